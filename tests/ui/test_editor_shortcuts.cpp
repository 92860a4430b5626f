// Every key binding as a keyboard makes it (issue 19): no two actions share a sequence,
// no action has two spellings of one key press, and on a real X server (Xvfb) the keys
// pressed through the window system (xdotool, XTEST) reach their actions. QTest's key
// events skip X11's shortcut matching, which tries every spelling of a press: with
// "Shift+[", "{" and "Shift+{" on one action each press was an "Ambiguous shortcut
// overload" that did nothing, and every QTest-driven test passed.
#include <functional>
#include <map>

#include <QAction>
#include <QProcess>
#include <QSpinBox>
#include <QStandardPaths>
#include <QUndoStack>

#include "actions/editor_actions.h"
#include "document/editor_document.h"
#include "panels/help_overlay.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::test;

namespace {

QStringList ambiguityMessages;
QtMessageHandler previousHandler = nullptr;

void catchAmbiguity(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.contains("Ambiguous shortcut")) ambiguityMessages << message;
  if (previousHandler) previousHandler(type, context, message);
}

// A key that types a different character with Shift on a US keyboard: its shifted
// spelling ("{") is the one sequence for that press.
bool shiftedPunctuation(const QKeySequence& sequence) {
  for (int i = 0; i < sequence.count(); ++i) {
    const int key = sequence[static_cast<uint>(i)];
    const int bare = key & ~int(Qt::KeyboardModifierMask);
    const bool punctuation = bare >= 0x21 && bare <= 0x7e && !(bare >= 'A' && bare <= 'Z') &&
                             !(bare >= '0' && bare <= '9');
    if ((key & Qt::ShiftModifier) && punctuation) return true;
  }
  return false;
}

}  // namespace

