#include "dialogs/import_classes_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "dialogs/class_map_form.h"

namespace studio {

ImportClassesDialog::ImportClassesDialog(const QString& fileName,
                                         const std::vector<std::string>& missing,
                                         const ctab::ClassSet& setClasses, QWidget* parent)
    : QDialog(parent), note_(new QLabel(this)) {
  setObjectName("importClassesDialog");
  setWindowTitle(tr("Classes of %1").arg(fileName));
  for (const ctab::BaseClass& c : setClasses.all())
    setNames_.push_back(c.name);
  std::vector<ClassMapForm::Row> rows;
  for (const std::string& name : missing)
    rows.push_back({name, -1,
                    tr("The set's tables share their classes and have none called %1: import "
                       "its cells as one of them, or leave them out")
                        .arg(QString::fromStdString(name))});
  form_ = new ClassMapForm(rows, setNames_, this);
  auto* intro = new QLabel(
      tr("The tables of this document share their classes, and %1 has classes they do not "
         "have. Choose which of the set's classes each becomes, or leave its cells out (as "
         "ctab convert --class-map does):")
          .arg(fileName),
      this);
  intro->setWordWrap(true);
  auto* load = new QPushButton(tr("Class Map File..."), this);
  load->setObjectName("loadClassMap");
  load->setToolTip(tr("Set the choices from a file of lines 'theirs = ours'"));
  connect(load, &QPushButton::clicked, this, &ImportClassesDialog::loadClassMap);
  note_->setObjectName("importClassesNote");
  note_->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro);
  layout->addWidget(form_);
  layout->addWidget(load, 0, Qt::AlignLeft);
  layout->addWidget(note_);
  layout->addWidget(buttons);
}

ctab::ForeignClassMap ImportClassesDialog::mapping() const {
  ctab::ForeignClassMap map;
  for (const auto& [theirs, ours] : form_->choices()) {
    if (ours)
      map.pairs.emplace_back(theirs, *ours);
    else
      map.drop.push_back(theirs);
  }
  return map;
}

void ImportClassesDialog::loadClassMap() {
  const auto chosen = ClassMapForm::askForMapFile(this);
  if (!chosen) return;
  const auto& map = *chosen;
  if (!map) {
    note_->setText(QString::fromStdString(map.error().message));
    return;
  }
  for (const auto& [theirs, ours] : map->pairs)
    for (std::size_t i = 0; i < setNames_.size(); ++i)
      if (ctab::sameClassName(setNames_[i], ours)) form_->choose(theirs, int(i));
  for (const std::string& dropped : map->drop)
    form_->choose(dropped, -1);
  note_->setText(tr("Choices set from the class map"));
}

}  // namespace studio
