// The editor under bad input (issue 24), as a user meets it at a venue: a folder of
// frames copied off a robot with corrupt, truncated, empty and non-image files among
// the good ones; a damaged table opened over the work in progress; two editors on one
// table file (two laptops on one share), where the second must not overwrite the
// first's work unasked.
#include <sys/wait.h>
#include <unistd.h>

#include <QAction>
#include <QFile>
#include <QStatusBar>
#include <QListWidget>
#include <QPushButton>
#include <QMessageBox>

#include "actions/editor_actions.h"
#include "ctab/table_io.h"
#include "document/editor_document.h"
#include "flows/file_watch.h"
#include "studio_test_support.h"

using namespace studio;
using namespace studio::test;

class TestEditorFailures : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;

  QByteArray sample(int n) const {
    QFile file(sourcePath(QString("sample_images/scene_00%1.png").arg(n)));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
  }

  // A stroke of class `key` (1..8) across the image's row y.
  static void paintRow(MainWindow& window, Qt::Key key, int y) {
    QTest::keyClick(&window, key);
    ImageCanvas* canvas = window.imageArea()->primary();
    drag(canvas, {viewPoint(canvas, 20, y), viewPoint(canvas, 300, y + 4)});
    settle(window);
  }

  static ctab::ColorTable cellsOnDisk(const QString& path) {
    auto loaded = ctab::loadTable(path.toStdString());
    return loaded ? loaded->table : ctab::ColorTable{};
  }

  // Saves as Ctrl+S does and answers the changed-on-disk question with `button`
  // (empty: expect no question). Returns the question's text.
  static QString saveAnswering(MainWindow& window, const QString& button) {
    QString asked;
    QPointer<QTimer> watcher = answerNextDialog([&asked, button](QWidget* modal) {
      auto* box = qobject_cast<QMessageBox*>(modal);
      QVERIFY(box);
      QCOMPARE(box->objectName(), QString("changedOnDiskBox"));
      asked = box->text();
      if (button.isEmpty()) {
        box->close();
        return;
      }
      auto* answer = box->findChild<QPushButton*>(button);
      if (!answer) answer = static_cast<QPushButton*>(box->button(QMessageBox::Cancel));
      answer->click();
    });
    window.editorActions()->save->trigger();
    delete watcher;  // nothing asked: stop watching
    return asked;
  }

 private slots:
  void init() {
    window_ = freshMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }
  void cleanup() {
    window_->document()->reset();
    window_.reset();
  }

  void aFolderWithBadFilesOpensTheGoodOnesAndListsEachBadOne() {
    const QString folder = dir_.filePath("robot_log");
    QDir().mkpath(folder);
    const QByteArray good = sample(1);
    QVERIFY(!good.isEmpty());
    writeBytes(QDir(folder).filePath("a_good.png"), good);
    writeBytes(QDir(folder).filePath("b_truncated.png"), good.left(good.size() / 2));
    QByteArray corrupt = sample(2);
    for (int i = 100; i < corrupt.size(); i += 97) corrupt[i] = char(corrupt[i] ^ 0x5a);
    writeBytes(QDir(folder).filePath("c_corrupt.png"), corrupt);
    writeBytes(QDir(folder).filePath("d_empty.jpg"), QByteArray());
    writeBytes(QDir(folder).filePath("e_notes.bmp"), "these are the lighting notes, not a frame\n");
    writeBytes(QDir(folder).filePath("f_good.png"), sample(3));
    window_->openFrames({folder});
    settle(*window_);

    FrameLibrary* frames = window_->frames();
    QCOMPARE(frames->count(), 2);
    QVERIFY(frames->at(0).path.endsWith("a_good.png"));
    QVERIFY(frames->at(1).path.endsWith("f_good.png"));
    // Each bad file once, with the core's one-line reason naming it.
    const std::vector<FrameProblem>& problems = frames->problems();
    QCOMPARE(int(problems.size()), 4);
    const QStringList bad = {"b_truncated.png", "c_corrupt.png", "d_empty.jpg", "e_notes.bmp"};
    for (int i = 0; i < bad.size(); ++i) {
      QVERIFY2(problems[std::size_t(i)].path.endsWith(bad[i]), qPrintable(problems[std::size_t(i)].path));
      QVERIFY2(problems[std::size_t(i)].reason.contains(bad[i]), qPrintable(problems[std::size_t(i)].reason));
      QVERIFY(!problems[std::size_t(i)].reason.contains('\n'));
    }
    QVERIFY(problems[2].reason.contains("file is empty"));
    // The Problems panel shows them, in front of the frames.
    auto* list = window_->findChild<QListWidget*>("problemsList");
    QCOMPARE(list->count(), 4);
    QVERIFY(list->isVisibleTo(window_.get()));
  }

  void aDamagedTableKeepsTheDocument() {
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
    // Work in progress: a stroke not yet saved.
    ImageCanvas* canvas = window_->imageArea()->primary();
    QTest::keyClick(window_.get(), Qt::Key_1);
    drag(canvas, {viewPoint(canvas, 100, 200), viewPoint(canvas, 140, 205)});
    settle(*window_);
    EditorDocument* doc = window_->document();
    QVERIFY(doc->isModified());
    const ctab::ColorTable work = doc->content().table;
    const QString path = doc->path();
    const int steps = doc->undoStack()->count();

    // A copy cut off by a USB stick pulled too early, and one with a flipped byte.
    QFile original(sourcePath("resources/default.ctab"));
    QVERIFY(original.open(QIODevice::ReadOnly));
    const QByteArray bytes = original.readAll();
    QByteArray flipped = bytes;
    flipped[bytes.size() / 2] = char(flipped[bytes.size() / 2] ^ 0x01);
    for (const auto& [name, content] : {std::pair{QString("cut.ctab"), bytes.left(bytes.size() / 3)},
                                        std::pair{QString("flipped.ctab"), flipped}}) {
      const QString damaged = dir_.filePath(name);
      writeBytes(damaged, content);
      QString said;
      answerNextDialog([&said](QWidget* box) {
        said = static_cast<QMessageBox*>(box)->text();
        static_cast<QMessageBox*>(box)->accept();
      });
      QVERIFY(!window_->openTable(damaged));
      QVERIFY2(said.startsWith(damaged + ": "), qPrintable(said));
      QVERIFY(!said.contains('\n'));
      // Nothing of the work is lost: the same cells, file, history and unsaved state.
      QVERIFY(doc->content().table == work);
      QCOMPARE(doc->path(), path);
      QCOMPARE(doc->undoStack()->count(), steps);
      QVERIFY(doc->isModified());
    }
  }

  void theSecondEditorOnAFileIsToldItChangedBeforeOverwritingTheFirstsWork() {
    const QString shared = dir_.filePath("shared.ctab");
    QFile::remove(shared);
    QVERIFY(QFile::copy(sourcePath("resources/default.ctab"), shared));
    const QString frame = sourcePath("sample_images/scene_001.png");
    MainWindow& first = *window_;
    auto secondWindow = showMainWindow();
    MainWindow& second = *secondWindow;
    for (MainWindow* w : {&first, &second}) {
      // Save's own question is this test's; the watch's, asked when the other editor
      // writes, is tested on its own (aFileChangedOnDisk...) and would come between.
      w->fileWatch()->setEnabled(false);
      QVERIFY(w->openTable(shared));
      w->openFrames({frame});
      settle(*w);
    }
    // The first editor paints and saves: nobody else wrote the file, no question.
    paintRow(first, Qt::Key_1, 60);
    QCOMPARE(saveAnswering(first, QString()), QString());
    QVERIFY(!first.document()->isModified());
    const ctab::ColorTable firstWork = first.document()->content().table;
    QVERIFY(cellsOnDisk(shared) == firstWork);

    // The second paints elsewhere and saves: asked, it cancels; the first's work stays.
    paintRow(second, Qt::Key_2, 200);
    const ctab::ColorTable secondWork = second.document()->content().table;
    QVERIFY(!(secondWork == firstWork));
    const QString asked = saveAnswering(second, "cancelButton");
    QVERIFY2(asked.contains(shared) && asked.contains("changed on disk"), qPrintable(asked));
    QVERIFY(cellsOnDisk(shared) == firstWork);
    QVERIFY(second.document()->isModified());
    QVERIFY(second.windowTitle().contains("*"));

    // Asked again, it overwrites on purpose.
    QVERIFY(!saveAnswering(second, "overwriteButton").isEmpty());
    QVERIFY(cellsOnDisk(shared) == secondWork);
    QVERIFY(!second.document()->isModified());

    // Now the first is behind: it is asked too, and saves its new work elsewhere.
    paintRow(first, Qt::Key_3, 120);
    const QString copy = dir_.filePath("first_copy.ctab");
    QFile::remove(copy);
    answerNextDialog([copy](QWidget* modal) {
      auto* box = qobject_cast<QMessageBox*>(modal);
      QVERIFY(box && box->objectName() == "changedOnDiskBox");
      answerFileDialog(copy);
      box->findChild<QPushButton*>("saveElsewhereButton")->click();
    });
    first.editorActions()->save->trigger();
    QCOMPARE(first.document()->path(), QFileInfo(copy).absoluteFilePath());
    QVERIFY(cellsOnDisk(copy) == first.document()->content().table);
    QVERIFY(cellsOnDisk(shared) == secondWork);
    second.document()->reset();
  }

  // Issue 29, item 16: another program writes the open file: the editor offers to
  // reload at once; unsaved work can stay as a table of the set.
  void aFileChangedOnDiskIsOfferedForReloadKeepingTheWork() {
    const QString path = dir_.filePath("watched.ctab");
    QVERIFY(QFile::copy(sourcePath("resources/default.ctab"), path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    QVERIFY(window_->openTable(path));
    ctab::TableDocument other = ctab::loadTable(path.toStdString()).value();
    other.table.paint(ctab::Ycbcr{30, 200, 40}, 3, ctab::PaintOp::SetExclusive, ctab::ClassBits(4));
    // Unsaved work of our own.
    EditorDocument* doc = window_->document();
    doc->paintColours(1, {ctab::Ycbcr{200, 60, 200}}, 2, ctab::PaintOp::SetExclusive, ctab::ClassBits(1));
    const ctab::ColorTable mine = doc->content().table;
    QVERIFY(doc->isModified());
    QString asked;
    answerNextDialog([&](QWidget* box) {
      asked = box->objectName();
      box->findChild<QPushButton*>("reloadKeepButton")->click();
    });
    QVERIFY(ctab::saveTable(path.toStdString(), other).ok());  // another editor's save
    QTRY_COMPARE_WITH_TIMEOUT(asked, QString("fileChangedBox"), 5000);
    QTRY_COMPARE(doc->tableCount(), 2);
    QVERIFY(doc->tableContent(0).table == other.table);
    QCOMPARE(doc->tableName(1), QString("mine"));
    QVERIFY(doc->tableContent(1).table == mine);
    QVERIFY(doc->isModified());  // the kept table is not saved yet
    QVERIFY(!doc->changedOnDisk());

    // Without unsaved work: Reload takes the file as it is; our own save asks nothing.
    QVERIFY(window_->save());
    QTest::qWait(600);
    QCOMPARE(QApplication::activeModalWidget(), static_cast<QWidget*>(nullptr));
    ctab::TableDocument third = other;
    third.table.paint(ctab::Ycbcr{90, 90, 90}, 2, ctab::PaintOp::SetExclusive, ctab::ClassBits(2));
    asked.clear();
    answerNextDialog([&](QWidget* box) {
      asked = box->objectName();
      QVERIFY(!box->findChild<QPushButton*>("reloadKeepButton"));
      box->findChild<QPushButton*>("reloadButton")->click();
    });
    QVERIFY(ctab::saveTable(path.toStdString(), third).ok());
    QTRY_COMPARE_WITH_TIMEOUT(asked, QString("fileChangedBox"), 5000);
    QTRY_VERIFY(doc->content().table == third.table);
    QCOMPARE(doc->tableCount(), 1);
    QVERIFY(!doc->isModified());
  }

  // Issue 29, item 17: what reading a table mended is in the Problems panel at open.
  void aTablesLoadWarningsAreListedWhenItIsOpened() {
    const QString c64 = dir_.filePath("no_end_marker.c64");
    ctab::TableDocument doc;
    QVERIFY(ctab::saveTable(c64.toStdString(), doc).ok());
    QFile file(c64);
    QVERIFY(file.resize(file.size() - 4));  // the end marker cut off
    QVERIFY(window_->openTable(c64));
    auto* problems = window_->findChild<QListWidget*>("problemsList");
    QCOMPARE(problems->count(), 1);
    QVERIFY2(problems->item(0)->text().contains("the end marker after the 262144 cells is missing"),
             qPrintable(problems->item(0)->text()));
    QVERIFY(window_->statusBar()->currentMessage().contains("with 1 warning: see Problems"));
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    QCOMPARE(problems->count(), 0);  // another table: its own warnings, here none
  }

  // Item 15: a save killed mid-write left table.ctab.tmp-PID; the next open removes it
  // and says so, and a running save's temporary (this process's) stays.
  void theTemporaryOfAKilledSaveIsRemovedAtTheNextOpen() {
    const QString table = dir_.filePath("killed.ctab");
    QVERIFY(QFile::copy(sourcePath("resources/default.ctab"), table));
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);
    const QString stale = table + ".tmp-" + QString::number(child);
    const QString running = table + ".tmp-" + QString::number(::getpid());
    writeBytes(stale, "partial");
    writeBytes(running, "partial");
    QVERIFY(window_->openTable(table));
    QVERIFY(!QFile::exists(stale));
    QVERIFY(QFile::exists(running));
    QVERIFY2(window_->statusBar()->currentMessage().contains(
                 "removed 1 temporary file that an interrupted save left: killed.ctab.tmp-"),
             qPrintable(window_->statusBar()->currentMessage()));
    QFile::remove(running);
  }
};

QTEST_MAIN(TestEditorFailures)
#include "test_editor_failures.moc"
