// Rows of "CLASS as [choice]": each class of one side mapped onto a class of the
// other, or left out. The export maps our classes onto a format's, an import into a
// set the file's classes onto the set's; both can take a class-map file's lines
// (`theirs = ours`) as ctab convert --class-map reads them.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <QWidget>

#include "ctab/formats/foreign_table.h"

class QComboBox;
class QFormLayout;

namespace studio {

class ClassMapForm : public QWidget {
  Q_OBJECT
 public:
  struct Row {
    std::string from;
    int initial = -1;  ///< the index in `to` it starts as; -1: left out
    QString tip;
  };
  /// @param to the classes a row can become; every row can also be left out
  ClassMapForm(const std::vector<Row>& rows, const std::vector<std::string>& to,
               QWidget* parent = nullptr);

  /// Per row, the class it becomes (nullopt: left out), in the rows' order.
  std::vector<std::pair<std::string, std::optional<std::string>>> choices() const;
  /// Sets one row: an index into `to`, or -1 to leave it out. Unknown names are ignored.
  void choose(const std::string& from, int to);
  bool empty() const { return boxes_.empty(); }

  /// A class-map file the user chooses (lines `theirs = ours`), read: nullopt when
  /// cancelled, else the map or why the file cannot be one.
  static std::optional<ctab::Result<ctab::ForeignClassMap>> askForMapFile(QWidget* parent);

 signals:
  void changed();

 private:
  std::vector<std::string> to_;
  std::vector<std::pair<std::string, QComboBox*>> boxes_;
};

}  // namespace studio
