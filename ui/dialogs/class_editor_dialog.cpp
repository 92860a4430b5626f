#include "dialogs/class_editor_dialog.h"

#include <algorithm>

#include <QColorDialog>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "document/editor_document.h"
#include "render/class_overlay.h"

namespace studio {
namespace {
enum Column { kKey, kName, kCells, kColumns };

QIcon swatch(ctab::Rgb rgb) {
  QPixmap pixmap(16, 16);
  pixmap.fill(toQColor(rgb));
  QPainter painter(&pixmap);
  painter.setPen(Qt::black);
  painter.drawRect(0, 0, 15, 15);
  return QIcon(pixmap);
}

QString message(const ctab::Error& error) {
  return QString::fromStdString(error.message);
}
}  // namespace

ClassEditorDialog::ClassEditorDialog(EditorDocument* document, QWidget* parent)
    : QDialog(parent),
      document_(document),
      table_(new QTableWidget(0, kColumns, this)),
      problem_(new QLabel(this)),
      add_(new QPushButton(tr("&Add..."), this)),
      remove_(new QPushButton(tr("&Remove"), this)),
      up_(new QPushButton(tr("Move &Up"), this)),
      down_(new QPushButton(tr("Move &Down"), this)),
      colour_(new QPushButton(tr("&Colour..."), this)) {
  setObjectName("classEditor");
  setWindowTitle(tr("Classes"));
  table_->setObjectName("classTable");
  table_->setHorizontalHeaderLabels({tr("Key"), tr("Name"), tr("Cells")});
  table_->verticalHeader()->hide();
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::SelectedClicked);
  table_->horizontalHeader()->setSectionResizeMode(kName, QHeaderView::Stretch);
  table_->setToolTip(
      tr("Double-click a name (or F2) to rename it. Names: letters, digits, "
         "'_' and '-', unique; the key paints with the class."));
  problem_->setObjectName("classProblem");
  problem_->setWordWrap(true);
  problem_->setStyleSheet("color: #c0392b;");
  add_->setObjectName("addClass");
  remove_->setObjectName("removeClass");
  up_->setObjectName("moveClassUp");
  down_->setObjectName("moveClassDown");
  colour_->setObjectName("recolourClass");
  add_->setToolTip(tr("A new, empty class at the end (at most 8)"));
  remove_->setToolTip(tr("Clear the class from every cell; the classes after it move up"));
  up_->setToolTip(tr("Swap with the class before: its bit and key change, cells follow"));
  down_->setToolTip(tr("Swap with the class after"));
  colour_->setToolTip(tr("The colour the class is drawn in"));

  auto* buttons = new QVBoxLayout;
  for (QPushButton* b : {add_, remove_, up_, down_, colour_})
    buttons->addWidget(b);
  buttons->addStretch(1);
  auto* row = new QHBoxLayout;
  row->addWidget(table_, 1);
  row->addLayout(buttons);
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
  // Return commits a rename; it must not also press a default button and close.
  for (QPushButton* b : findChildren<QPushButton*>())
    b->setAutoDefault(false);
  close->button(QDialogButtonBox::Close)->setAutoDefault(false);
  connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row, 1);
  layout->addWidget(problem_);
  layout->addWidget(new QLabel(tr("Every change is one step of Edit > Undo."), this));
  layout->addWidget(close);
  // Room for all eight classes without scrolling.
  table_->setMinimumHeight(table_->horizontalHeader()->sizeHint().height() +
                           ctab::kMaxClasses * table_->verticalHeader()->defaultSectionSize() +
                           2 * table_->frameWidth());
  resize(460, sizeHint().height());

  connect(add_, &QPushButton::clicked, this, [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Add class"), tr("Name of the new class:"),
                                               QLineEdit::Normal, QString(), &ok);
    if (ok) addNamed(name.trimmed());
  });
  connect(remove_, &QPushButton::clicked, this, [this] { removeCurrent(true); });
  connect(up_, &QPushButton::clicked, this, [this] { moveCurrent(-1); });
  connect(down_, &QPushButton::clicked, this, [this] { moveCurrent(+1); });
  connect(colour_, &QPushButton::clicked, this, &ClassEditorDialog::recolourCurrent);
  connect(table_, &QTableWidget::itemChanged, this, &ClassEditorDialog::renamed);
  connect(table_, &QTableWidget::itemSelectionChanged, this, &ClassEditorDialog::updateButtons);
  connect(document_, &EditorDocument::classesChanged, this, &ClassEditorDialog::refresh);
  connect(document_, &EditorDocument::tableChanged, this, &ClassEditorDialog::refresh);
}

int ClassEditorDialog::currentBit() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.first().row();
}

void ClassEditorDialog::selectBit(int bit) {
  if (bit >= 0 && bit < table_->rowCount()) table_->selectRow(bit);
  updateButtons();
}

