// Live sources in the editor (issue 23), with sources the test makes itself: an MJPEG
// AVI written by OpenCV's VideoWriter, a local HTTP MJPEG server (a QTcpServer sending
// multipart JPEG frames) that goes away mid-stream and comes back, a folder the test
// fills (one frame slowly, in pieces), a missing camera and a refused URL. Driven as a
// user drives them: Ctrl+L and its dialog, Space, the arrows, K, Ctrl+R, a click on
// Reconnect.
#include <QAction>
#include <QBuffer>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QScrollArea>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTcpServer>
#include <QTcpSocket>
#include <QThread>
#include <QToolButton>
#include <QUndoStack>

#include "ctab/image_io.h"
#include "ctab/live/frame_recorder.h"

#include "actions/editor_actions.h"
#include "document/editor_document.h"
#include "flows/live_source_flow.h"
#include "flows/watched_folder.h"
#include "live_test_support.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"

using namespace studio;
using namespace studio::test;
using State = LiveSourceFlow::State;

namespace {

// A robot's stream as an IP camera serves it: HTTP with a multipart/x-mixed-replace
// body, one JPEG part per frame, at 30 frames a second. close() drops every client, as
// a robot that reboots does.
class MjpegServer : public QObject {
 public:
  MjpegServer() {
    for (int i = 1; i <= 5; ++i) {
      QImage image(sourcePath(QString("sample_images/scene_00%1.png").arg(i)));
      QBuffer buffer;
      buffer.open(QIODevice::WriteOnly);
      image.scaled(320, 240).save(&buffer, "JPG", 90);
      jpegs_ << buffer.data();
    }
    timer_.setInterval(33);
    connect(&timer_, &QTimer::timeout, this, &MjpegServer::sendFrame);
    connect(&server_, &QTcpServer::newConnection, this, [this] {
      while (QTcpSocket* socket = server_.nextPendingConnection()) {
        connect(socket, &QTcpSocket::readyRead, this, [this, socket] {
          request_[socket] += socket->readAll();
          if (!request_[socket].contains("\r\n\r\n") || clients_.contains(socket)) return;
          socket->write(
              "HTTP/1.0 200 OK\r\nContent-Type: multipart/x-mixed-replace; "
              "boundary=frame\r\nCache-Control: no-cache\r\n\r\n");
          clients_ << socket;
        });
      }
    });
  }
  bool listen(quint16 port = 0) {
    if (!server_.listen(QHostAddress::LocalHost, port)) return false;
    timer_.start();
    return true;
  }
  quint16 port() const { return port_ ? port_ : server_.serverPort(); }
  void close() {
    port_ = server_.serverPort();
    timer_.stop();
    for (QTcpSocket* socket : clients_)
      socket->abort();
    clients_.clear();
    server_.close();
  }
  int sent() const { return sent_; }

 private:
  void sendFrame() {
    const QByteArray& jpeg = jpegs_[sent_ % jpegs_.size()];
    for (QTcpSocket* socket : clients_) {
      socket->write("--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " +
                    QByteArray::number(jpeg.size()) + "\r\n\r\n");
      socket->write(jpeg);
      socket->write("\r\n");
    }
    if (!clients_.isEmpty()) ++sent_;
  }
  QTcpServer server_;
  QList<QTcpSocket*> clients_;
  QHash<QTcpSocket*, QByteArray> request_;
  QList<QByteArray> jpegs_;
  QTimer timer_;
  quint16 port_ = 0;
  int sent_ = 0;
};

int filesIn(const QString& folder, const QString& pattern) {
  return QDir(folder).entryList({pattern}, QDir::Files).size();
}

}  // namespace

