#include "flows/conversion_flow.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMessageBox>

#include "actions/editor_actions.h"
#include "dialogs/import_classes_dialog.h"
#include "document/editor_document.h"
#include "flows/document_files.h"
#include "flows/notifier.h"

namespace studio {
namespace {

// The filter chosen settles the two names that several formats share (.raw and .c64).
struct ForeignFilter {
  const char* filter;
  const char* format;  // the --format name it forces, or "" (the extension decides)
};
const ForeignFilter kForeignFilters[] = {
    {QT_TRANSLATE_NOOP("ConversionFlow", "B-Human run-length (*.c64)"), "bhuman"},
    {QT_TRANSLATE_NOOP("ConversionFlow", "Raw cells (*.raw)"), "raw"},
    {QT_TRANSLATE_NOOP("ConversionFlow", "Colour Detection Table (*.cdt)"), ""},
    {QT_TRANSLATE_NOOP("ConversionFlow", "SSL-Vision LUT (*.xml)"), ""},
    {QT_TRANSLATE_NOOP("ConversionFlow", "NUbots LUT (*.lut)"), ""},
    {QT_TRANSLATE_NOOP("ConversionFlow", "NUbots LookUpTable (*.yaml *.yml)"), ""},
    {QT_TRANSLATE_NOOP("ConversionFlow", "rUNSWift NNMC (*.nnmc *.bz2)"), ""},
    {QT_TRANSLATE_NOOP("ConversionFlow", "UT Austin Villa (*.col)"), ""},
    {QT_TRANSLATE_NOOP("ConversionFlow", "NaoTH colortable (*.c64)"), "naoth"},
    {QT_TRANSLATE_NOOP("ConversionFlow", "UPennalizers LUT (*.raw)"), "upenn"},
    {QT_TRANSLATE_NOOP("ConversionFlow", "Northern Bites (*.mtb)"), ""},
};

QString foreignFilters() {
  QStringList list;
  for (const ForeignFilter& f : kForeignFilters)
    list << ConversionFlow::tr(f.filter);
  list << ConversionFlow::tr("All files (*)");
  return list.join(";;");
}

// The format a chosen filter forces on a path whose extension several formats share;
// "" lets the extension (and for a .c64, its content) decide.
std::string forcedFormat(const QString& selectedFilter, const QString& path) {
  const auto kind = ctab::formatFromPath(path.toStdString());
  const bool shared = kind == ctab::TableFormat::Raw || kind == ctab::TableFormat::C64;
  for (const ForeignFilter& f : kForeignFilters)
    if (shared && ConversionFlow::tr(f.filter) == selectedFilter) return f.format;
  return "";
}

// The conversion dialog's rerun of a conversion that fills a report: the report, or
// why the conversion fails with those policies.
template <typename Convert>
ConversionDialog::Rerun rerunOf(Convert convert) {
  return [convert](const ConversionPolicies& policies) -> ctab::Result<ctab::ConversionReport> {
    ctab::ConversionReport report;
    if (auto converted = convert(policies, &report); !converted) return converted.error();
    return report;
  };
}

}  // namespace

ConversionFlow::ConversionFlow(EditorDocument* document, DocumentFiles* files, Notifier* notifier,
                               QObject* parent)
    : QObject(parent), document_(document), files_(files), notifier_(notifier) {}

void ConversionFlow::bindActions(const EditorActions& a) {
  connect(a.importTable, &QAction::triggered, this, &ConversionFlow::importTable);
  connect(a.exportTable, &QAction::triggered, this, &ConversionFlow::exportTable);
}

void ConversionFlow::importTable() {
  QString selected;
  const QString path = QFileDialog::getOpenFileName(notifier_->window(), tr("Import table"),
                                                    files_->startFolder(), foreignFilters(), &selected);
  if (path.isEmpty()) return;
  importFile(path, forcedFormat(selected, path));
}

std::optional<ConversionPolicies> ConversionFlow::chooseConversion(
    const QString& title, const QString& path, const ctab::Result<ctab::ConversionReport>& first,
    const ctab::ForeignSpec* exportSpec, const ConversionDialog::Rerun& rerun) {
  if (first && first.value().decided.empty()) return ConversionPolicies{};  // exact: nothing to ask
  if (!first && !exportSpec) {  // nothing to choose could mend it
    notifier_->error(QString::fromStdString(first.error().message));
    return std::nullopt;
  }
  ConversionDialog dialog(title, QFileInfo(path).fileName(), first, document_->classes(),
                          exportSpec, rerun, notifier_->window());
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return dialog.policies();
}

void ConversionFlow::importFile(const QString& path, const std::string& format) {
  ctab::LoadOptions options;
  options.format = format;
  const bool raw = format == "raw" || (format.empty() && ctab::formatFromPath(path.toStdString()) ==
                                                             ctab::TableFormat::Raw);
  if (raw) {
    // A .raw table has no names: ask for them, the document's own as the default.
    QStringList names;
    for (const auto& c : document_->classes().all())
      names << QString::fromStdString(c.name);
    bool ok = false;
    const QString list = QInputDialog::getText(notifier_->window(), tr("Classes of the .raw table"),
                                               tr("Class names, bit 0 first, separated by commas:"),
                                               QLineEdit::Normal, names.join(','), &ok);
    if (!ok) return;
    auto classes = ctab::ClassSet::fromList(list.toStdString());
    if (!classes) {
      notifier_->error(QString::fromStdString(classes.error().message));
      return;
    }
    options.classes = classes.value();
  }
  // Read with the default policies; again with the user's while they choose.
  auto read = [path, options](const ConversionPolicies& policies, ctab::ConversionReport* report) {
    ctab::LoadOptions withPolicies = options;
    policies.applyTo(withPolicies.import);
    withPolicies.report = report;
    return ctab::loadTable(path.toStdString(), withPolicies);
  };
  ctab::ConversionReport report;
  auto loaded = read(ConversionPolicies{}, &report);
  if (!loaded) {
    notifier_->error(QString::fromStdString(loaded.error().message));
    return;
  }
  const auto policies = chooseConversion(tr("Import"), path, report, nullptr, rerunOf(read));
  if (!policies) return;
  if (!report.decided.empty()) loaded = read(*policies, nullptr);
  if (!loaded) {
    notifier_->error(QString::fromStdString(loaded.error().message));
    return;
  }
  // Into a set, whose tables share their classes: the file's classes it lacks are
  // mapped onto the set's or left out (a dead end before, issue 19).
  ctab::ForeignClassMap mapping;
  const auto missing = ctab::classesWithoutCounterpart(loaded->classes, document_->classes());
  if (document_->tableCount() > 1 && !missing.empty()) {
    ImportClassesDialog dialog(QFileInfo(path).fileName(), missing, document_->classes(),
                               notifier_->window());
    if (dialog.exec() != QDialog::Accepted) return;
    mapping = dialog.mapping();
  }
  const ctab::Status imported =
      document_->importDocument(loaded.value(), QFileInfo(path).fileName(), mapping);
  if (!imported) {
    notifier_->error(QString::fromStdString(imported.error().message));
    return;
  }
  notifier_->say(tr("Imported %1").arg(path));
}

void ConversionFlow::exportTable() {
  QString selected;
  const QString path = QFileDialog::getSaveFileName(notifier_->window(), tr("Export table"),
                                                    files_->startFolder(), foreignFilters(), &selected);
  if (path.isEmpty()) return;
  const std::string format = forcedFormat(selected, path);
  auto encode = [this, path, format](const ConversionPolicies& policies,
                                     ctab::ConversionReport* report) {
    ctab::SaveOptions options;
    options.format = format;
    options.report = report;
    policies.applyTo(options.exportOptions);
    return document_->encodeExport(path, options);
  };
  // A format with classes of its own: a class of ours it lacks is mapped in the
  // question instead of ending the export.
  const auto target = ctab::resolveFormat(path.toStdString(), format);
  const ctab::ForeignSpec* spec = target ? ctab::foreignSpecOf(target.value()) : nullptr;
  ctab::ConversionReport report;
  auto encoded = encode(ConversionPolicies{}, &report);
  const ctab::Result<ctab::ConversionReport> first =
      encoded ? ctab::Result<ctab::ConversionReport>(report)
              : ctab::Result<ctab::ConversionReport>(encoded.error());
  const auto policies = chooseConversion(tr("Export"), path, first, spec, rerunOf(encode));
  if (!policies) return;
  if (!encoded || !report.decided.empty()) encoded = encode(*policies, nullptr);
  if (!encoded) {
    notifier_->error(QString::fromStdString(encoded.error().message));
    return;
  }
  if (ctab::Status written = ctab::writeFileAtomically(path.toStdString(), encoded->bytes);
      !written) {
    notifier_->error(QString::fromStdString(written.error().message));
    return;
  }
  // What the format could not keep, and every class that crossed into it.
  QStringList lost, mapped;
  for (const std::string& w : encoded->warnings)
    lost << QString::fromStdString(w);
  ctab::ConversionReport final;
  (void)encode(*policies, &final);
  for (const std::string& m : final.mappings)
    mapped << QString::fromStdString(m);
  if (!lost.isEmpty())
    QMessageBox::information(notifier_->window(), tr("Exported with losses"),
                             tr("%1 was written; the format could not keep:\n%2%3")
                                 .arg(path, lost.join('\n'),
                                      mapped.isEmpty() ? QString() : "\n\n" + mapped.join('\n')));
  else
    notifier_->say(
        tr("Exported %1%2").arg(path, mapped.isEmpty() ? QString() : ": " + mapped.join(", ")),
        8000);
}

}  // namespace studio
