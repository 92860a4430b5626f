#include "dialogs/conversion_dialog.h"

#include "dialogs/class_map_form.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace studio {

void ConversionPolicies::applyTo(ctab::ExportOptions& options) const {
  options.mapping = mapping;
  options.yMerge = yMerge;
  options.ambiguous = ambiguous;
  options.priority = priority;
}

namespace {
bool decided(const ctab::ConversionReport& report, const std::string& prefix) {
  for (const auto& d : report.decided)
    if (d.policy.rfind(prefix, 0) == 0) return true;
  return false;
}

// The policies to offer: those that decided cells, or when the conversion could not
// run at all, those the format can need.
struct Needed {
  bool merge = false, yMerge = false, ambiguous = false;
};
Needed neededPolicies(const ctab::Result<ctab::ConversionReport>& first,
                      const ctab::ForeignSpec* exportSpec) {
  if (first) {
    const ctab::ConversionReport& r = first.value();
    return Needed{decided(r, "--merge"), decided(r, "--y-merge"),
                  decided(r, "--priority") || decided(r, "--ambiguous")};
  }
  if (!exportSpec) return {};
  return Needed{false, exportSpec->bitsY < 6, !exportSpec->bitmask};
}
}  // namespace

ConversionDialog::ConversionDialog(const QString& title, const QString& fileName,
                                   const ctab::Result<ctab::ConversionReport>& first,
                                   const ctab::ClassSet& classes,
                                   const ctab::ForeignSpec* exportSpec, Rerun rerun,
                                   QWidget* parent)
    : QDialog(parent),
      rerun_(std::move(rerun)),
      exportSpec_(exportSpec),
      report_(new QLabel(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
  setObjectName("conversionDialog");
  setWindowTitle(title);
  auto* layout = new QVBoxLayout(this);
  auto* intro =
      new QLabel((exportSpec ? tr("%1 cannot be converted exactly. Choose which of its classes "
                                  "each of ours becomes, and how the cells it cannot hold are "
                                  "decided (the same policies as ctab convert's flags):")
                             : tr("%1 cannot be converted exactly. Choose how the cells it "
                                  "cannot hold are decided (the same policies as ctab "
                                  "convert's flags):"))
                     .arg(fileName),
                 this);
  intro->setWordWrap(true);
  layout->addWidget(intro);
  auto* form = new QFormLayout;
  layout->addLayout(form);
  auto schedule = [this] { QTimer::singleShot(0, this, &ConversionDialog::rerun); };

  const Needed needed = neededPolicies(first, exportSpec);
  if (exportSpec) {
    // Each of our classes as one of the format's (--class-map), or left out (--drop).
    std::vector<ClassMapForm::Row> rows;
    for (int i = 0; i < classes.size(); ++i) {
      const std::string& ours = classes.at(i).name;
      const int theirs = ctab::foreignClassFor(*exportSpec, {}, ours);
      rows.push_back(
          {ours, theirs,
           theirs >= 0 ? tr("%1 is written as %2's class of this name")
                             .arg(QString::fromStdString(ours),
                                  QString::fromStdString(exportSpec->title))
                       : tr("%2 has no class of this name: choose one, or leave %1's cells out")
                             .arg(QString::fromStdString(ours),
                                  QString::fromStdString(exportSpec->title))});
    }
    std::vector<std::string> theirNames;
    for (const ctab::ForeignClass& c : exportSpec->classes)
      theirNames.push_back(c.name);
    mapping_ = new ClassMapForm(rows, theirNames, this);
    form->addRow(mapping_);
    connect(mapping_, &ClassMapForm::changed, this, schedule);
    auto* load = new QPushButton(tr("Class Map File..."), this);
    load->setObjectName("loadClassMap");
    load->setToolTip(
        tr("Set the classes from a file of lines 'theirs = ours', as ctab "
           "convert --class-map reads"));
    form->addRow(QString(), load);
    connect(load, &QPushButton::clicked, this, &ConversionDialog::loadClassMap);
  }
  // Each combo box lists its policies in the order of the core's enum.
  if (needed.merge)
    merge_ = addPolicyBox(form, "mergePolicy", tr("128-level cells"),
                          {tr("union: every class kept, disagreement ambiguous"),
                           tr("majority: the most frequent value")},
                          tr("How the 8 cells of the 128-level grid in one of ours become one "
                             "(--merge union|majority)"));
  if (needed.yMerge)
    yMerge_ = addPolicyBox(form, "yMergePolicy", tr("Y levels"),
                           {tr("majority: the most frequent value"),
                            tr("priority: the first class of the priority list present"),
                            tr("any: a class in any of the levels survives")},
                           tr("How our Y levels become one of the format's (--y-merge "
                              "majority|priority|any)"));
  if (needed.ambiguous || needed.yMerge) {
    if (needed.ambiguous)
      ambiguous_ = addPolicyBox(
          form, "ambiguousPolicy", tr("Ambiguous cells"),
          {tr("its member first in the priority list"), tr("none: the cell is left empty")},
          tr("What an ambiguous cell the format cannot store becomes "
             "(--priority / --ambiguous none)"));
    priority_ = new QListWidget(this);
    priority_->setObjectName("priorityList");
    priority_->setDragDropMode(QAbstractItemView::InternalMove);
    priority_->setToolTip(tr("Highest priority first: drag a class to move it (--priority)"));
    for (int i = 0; i < classes.size(); ++i)
      priority_->addItem(QString::fromStdString(classes.at(i).name));
    priority_->setMaximumHeight(priority_->sizeHintForRow(0) * (classes.size() + 1));
    form->addRow(tr("Priority"), priority_);
    QAbstractItemModel* model = priority_->model();
    connect(model, &QAbstractItemModel::rowsMoved, this, schedule);
    connect(model, &QAbstractItemModel::rowsInserted, this, schedule);
    connect(model, &QAbstractItemModel::layoutChanged, this, schedule);
  }
  report_->setObjectName("conversionReport");
  report_->setWordWrap(true);
  report_->setTextFormat(Qt::PlainText);
  layout->addWidget(report_);
  buttons_->button(QDialogButtonBox::Ok)->setText(title);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons_);
  showReport(first);
  // The controls' first state may differ from the defaults (a class without a
  // counterpart starts left out): convert once with it.
  if (mapping_ && !mapping_->empty()) schedule();
}

