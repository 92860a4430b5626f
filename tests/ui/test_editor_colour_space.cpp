// The colour-space slice as the frame's colours mark it: rings on the cells of the
// level shown that the current frame's pixels fall in, counted for that level and that
// frame, and none while the marks are off.
#include <algorithm>

#include <QCheckBox>
#include <QSettings>
#include <QTest>

#include "ctab/image.h"

#include "studio_test_support.h"
#include "views/slice_canvas.h"
#include "views/slice_panel.h"

using namespace studio;
using namespace studio::test;

class TestEditorColourSpace : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;

 private slots:
  void init() {
    isolateSettings();
    QSettings().clear();
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
  }
  void cleanup() {
    window_->close();
    window_.reset();
  }

  // The colour space rings the frame's colours of the level it shows, counted anew
  // for each level and frame, and not at all while the marks are off.
  void theSliceMarksTheColoursOfTheLevelShown() {
    window_->openFrames(
        {sourcePath("sample_images/scene_001.png"), sourcePath("sample_images/scene_002.png")});
    settle(*window_);
    SlicePanel* panel = window_->slicePanel();
    for (int frame : {0, 1})
      for (int level : {20, 31, 44}) {
        window_->frames()->setCurrentIndex(frame);
        panel->setLevel(level);
        settle(*window_);
        const ctab::ImageView view = window_->frames()->current()->view();
        std::vector<std::uint32_t> want(64 * 64, 0);
        for (int y = 0; y < view.height; ++y)
          for (int x = 0; x < view.width; ++x) {
            std::uint8_t p[3];
            ctab::pixelAt(view, x, y, p);
            if (p[0] >> 2 == level) ++want[std::size_t(p[1] >> 2) << 6 | std::size_t(p[2] >> 2)];
          }
        QVERIFY(panel->canvas()->histogram());
        QVERIFY(*panel->canvas()->histogram() == want);
        QVERIFY(std::count_if(want.begin(), want.end(), [](std::uint32_t n) { return n; }) > 3);
      }
    QCheckBox* marks = nullptr;
    for (QCheckBox* box : panel->findChildren<QCheckBox*>())
      if (box->text() == "Frame colours") marks = box;
    QVERIFY(marks);
    marks->setChecked(false);
    QVERIFY(!panel->canvas()->histogram());
  }
};

QTEST_MAIN(TestEditorColourSpace)
#include "test_editor_colour_space.moc"
