#include "studio_app.h"

#include <cstdio>
#include <cstring>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>

#include "document/editor_document.h"
#include "main_window.h"
#include "preview/segmentation_preview.h"

namespace studio {
namespace {

bool hasDisplay() {
  return !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

bool wantsScreenshot(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--screenshot") == 0 ||
        std::strncmp(argv[i], "--screenshot=", 13) == 0)
      return true;
  return false;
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
  const int index = window.document()->tableNames().indexOf(QString::fromStdString(name));
  if (index < 0)
    return ctab::Error{file + ": no table '" + name + "' (its tables: " +
                       window.document()->tableNames().join(", ").toStdString() + ")"};
  window.document()->setCurrentTable(index);
  return {};
}

// Loads, lays out, renders once, writes the PNG: nothing is written on any error.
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
  const bool shot = wantsScreenshot(argc, argv);
  // A screenshot needs no display: without one, render offscreen.
  if (shot && !hasDisplay() && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication::setAttribute(Qt::AA_EnableHighDpiScaling);
  QApplication::setAttribute(Qt::AA_UseHighDpiPixmaps);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ColortableStudio");
  QApplication::setApplicationName("ctab-studio");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription("Colortable Studio: paint colour tables onto camera frames.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption table(
      "table", "The colour table to open (else a new one); FILE:NAME shows a set's table NAME.",
      "T");
  const QCommandLineOption shotOption("screenshot", "Render the window once to OUT.png and exit.",
                                      "OUT.png");
  const QCommandLineOption view(
      "view", "The view of the screenshot: original, raw, resolved, blobs or split.", "VIEW",
      "resolved");
  const QCommandLineOption raw("raw", "Raw frames' format: yuv444, yuyv or yuyv-macro.", "FORMAT");
  const QCommandLineOption frameSize("size", "Raw frames' size.", "WxH");
  const QCommandLineOption window("window", "The screenshot's window size.", "WxH", "1280x800");
  parser.addOptions({table, shotOption, view, raw, frameSize, window});
  parser.addPositionalArgument("PATHS", "Frames or folders of frames to open.", "[PATHS...]");
  parser.process(app);  // --help, --version and unknown options end here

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
    if (parser.isSet(table)) {
      const auto [file, name] = ctab::splitTableSpec(parser.value(table).toStdString());
      ctab::Status opened = mainWindow.document()->open(QString::fromStdString(file));
      if (opened) opened = showTable(mainWindow, file, name);
      if (!opened) return fail(QString::fromStdString(opened.error().message));
    }
    mainWindow.frames()->setRawFormatProvider(
        [rawFormat](const QString&, const QString&) { return rawFormat; });
    // Exactly the frames given: a table's frames of the last session are not mixed in.
    if (!parser.positionalArguments().isEmpty()) mainWindow.frames()->clear();
    mainWindow.openFrames(parser.positionalArguments());
    if (!mainWindow.frames()->problems().empty()) {
      const FrameProblem& p = mainWindow.frames()->problems().front();
      return fail(p.reason.contains("no format given")
                      ? p.path + ": a raw frame needs --raw FORMAT --size WxH"
                      : p.reason);
    }
    mainWindow.setViewByName(parser.value(view));
    return screenshot(mainWindow, parser.value(shotOption), *windowSize);
  }
  mainWindow.show();
  mainWindow.raise();
  mainWindow.activateWindow();
  if (parser.isSet(table)) {
    const auto [file, name] = ctab::splitTableSpec(parser.value(table).toStdString());
    if (!mainWindow.openTable(QString::fromStdString(file))) {
      std::fprintf(stderr, "ctab-studio: started with a new table instead\n");
    } else if (const ctab::Status shown = showTable(mainWindow, file, name); !shown) {
      std::fprintf(stderr, "ctab-studio: %s\n", shown.error().message.c_str());
    }
  }
  if (!parser.positionalArguments().isEmpty()) {
    mainWindow.frames()->clear();  // the frames given, not the table's of last time
    mainWindow.openFrames(parser.positionalArguments());
  }
  // Last, so that recovered work is what the window shows.
  QTimer::singleShot(0, &mainWindow, &MainWindow::offerRecovery);
  return app.exec();
}

}  // namespace studio