void ClassEditorDialog::showEvent(QShowEvent* event) {
  refresh();
  QDialog::showEvent(event);
}

void ClassEditorDialog::refresh() {
  if (!isVisible()) return;  // painting goes on behind a closed editor: count on show
  const int keep = std::max(0, currentBit());
  refreshing_ = true;  // our own item changes are no renames
  const ctab::ClassSet& classes = document_->classes();
  // Rows are updated in place, never replaced: a rename arrives from inside the
  // edited item's own setData, which must not delete that item.
  table_->setRowCount(classes.size());
  const QLocale locale;
  const ctab::TableStats stats = ctab::computeStats(document_->table());
  auto cell = [this](int row, int column, Qt::ItemFlags flags) {
    QTableWidgetItem* item = table_->item(row, column);
    if (!item) {
      item = new QTableWidgetItem;
      item->setFlags(flags);
      table_->setItem(row, column, item);
    }
    return item;
  };
  const Qt::ItemFlags fixed = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
  for (int bit = 0; bit < classes.size(); ++bit) {
    QTableWidgetItem* key = cell(bit, kKey, fixed);
    key->setText(QString::number(bit + 1));
    key->setTextAlignment(Qt::AlignCenter);
    QTableWidgetItem* name = cell(bit, kName, fixed | Qt::ItemIsEditable);
    name->setIcon(swatch(classes.at(bit).color));
    name->setText(QString::fromStdString(classes.at(bit).name));
    QTableWidgetItem* cells = cell(bit, kCells, fixed);
    cells->setText(locale.toString(stats.exact[bit] + stats.inAmbiguous[bit]));
    cells->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    cells->setToolTip(tr("Cells holding the class, alone or in an ambiguous set"));
  }
  table_->resizeColumnToContents(kKey);
  refreshing_ = false;
  selectBit(std::min(keep, classes.size() - 1));
}

void ClassEditorDialog::updateButtons() {
  const int bit = currentBit(), n = table_->rowCount();
  add_->setEnabled(n < ctab::kMaxClasses);
  remove_->setEnabled(bit >= 0);
  colour_->setEnabled(bit >= 0);
  up_->setEnabled(bit > 0);
  down_->setEnabled(bit >= 0 && bit + 1 < n);
}

void ClassEditorDialog::showProblem(const QString& text) {
  problem_->setText(text);
}

void ClassEditorDialog::renamed(QTableWidgetItem* item) {
  if (refreshing_ || item->column() != kName) return;
  const int bit = item->row();
  const ctab::Status status = document_->renameClass(bit, item->text().trimmed());
  showProblem(status ? QString() : message(status.error()));
  if (!status) refresh();  // back to the name the class still has
}

void ClassEditorDialog::addNamed(const QString& name) {
  const ctab::Status status = document_->addClass(name);
  showProblem(status ? QString() : message(status.error()));
  if (status) selectBit(document_->classes().size() - 1);
}

void ClassEditorDialog::removeCurrent(bool askFirst) {
  const int bit = currentBit();
  if (bit < 0) return;
  const QString name = QString::fromStdString(document_->classes().at(bit).name);
  const int cells = document_->cellsWithClass(bit);
  if (askFirst && cells > 0) {
    QMessageBox box(QMessageBox::Question, tr("Remove class"),
                    tr("Remove %1? It is cleared from %2 cell(s) (ambiguous sets lose it) and "
                       "the classes after it move up one key. Undo brings it back.")
                        .arg(name, QLocale().toString(cells)),
                    QMessageBox::Yes | QMessageBox::Cancel, this);
    box.setObjectName("removeClassBox");
    if (box.exec() != QMessageBox::Yes) return;
  }
  const ctab::Status status = document_->removeClass(bit);
  showProblem(status ? QString() : message(status.error()));
}

void ClassEditorDialog::moveCurrent(int delta) {
  const int bit = currentBit();
  if (bit < 0) return;
  const ctab::Status status = document_->moveClass(bit, bit + delta);
  showProblem(status ? QString() : message(status.error()));
  if (status) selectBit(bit + delta);
}

void ClassEditorDialog::recolourCurrent() {
  const int bit = currentBit();
  if (bit < 0) return;
  const QColor chosen = QColorDialog::getColor(
      toQColor(document_->classes().at(bit).color), this,
      tr("Colour of %1").arg(QString::fromStdString(document_->classes().at(bit).name)));
  if (!chosen.isValid()) return;
  const ctab::Rgb rgb{static_cast<std::uint8_t>(chosen.red()),
                      static_cast<std::uint8_t>(chosen.green()),
                      static_cast<std::uint8_t>(chosen.blue())};
  const ctab::Status status = document_->recolourClass(bit, rgb);
  showProblem(status ? QString() : message(status.error()));
}

}  // namespace studio
