// An import into a set of tables, whose classes the tables share: the file's classes
// the set lacks are mapped onto the set's or left out, as `ctab convert --class-map`
// maps them (a class-map file's lines `theirs = ours` can fill the choices).
#pragma once

#include <string>
#include <vector>

#include <QDialog>

#include "ctab/class_set.h"
#include "ctab/formats/foreign_table.h"

class QLabel;

namespace studio {

class ClassMapForm;

class ImportClassesDialog : public QDialog {
  Q_OBJECT
 public:
  /// @param missing the file's classes without a class of the same name in the set
  ImportClassesDialog(const QString& fileName, const std::vector<std::string>& missing,
                      const ctab::ClassSet& setClasses, QWidget* parent = nullptr);

  /// The choices as a class map: (file's class, set's class) pairs and the file's
  /// classes left out.
  ctab::ForeignClassMap mapping() const;

 private:
  void loadClassMap();

  std::vector<std::string> setNames_;
  ClassMapForm* form_;
  QLabel* note_;
};

}  // namespace studio
