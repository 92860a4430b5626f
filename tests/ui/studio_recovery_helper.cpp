// The editor as a child process for the crash-recovery test (test_studio_recovery):
// the real MainWindow, driven by QTest-style events from inside the process.
//   paint TABLE FRAME EXPECTED  paint three strokes, and at the first autosave write
//                               the document as it was then to EXPECTED and print
//                               "autosaved"; then wait to be killed
//   recover OUT                 start, accept the recovery offer, write the document
//                               to OUT and print "recovered modified=1|0"
//   damaged                     start and print "damaged-reported" when a damaged
//                               recovery file is reported
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>

#include "ctab/table_io.h"

#include "document/autosave.h"
#include "document/editor_document.h"
#include "main_window.h"
#include "ui/child_window_support.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::child;

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  // The editor's own names: the recovery folder is the one ctab-studio uses.
  QApplication::setOrganizationName("ColortableStudio");
  QApplication::setApplicationName("ctab-studio");
  const QStringList args = app.arguments();
  if (args.size() < 2) return 2;
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  const QString mode = args[1];
  if (mode == "paint" && args.size() == 5) {
    if (!window.openTable(args[2])) return 3;
    window.openFrames({args[3]});
    QApplication::processEvents();
    window.autosave()->setDelay(300);
    const QString expected = args[4];
    QObject::connect(window.autosave(), &Autosave::saved, [&window, expected] {
      if (!ctab::saveTable(expected.toStdString(), window.document()->content())) return;
      say("autosaved");
    });
    ImageCanvas* canvas = window.imageArea()->primary();
    stroke(canvas, {40, 150}, {120, 170});  // the field
    stroke(canvas, {60, 40}, {200, 60});    // the wall
    stroke(canvas, {150, 120}, {170, 125});
    return app.exec();  // until killed
  }
  if (mode == "recover" && args.size() == 3) {
    bool offered = false;
    answerBoxes([&offered](QMessageBox* box) {
      if (box->objectName() != "recoveryBox") {
        box->close();
        return;
      }
      offered = true;
      box->findChild<QPushButton*>("recoverButton")->click();
    });
    window.offerRecovery();
    if (!offered) {
      say("no-offer");
      return 4;
    }
    if (!ctab::saveTable(args[2].toStdString(), window.document()->content())) return 5;
    say(window.document()->isModified() ? "recovered modified=1" : "recovered modified=0");
    return 0;
  }
  if (mode == "damaged") {
    answerBoxes([](QMessageBox* box) {
      if (box->objectName() == "recoveryDamagedBox") say("damaged-reported");
      if (box->objectName() == "recoveryBox") say("offered");
      box->close();
    });
    window.offerRecovery();
    say(window.document()->isModified() ? "modified=1" : "modified=0");
    return 0;
  }
  return 2;
}
