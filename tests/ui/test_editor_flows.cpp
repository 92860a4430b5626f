// The window's flows on their own (issue 21): each is a class with one job that works
// without the main window, given the document, the frames and a window to ask in.
#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QSignalSpy>
#include <QTabBar>

#include "actions/editor_actions.h"
#include "document/autosave.h"
#include "document/editor_document.h"
#include "flows/document_files.h"
#include "flows/notifier.h"
#include "flows/table_operations.h"
#include "flows/table_set_tabs.h"
#include "preview/comparison_preview.h"
#include "preview/segmentation_preview.h"
#include "studio_test_support.h"
#include "tools/brush_state.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::test;

class TestEditorFlows : public QObject {
  Q_OBJECT
  // The parts a flow is given, in a bare window.
  struct Parts {
    QMainWindow window;
    EditorDocument document;
    FrameLibrary frames;
    SegmentationPreview preview{&document};
    ComparisonPreview comparison{&document, &preview};
    BrushState brush;
    Autosave autosave{&document};
    Notifier notifier{&window};
    EditorActions actions{&window};
    ImageViewArea area{&preview};
    QMenu copyFrom, compareWith;
  };

 private slots:
  void init() { isolateSettings(); }

  void documentFilesOpenFramesAndShowTheFirstNewOne() {
    Parts p;
    DocumentFiles files(&p.document, &p.frames, &p.autosave, &p.notifier);
    QSignalSpy opened(&files, &DocumentFiles::framesOpened);
    QSignalSpy said(&p.notifier, &Notifier::said);
    files.openFrames({sourcePath("sample_images/scene_001.png")});
    files.openFrames({sourcePath("sample_images/scene_002.png"), sourcePath("sample_images/scene_003.png")});
    QCOMPARE(p.frames.count(), 3);
    QCOMPARE(p.frames.currentIndex(), 1);  // the first of those just opened
    QCOMPARE(opened.count(), 2);
    QVERIFY(said.last().first().toString().contains("2 frame"));
    QVERIFY(files.openTable(sourcePath("resources/default.ctab")));
    QCOMPARE(files.startFolder(), QFileInfo(sourcePath("resources/default.ctab")).absolutePath());
  }

  void tableTabsKeepEachTablesFrames() {
    Parts p;
    TableSetTabs tabs(&p.document, &p.frames, &p.comparison, p.area.primary(), &p.notifier,
                      &p.window);
    tabs.bindActions(p.actions, &p.copyFrom, &p.compareWith);
    QVERIFY(p.document.addTable("bottom", false).ok());
    QCOMPARE(tabs.tabBar()->count(), 2);
    QVERIFY(p.actions.removeTable->isEnabled());
    QCOMPARE(p.copyFrom.actions().size(), 1);  // the other table
    p.frames.open({sourcePath("sample_images/scene_004.png")});
    p.document.setCurrentTable(0);
    QCOMPARE(p.frames.count(), 0);  // table1 had none
    p.document.setCurrentTable(1);
    QCOMPARE(p.frames.count(), 1);
    QVERIFY(p.frames.current()->path.endsWith("scene_004.png"));
    QCOMPARE(tabs.tabBar()->currentIndex(), 1);
  }

  void tableOperationsGreyFreeCellWorkInCdtMode() {
    Parts p;
    DocumentFiles files(&p.document, &p.frames, &p.autosave, &p.notifier);
    TableOperations operations(&p.document, &p.brush, &p.comparison, &files, &p.notifier);
    operations.bindActions(p.actions, &p.copyFrom);
    QVERIFY(p.actions.growClass->isEnabled());
    p.document.enterCdtMode();
    QVERIFY(!p.actions.growClass->isEnabled());
    QVERIFY(p.actions.growClass->toolTip().contains("CDT mode"));
    QVERIFY(p.actions.cdtMode->isChecked());
    operations.setCdtMode(false);
    QVERIFY(p.actions.growClass->isEnabled());
    QVERIFY(!p.actions.growClass->toolTip().contains("CDT mode"));
  }
};

QTEST_MAIN(TestEditorFlows)
#include "test_editor_flows.moc"
