// Edits a table's metadata: venue, lighting, camera, author and notes; other keys
// the file carries are kept as they are.
#pragma once

#include <QDialog>
#include <map>

#include "ctab/table_document.h"

class QLineEdit;
class QPlainTextEdit;

namespace studio {

class MetadataDialog : public QDialog {
  Q_OBJECT
 public:
  MetadataDialog(const ctab::Metadata& metadata, QWidget* parent = nullptr);
  ctab::Metadata metadata() const;

 private:
  ctab::Metadata original_;
  std::map<std::string, QLineEdit*> fields_;
  QPlainTextEdit* notes_;
};

}  // namespace studio