class TestEditorShortcuts : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;

  QList<QAction*> boundActions() const {
    QList<QAction*> bound;
    for (QAction* a : window_->findChildren<QAction*>())
      if (!a->shortcuts().isEmpty()) bound << a;
    return bound;
  }

 private slots:
  void initTestCase() { previousHandler = qInstallMessageHandler(catchAmbiguity); }
  void init() {
    isolateSettings();
    QSettings().clear();
    ambiguityMessages.clear();
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();
    window_.reset();
  }

  void noTwoActionsShareASequence() {
    std::map<QString, QString> owner;
    const QList<QAction*> bound = boundActions();
    QVERIFY(bound.size() > 40);
    for (QAction* a : bound)
      for (const QKeySequence& k : a->shortcuts()) {
        const QString key = k.toString(QKeySequence::PortableText);
        const QString name = QString(a->text()).remove('&');
        QVERIFY2(!owner.count(key), qPrintable(key + ": " + owner[key] + " and " + name));
        owner[key] = name;
        QVERIFY2(!shiftedPunctuation(k),
                 qPrintable(name + ": " + key + " (bind the character Shift types instead)"));
      }
  }

  // The keys of the README, pressed on a real X server as a window system sends them.
  void realKeyPressesReachTheirActions() {
    if (QGuiApplication::platformName() != "xcb")
      QSKIP("needs a real X display (the ui.xvfb variant of this test runs it)");
    const QString xdotool = QStandardPaths::findExecutable("xdotool");
    if (xdotool.isEmpty()) QSKIP("needs xdotool (Debian package xdotool) to send real key presses");
    window_->openFrames(
        {sourcePath("sample_images/scene_001.png"), sourcePath("sample_images/scene_002.png")});
    settle(*window_);
    window_->imageArea()->primary()->setFocus();
    BrushState* brush = window_->brush();
    auto press = [&](const QString& keys) {
      QProcess run;
      run.start(xdotool, {"key", "--delay", "20", keys});
      QVERIFY2(run.waitForFinished(10000) && run.exitCode() == 0,
               qPrintable("xdotool key " + keys + ": " + run.readAllStandardError()));
    };
    struct Case {
      QString keys;
      std::function<int()> value;
      int change;  // how much the value must change
    };
    auto scale = [this] { return int(window_->imageArea()->transform()->scale() * 1000); };
    const QList<Case> cases = {
        {"bracketright", [=] { return brush->imageRadius(); }, +1},
        {"bracketleft", [=] { return brush->imageRadius(); }, -1},
        {"shift+bracketright", [=] { return brush->colourRadius(); }, +1},
        {"shift+bracketright", [=] { return brush->colourRadius(); }, +1},
        {"shift+bracketleft", [=] { return brush->colourRadius(); }, -1},
        {"period", [=] { return brush->tolerance(); }, +1},
        {"comma", [=] { return brush->tolerance(); }, -1},
        {"w", [=] { return int(brush->connectedOnly()); }, -1},
        {"w", [=] { return int(brush->connectedOnly()); }, +1},
        {"3", [=] { return int(brush->classes()); }, 4 - 1},
        {"e", [=] { return int(brush->mode()); }, int(ctab::PaintOp::Clear) - int(brush->mode())},
        {"a", [=] { return int(brush->mode()); },
         int(ctab::PaintOp::Add) - int(ctab::PaintOp::Clear)},
        {"F3", [this] { return int(window_->imageArea()->overlay()); },
         int(Overlay::Raw) - int(window_->imageArea()->overlay())},
        {"Next", [this] { return window_->frames()->currentIndex(); }, +1},
        {"Prior", [this] { return window_->frames()->currentIndex(); }, -1},
        {"F1", [this] { return int(window_->helpOverlay()->isVisible()); }, +1},
        {"Escape", [this] { return int(window_->helpOverlay()->isVisible()); }, -1},
    };
    for (const Case& c : cases) {
      const int before = c.value();
      press(c.keys);
      QTRY_VERIFY2_WITH_TIMEOUT(c.value() == before + c.change,
                                qPrintable(QString("%1: %2 -> %3, wanted %4")
                                               .arg(c.keys)
                                               .arg(before)
                                               .arg(c.value())
                                               .arg(before + c.change)),
                                3000);
      if (c.keys == "Escape") window_->imageArea()->primary()->setFocus();
    }
    // Zoom in: Ctrl++ (Ctrl+Shift+= on a US keyboard), Ctrl+= and the keypad's +.
    for (const char* keys : {"ctrl+equal", "ctrl+shift+equal", "ctrl+KP_Add"}) {
      const int before = scale();
      press(keys);
      QTRY_VERIFY2_WITH_TIMEOUT(scale() > before, qPrintable(keys), 3000);
    }
    const int zoomed = scale();
    press("ctrl+minus");
    QTRY_VERIFY2_WITH_TIMEOUT(scale() < zoomed, "ctrl+minus", 3000);
    QVERIFY2(ambiguityMessages.isEmpty(), qPrintable(ambiguityMessages.join('\n')));
  }

  // Issue 29: the calibrate flow's keys and a click, through the window system. C enters
  // the mode, a class key chooses what a click teaches, a real click teaches it,
  // Ctrl+Return accepts and the mode stays, Esc leaves it.
  void realKeysAndAClickDriveTheCalibrateMode() {
    if (QGuiApplication::platformName() != "xcb")
      QSKIP("needs a real X display (the ui.xvfb variant of this test runs it)");
    const QString xdotool = QStandardPaths::findExecutable("xdotool");
    if (xdotool.isEmpty()) QSKIP("needs xdotool (Debian package xdotool) to send real key presses");
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    ImageCanvas* canvas = window_->imageArea()->primary();
    canvas->setFocus();
    auto run = [&](const QStringList& args) {
      QProcess xdo;
      xdo.start(xdotool, args);
      QVERIFY2(xdo.waitForFinished(10000) && xdo.exitCode() == 0,
               qPrintable("xdotool " + args.join(' ') + ": " + xdo.readAllStandardError()));
    };
    const EditorActions& a = *window_->editorActions();
    run({"key", "c"});
    QTRY_VERIFY_WITH_TIMEOUT(a.calibrateMode->isChecked(), 3000);
    run({"key", "6"});
    QTRY_COMPARE_WITH_TIMEOUT(window_->brush()->classes(), ctab::ClassBits(1u << 5), 3000);
    // A left click in the canvas's middle, on the frame however it is zoomed: one green
    // click. Placed relative to the window, as xdotool finds it.
    QVERIFY(canvas->pixelAt(canvas->rect().center()));
    const QPoint at = canvas->mapTo(window_.get(), canvas->rect().center());
    run({"mousemove", "--window", QString::number(window_->winId()), QString::number(at.x()),
         QString::number(at.y())});
    QTest::qWait(100);  // the move's hover arrives before the press
    run({"click", "1"});
    QTRY_COMPARE_WITH_TIMEOUT(window_->document()->clicks().size(), std::size_t(1), 3000);
    QCOMPARE(window_->document()->clicks()[0].classBit, 5);
    const ctab::ColorTable shown = window_->document()->table();
    run({"key", "ctrl+Return"});
    QTRY_VERIFY_WITH_TIMEOUT(window_->document()->content().table == shown, 3000);
    QVERIFY(a.calibrateMode->isChecked());  // accepting keeps the mode
    run({"key", "Escape"});
    QTRY_VERIFY_WITH_TIMEOUT(!a.calibrateMode->isChecked(), 3000);
    QVERIFY2(ambiguityMessages.isEmpty(), qPrintable(ambiguityMessages.join('\n')));
  }

  // Issue 29, item 13: a toolbar spin box eats digits and [ ]; Return takes the typed
  // value and gives the keys back to the canvas, Escape drops it and does the same.
  void returnOrEscapeInASpinBoxGivesTheKeysBackToTheCanvas() {
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    auto* radius = window_->findChild<QSpinBox*>("imageRadius");
    ImageCanvas* canvas = window_->imageArea()->primary();
    radius->setFocus();
    QTRY_VERIFY(radius->hasFocus());
    radius->selectAll();
    QTest::keyClicks(radius, "7");
    QTest::keyClick(radius, Qt::Key_Return);
    QCOMPARE(window_->brush()->imageRadius(), 7);
    QTRY_VERIFY(canvas->hasFocus());
    pressKey(window_.get(), Qt::Key_6);  // a class key works again at once
    QCOMPARE(window_->brush()->classes(), ctab::ClassBits(1u << 5));
    radius->setFocus();
    QTRY_VERIFY(radius->hasFocus());
    radius->selectAll();
    QTest::keyClicks(radius, "12");
    QTest::keyClick(radius, Qt::Key_Escape);
    QCOMPARE(window_->brush()->imageRadius(), 7);  // the typed value was dropped
    QCOMPARE(radius->value(), 7);
    QTRY_VERIFY(canvas->hasFocus());
    // Item 14: the colour radius reads "1 cell", then "2 cells".
    auto* colour = window_->findChild<QSpinBox*>("colourRadius");
    window_->brush()->setColourRadius(1);
    QCOMPARE(colour->text(), QString("1 cell"));
    window_->brush()->setColourRadius(2);
    QCOMPARE(colour->text(), QString("2 cells"));
  }
};

QTEST_MAIN(TestEditorShortcuts)
#include "test_editor_shortcuts.moc"
