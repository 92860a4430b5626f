// Asks which classes to copy from another table, and whether they replace this
// table's cells of them or are added to them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <QDialog>

#include "ctab/class_copy.h"

class QCheckBox;
class QRadioButton;

namespace studio {

class CopyClassesDialog : public QDialog {
  Q_OBJECT
 public:
  CopyClassesDialog(const QString& sourceName, const std::vector<std::string>& shared,
                    QWidget* parent = nullptr);
  std::vector<std::string> chosen() const;
  ctab::ClassCopyMode mode() const;

 private:
  std::vector<std::pair<std::string, QCheckBox*>> boxes_;
  QRadioButton* replace_;
};

}  // namespace studio
