#include "main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>

#include "actions/editor_actions.h"
#include "actions/window_menus.h"
#include "document/autosave.h"
#include "document/editor_document.h"
#include "flows/calibration_flow.h"
#include "flows/conversion_flow.h"
#include "flows/file_watch.h"
#include "flows/live_source_flow.h"
#include "flows/notifier.h"
#include "flows/table_operations.h"
#include "flows/table_set_tabs.h"
#include "panels/brush_controls.h"
#include "panels/class_palette.h"
#include "panels/frame_strip.h"
#include "panels/help_overlay.h"
#include "panels/live_panel.h"
#include "panels/live_status.h"
#include "panels/motion_panel.h"
#include "panels/pixel_readout.h"
#include "panels/problems_panel.h"
#include "panels/samples_panel.h"
#include "panels/stage_times_panel.h"
#include "panels/statistics_panel.h"
#include "preview/comparison_preview.h"
#include "preview/motion_preview.h"
#include "preview/segmentation_preview.h"
#include "tools/brush_state.h"
#include "tools/calibrate_tool.h"
#include "tools/image_brush_tool.h"
#include "tools/slice_brush_tool.h"
#include "views/image_canvas.h"
#include "views/image_view_area.h"
#include "views/slice_canvas.h"
#include "views/slice_overview.h"
#include "views/slice_panel.h"

