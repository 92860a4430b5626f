#include "studio_app.h"

#include <csignal>
#include <cstdio>
#include <cstring>

#include <initializer_list>

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSaveFile>
#include <QThread>
#include <QTimer>

#include "ctab/live/video_reader.h"
#include "ctab/table_io.h"

#include "document/editor_document.h"
#include "flows/live_source_flow.h"
#include "flows/watched_folder.h"
#include "english_plurals.h"
#include "main_window.h"
#include "preview/segmentation_preview.h"

namespace studio {
namespace {

bool hasDisplay() {
  return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

bool hasArgument(int argc, char** argv, std::initializer_list<const char*> names) {
  for (int i = 1; i < argc; ++i)
    for (const char* name : names) {
      const std::size_t n = std::strlen(name);
      if (std::strcmp(argv[i], name) == 0 || (std::strncmp(argv[i], name, n) == 0 && argv[i][n] == '='))
        return true;
    }
  return false;
}

bool wantsScreenshot(int argc, char** argv) {
  return hasArgument(argc, argv, {"--screenshot"});
}

// --help and --version print and exit, on any machine: no window, so no display.
bool wantsTextOnly(int argc, char** argv) {
  return hasArgument(argc, argv, {"-h", "--help", "--help-all", "-v", "--version"});
}

// The command line: the same options whether a window follows or only text.
struct Options {
  QCommandLineOption table{
      "table", "The colour table to open (else a new one); FILE:NAME shows a set's table NAME.",
      "T"};
  QCommandLineOption shot{"screenshot", "Render the window once to OUT.png and exit.", "OUT.png"};
  QCommandLineOption view{"view", "The view of the screenshot: original, raw, resolved, blobs or split.",
                          "VIEW", "resolved"};
  QCommandLineOption raw{"raw", "Raw frames' format: yuv444, yuyv or yuyv-macro.", "FORMAT"};
  QCommandLineOption frameSize{"size", "Raw frames' size.", "WxH"};
  QCommandLineOption window{"window", "The screenshot's window size.", "WxH", "1280x800"};
  QCommandLineOption source{"source",
                            "A live source to play: a URL (HTTP MJPEG, RTSP), a video file, a "
                            "camera /dev/videoN, or a folder to watch as frames arrive.",
                            "SOURCE"};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription(
        "Colortable Studio: paint colour tables onto camera frames. A table file among the "
        "PATHS (.ctab, .cdt, .c64, ...) opens as the table, as --table does.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({table, shot, view, raw, frameSize, window, source});
    parser.addPositionalArgument("PATHS", "Frames or folders of frames to open, and a table.",
                                 "[PATHS...]");
  }
};

void nameApplication() {
  QCoreApplication::setOrganizationName("ColortableStudio");
  QCoreApplication::setApplicationName("ctab-studio");
  QCoreApplication::setApplicationVersion("0.1.0");
}

// The table among the positional paths (what users type: ctab-studio robot.ctab
// frames/), the frames and folders apart from it; an error for two tables.
struct SplitPaths {
  QString table;
  QStringList frames;
  QString error;
};
SplitPaths splitPaths(const QStringList& paths, bool tableGiven) {
  SplitPaths split;
  for (const QString& path : paths) {
    const bool isTable =
        !QFileInfo(path).isDir() && ctab::formatFromPath(path.toStdString()).has_value();
    if (!isTable) {
      split.frames << path;
    } else if (tableGiven || !split.table.isEmpty()) {
      split.error = QString("%1: a second table (%2 is opened already); give one table")
                        .arg(path, split.table.isEmpty() ? "the one of --table" : split.table);
    } else {
      split.table = path;
    }
  }
  return split;
}

int fail(const QString& message) {
  std::fprintf(stderr, "ctab-studio: %s\n", message.toLocal8Bit().constData());
  return 2;
}

std::optional<QSize> parseSize(const QString& text) {
  const QStringList parts = text.toLower().split('x');
  bool okW = false, okH = false;
  if (parts.size() != 2) return std::nullopt;
  const int w = parts[0].toInt(&okW), h = parts[1].toInt(&okH);
  if (!okW || !okH || w < 64 || h < 64 || w > 16384 || h > 16384) return std::nullopt;
  return QSize(w, h);
}

// Shows the table `name` of the document just opened from `file` ("" keeps the
// first); the error names the file and its tables.
ctab::Status showTable(MainWindow& window, const std::string& file, const std::string& name) {
  if (name.empty()) return {};
  std::vector<std::string> names;
  for (const QString& n : window.document()->tableNames()) names.push_back(n.toStdString());
  const auto index = ctab::tableIndex(names, name, file);
  if (!index) return index.error();
  window.document()->setCurrentTable(static_cast<int>(index.value()));
  return {};
}

// Loads, lays out, renders once, writes the PNG: nothing is written on any error.
// A screenshot of a live source shows its first frame segmented; a source that cannot
// be opened is its one line. A folder's frames are those complete within two polls.
QString waitForLiveFrame(MainWindow& window, const QString& source) {
  LiveSourceFlow* live = window.live();
  window.openSource(source);
  QElapsedTimer clock;
  clock.start();
  const qint64 limit = ctab::kStreamOpenTimeoutMs + ctab::kStreamReadTimeoutMs + 2000;
  while (clock.elapsed() < limit) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
    if (live->state() == LiveSourceFlow::State::Stopped && !live->shownFrame())
      return live->stoppedWhy();
    if (live->watchingFolder() ? clock.elapsed() > 3 * WatchedFolder::kPollMs
                               : live->shownFrame() != nullptr)
      break;
    QThread::msleep(5);
  }
  if (!live->watchingFolder() && !live->shownFrame())
    return QString("%1: no frame within %2 s").arg(source).arg(limit / 1000);
  live->setFrozen(true);  // the frame the screenshot shows, not a newer one
  window.preview()->flush();
  return {};
}

int screenshot(MainWindow& window, const QString& out, const QSize& size) {
  window.resize(size);
  window.show();
  QCoreApplication::processEvents();
  window.preview()->flush();
  QCoreApplication::processEvents();
  if (window.size() != size)
    std::fprintf(stderr, "ctab-studio: the window needs at least %dx%d; rendered at that size\n",
                 window.width(), window.height());
  const QImage image = window.grab().toImage();
  QSaveFile file(out);
  if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit())
    return fail(QString("%1: cannot write the screenshot (%2)").arg(out, file.errorString()));
  return 0;
}

}  // namespace

