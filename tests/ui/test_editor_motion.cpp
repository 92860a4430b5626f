// The editor's Motion dock, driven as a user drives it: a folder of rolling-shutter
// frames with a motion.json beside them, the corrected centroids and the corrected
// frame shown as the core computes them, and a motion typed in.
#include <cmath>
#include <nlohmann/json.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QUndoStack>

#include "ctab/correction_warp.h"
#include "ctab/image_io.h"
#include "ctab/rolling_shutter_experiment.h"

#include "document/editor_document.h"
#include "preview/motion_preview.h"
#include "studio_test_support.h"
#include "views/image_view_area.h"

using namespace studio;
using namespace studio::test;

class TestEditorMotion : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  ctab::MotionSpec spec_;

  template <typename T>
  T* child(const char* name) const {
    T* w = window_->findChild<T*>(name);
    if (!w) qFatal("no %s", name);
    return w;
  }

 private slots:
  void init() {
    isolateSettings();
    QVERIFY(dir_.isValid());
    // A frame of the bearing experiment: the head panning at 300 deg/s.
    ctab::RollingShutterExperimentParams p;
    p.noise = 0;
    const double t = 0.1;
    const ctab::YcbcrImage frame = ctab::renderRollingShutterFrame(p, false, t, 1);
    QVERIFY(ctab::writeImagePng(dir_.filePath("pan.png").toStdString(), frame.view()).ok());
    spec_.camera = p.camera;
    spec_.rCur = ctab::cameraOrientation(p, ctab::headPan(p, false, t));
    spec_.rPrev = ctab::cameraOrientation(p, ctab::headPan(p, false, t - 1 / p.frameRate));
    nlohmann::json j;
    j["camera"] = {p.camera.f, p.camera.cx, p.camera.cy, p.camera.width, p.camera.height};
    j["model"] = "exact";
    std::vector<double> prev, cur;
    for (int i = 0; i < 9; ++i)
      prev.push_back(spec_.rPrev(i / 3, i % 3)), cur.push_back(spec_.rCur(i / 3, i % 3));
    j["frames"]["pan.png"] = {{"r_prev", prev}, {"r_cur", cur}, {"dt", spec_.dt}};
    QFile f(dir_.filePath("motion.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(j.dump()));
    f.close();
    window_ = showMainWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QVERIFY(window_->openTable(sourcePath("resources/default.ctab")));
    window_->openFrames({dir_.path()});
    settle(*window_);
    QCOMPARE(window_->frames()->count(), 1);
  }
  void cleanup() {
    window_->document()->undoStack()->setClean();
    window_.reset();
  }

  void aMotionFileBesideTheFramesIsUsed() {
    QVERIFY(window_->motion()->motion().has_value());
    QCOMPARE(window_->motion()->source(), MotionSource::File);
    QCOMPARE(window_->motion()->model(), ctab::CompensationModel::Exact);
    QVERIFY(child<QLabel>("motionStatus")->text().contains("motion.json"));
    const auto expected = ctab::RollingShutterMotion::create(spec_).value();
    QVERIFY(std::abs(window_->motion()->motion()->alpha() - expected.alpha()) < 1e-12);
  }

  void correctedCentroidsAreTheCoresCorrection() {
    auto* box = child<QCheckBox>("motionShowCentroids");
    box->click();
    settle(*window_);
    const auto& shifts = window_->motion()->centroidShifts();
    const auto& blobs = window_->preview()->segmentation().blobs;
    QCOMPARE(shifts.size(), blobs.size());
    QVERIFY(!blobs.empty());
    const auto motion = ctab::RollingShutterMotion::create(spec_).value();
    for (std::size_t i = 0; i < blobs.size(); ++i) {
      const ctab::Point2 c =
          motion.correct({blobs[i].cx, blobs[i].cy}, ctab::CompensationModel::Exact).value();
      QCOMPARE(shifts[i].corrected, QPointF(c.x, c.y));
      QCOMPARE(shifts[i].recorded, QPointF(blobs[i].cx, blobs[i].cy));
    }
    // The ball is the biggest orange blob: the pan moved it by many pixels.
    double longest = 0;
    for (const CentroidShift& s : shifts)
      longest = std::max(
          longest, std::hypot(s.corrected.x() - s.recorded.x(), s.corrected.y() - s.recorded.y()));
    QVERIFY(longest > 5);
  }

  void theCorrectedFrameIsShownBesideTheRecordedOne() {
    child<QCheckBox>("motionShowImage")->click();
    settle(*window_);
    QVERIFY(window_->imageArea()->split());
    const QImage shown = window_->imageArea()->secondary()->image();
    const auto motion = ctab::RollingShutterMotion::create(spec_).value();
    auto warp = ctab::CorrectionWarp::build(motion, ctab::CompensationModel::Exact);
    QVERIFY(warp.ok());
    ctab::YcbcrImage corrected;
    QVERIFY(warp->apply(window_->frames()->current()->view(), corrected).ok());
    const std::vector<std::uint8_t> rgb = ctab::toRgb(corrected.view());
    const QImage expected(rgb.data(), corrected.width, corrected.height, corrected.width * 3,
                          QImage::Format_RGB888);
    QCOMPARE(shown.convertToFormat(QImage::Format_RGB888), expected);
    // Switching the model to equation (1) changes the picture.
    child<QComboBox>("motionModel")->setCurrentIndex(0);
    settle(*window_);
    QVERIFY(window_->imageArea()->secondary()->image().convertToFormat(QImage::Format_RGB888) !=
            expected);
    // Unticked, the view is as the option found it (issue 19: split stayed on).
    child<QCheckBox>("motionShowImage")->click();
    settle(*window_);
    QVERIFY(!window_->imageArea()->split());
    // A split the user had on stays on.
    pressKey(window_.get(), Qt::Key_F5);
    QVERIFY(window_->imageArea()->split());
    child<QCheckBox>("motionShowImage")->click();
    child<QCheckBox>("motionShowImage")->click();
    settle(*window_);
    QVERIFY(window_->imageArea()->split());
  }

  void aMotionTypedInIsUsed() {
    child<QComboBox>("motionSource")->setCurrentIndex(int(MotionSource::Manual));
    auto* pan = child<QDoubleSpinBox>("motionPan");
    pan->setValue(300);
    settle(*window_);
    QVERIFY(window_->motion()->motion().has_value());
    // 300 deg/s to the left over one frame of 30 Hz: alpha = -10 degrees.
    QVERIFY(std::abs(window_->motion()->motion()->alpha() + 10 * M_PI / 180) < 1e-9);
    // The optical centre defaults to the frame's and can be typed in.
    QCOMPARE(window_->motion()->motion()->spec().camera.cx, (208 - 1) / 2.0);
    window_->findChild<QDoubleSpinBox*>("motionCx")->setValue(90);
    settle(*window_);
    QCOMPARE(window_->motion()->motion()->spec().camera.cx, 90.0);
    child<QComboBox>("motionSource")->setCurrentIndex(int(MotionSource::None));
    settle(*window_);
    QVERIFY(!window_->motion()->motion().has_value());
  }

  void aBadMotionFileIsReportedAndNotUsed() {
    QFile f(dir_.filePath("bad.json"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"camera\": [1, 2]}");
    f.close();
    QVERIFY(!window_->motion()->loadFile(dir_.filePath("bad.json")));
    QVERIFY(child<QLabel>("motionStatus")->text().contains("bad.json"));
    QVERIFY(child<QLabel>("motionStatus")->text().contains("camera"));
  }
};

QTEST_MAIN(TestEditorMotion)
#include "test_editor_motion.moc"
