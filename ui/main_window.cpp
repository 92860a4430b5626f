#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMimeData>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>

#include "document/autosave.h"
#include "document/editor_document.h"
#include "panels/class_palette.h"
#include "panels/frame_strip.h"
#include "panels/help_overlay.h"
#include "panels/motion_panel.h"
#include "panels/stage_times_panel.h"
#include "panels/statistics_panel.h"
#include "preview/comparison_preview.h"
#include "preview/motion_preview.h"
#include "preview/segmentation_preview.h"
#include "tools/brush_state.h"
#include "tools/image_brush_tool.h"
#include "tools/slice_brush_tool.h"
#include "views/image_canvas.h"
#include "views/slice_canvas.h"
#include "views/slice_overview.h"
#include "views/slice_panel.h"

namespace studio {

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
      problems_(new QListWidget(this)),
      palette_(new ClassPalette(brush_, this)),
      help_(new HelpOverlay(this)),
      hoverLabel_(new QLabel(this)),
      opacity_(new QSlider(Qt::Horizontal, this)),
      minBlobArea_(new QSpinBox(this)) {
  setObjectName("mainWindow");
  setAcceptDrops(true);
  imageArea_->setTool(imageTool_);
  imageArea_->setClasses(&document_->classes());
  statusBar()->addWidget(hoverLabel_, 1);
  hoverLabel_->setObjectName("hoverLabel");
  hoverLabel_->setTextFormat(Qt::PlainText);
  modeLabel_ = new QLabel(tr(" CDT mode "), this);
  modeLabel_->setObjectName("cdtModeLabel");
  modeLabel_->setToolTip(tr("Painting grows and cuts one rectangle per class and Y level"));
  modeLabel_->setStyleSheet("QLabel { background: #2c3e50; color: white; border-radius: 3px; }");
  statusBar()->addPermanentWidget(modeLabel_);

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

  createDocks();
  createActions();
  createMenusAndToolbars();
  createTableTabs();

  connect(opacity_, &QSlider::valueChanged, this,
          [this](int v) { imageArea_->setOverlayOpacity(v / 100.0); });
  connect(minBlobArea_, qOverload<int>(&QSpinBox::valueChanged), imageArea_,
          &ImageViewArea::setMinBlobArea);
  connect(brush_, &BrushState::changed, this, &MainWindow::syncBrushControls);
  connect(document_, &EditorDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(document_, &EditorDocument::pathChanged, this, &MainWindow::updateTitle);
  connect(document_, &EditorDocument::classesChanged, this, &MainWindow::classesChanged);
  connect(document_, &EditorDocument::classesRemapped, this, &MainWindow::followClassEdit);
  connect(document_, &EditorDocument::cdtModeChanged, this, &MainWindow::cdtModeChanged);
  connect(frames_, &FrameLibrary::currentChanged, this, &MainWindow::frameChanged);
  connect(frames_, &FrameLibrary::problemsChanged, this, &MainWindow::refreshProblems);
  connect(imageArea_, &ImageViewArea::hovered, this, &MainWindow::showHover);
  connect(preview_, &SegmentationPreview::updated, this, &MainWindow::refreshHover);
  connect(document_, &EditorDocument::tableChanged, this, &MainWindow::refreshHover);
  connect(slicePanel_, &SlicePanel::hovered, this, &MainWindow::showSliceHover);
  connect(imageTool_, &ImageBrushTool::picked, this, &MainWindow::pickColour);
  connect(imageTool_, &ImageBrushTool::feedbackChanged, imageArea_->primary(),
          qOverload<>(&QWidget::update));
  connect(imageTool_, &ImageBrushTool::reachChanged, this,
          [this] { slicePanel_->canvas()->setReach(imageTool_->reach()); });
  connect(slicePanel_->tool(), &SliceBrushTool::picked, this,
          [this](ctab::ClassBits classes) { brush_->setClasses(classes); });
  frames_->setRawFormatProvider([this](const QString& folder, const QString& sample) {
    return askRawFormat(folder, sample);
  });

  imageArea_->setMotion(motion_);
  connect(overview_, &SliceOverview::levelChosen, this, [this](int level) {
    slicePanel_->setLevel(level);
    sliceDock_->raise();  // open it in the colour-space view
  });
  connect(slicePanel_, &SlicePanel::levelChanged, overview_, &SliceOverview::setCurrentLevel);
  connect(comparison_, &ComparisonPreview::changed, this, [this] {
    imageArea_->primary()->setMarks(comparison_->pixelOverlay(), comparison_->pixelMask());
    slicePanel_->canvas()->setHighlighted(comparison_->active() ? &comparison_->differingCells()
                                                                : nullptr);
    a_.endCompare->setEnabled(comparison_->active());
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
      splitBeforeCorrected_ = a_.viewSplit->isChecked();
      a_.viewSplit->setChecked(true);
    } else if (!corrected && splitBeforeCorrected_) {
      a_.viewSplit->setChecked(*splitBeforeCorrected_);
      splitBeforeCorrected_.reset();
    }
  });

  classesChanged();
  cdtModeChanged(document_->isCdtMode());
  restoreSettings();
  syncBrushControls();
  updateTitle();
  updateUndoActions();
  refreshProblems();
  imageArea_->primary()->setFocus();
}

MainWindow::~MainWindow() = default;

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
  // The motion form is tall and seldom used; scrolled, it does not take the height
  // the colour space needs (the two dock groups share the right column).
  auto* motionScroll = new QScrollArea(this);
  motionScroll->setWidget(motionPanel_);
  motionScroll->setWidgetResizable(true);
  motionScroll->setFrameShape(QFrame::NoFrame);
  motionDock_ = dock(motionScroll, tr("Motion"), "motionDock", Qt::RightDockWidgetArea);
  overviewDock_ = dock(overview_, tr("All levels"), "overviewDock", Qt::RightDockWidgetArea);
  tabifyDockWidget(sliceDock_, overviewDock_);
  sliceDock_->raise();
  stageTimesDock_ = dock(stageTimes_, tr("Stage times"), "stageTimesDock", Qt::RightDockWidgetArea);
  tabifyDockWidget(statisticsDock_, stageTimesDock_);
  tabifyDockWidget(statisticsDock_, motionDock_);
  statisticsDock_->raise();
  framesDock_ = dock(strip_, tr("Frames"), "framesDock", Qt::BottomDockWidgetArea);
  problems_->setObjectName("problemsList");
  problemsDock_ = dock(problems_, tr("Problems"), "problemsDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(framesDock_, problemsDock_);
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

void MainWindow::frameChanged() {
  const Frame* frame = frames_->current();
  if (frame) motion_->lookBeside(frame->path);  // a motion.json beside the frames
  preview_->setFrame(frame);
  slicePanel_->setFrame(frame);
  imageArea_->refresh();
  refreshHover();
}

void MainWindow::refreshHover() {
  // What is under the cursor changed without the cursor moving (an undo, another
  // frame, the preview catching up): the readout follows.
  if (hoveredPixel_) showHover(*hoveredPixel_);
  if (hoveredCell_) showSliceHover(hoveredCell_->level, hoveredCell_->cb, hoveredCell_->cr);
}

void MainWindow::showHover(QPoint pixel) {
  const Frame* frame = frames_->current();
  hoveredPixel_ = pixel.x() < 0 ? std::nullopt : std::optional<QPoint>(pixel);
  if (pixel.x() >= 0) hoveredCell_.reset();
  if (!frame || pixel.x() < 0 || pixel.x() >= frame->view().width ||
      pixel.y() >= frame->view().height) {
    hoverLabel_->clear();
    return;
  }
  std::uint8_t p[3];
  ctab::pixelAt(frame->view(), pixel.x(), pixel.y(), p);
  const ctab::ClassSet& classes = document_->classes();
  const ctab::ClassBits cell = document_->table().classify(p[0], p[1], p[2]);
  QString text = tr("x %1  y %2   Y %3 Cb %4 Cr %5   cell %6")
                     .arg(pixel.x())
                     .arg(pixel.y())
                     .arg(p[0])
                     .arg(p[1])
                     .arg(p[2])
                     .arg(QString::fromStdString(classes.describe(cell)));
  if (!preview_->isStale()) {
    const ctab::PixelExplanation e = preview_->explain(pixel.x(), pixel.y());
    if (e.votedRegion) {
      QStringList votes;
      for (int c = 0; c < ctab::kMaxClasses; ++c)
        if (e.raw & (1u << c))
          votes << QString("%1 %2")
                       .arg(QString::fromStdString(classes.describe(ctab::ClassBits(1u << c))))
                       .arg(e.votes[static_cast<std::size_t>(c)]);
      text += tr("   region of %1 runs, votes: %2 (threshold %3) \u2192 %4")
                  .arg(e.regionRuns)
                  .arg(votes.join(", "))
                  .arg(e.threshold)
                  .arg(e.resolved ? QString::fromStdString(classes.describe(e.resolved))
                                  : tr("deleted"));
    } else {
      text += tr("   \u2192 %1").arg(QString::fromStdString(classes.describe(e.resolved)));
    }
  }
  hoverLabel_->setText(text);
}

void MainWindow::showSliceHover(int level, int cb, int cr) {
  if (cb < 0) {
    hoveredCell_.reset();
    hoverLabel_->clear();
    return;
  }
  hoveredCell_ = HoveredCell{level, cb, cr};
  hoveredPixel_.reset();
  const ctab::ClassBits cell = document_->table().cell(ctab::CellCoord{level, cb, cr});
  hoverLabel_->setText(tr("cell Y %1 Cb %2 Cr %3 (colours Y %4-%5, Cb %6-%7, Cr %8-%9)   %10")
                           .arg(level)
                           .arg(cb)
                           .arg(cr)
                           .arg(level * 4)
                           .arg(level * 4 + 3)
                           .arg(cb * 4)
                           .arg(cb * 4 + 3)
                           .arg(cr * 4)
                           .arg(cr * 4 + 3)
                           .arg(QString::fromStdString(document_->classes().describe(cell))));
}

void MainWindow::pickColour(ctab::Ycbcr colour, ctab::ClassBits classes) {
  if (classes) brush_->setClasses(classes);
  slicePanel_->setLevel(colour.y >> 2);
  statusBar()->showMessage(tr("Picked %1 at Y %2 Cb %3 Cr %4")
                               .arg(QString::fromStdString(document_->classes().describe(classes)))
                               .arg(colour.y)
                               .arg(colour.cb)
                               .arg(colour.cr),
                           4000);
}

void MainWindow::syncBrushControls() {
  imageArea_->setCursorRadius(brush_->imageRadius());
  a_.connectedDab->setChecked(brush_->connectedOnly());
  for (QAction* act : a_.modes->actions())
    if (act->data().toInt() == static_cast<int>(brush_->mode())) act->setChecked(true);
}

void MainWindow::refreshProblems() {
  problems_->clear();
  for (const FrameProblem& p : frames_->problems())
    problems_->addItem(p.reason);
  const bool any = !frames_->problems().empty();
  problemsDock_->setWindowTitle(any ? tr("Problems (%1)").arg(frames_->problems().size())
                                    : tr("Problems"));
  // Shown only with something to say: an empty tab in front hid the frame strip.
  problemsDock_->setVisible(any);
  if (any)
    problemsDock_->raise();
  else
    framesDock_->raise();
}

bool MainWindow::setViewByName(const QString& name) {
  a_.viewSplit->setChecked(name == "split");
  a_.viewBlobs->setChecked(name == "blobs");
  if (name == "original")
    a_.viewOriginal->trigger();
  else if (name == "raw")
    a_.viewRaw->trigger();
  else if (name == "resolved" || name == "blobs" || name == "split")
    a_.viewResolved->trigger();
  else
    return false;
  return true;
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
  layoutRestored_ = restoreState(s.value("window/state").toByteArray());
  brush_->setImageRadius(s.value("brush/imageRadius", brush_->imageRadius()).toInt());
  brush_->setColourRadius(s.value("brush/colourRadius", brush_->colourRadius()).toInt());
  brush_->setConnectedOnly(s.value("brush/connected", brush_->connectedOnly()).toBool());
  brush_->setTolerance(s.value("brush/tolerance", brush_->tolerance()).toInt());
  rebuildRecentMenu();
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  s.setValue("brush/imageRadius", brush_->imageRadius());
  s.setValue("brush/colourRadius", brush_->colourRadius());
  s.setValue("brush/connected", brush_->connectedOnly());
  s.setValue("brush/tolerance", brush_->tolerance());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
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
  QStringList frames;
  for (const QUrl& url : event->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    const auto format = ctab::formatFromPath(path.toStdString());
    if (format == ctab::TableFormat::Ctab) {
      if (maybeSave()) openTable(path);
    } else if (!QFileInfo(path).isDir() && format) {
      importTableFile(path, "");
    } else {
      frames << path;
    }
  }
  if (!frames.isEmpty()) openFrames(frames);
  event->acceptProposedAction();
}

}  // namespace studio
