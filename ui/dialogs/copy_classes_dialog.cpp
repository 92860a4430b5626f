#include "dialogs/copy_classes_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace studio {

CopyClassesDialog::CopyClassesDialog(const QString& sourceName,
                                     const std::vector<std::string>& shared, QWidget* parent)
    : QDialog(parent), replace_(new QRadioButton(tr("Replace this table's cells of them"), this)) {
  setObjectName("copyClassesDialog");
  setWindowTitle(tr("Copy classes"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Classes to copy from %1:").arg(sourceName), this));
  for (const std::string& name : shared) {
    auto* box = new QCheckBox(QString::fromStdString(name), this);
    box->setObjectName(QString::fromStdString("copy_" + name));
    box->setChecked(true);
    layout->addWidget(box);
    boxes_.emplace_back(name, box);
  }
  auto* add = new QRadioButton(tr("Add them to this table's cells"), this);
  replace_->setObjectName("copyReplace");
  add->setObjectName("copyAdd");
  replace_->setChecked(true);
  layout->addWidget(replace_);
  layout->addWidget(add);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

std::vector<std::string> CopyClassesDialog::chosen() const {
  std::vector<std::string> names;
  for (const auto& [name, box] : boxes_)
    if (box->isChecked()) names.push_back(name);
  return names;
}

ctab::ClassCopyMode CopyClassesDialog::mode() const {
  return replace_->isChecked() ? ctab::ClassCopyMode::Replace : ctab::ClassCopyMode::Add;
}

}  // namespace studio