void ConversionDialog::loadClassMap() {
  const auto chosen = ClassMapForm::askForMapFile(this);
  if (!chosen) return;
  const auto& map = *chosen;
  if (!map) {
    report_->setText(QString::fromStdString(map.error().message));
    return;
  }
  // As ctab convert applies a map: its pairs and drops, the other classes by name; a
  // class neither maps keeps the choice made here.
  for (const auto& [ours, chosen] : mapping_->choices()) {
    const int theirs = ctab::foreignClassFor(*exportSpec_, map.value(), ours);
    if (theirs >= 0 || theirs == -2) mapping_->choose(ours, theirs);
  }
  QTimer::singleShot(0, this, &ConversionDialog::rerun);
}

void ConversionDialog::accept() {
  collectPolicies();  // a choice made just now, before its rerun ran
  QDialog::accept();
}

void ConversionDialog::rerun() {
  collectPolicies();
  showReport(rerun_(policies_));
}

void ConversionDialog::showReport(const ctab::Result<ctab::ConversionReport>& report) {
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(report.ok());
  if (!report) {
    report_->setText(QString::fromStdString(report.error().message));
    return;
  }
  const std::string line = report.value().policyLine();
  QString text = line.empty() ? tr("Exact: no cell needs a policy.") : QString::fromStdString(line) + '.';
  // Each class across the boundary, one line: a silent red -> pink is a wrong table.
  for (const std::string& mapped : report.value().mappings)
    text += "\n" + QString::fromStdString(mapped);
  report_->setText(text);
}

QComboBox* ConversionDialog::addPolicyBox(QFormLayout* form, const char* name, const QString& label,
                                          const QStringList& policies, const QString& tip) {
  auto* box = new QComboBox(this);
  box->setObjectName(name);
  box->addItems(policies);
  box->setToolTip(tip);
  form->addRow(label, box);
  connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { QTimer::singleShot(0, this, &ConversionDialog::rerun); });
  return box;
}

void ConversionDialog::collectPolicies() {
  if (merge_) policies_.merge = static_cast<ctab::MergePolicy>(merge_->currentIndex());
  if (yMerge_) policies_.yMerge = static_cast<ctab::YMergePolicy>(yMerge_->currentIndex());
  if (ambiguous_)
    policies_.ambiguous = static_cast<ctab::AmbiguousPolicy>(ambiguous_->currentIndex());
  policies_.mapping = {};
  if (mapping_)
    for (const auto& [ours, theirs] : mapping_->choices()) {
      if (theirs)
        policies_.mapping.pairs.emplace_back(*theirs, ours);
      else
        policies_.mapping.drop.push_back(ours);
    }
  policies_.priority.clear();
  if (priority_)
    for (int i = 0; i < priority_->count(); ++i)
      policies_.priority.push_back(priority_->item(i)->text().toStdString());
}

}  // namespace studio
