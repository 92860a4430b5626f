// Autosave within one session: when the recovery file is written (after the delay,
// at once for a large edit), what it holds, and that saving or closing deletes it;
// at start-up only recovery files newer than their documents are offered.
#include <QAbstractButton>
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QUndoStack>

#include "ctab/table_io.h"

#include "document/autosave.h"
#include "document/editor_document.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::test;

class TestEditorAutosave : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  QString table_;

  void paintStroke(int radius) {
    window_->brush()->setColourRadius(radius);
    ImageCanvas* canvas = window_->imageArea()->primary();
    drag(canvas,
         {viewPoint(canvas, 40, 150), viewPoint(canvas, 80, 160), viewPoint(canvas, 120, 170)});
    settle(*window_);
  }

 private slots:
  void init() {
    isolateSettings();
    QDir(Autosave::recoveryDir()).removeRecursively();
    table_ = dir_.filePath("table.ctab");
    QFile::remove(table_);
    QVERIFY(QFile::copy(sourcePath("resources/default.ctab"), table_));
    window_ = std::make_unique<MainWindow>();
    window_->resize(1280, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->openTable(table_));
    window_->openFrames({sourcePath("sample_images/scene_001.png")});
    settle(*window_);
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();
    window_.reset();
  }

  void theFirstUnsavedChangeIsWrittenAfterTheDelay() {
    window_->autosave()->setDelay(200);
    paintStroke(1);
    const QString path = window_->autosave()->recoveryPath();
    QVERIFY(!QFileInfo::exists(path));  // not at once for a small edit
    QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(path), 5000);
    QString original;
    auto doc = Autosave::load(path, &original);
    QVERIFY(doc.ok());
    QCOMPARE(original, QFileInfo(table_).absoluteFilePath());
    QVERIFY(doc->tables.at(0).table == window_->document()->table());
    QVERIFY(path.startsWith(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)));
    QVERIFY(QFileInfo(path).fileName().startsWith("table-"));
  }

  void aLargeEditIsWrittenAtOnce() {
    window_->autosave()->setDelay(Autosave::kDelayMs);
    const int before = window_->autosave()->saves();
    paintStroke(12);  // 25^3 cells around each colour: far more than 10,000
    QCOMPARE(window_->autosave()->saves(), before + 1);
    auto doc = Autosave::load(window_->autosave()->recoveryPath());
    QVERIFY(doc.ok());
    QVERIFY(doc->tables.at(0).table == window_->document()->table());
  }

  void savingOrClosingDeletesTheRecoveryFile() {
    paintStroke(12);
    const QString path = window_->autosave()->recoveryPath();
    QVERIFY(QFileInfo::exists(path));
    QVERIFY(window_->save());
    QVERIFY(!QFileInfo::exists(path));
    window_->brush()->setMode(ctab::PaintOp::Clear);  // the same stroke again changes nothing
    paintStroke(12);
    QVERIFY(QFileInfo::exists(path));
    answerNextDialog([](QWidget* box) {
      qobject_cast<QMessageBox*>(box)->button(QMessageBox::Discard)->click();
    });
    QVERIFY(window_->close());
    QVERIFY(!QFileInfo::exists(path));
  }

  void onlyWorkNewerThanItsDocumentIsOffered() {
    paintStroke(12);
    const QString path = window_->autosave()->recoveryPath();
    QVERIFY(QFileInfo::exists(path));
    QCOMPARE(int(Autosave::pending().size()), 1);
    // The document saved later elsewhere (say by another editor): nothing to offer.
    QFile doc(table_);
    QVERIFY(doc.open(QIODevice::ReadWrite));
    QVERIFY(doc.setFileTime(QDateTime::currentDateTime().addSecs(60),
                            QFileDevice::FileModificationTime));
    doc.close();
    QCOMPARE(int(Autosave::pending().size()), 0);
  }
};

QTEST_MAIN(TestEditorAutosave)
#include "test_editor_autosave.moc"