namespace studio {
namespace {

// Raised when the default docks move, so that a layout saved before is not restored
// over them (1: the Live dock under the image, tabbed with the frames).
constexpr int kDockLayoutVersion = 1;

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      document_(new EditorDocument(this)),
      autosave_(new Autosave(document_, this)),
      frames_(new FrameLibrary(this)),
      preview_(new SegmentationPreview(document_, this)),
      brush_(new BrushState(this)),
      imageTool_(new ImageBrushTool(document_, frames_, brush_, this)),
      imageArea_(new ImageViewArea(preview_, this)),
      slicePanel_(new SlicePanel(document_, brush_, this)),
      overview_(new SliceOverview(document_, this)),
      statistics_(new StatisticsPanel(preview_, this)),
      stageTimes_(new StageTimesPanel(preview_, this)),
      motion_(new MotionPreview(preview_, this)),
      comparison_(new ComparisonPreview(document_, preview_, this)),
      motionPanel_(new MotionPanel(motion_, this)),
      strip_(new FrameStrip(frames_, this)),
      problems_(new ProblemsPanel(frames_, this)),
      palette_(new ClassPalette(brush_, this)),
      help_(new HelpOverlay(this)),
      readout_(new PixelReadout(document_, frames_, preview_, this)),
      modeLabel_(new QLabel(tr(" CDT mode "), this)),
      opacity_(new QSlider(Qt::Horizontal, this)),
      minBlobArea_(new QSpinBox(this)),
      notifier_(new Notifier(this)),
      actions_(new EditorActions(this)),
      brushControls_(new BrushControls(brush_, actions_->connectedDab, this)),
      files_(new DocumentFiles(document_, frames_, autosave_, notifier_, this)),
      fileWatch_(new FileWatch(document_, notifier_, this)),
      conversions_(new ConversionFlow(document_, files_, notifier_, this)),
      tableOperations_(
          new TableOperations(document_, brush_, comparison_, files_, notifier_, this)),
      tables_(new TableSetTabs(document_, frames_, comparison_, imageArea_->primary(), notifier_,
                               this)),
      calibration_(new CalibrationFlow(document_, frames_, brush_, notifier_, this)),
      calibrateTool_(new CalibrateTool(calibration_, document_, frames_, brush_, this)),
      samples_(new SamplesPanel(document_, frames_, this)),
      live_(new LiveSourceFlow(document_, frames_, preview_, notifier_, this)),
      livePanel_(new LivePanel(live_, *actions_, this)),
      liveStatus_(new LiveStatus(live_, actions_->reconnectSource, this)) {
  setObjectName("mainWindow");
  setAcceptDrops(true);
  imageArea_->setTool(imageTool_);
  imageArea_->setClasses(&document_->classes());
  imageArea_->setMotion(motion_);
  statusBar()->addWidget(readout_, 1);
  modeLabel_->setObjectName("cdtModeLabel");
  modeLabel_->setToolTip(tr("Painting grows and cuts one rectangle per class and Y level"));
  modeLabel_->setStyleSheet("QLabel { background: #2c3e50; color: white; border-radius: 3px; }");
  statusBar()->addPermanentWidget(liveStatus_);
  statusBar()->addPermanentWidget(modeLabel_);
  opacity_->setObjectName("overlayOpacity");
  opacity_->setRange(0, 100);
  opacity_->setValue(85);
  opacity_->setMinimumWidth(80);  // narrower, it is a dot: the toolbar overflows instead
  opacity_->setMaximumWidth(120);
  opacity_->setToolTip(tr("Opacity of the class overlay over the frame"));
  minBlobArea_->setRange(1, 100000);
  minBlobArea_->setValue(20);
  minBlobArea_->setSuffix(tr(" px"));
  minBlobArea_->setMaximumWidth(minBlobArea_->fontMetrics().horizontalAdvance("00000 px") + 40);
  minBlobArea_->setToolTip(tr("Blobs smaller than this are not drawn"));

  // The table tabs above the frame.
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(tables_->tabBar());
  layout->addWidget(imageArea_, 1);
  setCentralWidget(central);

  createDocks();
  const FilledMenus menus =
      buildMenus(this, *actions_,
                 {sliceDock_, overviewDock_, statisticsDock_, stageTimesDock_, motionDock_,
                  framesDock_, problemsDock_, samplesDock_, liveDock_});
  buildToolBars(this, *actions_, brushControls_, opacity_, minBlobArea_, palette_);
  actions_->bindBrush(brush_, palette_);
  actions_->bindViews(imageArea_);
  actions_->bindHistory(document_, notifier_);
  files_->bindActions(*actions_, menus.recent);
  conversions_->bindActions(*actions_);
  tableOperations_->bindActions(*actions_, menus.copyFromTable);
  tables_->bindActions(*actions_, menus.copyFromTable, menus.compareWithTable);
  calibration_->bindActions(*actions_);
  live_->bindActions(*actions_);
  help_->setActions(actions());
  connectParts();

  palette_->setClasses(document_->classes());
  actions_->showClasses(document_->classes());
  modeLabel_->setVisible(document_->isCdtMode());
  restoreSettings();
  imageArea_->setCursorRadius(brush_->imageRadius());
  updateTitle();
  problemsDock_->setVisible(false);  // until there is something in it
  liveDock_->setVisible(false);      // until a source opens
  framesDock_->raise();              // not the tab that hiding the problems left in front
  imageArea_->primary()->setFocus();
}

MainWindow::~MainWindow() = default;

QLabel* MainWindow::hoverLabel() const {
  return readout_;
}

QTabBar* MainWindow::tableTabs() const {
  return tables_->tabBar();
}

void MainWindow::openSource(const QString& source) {
  live_->open(source);
}

bool MainWindow::setViewByName(const QString& name) {
  return actions_->setViewByName(name);
}

void MainWindow::connectParts() {
  connect(actions_->quit, &QAction::triggered, this, &QWidget::close);
  connect(actions_->help, &QAction::triggered, help_, &HelpOverlay::toggle);
  connect(opacity_, &QSlider::valueChanged, this,
          [this](int v) { imageArea_->setOverlayOpacity(v / 100.0); });
  connect(minBlobArea_, qOverload<int>(&QSpinBox::valueChanged), imageArea_,
          &ImageViewArea::setMinBlobArea);
  connect(brush_, &BrushState::changed, this,
          [this] { imageArea_->setCursorRadius(brush_->imageRadius()); });

  // The document: title, classes (palette, keys, overlays), CDT mode.
  connect(document_, &EditorDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_, &EditorDocument::pathChanged, this, &MainWindow::updateTitle);
  connect(document_, &EditorDocument::cdtModeChanged, this, [this](bool on) {
    modeLabel_->setVisible(on);
    updateTitle();
  });
  connect(document_, &EditorDocument::classesChanged, this, [this] {
    palette_->setClasses(document_->classes());
    imageArea_->setClasses(&document_->classes());
    actions_->showClasses(document_->classes());
  });
  connect(document_, &EditorDocument::classesRemapped, brush_, &BrushState::followClassEdit);
  connect(tables_, &TableSetTabs::tablesShown, this, &MainWindow::updateTitle);
  connect(tables_, &TableSetTabs::tablesShown, tableOperations_,
          &TableOperations::updateFreeCellActions);
  connect(tables_, &TableSetTabs::copyClassesRequested, tableOperations_,
          &TableOperations::copyClassesFromTable);
  connect(tables_, &TableSetTabs::compareRequested, tableOperations_,
          &TableOperations::compareWithTable);
  connect(files_, &DocumentFiles::framesOpened, tables_, &TableSetTabs::rememberFrames);

  // The frame: preview, slice marks, motion file beside it; the problems' dock.
  connect(frames_, &FrameLibrary::currentChanged, this, [this] {
    const Frame* frame = frames_->current();
    if (frame && !frame->live()) motion_->lookBeside(frame->path);  // a motion.json beside them
    preview_->setFrame(frame);
    slicePanel_->setFrame(frame);
    imageArea_->refresh();
  });
  // The live frame changes in place: segmented anew, the views follow once it is.
  connect(frames_, &FrameLibrary::liveFrameChanged, this, [this] {
    if (!frames_->liveIsCurrent()) return;
    preview_->setFrame(frames_->current());
    slicePanel_->setFrame(frames_->current());
  });
  connect(imageArea_, &ImageViewArea::spaceTapped, actions_->freezeLive, [this] {
    if (actions_->freezeLive->isEnabled()) actions_->freezeLive->trigger();
  });
  connect(problems_, &ProblemsPanel::problemsShown, this, [this](int count) {
    // Shown only with something to say: an empty tab in front hid the frame strip.
    problemsDock_->setWindowTitle(count ? tr("Problems (%1)").arg(count) : tr("Problems"));
    problemsDock_->setVisible(count > 0);
    (count ? problemsDock_ : framesDock_)->raise();
  });

  // The tools and the views.
  connect(imageArea_, &ImageViewArea::hovered, readout_, &PixelReadout::showPixel);
  connect(slicePanel_, &SlicePanel::hovered, readout_, &PixelReadout::showCell);
  connect(imageTool_, &ImageBrushTool::picked, this,
          [this](ctab::Ycbcr colour, ctab::ClassBits classes) {
            // The eyedropper: the classes under the cursor, and the slice at its Y level.
            if (classes) brush_->setClasses(classes);
            slicePanel_->setLevel(colour.y >> 2);
            notifier_->say(tr("Picked %1 at Y %2 Cb %3 Cr %4")
                               .arg(QString::fromStdString(document_->classes().describe(classes)))
                               .arg(colour.y)
                               .arg(colour.cb)
                               .arg(colour.cr));
          });
  connect(imageTool_, &ImageBrushTool::feedbackChanged, imageArea_->primary(),
          qOverload<>(&QWidget::update));
  connect(imageTool_, &ImageBrushTool::reachChanged, this,
          [this] { slicePanel_->canvas()->setReach(imageTool_->reach()); });
  connect(imageTool_, &ImageBrushTool::changedNothing, this,
          [this](const QString& why) { notifier_->say(why, 6000); });
  // Return or Escape in a toolbar spin box: the keys are the canvas's again.
  connect(brushControls_, &BrushControls::editingDone, this,
          [this] { imageArea_->primary()->setFocus(Qt::OtherFocusReason); });
  connect(slicePanel_->tool(), &SliceBrushTool::picked, brush_, &BrushState::setClasses);
  connect(slicePanel_->tool(), &SliceBrushTool::changedNothing, this,
          [this](const QString& why) { notifier_->say(why, 6000); });
  // The calibrate mode: its tool on the frame, the clicks' table in every view (the
  // slice shows it, to be painted once accepted), teach qualities by the palette.
  connect(calibrateTool_, &CalibrateTool::feedbackChanged, imageArea_->primary(),
          qOverload<>(&QWidget::update));
  connect(calibration_, &CalibrationFlow::activeChanged, this, [this](bool on) {
    imageArea_->setTool(on ? static_cast<CanvasTool*>(calibrateTool_) : imageTool_);
    slicePanel_->canvas()->setEnabled(!on);
    if (on) samplesDock_->raise();
  });
  connect(calibration_, &CalibrationFlow::rebuilt, this,
          [this] { palette_->setTeachQualities(calibration_->qualities()); });
  connect(files_, &DocumentFiles::tableWarnings, problems_,
          [this](const QStringList& lines) { problems_->setGroup("table", lines); });
  connect(calibration_, &CalibrationFlow::missingFramesChanged, problems_,
          [this](const QStringList& lines) { problems_->setGroup("clicks", lines); });
  connect(overview_, &SliceOverview::levelChosen, this, [this](int level) {
    slicePanel_->setLevel(level);
    sliceDock_->raise();  // open it in the colour-space view
  });
  connect(slicePanel_, &SlicePanel::levelChanged, overview_, &SliceOverview::setCurrentLevel);
  connect(comparison_, &ComparisonPreview::changed, this, [this] {
    imageArea_->primary()->setMarks(comparison_->pixelOverlay(), comparison_->pixelMask());
    slicePanel_->canvas()->setHighlighted(comparison_->active() ? &comparison_->differingCells()
                                                                : nullptr);
  });
  connect(stageTimesDock_, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    // The tab group follows what it shows: every stage's row when the times are in
    // front (as far as the colour space's minimum leaves room), the short statistics
    // otherwise. After the tab switch, and never while the window closes.
    QTimer::singleShot(0, this, [this, shown] {
      if (!isVisible()) return;
      QWidget* content = shown ? static_cast<QWidget*>(stageTimes_) : statistics_;
      resizeDocks({statisticsDock_}, {content->sizeHint().height() + 30}, Qt::Vertical);
    });
  });
  connect(motion_, &MotionPreview::changed, imageArea_, &ImageViewArea::refresh);
  connect(motion_, &MotionPreview::changed, this, [this] {
    // The corrected frame is shown beside the recorded one; unticked, the view is
    // again as the option found it.
    const bool corrected = motion_->showCorrectedImage();
    if (corrected && !splitBeforeCorrected_) {
      splitBeforeCorrected_ = actions_->viewSplit->isChecked();
      actions_->viewSplit->setChecked(true);
    } else if (!corrected && splitBeforeCorrected_) {
      actions_->viewSplit->setChecked(*splitBeforeCorrected_);
      splitBeforeCorrected_.reset();
    }
  });
}

void MainWindow::createDocks() {
  auto dock = [this](QWidget* content, const QString& title, const QString& name,
                     Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(content);
    addDockWidget(area, d);
    return d;
  };
  // The right column runs to the bottom; frames and problems sit under the image.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  sliceDock_ = dock(slicePanel_, tr("Colour space"), "sliceDock", Qt::RightDockWidgetArea);
  statisticsDock_ = dock(statistics_, tr("Statistics"), "statisticsDock", Qt::RightDockWidgetArea);
  // The motion and live forms are tall; scrolled, they do not take the height the
  // colour space needs (the two dock groups share the right column).
  auto scrolled = [this](QWidget* content) {
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    return scroll;
  };
  motionDock_ = dock(scrolled(motionPanel_), tr("Motion"), "motionDock", Qt::RightDockWidgetArea);
  overviewDock_ = dock(overview_, tr("All levels"), "overviewDock", Qt::RightDockWidgetArea);
  tabifyDockWidget(sliceDock_, overviewDock_);
  sliceDock_->raise();
  stageTimesDock_ = dock(stageTimes_, tr("Stage times"), "stageTimesDock", Qt::RightDockWidgetArea);
  tabifyDockWidget(statisticsDock_, stageTimesDock_);
  tabifyDockWidget(statisticsDock_, motionDock_);
  statisticsDock_->raise();
  framesDock_ = dock(strip_, tr("Frames"), "framesDock", Qt::BottomDockWidgetArea);
  problemsDock_ = dock(problems_, tr("Problems"), "problemsDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(framesDock_, problemsDock_);
  samplesDock_ = dock(samples_, tr("Clicks"), "samplesDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(framesDock_, samplesDock_);
  // Under the image, the width of it: in the right column, tabbed with the statistics,
  // its last rows were cut off and the colour space shrank when it appeared.
  liveDock_ = dock(scrolled(livePanel_), tr("Live"), "liveDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(framesDock_, liveDock_);
  framesDock_->raise();
}

void MainWindow::applyDefaultDockSizes() {
  // Room for the frame first: the statistics at their natural height, a low strip.
  // Only meaningful once the window has its size, hence on the first show.
  resizeDocks({sliceDock_}, {360}, Qt::Horizontal);
  resizeDocks({statisticsDock_}, {statistics_->sizeHint().height() + 30}, Qt::Vertical);
  resizeDocks({framesDock_}, {150}, Qt::Vertical);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (!layoutRestored_ && !defaultDocksApplied_) {
    defaultDocksApplied_ = true;
    QTimer::singleShot(0, this, &MainWindow::applyDefaultDockSizes);
  }
}

void MainWindow::updateTitle() {
  const QString table = document_->tableName(document_->currentTable());
  setWindowTitle(QString("%1%2%3%4 \u2014 Colortable Studio")
                     .arg(document_->displayName(), table.isEmpty() ? QString() : " : " + table,
                          document_->isModified() ? "*" : "",
                          document_->isCdtMode() ? tr(" [CDT]") : QString()));
}

void MainWindow::restoreSettings() {
  QSettings s;
  if (!restoreGeometry(s.value("window/geometry").toByteArray())) {
    // The first start: most of the screen, centred (Qt's default, the layout's hint of
    // about 1000x670, left the colour space a third of its room).
    if (const QScreen* screen = QGuiApplication::primaryScreen()) {
      const QRect room = screen->availableGeometry();
      resize((room.size() * 0.9).expandedTo(minimumSizeHint()).boundedTo(room.size()));
      move(room.topLeft() + QPoint((room.width() - width()) / 2, (room.height() - height()) / 2));
    }
  }
  layoutRestored_ = restoreState(s.value("window/state").toByteArray(), kDockLayoutVersion);
  brush_->restore(s);
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState(kDockLayoutVersion));
  brush_->save(s);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!files_->maybeSave()) {
    event->ignore();
    return;
  }
  saveSettings();
  autosave_->discard();  // closed on purpose: saved, or the work given up
  event->accept();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  if (help_->isVisible()) help_->setGeometry(rect());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    paths << url.toLocalFile();
  files_->openDropped(paths, [this](const QString& path) { conversions_->importFile(path, ""); });
  event->acceptProposedAction();
}

}  // namespace studio