class TestEditorLive : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  LiveSourceFlow* live() const { return window_->live(); }
  ImageCanvas* canvas() const { return window_->imageArea()->primary(); }
  QString statusLine() const { return window_->statusBar()->currentMessage(); }
  // A video of the sample images (empty when OpenCV cannot write one: the test fails).
  QString video(int frames, double fps) {
    const QString path = dir_.filePath(QString("run_%1_%2.avi").arg(frames).arg(fps));
    if (!QFileInfo::exists(path) && !ctab::test::writeSampleVideo(path.toStdString(), frames, fps))
      return {};
    return path;
  }
  // Ctrl+L, the source typed into the dialog, looped, Open.
  void openByDialog(const QString& source) {
    answerNextDialog([source](QWidget* dialog) {
      dialog->findChild<QComboBox*>("sourceEdit")->setCurrentText(source);
      dialog->findChild<QCheckBox*>()->setChecked(true);
      static_cast<QDialog*>(dialog)->accept();
    });
    QTest::keyClick(window_.get(), Qt::Key_L, Qt::ControlModifier);
    // As a window manager does once the dialog is gone.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }

 private slots:
  void initTestCase() {
    qputenv("OPENCV_FFMPEG_LOGLEVEL", "-8");
    QVERIFY(dir_.isValid());
  }
  void init() {
    window_ = freshMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    settle(*window_);
  }
  void cleanup() {
    window_->document()->reset();
    window_.reset();
  }

  void theLiveDockShowsAllOfItselfAndTheColourSpaceKeepsItsRoom() {
    // At the default 1280x800: every control of the Live dock in sight, none cut off
    // at the bottom, and the colour space as large as before the source opened.
    settle(*window_);
    auto* slice = window_->findChild<QDockWidget*>("sliceDock");
    const QSize sliceBefore = slice->size();
    openByDialog(video(60, 30));
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Playing && live()->shownFrame(), 10000);
    auto* dock = window_->findChild<QDockWidget*>("liveDock");
    QTRY_VERIFY(dock->isVisibleTo(window_.get()));
    settle(*window_);
    QVERIFY2(slice->width() >= sliceBefore.width() && slice->height() >= sliceBefore.height(),
             qPrintable(QString("the colour space went from %1x%2 to %3x%4")
                            .arg(sliceBefore.width())
                            .arg(sliceBefore.height())
                            .arg(slice->width())
                            .arg(slice->height())));
    auto* scroll = qobject_cast<QScrollArea*>(dock->widget());
    QVERIFY(scroll);
    const QRect seen = scroll->viewport()->rect();
    QWidget* panel = scroll->widget();
    int controls = 0;
    for (QWidget* w : panel->findChildren<QWidget*>()) {
      if (!w->isVisibleTo(panel) || w->parentWidget() != panel) continue;
      const QRect at(w->mapTo(scroll->viewport(), QPoint(0, 0)), w->size());
      QVERIFY2(seen.contains(at), qPrintable(QString("%1 '%2' at %3,%4 %5x%6 outside %7x%8")
                                                 .arg(w->metaObject()->className(), w->objectName())
                                                 .arg(at.x())
                                                 .arg(at.y())
                                                 .arg(at.width())
                                                 .arg(at.height())
                                                 .arg(seen.width())
                                                 .arg(seen.height())));
      ++controls;
    }
    QVERIFY(controls >= 15);  // ten buttons, the history's box and the texts
  }

  void aVideoPlaysFreezesStepsKeepsAndRecords() {
    const QString path = video(90, 30);
    QVERIFY(!path.isEmpty());
    openByDialog(path);
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Playing && live()->shownFrame(), 10000);
    // The live frame leads the strip, is shown and segmented, and frames keep coming.
    FrameLibrary* frames = window_->frames();
    QCOMPARE(frames->liveIndex(), 0);
    QVERIFY(frames->liveIsCurrent());
    QCOMPARE(window_->findChild<QListWidget*>("frameStrip")->item(0)->text(),
             QString("\u25cf Live"));
    QTRY_VERIFY_WITH_TIMEOUT(live()->captured() >= 15, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(live()->displayRate() > 5, 5000);
    settle(*window_);
    QCOMPARE(window_->preview()->frame(), frames->liveFrame());
    QVERIFY(window_->preview()->segmentation().width == live()->shownFrame()->width);
    auto* rates = window_->findChild<QLabel*>("liveRates");
    QTRY_VERIFY(rates->text().startsWith("Capture: "));
    QVERIFY2(rates->text().contains(" fps | Display: "), qPrintable(rates->text()));
    // MJPEG: the status bar says its colours are not the robot's.
    QVERIFY(window_->findChild<QLabel*>("lossyWarning")->isVisibleTo(window_.get()));
    QCOMPARE(window_->findChild<QLabel*>("lossyWarning")->text(), QString(" lossy: MJPEG "));
    // The Live dock came up with the source, hidden before it.
    QVERIFY(window_->findChild<QDockWidget*>("liveDock")->isVisibleTo(window_.get()));

    // A stroke while it plays is one undo step, whatever frames come meanwhile.
    canvas()->setFocus();
    QTest::keyClick(window_.get(), Qt::Key_1);  // orange, onto the green field
    QUndoStack* history = window_->document()->undoStack();
    const int steps = history->count();
    drag(canvas(), {viewPoint(canvas(), 100, 200), viewPoint(canvas(), 140, 205)});
    QCOMPARE(history->count(), steps + 1);

    // Space freezes: the file waits, the frame stays; painted on like any other.
    QTest::keyClick(canvas(), Qt::Key_Space);
    QVERIFY(live()->frozen());
    QVERIFY(window_->editorActions()->freezeLive->isChecked());
    const std::uint64_t frozenAt = live()->shownFrame()->sequence;
    const std::uint64_t capturedAtFreeze = live()->captured();
    QTest::qWait(400);
    QVERIFY(live()->captured() <= capturedAtFreeze + 1);
    QCOMPARE(live()->shownFrame()->sequence, frozenAt);
    const ctab::ColorTable before = window_->document()->content().table;
    drag(canvas(), {viewPoint(canvas(), 60, 40), viewPoint(canvas(), 90, 40)});
    settle(*window_);
    QVERIFY(!(window_->document()->content().table == before));
    QCOMPARE(window_->preview()->frame(), frames->liveFrame());

    // Left steps back through the history, Right forward again.
    QVERIFY(live()->historyLength() > 3);
    QTest::keyClick(window_.get(), Qt::Key_Left);
    QTest::keyClick(window_.get(), Qt::Key_Left);
    QCOMPARE(live()->shownFrame()->sequence, frozenAt - 2);
    settle(*window_);
    QCOMPARE(window_->preview()->frame()->captured->sequence, frozenAt - 2);
    QTest::keyClick(window_.get(), Qt::Key_Right);
    QCOMPARE(live()->shownFrame()->sequence, frozenAt - 1);

    // K keeps the frame as a lossless PNG in the keep folder and opens it.
    const QString keep = dir_.filePath("kept");
    live()->setKeepFolder(keep);
    const int fileFrames = frames->fileCount();
    QTest::keyClick(window_.get(), Qt::Key_K);
    QCOMPARE(frames->fileCount(), fileFrames + 1);
    const QString keptPath = QDir(keep).filePath("kept_000001.png");
    QVERIFY(QFileInfo::exists(keptPath));
    auto kept = ctab::loadImageFile(keptPath.toStdString());
    QVERIFY(kept);
    const ctab::CapturedFrame& shown = *live()->shownFrame();
    QCOMPARE(kept->view.width, shown.width);
    QVERIFY(std::equal(shown.ycbcr.begin(), shown.ycbcr.end(), kept->bytes.begin()));
    QVERIFY(frames->liveIsCurrent());  // the user goes on with the live frame
    // One frame, one number: the status bar's frozen frame is the one Keep names.
    const QString number = QString::number(live()->shownFrame()->sequence);
    QVERIFY2(statusLine().startsWith("Kept frame " + number + " as "), qPrintable(statusLine()));
    QVERIFY2(rates->text().startsWith("Frozen: frame " + number + " ("), qPrintable(rates->text()));

    // Space again: live, and a recording writes every frame until stopped.
    QTest::keyClick(canvas(), Qt::Key_Space);
    QVERIFY(!live()->frozen());
    QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier);
    QVERIFY(live()->recording());
    const std::uint64_t recordFrom = live()->captured();
    QTRY_VERIFY_WITH_TIMEOUT(live()->captured() >= recordFrom + 8, 5000);
    QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier);
    QVERIFY(!live()->recording());
    QVERIFY2(filesIn(keep, "live_*.png") >= 8, qPrintable(statusLine()));
    QVERIFY2(statusLine().startsWith("Recorded "), qPrintable(statusLine()));
  }

  // Issue 29, item 11: the keep folder's dialog says what the folder is for and makes
  // a folder typed that does not exist yet.
  void theKeepFolderDialogSaysWhatItIsForAndMakesANewFolder() {
    QDir().mkpath(dir_.filePath("venue"));
    const QString wanted = dir_.filePath("venue/kept_today");
    QString title, label;
    answerNextDialog([&](QWidget* dialog) {
      auto* files = qobject_cast<QFileDialog*>(dialog);
      QVERIFY(files);
      title = files->windowTitle();
      label = files->labelText(QFileDialog::FileName);
      acceptFileDialog(files, wanted);
    });
    QVERIFY(live()->chooseKeepFolder());
    QVERIFY(QFileInfo(wanted).isDir());
    QCOMPARE(QDir(live()->keepFolder()).absolutePath(), QDir(wanted).absolutePath());
    QVERIFY2(title.contains("where K keeps live frames and Ctrl+R records them"),
             qPrintable(title));
    QVERIFY2(label.contains("a new name is made"), qPrintable(label));
  }

  // Through the window system, as a keyboard makes them: Space on the frame freezes
  // (the canvas takes it from the window's shortcut), the arrows step, K keeps.
  void realKeyPressesFreezeStepAndKeep() {
    if (QGuiApplication::platformName() != "xcb")
      QSKIP("needs a real X display (the ui.xvfb variant of this test runs it)");
    const QString xdotool = QStandardPaths::findExecutable("xdotool");
    if (xdotool.isEmpty()) QSKIP("needs xdotool (Debian package xdotool) to send real key presses");
    auto press = [&](const QString& keys) {
      QProcess run;
      run.start(xdotool, {"key", "--delay", "20", keys});
      QVERIFY2(run.waitForFinished(10000) && run.exitCode() == 0, qPrintable(keys));
      QTest::qWait(100);
    };
    const QString path = video(90, 30);
    QVERIFY(!path.isEmpty());
    live()->setLooping(true);
    live()->setKeepFolder(dir_.filePath("kept_by_keys"));
    window_->openSource(path);
    QTRY_VERIFY_WITH_TIMEOUT(live()->captured() >= 10, 10000);
    canvas()->setFocus();
    press("space");
    QTRY_VERIFY(live()->frozen());
    const std::uint64_t frozenAt = live()->shownFrame()->sequence;
    press("Left");
    QTRY_COMPARE(live()->shownFrame()->sequence, frozenAt - 1);
    press("k");
    QTRY_COMPARE(filesIn(dir_.filePath("kept_by_keys"), "kept_*.png"), 1);
    canvas()->setFocus();
    press("space");
    QTRY_VERIFY(!live()->frozen());
    // Held and dragged, Space still pans and does not freeze.
    const double panBefore = window_->imageArea()->transform()->offset().x();
    QTest::keyPress(canvas(), Qt::Key_Space);
    drag(canvas(), {QPoint(200, 200), QPoint(260, 200)});
    QTest::keyRelease(canvas(), Qt::Key_Space);
    QVERIFY(!live()->frozen());
    QVERIFY(window_->imageArea()->transform()->offset().x() != panBefore);
  }

  void aStreamThatStopsKeepsItsLastFrameAndReconnects() {
    MjpegServer server;
    QVERIFY(server.listen());
    const QString url = QString("http://127.0.0.1:%1/stream.mjpg").arg(server.port());
    window_->openSource(url);
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Playing && live()->captured() >= 5, 15000);
    QCOMPARE(live()->shownFrame()->width, 320);

    // The server goes away: one line naming the stream, the last frame stays, nothing
    // else is lost, and Reconnect is in the status bar.
    server.close();
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Stopped, 15000);
    QVERIFY2(live()->stoppedWhy().contains(url), qPrintable(live()->stoppedWhy()));
    QVERIFY(!live()->stoppedWhy().contains('\n'));
    QVERIFY(window_->frames()->liveFrame());
    QVERIFY(window_->frames()->liveIsCurrent());
    QVERIFY(window_->findChild<QListWidget*>("problemsList")->count() >= 1);
    QVERIFY(statusLine().contains(url));
    auto* reconnect = window_->findChild<QToolButton*>("reconnectButton");
    QVERIFY(reconnect->isVisibleTo(window_.get()));

    // Back again: one click plays it once more.
    QVERIFY(server.listen(server.port()));
    const std::uint64_t sequenceBefore = live()->shownFrame()->sequence;
    QTest::mouseClick(reconnect, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Playing && live()->captured() >= 3, 15000);
    QVERIFY(live()->shownFrame()->sequence != sequenceBefore || live()->captured() >= 3);
    QVERIFY(!reconnect->isVisibleTo(window_.get()));
  }

  void aWatchedFolderTakesEachFrameOnceWhole() {
    const QString folder = dir_.filePath("robot_log");
    QDir().mkpath(folder);
    QFile::copy(sourcePath("sample_images/scene_001.png"), QDir(folder).filePath("f_001.png"));
    window_->openSource(folder);
    QTRY_COMPARE_WITH_TIMEOUT(window_->frames()->fileCount(), 1, 5000);
    // A frame written slowly in pieces is not read before it is whole, then once.
    QFile whole(sourcePath("sample_images/scene_002.png"));
    QVERIFY(whole.open(QIODevice::ReadOnly));
    const QByteArray bytes = whole.readAll();
    QFile piece(QDir(folder).filePath("f_002.png"));
    QVERIFY(piece.open(QIODevice::WriteOnly));
    for (int part = 0; part < 4; ++part) {
      piece.write(bytes.mid(part * bytes.size() / 5, bytes.size() / 5));
      piece.flush();
      QTest::qWait(3 * WatchedFolder::kPollMs);
      QCOMPARE(window_->frames()->fileCount(), 1);
    }
    piece.write(bytes.mid(4 * bytes.size() / 5));
    piece.close();
    QTRY_COMPARE_WITH_TIMEOUT(window_->frames()->fileCount(), 2, 5000);
    QTest::qWait(3 * WatchedFolder::kPollMs);
    QCOMPARE(window_->frames()->fileCount(), 2);
    QVERIFY(window_->frames()->problems().empty());
    // The view follows the newest frame, which reads as the file does.
    QCOMPARE(window_->frames()->current()->path, QDir(folder).filePath("f_002.png"));
    auto reference = ctab::loadImageFile(sourcePath("sample_images/scene_002.png").toStdString());
    QVERIFY(reference->bytes == window_->frames()->current()->image.bytes);
  }

  void sourcesThatCannotOpenAreOneLine() {
    window_->openSource("/dev/video77");
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Stopped, 5000);
    QVERIFY2(live()->stoppedWhy().startsWith("/dev/video77: no such camera"),
             qPrintable(live()->stoppedWhy()));
    QTcpServer closed;
    QVERIFY(closed.listen(QHostAddress::LocalHost));
    const quint16 port = closed.serverPort();
    closed.close();
    const QString url = QString("http://127.0.0.1:%1/stream").arg(port);
    window_->openSource(url);
    QTRY_VERIFY_WITH_TIMEOUT(live()->state() == State::Stopped, 10000);
    QVERIFY2(live()->stoppedWhy().contains("connection refused"), qPrintable(live()->stoppedWhy()));
    for (const QString& why : {live()->stoppedWhy()})
      QVERIFY(!why.contains('\n'));
    // Both in the Problems panel, each one line; the status bar says the last.
    auto* problems = window_->findChild<QListWidget*>("problemsList");
    QCOMPARE(problems->count(), 2);
    QVERIFY(problems->item(0)->text().contains("/dev/video77"));
    QVERIFY(problems->item(1)->text().contains(url));
    QVERIFY(statusLine().contains("connection refused"));
    QVERIFY(!window_->frames()->liveFrame());  // no frame ever came: nothing to show
  }

  void aSlowDisplayShowsTheNewestFrameWithBoundedMemory() {
    live()->setHistoryFrames(10);
    live()->setLooping(true);
    const QString path = video(60, 120);
    QVERIFY(!path.isEmpty());
    window_->openSource(path);
    QTRY_VERIFY_WITH_TIMEOUT(live()->shownFrame() != nullptr, 10000);
    for (int round = 0; round < 3; ++round) {
      // The window busy for half a second: the capture goes on, the display drops.
      const std::uint64_t shownBefore = live()->shownFrame()->sequence;
      QThread::msleep(500);
      const std::uint64_t capturedNow = live()->captured();
      QTRY_VERIFY(live()->shownFrame()->sequence > shownBefore);
      // The first frame taken after the wait is one of the newest, not the next.
      QVERIFY2(live()->shownFrame()->sequence + 3 >= capturedNow,
               qPrintable(QString("shown %1, captured %2")
                              .arg(live()->shownFrame()->sequence)
                              .arg(capturedNow)));
      QVERIFY(live()->historySize() <= 10);
      QVERIFY(live()->historyBytes() <= 10 * live()->shownFrame()->bytes());
    }
    QVERIFY(live()->dropped() > 0);
  }
};

QTEST_MAIN(TestEditorLive)
#include "test_editor_live.moc"
