// The editor as a child process for the failed and killed saves (test_studio_saves).
//   save TABLE FRAME [--fsize BYTES] [--drop-root]
//       opens TABLE and FRAME in the real window, paints a stroke, then (after
//       RLIMIT_FSIZE of BYTES, a full disk as the process sees it, or, when run as
//       root, as the user nobody, for whom a read-only folder is read-only) saves with
//       File > Save. Prints "error: TEXT" for each error box, then "modified=1|0" and
//       "title=TITLE".
//   loop A B TARGET
//       the editor's document saving A's tables and B's to TARGET in turn, forever,
//       after printing "saving": for a parent that kills it at random moments.
#include <csignal>
#include <string>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <QAction>
#include <QCoreApplication>

#include "actions/editor_actions.h"
#include "document/editor_document.h"
#include "main_window.h"
#include "ui/child_window_support.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::child;

namespace {

int saveLoop(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc != 5) return 2;
  EditorDocument a, b;
  if (!a.open(argv[2]) || !b.open(argv[3])) return 3;
  say("saving");
  for (;;) {
    if (!a.saveAs(argv[4]) || !b.saveAs(argv[4])) return 4;
  }
}

int failedSave(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ColortableStudioTests");
  QApplication::setApplicationName("ctab-studio-save-helper");
  // As runStudio() does: a write past the size limit fails instead of killing us.
  std::signal(SIGXFSZ, SIG_IGN);
  const QStringList args = app.arguments();
  if (args.size() < 4) return 2;
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  if (!window.openTable(args[2])) return 3;
  window.openFrames({args[3]});
  QApplication::processEvents();
  stroke(window.imageArea()->primary(), {40, 150}, {120, 170});
  QApplication::processEvents();
  if (!window.document()->isModified()) return 4;
  for (int i = 4; i < args.size(); ++i) {
    if (args[i] == "--fsize" && i + 1 < args.size()) {
      const rlim_t bytes = args[++i].toULongLong();
      const rlimit limit{bytes, bytes};
      if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return 5;
    } else if (args[i] == "--drop-root") {
      // Root writes into read-only folders; the user nobody does not. Changing user
      // makes the process undumpable, which LeakSanitizer's exit check needs it not
      // to be (the tests run under ASan too).
      if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return 6;
      ::prctl(PR_SET_DUMPABLE, 1);
    } else {
      return 2;
    }
  }
  answerBoxes([](QMessageBox* box) {
    say(("error: " + box->text().toStdString()).c_str());
    box->close();
  });
  window.editorActions()->save->trigger();  // File > Save, as Ctrl+S
  QApplication::processEvents();
  say(window.document()->isModified() ? "modified=1" : "modified=0");
  say(("title=" + window.windowTitle().toStdString()).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "loop") return saveLoop(argc, argv);
  if (mode == "save") return failedSave(argc, argv);
  return 2;
}