int runStudio(int argc, char** argv) {
  // Under a file size limit (ulimit -f) a write past it would kill the editor with
  // SIGXFSZ, unsaved work and all; ignored, the write fails and the save says why.
  std::signal(SIGXFSZ, SIG_IGN);
  if (wantsTextOnly(argc, argv)) {
    QCoreApplication app(argc, argv);
    nameApplication();
    QCommandLineParser parser;
    Options().addTo(parser);
    parser.process(app);  // prints the help or the version and exits 0
    return 0;
  }
  const bool shot = wantsScreenshot(argc, argv);
  // A screenshot needs no display: without one, render offscreen. The window does:
  // say so in one line instead of Qt's abort about its platform plugin.
  if (!hasDisplay() && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    if (!shot)
      return fail("no display to open the window on (DISPLAY and WAYLAND_DISPLAY are unset); "
                  "--screenshot OUT.png renders the window without one");
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  installEnglishPlurals();  // "1 cell", "2 cells": Qt shows "(s)" as written otherwise
  nameApplication();

  QCommandLineParser parser;
  const Options options;
  options.addTo(parser);
  parser.process(app);  // unknown options end here
  const QCommandLineOption &table = options.table, &shotOption = options.shot,
                           &view = options.view, &raw = options.raw,
                           &frameSize = options.frameSize, &window = options.window,
                           &source = options.source;
  const SplitPaths paths = splitPaths(parser.positionalArguments(), parser.isSet(table));
  if (!paths.error.isEmpty()) return fail(paths.error);
  // The table: --table's, or the table file among the paths.
  const QString tableSpec = parser.isSet(table) ? parser.value(table) : paths.table;

  std::optional<RawFrameFormat> rawFormat;
  if (parser.isSet(raw) || parser.isSet(frameSize)) {
    rawFormat = parseRawFrameFormat(parser.value(raw), parser.value(frameSize));
    if (!rawFormat)
      return fail(QString("--raw FORMAT --size WxH wanted (yuv444|yuyv|yuyv-macro, e.g. 320x240), "
                          "not '%1' '%2'")
                      .arg(parser.value(raw), parser.value(frameSize)));
  }
  const std::optional<QSize> windowSize = parseSize(parser.value(window));
  if (!windowSize)
    return fail(
        QString("--window WxH wanted (64 to 16384 each), not '%1'").arg(parser.value(window)));
  if (shot &&
      !QStringList{"original", "raw", "resolved", "blobs", "split"}.contains(parser.value(view)))
    return fail(QString("--view must be original, raw, resolved, blobs or split, not '%1'")
                    .arg(parser.value(view)));

  MainWindow mainWindow;
  mainWindow.setFixedRawFormat(rawFormat);
  if (shot) {
    // No dialogs in a script: every problem is one line and exit code 2.
    if (!tableSpec.isEmpty()) {
      const auto [file, name] = ctab::splitTableSpec(tableSpec.toStdString());
      ctab::Status opened = mainWindow.document()->open(QString::fromStdString(file));
      if (opened) opened = showTable(mainWindow, file, name);
      if (!opened) return fail(QString::fromStdString(opened.error().message));
    }
    mainWindow.frames()->setRawFormatProvider(
        [rawFormat](const QString&, const QString&) { return rawFormat; });
    // Exactly the frames given: a table's frames of the last session are not mixed in.
    if (!paths.frames.isEmpty()) mainWindow.frames()->clear();
    mainWindow.openFrames(paths.frames);
    if (!mainWindow.frames()->problems().empty()) {
      const FrameProblem& p = mainWindow.frames()->problems().front();
      return fail(p.reason.contains("no format given")
                      ? p.path + ": a raw frame needs --raw FORMAT --size WxH"
                      : p.reason);
    }
    if (parser.isSet(source)) {
      const QString why = waitForLiveFrame(mainWindow, parser.value(source));
      if (!why.isEmpty()) return fail(why);
    }
    mainWindow.setViewByName(parser.value(view));
    return screenshot(mainWindow, parser.value(shotOption), *windowSize);
  }
  mainWindow.show();
  mainWindow.raise();
  mainWindow.activateWindow();
  if (!tableSpec.isEmpty()) {
    const auto [file, name] = ctab::splitTableSpec(tableSpec.toStdString());
    if (!mainWindow.openTable(QString::fromStdString(file))) {
      std::fprintf(stderr, "ctab-studio: started with a new table instead\n");
    } else if (const ctab::Status shown = showTable(mainWindow, file, name); !shown) {
      std::fprintf(stderr, "ctab-studio: %s\n", shown.error().message.c_str());
    }
  }
  if (!paths.frames.isEmpty()) {
    mainWindow.frames()->clear();  // the frames given, not the table's of last time
    mainWindow.openFrames(paths.frames);
  }
  if (parser.isSet(source)) mainWindow.openSource(parser.value(source));
  // Last, so that recovered work is what the window shows.
  QTimer::singleShot(0, &mainWindow, &MainWindow::offerRecovery);
  return app.exec();
}

}  // namespace studio
