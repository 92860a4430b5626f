// Import and export in our other formats and every other team's: the file dialog whose
// filter settles the names several formats share (.raw, .c64), the names a .raw table
// is given, the policy question of a lossy conversion (the cells each choice decides),
// the classes an import into a set maps, and what an export could not keep.
#pragma once

#include <optional>
#include <string>

#include <QObject>

#include "dialogs/conversion_dialog.h"

namespace studio {

class DocumentFiles;
class EditorActions;
class EditorDocument;
class Notifier;

class ConversionFlow : public QObject {
  Q_OBJECT
 public:
  ConversionFlow(EditorDocument* document, DocumentFiles* files, Notifier* notifier,
                 QObject* parent = nullptr);

  void bindActions(const EditorActions& actions);

  /// Asks for a file and imports it (undoable).
  void importTable();
  /// Reads another format into the document, after the user accepted its report.
  /// @param format a --format name, or "" to go by the file's name
  void importFile(const QString& path, const std::string& format);
  /// Asks for a file and format and writes the current table into it.
  void exportTable();

 private:
  // The policies the user chooses for a lossy conversion, seeing the cells each
  // decides (the defaults at once when none did); nullopt when cancelled. A failed
  // first try is asked about only for an export with classes to map (exportSpec);
  // otherwise its error is shown.
  std::optional<ConversionPolicies> chooseConversion(
      const QString& title, const QString& path, const ctab::Result<ctab::ConversionReport>& first,
      const ctab::ForeignSpec* exportSpec, const ConversionDialog::Rerun& rerun);

  EditorDocument* document_;
  DocumentFiles* files_;
  Notifier* notifier_;
};

}  // namespace studio
