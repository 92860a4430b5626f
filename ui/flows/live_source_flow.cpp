#include "flows/live_source_flow.h"

#include <algorithm>
#include <mutex>
#include <thread>

#include <QAction>
#include <QCryptographicHash>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QSettings>

#include "actions/editor_actions.h"
#include "ctab/live/frame_recorder.h"
#include "ctab/live/live_capture.h"
#include "ctab/live/source_spec.h"
#include "dialogs/keep_folder_dialog.h"
#include "dialogs/open_source_dialog.h"
#include "document/editor_document.h"
#include "document/frame_library.h"
#include "flows/notifier.h"
#include "flows/thread_wake.h"
#include "flows/watched_folder.h"
#include "preview/segmentation_preview.h"

namespace studio {

// Opening a stream or a camera can take seconds (a host that does not answer): it runs
// on a thread of its own that owns the job with the window, so that either may go
// first; the window polls for the outcome.
struct LiveSourceFlow::OpenJob {
  std::mutex mutex;
  bool done = false;
  std::optional<ctab::Result<std::unique_ptr<ctab::FrameReader>>> result;
};

namespace {
constexpr int kRecentSources = 10;
QString q(const std::string& s) {
  return QString::fromStdString(s);
}
}  // namespace

LiveSourceFlow::LiveSourceFlow(EditorDocument* document, FrameLibrary* frames,
                               SegmentationPreview* preview, Notifier* notifier, QObject* parent)
    : QObject(parent), document_(document), frames_(frames), preview_(preview), notifier_(notifier) {
  historyFrames_ = std::clamp(QSettings().value("live/historyFrames", kDefaultHistoryFrames).toInt(),
                              0, 100000);
  openPoll_.setInterval(20);
  connect(&openPoll_, &QTimer::timeout, this, &LiveSourceFlow::finishOpen);
  statsTimer_.setInterval(500);
  connect(&statsTimer_, &QTimer::timeout, this, [this] {
    pump();  // also a fallback should a segmentation have ended without a signal
    emit statsChanged();
  });
  connect(preview_, &SegmentationPreview::updated, this, &LiveSourceFlow::onPreviewUpdated);
  connect(&wake_, &ThreadWake::woken, this, &LiveSourceFlow::onWoken);
}

void LiveSourceFlow::onWoken() {
  std::optional<Mailbox::Stopped> stopped;
  {
    std::lock_guard<std::mutex> lock(mailbox_->mutex);
    stopped.swap(mailbox_->stopped);
  }
  pump();
  if (stopped && stopped->generation == generation_)
    onStopped(QString::fromStdString(stopped->why), stopped->failed);
}

LiveSourceFlow::~LiveSourceFlow() {
  // The thread first: no listener call comes after stop(). The frame set may already be
  // gone (the window's parts go in order), so nothing here touches it.
  if (capture_) capture_->stop();
  if (recorder_) recorder_->finish();
}

void LiveSourceFlow::bindActions(EditorActions& a) {
  actions_ = &a;
  connect(a.openSource, &QAction::triggered, this, &LiveSourceFlow::openDialog);
  connect(a.reconnectSource, &QAction::triggered, this, &LiveSourceFlow::reconnect);
  connect(a.stopSource, &QAction::triggered, this, &LiveSourceFlow::stop);
  connect(a.loopVideo, &QAction::toggled, this, &LiveSourceFlow::setLooping);
  connect(a.freezeLive, &QAction::triggered, this, [this](bool on) { setFrozen(on); });
  connect(a.stepBack, &QAction::triggered, this, [this] { step(-1); });
  connect(a.stepForward, &QAction::triggered, this, [this] { step(+1); });
  connect(a.keepFrame, &QAction::triggered, this, &LiveSourceFlow::keepFrame);
  connect(a.recordLive, &QAction::triggered, this, [this](bool on) { setRecording(on); });
  connect(a.chooseKeepFolder, &QAction::triggered, this, &LiveSourceFlow::chooseKeepFolder);
  setState(state_);  // the actions' enabled states
}

// ---- opening and closing

void LiveSourceFlow::openDialog() {
  OpenSourceDialog dialog(text_, loop_, notifier_->window());
  if (dialog.exec() != QDialog::Accepted || dialog.source().isEmpty()) return;
  setLooping(dialog.loop());
  open(dialog.source());
}

void LiveSourceFlow::open(const QString& text) {
  closeSource();
  text_ = text.trimmed();
  why_.clear();
  failed_ = false;
  ctab::SourceSpec spec = ctab::classifySource(text_.toStdString());
  spec.loop = loop_;
  kind_ = spec.kind;
  rememberRecent(text_);
  if (spec.kind == ctab::SourceKind::Folder) {
    folder_ = std::make_unique<WatchedFolder>(text_, frames_);
    connect(folder_.get(), &WatchedFolder::failed, this, [this](const QString& why) { fail(why); });
    connect(folder_.get(), &WatchedFolder::framesArrived, this, [this](int count) {
      notifier_->say(tr("%n frame(s) arrived in %1", "", count).arg(text_));
      emit statsChanged();
    });
    setState(State::Playing);
    notifier_->say(tr("Watching %1: frames join the set as they arrive").arg(text_), 6000);
    return;
  }
  beginOpen(spec);
}

void LiveSourceFlow::beginOpen(const ctab::SourceSpec& spec) {
  auto job = std::make_shared<OpenJob>();
  opening_ = job;
  std::thread([job, spec] {
    auto result = ctab::openVideoSource(spec);
    std::lock_guard<std::mutex> lock(job->mutex);
    job->result.emplace(std::move(result));
    job->done = true;
  }).detach();
  setState(State::Opening);
  notifier_->say(tr("Opening %1...").arg(text_), 10000);
  openPoll_.start();
}

void LiveSourceFlow::finishOpen() {
  if (!opening_) return openPoll_.stop();
  std::unique_lock<std::mutex> lock(opening_->mutex);
  if (!opening_->done) return;
  auto result = std::move(*opening_->result);
  lock.unlock();
  opening_.reset();
  openPoll_.stop();
  if (!result) return fail(q(result.error().message));

  // The capture thread only wakes the window (ThreadWake); what it says travels under
  // a mutex, tagged with its capture, so that a call from a source closed since is
  // dropped, not taken for the new one's.
  ctab::LiveCapture::Listener listener;
  const std::uint64_t generation = ++generation_;
  const ThreadWake* wake = &wake_;
  const std::shared_ptr<Mailbox> mailbox = mailbox_;
  listener.frameWaiting = [wake] { wake->wake(); };
  listener.stopped = [wake, mailbox, generation](const std::string& why, bool failed) {
    {
      std::lock_guard<std::mutex> lock(mailbox->mutex);
      mailbox->stopped = Mailbox::Stopped{generation, why, failed};
    }
    wake->wake();
  };
  capture_ = std::make_unique<ctab::LiveCapture>(std::move(result.value()), std::move(listener),
                                                 static_cast<std::size_t>(historyFrames_));
  capture_->setLooping(loop_);
  capture_->start();
  setState(State::Playing);
  statsTimer_.start();
  const ctab::SourceInfo& info = capture_->info();
  QString said = tr("Playing %1").arg(description());
  if (info.lossy)
    said += tr(" \u2014 lossy (%1): check the table on raw frames").arg(q(ctab::codecName(info.codec)));
  notifier_->say(said, 8000);
}

void LiveSourceFlow::onStopped(const QString& why, bool failed) {
  if (!capture_ || state_ != State::Playing) return;
  capture_->stop();  // the thread has ended; the history stays for stepping
  if (recorder_) setRecording(false);
  why_ = why;
  failed_ = failed;
  statsTimer_.stop();
  if (failed) frames_->addProblem(text_, why);
  notifier_->say(failed ? why + tr(" \u2014 Reconnect (Ctrl+Shift+R) opens it again") : why, 15000);
  setState(State::Stopped);
}

void LiveSourceFlow::fail(const QString& why) {
  // The last frame stays on screen; the reason in the status bar and the problems.
  if (capture_) capture_->stop();
  // fail() is also the watched folder's own failed() slot: it goes once its signal
  // has returned, not from inside it.
  if (folder_) folder_.release()->deleteLater();
  why_ = why;
  failed_ = true;
  statsTimer_.stop();
  frames_->addProblem(text_, why);
  notifier_->say(why + tr(" \u2014 Reconnect (Ctrl+Shift+R) tries again"), 15000);
  setState(State::Stopped);
}

void LiveSourceFlow::reconnect() {
  if (!text_.isEmpty()) open(text_);
}

void LiveSourceFlow::closeSource() {
  if (recorder_) setRecording(false);
  frozen_ = false;
  history_.clear();
  position_ = -1;
  opening_.reset();
  openPoll_.stop();
  statsTimer_.stop();
  if (capture_) capture_->stop();
  capture_.reset();
  ++generation_;  // calls still queued from it are dropped
  folder_.reset();
  displayMeter_.reset();
  lastDisplayed_ = ~std::uint64_t{0};
}

void LiveSourceFlow::stop() {
  if (state_ == State::Idle) return;
  closeSource();
  shown_.reset();
  why_.clear();
  frames_->removeLiveFrame();
  notifier_->say(tr("Closed %1").arg(text_));
  setState(State::Idle);
}

void LiveSourceFlow::setLooping(bool loop) {
  loop_ = loop;
  if (capture_) capture_->setLooping(loop);
  if (actions_ && actions_->loopVideo->isChecked() != loop) actions_->loopVideo->setChecked(loop);
}

// ---- frames to the screen

void LiveSourceFlow::pump() {
  if (!capture_ || frozen_) return;
  // The frame before is still being segmented: the newest waits in the capture's
  // slot (replaced by any newer one) until the preview is done.
  if (frames_->liveIsCurrent() && preview_->isStale()) return;
  if (std::optional<ctab::FramePtr> frame = capture_->takeNewest()) show(std::move(*frame));
}

void LiveSourceFlow::show(ctab::FramePtr frame) {
  const bool first = !shown_;
  shown_ = std::move(frame);
  frames_->setLiveFrame(shown_, description());
  if (first) setState(state_);  // freeze and keep need a frame
  emit frameShown();
}

void LiveSourceFlow::onPreviewUpdated() {
  const Frame* live = frames_->liveFrame();
  if (shown_ && live && preview_->frame() == live && live->captured == shown_ &&
      shown_->sequence != lastDisplayed_) {
    lastDisplayed_ = shown_->sequence;
    displayMeter_.tick();
  }
  pump();
}

// ---- freeze, step, keep, record

void LiveSourceFlow::setFrozen(bool frozen) {
  if (!capture_ || !shown_) frozen = false;
  if (frozen == frozen_) {
    if (actions_) actions_->freezeLive->setChecked(frozen_);
    return;
  }
  frozen_ = frozen;
  capture_->setPaused(frozen);  // a file waits; a stream goes on into the history
  if (frozen) {
    history_ = capture_->history().snapshot();
    position_ = static_cast<int>(history_.size()) - 1;
    for (int i = 0; i < static_cast<int>(history_.size()); ++i)
      if (history_[static_cast<std::size_t>(i)]->sequence == shown_->sequence) position_ = i;
    if (history_.empty()) {  // a history of 0 frames: the shown one alone
      history_.push_back(shown_);
      position_ = 0;
    }
    notifier_->say(tr("Frozen: paint on the frame; Left / Right step through the last %n frame(s)",
                      "", historyLength()),
                   6000);
  } else {
    history_.clear();
    position_ = -1;
    notifier_->say(tr("Live again"));
    pump();
  }
  setState(state_);
}

void LiveSourceFlow::step(int delta) {
  if (!frozen_ || history_.empty()) return;
  const int next = std::clamp(position_ + delta, 0, historyLength() - 1);
  if (next == position_) return;
  position_ = next;
  show(history_[static_cast<std::size_t>(position_)]);
  emit statsChanged();
}

bool LiveSourceFlow::keepFrame() {
  if (!shown_) {
    notifier_->say(tr("No live frame to keep: open a source first (Ctrl+L)"));
    return false;
  }
  if (keepFolder().isEmpty() && !chooseKeepFolder()) return false;
  const std::string folder = keepFolder().toStdString();
  QDir().mkpath(keepFolder());
  const std::string path =
      ctab::numberedFramePath(folder, "kept", ctab::nextFrameNumber(folder, "kept"));
  const ctab::Status written = ctab::writeCapturedFrame(path, *shown_);
  if (!written) {
    frames_->addProblem(q(path), q(written.error().message));
    notifier_->say(q(written.error().message), 10000);
    return false;
  }
  const ctab::FramePtr kept = shown_;
  frames_->open({q(path)});
  notifier_->say(tr("Kept frame %1 as %2").arg(kept->sequence).arg(q(path)), 6000);
  return true;
}

bool LiveSourceFlow::setRecording(bool on) {
  if (on == recording()) return true;
  if (on) {
    if (!capture_ || state_ != State::Playing ||
        (keepFolder().isEmpty() && !chooseKeepFolder())) {
      if (actions_) actions_->recordLive->setChecked(false);
      return false;
    }
    recorder_ = std::make_shared<ctab::FrameRecorder>(keepFolder().toStdString(), "live");
    capture_->setRecorder(recorder_);
    notifier_->say(tr("Recording every frame to %1").arg(keepFolder()), 6000);
  } else {
    if (capture_) capture_->setRecorder(nullptr);
    const ctab::FrameRecorder::Report report = recorder_->finish();
    recorder_.reset();
    QString said = tr("Recorded %n frame(s) to %1", "", static_cast<int>(report.written))
                       .arg(keepFolder());
    if (report.dropped)
      said += tr("; %n dropped (the disk was slower than the source)", "",
                 static_cast<int>(report.dropped));
    if (!report.firstError.empty()) {
      said += "; " + q(report.firstError);
      frames_->addProblem(keepFolder(), q(report.firstError));
    }
    notifier_->say(said, 10000);
  }
  if (actions_) actions_->recordLive->setChecked(recording());
  emit statsChanged();
  return true;
}

void LiveSourceFlow::setHistoryFrames(int frames) {
  historyFrames_ = std::max(0, frames);
  QSettings().setValue("live/historyFrames", historyFrames_);
  if (capture_) capture_->history().setCapacity(static_cast<std::size_t>(historyFrames_));
  emit statsChanged();
}

QString LiveSourceFlow::keepFolderKey() const {
  // Per document (hashed: a path's slashes would make settings groups); untitled
  // documents share one.
  const QByteArray hash =
      QCryptographicHash::hash(document_->path().toUtf8(), QCryptographicHash::Sha1);
  return "live/keepFolder/" + QString::fromLatin1(hash.toHex().left(16));
}

void LiveSourceFlow::setKeepFolder(const QString& folder) {
  QSettings().setValue(keepFolderKey(), folder);
  emit statsChanged();
}

QString LiveSourceFlow::keepFolder() const {
  return QSettings().value(keepFolderKey()).toString();
}

bool LiveSourceFlow::chooseKeepFolder() {
  QString start = keepFolder();
  if (start.isEmpty())
    start = document_->path().isEmpty() ? QDir::homePath() : QFileInfo(document_->path()).absolutePath();
  KeepFolderDialog dialog(notifier_->window(), start);
  if (dialog.exec() != QDialog::Accepted || dialog.folder().isEmpty()) return false;
  const QString folder = dialog.folder();
  setKeepFolder(folder);
  notifier_->say(tr("Kept and recorded frames go to %1").arg(folder), 6000);
  return true;
}

// ---- what the panels show

void LiveSourceFlow::setState(State state) {
  state_ = state;
  if (actions_) {
    const bool video = capture_ != nullptr && shown_ != nullptr;
    actions_->reconnectSource->setEnabled(!text_.isEmpty());
    actions_->stopSource->setEnabled(state_ != State::Idle);
    actions_->freezeLive->setEnabled(video);
    actions_->freezeLive->setChecked(frozen_);
    // The arrows are the history's only while frozen; otherwise they stay the widgets'.
    actions_->stepBack->setEnabled(frozen_);
    actions_->stepForward->setEnabled(frozen_);
    actions_->keepFrame->setEnabled(shown_ != nullptr);
    actions_->recordLive->setEnabled(capture_ != nullptr && state_ == State::Playing);
    actions_->recordLive->setChecked(recording());
  }
  emit stateChanged();
}

void LiveSourceFlow::rememberRecent(const QString& text) {
  QSettings settings;
  QStringList recent = settings.value("live/recentSources").toStringList();
  recent.removeAll(text);
  recent.prepend(text);
  while (recent.size() > kRecentSources)
    recent.removeLast();
  settings.setValue("live/recentSources", recent);
}

QString LiveSourceFlow::description() const {
  if (kind_ == ctab::SourceKind::Folder) return tr("watched folder %1").arg(text_);
  if (!capture_) return text_;
  const ctab::SourceInfo& info = capture_->info();
  QString text = tr("%1 %2x%3").arg(q(info.description)).arg(info.width).arg(info.height);
  // A file's own rate is what it plays at; a stream's or camera's stated rate is often a
  // container's default (25), so only the measured one is said (Capture: X fps).
  if (info.paced && info.fps > 0)
    text += tr(" at %1 fps").arg(info.fps, 0, 'f', info.fps == int(info.fps) ? 0 : 1);
  return text;
}

const ctab::SourceInfo* LiveSourceFlow::info() const {
  return capture_ ? &capture_->info() : nullptr;
}

bool LiveSourceFlow::lossy() const {
  return capture_ && capture_->info().lossy;
}

double LiveSourceFlow::captureRate() const {
  return capture_ && state_ == State::Playing ? capture_->captureRate() : 0.0;
}

double LiveSourceFlow::displayRate() const {
  return state_ == State::Playing && !frozen_ ? displayMeter_.rate() : 0.0;
}

std::uint64_t LiveSourceFlow::captured() const {
  return capture_ ? capture_->captured() : 0;
}

std::uint64_t LiveSourceFlow::dropped() const {
  return capture_ ? capture_->dropped() : 0;
}

int LiveSourceFlow::historySize() const {
  return capture_ ? static_cast<int>(capture_->history().size()) : 0;
}

std::size_t LiveSourceFlow::historyBytes() const {
  return capture_ ? capture_->history().bytes() : 0;
}

}  // namespace studio
