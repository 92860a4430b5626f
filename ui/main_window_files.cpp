// The window's file operations: tables (new, open, save, import, export, recent),
// frames, metadata, and the questions they ask.
#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>

#include "dialogs/import_classes_dialog.h"
#include "dialogs/metadata_dialog.h"
#include "dialogs/raw_format_dialog.h"
#include "document/autosave.h"
#include "document/editor_document.h"
#include "main_window.h"
#include "preview/comparison_preview.h"

namespace studio {
namespace {
constexpr int kRecentFiles = 8;
const char* const kTableFilter = QT_TRANSLATE_NOOP("MainWindow", "Colour tables (*.ctab)");
const char* const kCdtFilter =
    QT_TRANSLATE_NOOP("MainWindow", "Colour Detection Tables, rectangles (*.cdt)");
const char* const kOpenFilter =
    QT_TRANSLATE_NOOP("MainWindow", "Colour tables (*.ctab *.cdt);;All files (*)");

bool isCdtPath(const QString& path) {
  return ctab::formatFromPath(path.toStdString()) == ctab::TableFormat::Cdt;
}
// Import and export: our other formats and every other team's. The filter chosen
// settles the two names that several formats share (.raw and .c64).
struct ForeignFilter {
  const char* filter;
  const char* format;  // the --format name it forces, or "" (the extension decides)
};
const ForeignFilter kForeignFilters[] = {
    {QT_TRANSLATE_NOOP("MainWindow", "B-Human run-length (*.c64)"), "bhuman"},
    {QT_TRANSLATE_NOOP("MainWindow", "Raw cells (*.raw)"), "raw"},
    {QT_TRANSLATE_NOOP("MainWindow", "Colour Detection Table (*.cdt)"), ""},
    {QT_TRANSLATE_NOOP("MainWindow", "SSL-Vision LUT (*.xml)"), ""},
    {QT_TRANSLATE_NOOP("MainWindow", "NUbots LUT (*.lut)"), ""},
    {QT_TRANSLATE_NOOP("MainWindow", "NUbots LookUpTable (*.yaml *.yml)"), ""},
    {QT_TRANSLATE_NOOP("MainWindow", "rUNSWift NNMC (*.nnmc *.bz2)"), ""},
    {QT_TRANSLATE_NOOP("MainWindow", "UT Austin Villa (*.col)"), ""},
    {QT_TRANSLATE_NOOP("MainWindow", "NaoTH colortable (*.c64)"), "naoth"},
    {QT_TRANSLATE_NOOP("MainWindow", "UPennalizers LUT (*.raw)"), "upenn"},
    {QT_TRANSLATE_NOOP("MainWindow", "Northern Bites (*.mtb)"), ""},
};

QString foreignFilters() {
  QStringList list;
  for (const ForeignFilter& f : kForeignFilters)
    list << MainWindow::tr(f.filter);
  list << MainWindow::tr("All files (*)");
  return list.join(";;");
}

// The format a chosen filter forces on a path whose extension several formats share;
// "" lets the extension (and for a .c64, its content) decide.
std::string forcedFormat(const QString& selectedFilter, const QString& path) {
  const auto kind = ctab::formatFromPath(path.toStdString());
  const bool shared = kind == ctab::TableFormat::Raw || kind == ctab::TableFormat::C64;
  for (const ForeignFilter& f : kForeignFilters)
    if (shared && MainWindow::tr(f.filter) == selectedFilter) return f.format;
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

void MainWindow::showError(const QString& message) {
  statusBar()->showMessage(message, 10000);
  QMessageBox box(QMessageBox::Warning, tr("Colortable Studio"), message, QMessageBox::Ok, this);
  box.setObjectName("errorBox");
  box.exec();
}

bool MainWindow::openTable(const QString& path) {
  const ctab::Status status = document_->open(path);
  if (!status) {
    showError(QString::fromStdString(status.error().message));
    return false;
  }
  addRecentFile(path);
  statusBar()->showMessage(tr("Opened %1").arg(path), 4000);
  return true;
}

void MainWindow::openFrames(const QStringList& paths) {
  const int before = frames_->count();
  const int added = frames_->open(paths);
  if (added > 0) {
    // The frames just opened are the ones the user wants to see (issue 19: an added
    // frame went to the end of the strip and the old one stayed on screen).
    if (before > 0) frames_->setCurrentIndex(before);
    statusBar()->showMessage(tr("Opened %n frame(s)", "", added), 4000);
  }
  rememberTableFrames();
}

QString MainWindow::startFolder() const {
  // File dialogs start where the document's table is, not in the working folder.
  return document_->path().isEmpty() ? QString() : QFileInfo(document_->path()).absolutePath();
}

void MainWindow::newTable() {
  if (maybeSave()) document_->reset();
}

void MainWindow::openTableDialog() {
  if (!maybeSave()) return;
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open table"), startFolder(), tr(kOpenFilter));
  if (!path.isEmpty()) openTable(path);
}

void MainWindow::openFramesDialog() {
  const QString filter = tr("Camera frames (*.png *.jpg *.jpeg *.bmp *.yuyv *.yuv)");
  const QStringList paths =
      QFileDialog::getOpenFileNames(this, tr("Open frames"), startFolder(), filter);
  if (!paths.isEmpty()) openFrames(paths);
}

void MainWindow::openFolderDialog() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Open a folder of frames"), startFolder());
  if (!dir.isEmpty()) openFrames({dir});
}

bool MainWindow::save() {
  // A .cdt document back in free painting has cells no .cdt can hold: ask where.
  if (document_->path().isEmpty() || (isCdtPath(document_->path()) && !document_->isCdtMode()))
    return saveAs();
  const auto saved = document_->saveAs(document_->path());
  if (!saved) {
    showError(QString::fromStdString(saved.error().message));
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(document_->path()), 4000);
  return true;
}

bool MainWindow::saveAs() {
  // In CDT mode the rectangles are the document (.cdt); a .ctab keeps their cells. A
  // set's tables go to a .ctab, whatever mode one of them is in: a .cdt holds one.
  const bool cdt = document_->isCdtMode() && document_->tableCount() == 1;
  QString suggested = document_->path();
  if (!cdt && isCdtPath(suggested))
    suggested =
        QFileInfo(suggested).path() + "/" + QFileInfo(suggested).completeBaseName() + ".ctab";
  const QString filter = cdt ? tr(kCdtFilter) + ";;" + tr(kTableFilter) : tr(kTableFilter);
  QString path = QFileDialog::getSaveFileName(this, tr("Save table"), suggested, filter);
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += cdt ? ".cdt" : ".ctab";
  const auto saved = document_->saveAs(path);
  if (!saved) {
    showError(QString::fromStdString(saved.error().message));
    return false;
  }
  addRecentFile(path);
  return true;
}

bool MainWindow::maybeSave() {
  if (!document_->isModified()) return true;
  QMessageBox box(QMessageBox::Question, tr("Unsaved changes"),
                  tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName("unsavedBox");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save();
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

void MainWindow::importTable() {
  QString selected;
  const QString path = QFileDialog::getOpenFileName(this, tr("Import table"), startFolder(),
                                                    foreignFilters(), &selected);
  if (path.isEmpty()) return;
  importTableFile(path, forcedFormat(selected, path));
}

std::optional<ConversionPolicies> MainWindow::chooseConversion(
    const QString& title, const QString& path, const ctab::Result<ctab::ConversionReport>& first,
    const ctab::ForeignSpec* exportSpec, const ConversionDialog::Rerun& rerun) {
  if (first && first.value().decided.empty()) return ConversionPolicies{};  // exact: nothing to ask
  if (!first && !exportSpec) {  // nothing to choose could mend it
    showError(QString::fromStdString(first.error().message));
    return std::nullopt;
  }
  ConversionDialog dialog(title, QFileInfo(path).fileName(), first, document_->classes(),
                          exportSpec, rerun, this);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  return dialog.policies();
}

void MainWindow::importTableFile(const QString& path, const std::string& format) {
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
    const QString list = QInputDialog::getText(this, tr("Classes of the .raw table"),
                                               tr("Class names, bit 0 first, separated by commas:"),
                                               QLineEdit::Normal, names.join(','), &ok);
    if (!ok) return;
    auto classes = ctab::ClassSet::fromList(list.toStdString());
    if (!classes) {
      showError(QString::fromStdString(classes.error().message));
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
    showError(QString::fromStdString(loaded.error().message));
    return;
  }
  const auto policies = chooseConversion(tr("Import"), path, report, nullptr, rerunOf(read));
  if (!policies) return;
  if (!report.decided.empty()) loaded = read(*policies, nullptr);
  if (!loaded) {
    showError(QString::fromStdString(loaded.error().message));
    return;
  }
  // Into a set, whose tables share their classes: the file's classes it lacks are
  // mapped onto the set's or left out (a dead end before, issue 19).
  ctab::ForeignClassMap mapping;
  const auto missing = ctab::classesWithoutCounterpart(loaded->classes, document_->classes());
  if (document_->tableCount() > 1 && !missing.empty()) {
    ImportClassesDialog dialog(QFileInfo(path).fileName(), missing, document_->classes(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    mapping = dialog.mapping();
  }
  const ctab::Status imported =
      document_->importDocument(loaded.value(), QFileInfo(path).fileName(), mapping);
  if (!imported) {
    showError(QString::fromStdString(imported.error().message));
    return;
  }
  statusBar()->showMessage(tr("Imported %1").arg(path), 4000);
}

void MainWindow::exportTable() {
  QString selected;
  const QString path = QFileDialog::getSaveFileName(this, tr("Export table"), startFolder(),
                                                    foreignFilters(), &selected);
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
    showError(QString::fromStdString(encoded.error().message));
    return;
  }
  if (ctab::Status written = ctab::writeFileAtomically(path.toStdString(), encoded->bytes);
      !written) {
    showError(QString::fromStdString(written.error().message));
    return;
  }
  QStringList lost, mapped;
  for (const std::string& w : encoded->warnings)
    lost << QString::fromStdString(w);
  ctab::ConversionReport final;
  if (policies) (void)encode(*policies, &final);
  for (const std::string& m : final.mappings)
    mapped << QString::fromStdString(m);
  if (!lost.isEmpty())
    QMessageBox::information(this, tr("Exported with losses"),
                             tr("%1 was written; the format could not keep:\n%2%3")
                                 .arg(path, lost.join('\n'),
                                      mapped.isEmpty() ? QString() : "\n\n" + mapped.join('\n')));
  else
    statusBar()->showMessage(
        tr("Exported %1%2").arg(path, mapped.isEmpty() ? QString() : ": " + mapped.join(", ")),
        8000);
}

void MainWindow::editMetadata() {
  MetadataDialog dialog(document_->metadata(), this);
  if (dialog.exec() == QDialog::Accepted) document_->setMetadata(dialog.metadata());
}

void MainWindow::copyClassesDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Copy classes from"), startFolder(),
                                                    tr("Colour tables (*.ctab *.c64 *.cdt)"));
  if (path.isEmpty()) return;
  auto source = ctab::loadTable(path.toStdString());
  if (!source) {
    showError(QString::fromStdString(source.error().message));
    return;
  }
  copyClassesFrom(source.value(), QFileInfo(path).fileName());
}

void MainWindow::compareDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Compare with"), startFolder(),
                                                    tr("Colour tables (*.ctab *.c64 *.cdt)"));
  if (path.isEmpty()) return;
  auto other = ctab::loadTable(path.toStdString());
  if (!other) {
    showError(QString::fromStdString(other.error().message));
    return;
  }
  comparison_->compareWith(other.value(), QFileInfo(path).fileName());
  showComparison(QFileInfo(path).fileName());
}

void MainWindow::addRecentFile(const QString& path) {
  QSettings s;
  QStringList recent = s.value("recentFiles").toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kRecentFiles)
    recent.removeLast();
  s.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent) {
    QAction* act = recentMenu_->addAction(QFileInfo(path).fileName());
    act->setToolTip(path);
    connect(act, &QAction::triggered, this, [this, path] {
      if (maybeSave()) openTable(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

std::optional<RawFrameFormat> MainWindow::askRawFormat(const QString& folder,
                                                       const QString& sample) {
  if (fixedRawFormat_) return fixedRawFormat_;
  // Remembered per folder: a team's log folder is asked about once, ever.
  QSettings s;
  const QString key = "rawFormats/" + QString(folder).replace('/', '|');
  if (s.contains(key + "/format")) {
    if (auto known = parseRawFrameFormat(s.value(key + "/format").toString(),
                                         s.value(key + "/size").toString()))
      return known;
  }
  RawFormatDialog dialog(folder, guessRawFormat(QFileInfo(sample).size()), this);
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  const RawFrameFormat f = dialog.format();
  s.setValue(key + "/format", rawFormatName(f.format));
  s.setValue(key + "/size", QString("%1x%2").arg(f.width).arg(f.height));
  return f;
}

void MainWindow::offerRecovery() {
  for (const RecoveryCandidate& c : Autosave::pending()) {
    QString original;
    auto doc = Autosave::load(c.file, &original);
    if (!doc) {
      QMessageBox box(QMessageBox::Warning, tr("Damaged recovery file"),
                      tr("The recovery file %1 cannot be read and is kept as it is:\n%2")
                          .arg(c.file, QString::fromStdString(doc.error().message)),
                      QMessageBox::Ok, this);
      box.setObjectName("recoveryDamagedBox");
      box.exec();
      continue;
    }
    const QString name = original.isEmpty() ? tr("an untitled table") : original;
    QMessageBox box(QMessageBox::Question, tr("Recover unsaved work"),
                    tr("Colortable Studio did not close properly. Unsaved work on %1 was kept "
                       "(%2). Recover it?")
                        .arg(name, QLocale().toString(c.saved, QLocale::ShortFormat)),
                    QMessageBox::NoButton, this);
    box.setObjectName("recoveryBox");
    QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.addButton(tr("Later"), QMessageBox::RejectRole);
    recover->setObjectName("recoverButton");
    discard->setObjectName("discardButton");
    box.setDefaultButton(recover);
    box.exec();
    if (box.clickedButton() == recover) {
      if (!maybeSave()) return;
      document_->recover(doc.value(), original);
      QFile::remove(c.file);
      autosave_->saveNow();  // under this session's name, at once
      statusBar()->showMessage(tr("Recovered %1").arg(name), 6000);
      return;  // one document at a time; the others are offered next start
    }
    if (box.clickedButton() == discard) QFile::remove(c.file);
  }
}

}  // namespace studio
