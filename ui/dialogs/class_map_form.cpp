#include "dialogs/class_map_form.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>

namespace studio {

ClassMapForm::ClassMapForm(const std::vector<Row>& rows, const std::vector<std::string>& to,
                           QWidget* parent)
    : QWidget(parent), to_(to) {
  auto* form = new QFormLayout(this);
  form->setContentsMargins(0, 0, 0, 0);
  for (const Row& row : rows) {
    auto* box = new QComboBox(this);
    box->setObjectName(QString::fromStdString("mapping_" + row.from));
    for (const std::string& name : to_)
      box->addItem(QString::fromStdString(name));
    box->addItem(tr("(left out)"));
    box->setCurrentIndex(row.initial >= 0 && row.initial < int(to_.size()) ? row.initial
                                                                           : box->count() - 1);
    box->setToolTip(row.tip);
    form->addRow(tr("%1 as").arg(QString::fromStdString(row.from)), box);
    boxes_.emplace_back(row.from, box);
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this, &ClassMapForm::changed);
  }
}

std::vector<std::pair<std::string, std::optional<std::string>>> ClassMapForm::choices() const {
  std::vector<std::pair<std::string, std::optional<std::string>>> out;
  for (const auto& [from, box] : boxes_) {
    const int i = box->currentIndex();
    out.emplace_back(from, i >= 0 && i < int(to_.size()) ? std::optional(to_[std::size_t(i)])
                                                         : std::nullopt);
  }
  return out;
}

void ClassMapForm::choose(const std::string& from, int to) {
  for (const auto& [name, box] : boxes_)
    if (name == from) box->setCurrentIndex(to >= 0 && to < int(to_.size()) ? to : box->count() - 1);
}

std::optional<ctab::Result<ctab::ForeignClassMap>> ClassMapForm::askForMapFile(QWidget* parent) {
  const QString path = QFileDialog::getOpenFileName(
      parent, tr("Class map"), QString(), tr("Class maps (*.map *.txt *.cfg);;All files (*)"));
  if (path.isEmpty()) return std::nullopt;
  return ctab::loadClassMap(path.toStdString());
}

}  // namespace studio
