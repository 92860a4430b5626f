#include "document/frame_library.h"

#include <algorithm>

#include <QDir>
#include <QFileInfo>

#include "ctab/click_samples.h"

namespace studio {
namespace {

// In the raster engine's own format: a canvas draws it at every repaint, and an
// RGB888 frame would be converted again each time (twice in the split view).
QImage displayImage(const ctab::ImageView& view) {
  const std::vector<std::uint8_t> rgb = ctab::toRgb(view);
  QImage image(view.width, view.height, QImage::Format_RGB32);
  for (int y = 0; y < view.height; ++y) {
    const std::uint8_t* from = &rgb[static_cast<std::size_t>(y) * view.width * 3];
    auto* to = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < view.width; ++x, from += 3)
      to[x] = qRgb(from[0], from[1], from[2]);
  }
  return image;
}

}  // namespace

FrameLibrary::FrameLibrary(QObject* parent) : QObject(parent) {}

QStringList FrameLibrary::imageSuffixes() {
  return {"png", "jpg", "jpeg", "bmp"};
}

QStringList FrameLibrary::rawSuffixes() {
  return {"yuyv", "yuv"};
}

bool FrameLibrary::isFrameFile(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  return imageSuffixes().contains(suffix) || rawSuffixes().contains(suffix);
}

int FrameLibrary::open(const QStringList& paths) {
  std::vector<QString> added;
  const std::size_t problemsBefore = problems_.size();
  for (const QString& path : paths) {
    const QFileInfo info(path);
    if (info.exists()) opened_ << info.absoluteFilePath();
    if (info.isDir()) {
      QStringList names = QDir(path).entryList(QDir::Files, QDir::Name);
      for (const QString& name : names)
        if (isFrameFile(name)) openFile(QDir(path).filePath(name), added);
    } else {
      openFile(path, added);
    }
  }
  if (problems_.size() != problemsBefore) emit problemsChanged();
  if (added.empty()) return 0;
  emit framesChanged();
  if (current_ < 0) setCurrentIndex(count() - static_cast<int>(added.size()));
  return static_cast<int>(added.size());
}

void FrameLibrary::openFile(const QString& path, std::vector<QString>& added) {
  const std::string file = path.toStdString();
  ctab::Result<ctab::LoadedImage> loaded = ctab::Error{};
  if (rawSuffixes().contains(QFileInfo(path).suffix().toLower())) {
    const std::optional<RawFrameFormat> layout = rawFormatFor(path);
    if (!layout) {
      problems_.push_back({path, tr("%1: raw frame skipped, no format given").arg(path)});
      return;
    }
    loaded = ctab::loadRawImage(file, layout->format, layout->width, layout->height);
  } else {
    loaded = ctab::loadImageFile(file);
  }
  if (!loaded) {
    problems_.push_back({path, QString::fromStdString(loaded.error().message)});
    return;
  }
  auto frame = std::make_unique<Frame>();
  frame->path = path;
  frame->image = std::move(loaded.value());
  frame->rgb = displayImage(frame->image.view);
  frame->thumbnail = frame->rgb.scaled(120, 90, Qt::KeepAspectRatio, Qt::SmoothTransformation);
  frames_.push_back(std::move(frame));
  added.push_back(path);
}

std::optional<RawFrameFormat> FrameLibrary::rawFormatFor(const QString& path) {
  const QString folder = QFileInfo(path).absolutePath();
  for (const auto& [known, layout] : folderFormats_)
    if (known == folder) return layout;
  std::optional<RawFrameFormat> layout;
  if (rawFormat_) layout = rawFormat_(folder, path);
  folderFormats_.emplace_back(folder, layout);
  return layout;
}

std::unique_ptr<Frame> FrameLibrary::detachLive() {
  if (!hasLive_) return nullptr;
  std::unique_ptr<Frame> live = std::move(frames_.front());
  frames_.erase(frames_.begin());
  hasLive_ = false;
  return live;
}

void FrameLibrary::attachLive(std::unique_ptr<Frame> live) {
  if (!live) return;
  frames_.insert(frames_.begin(), std::move(live));
  hasLive_ = true;
}

void FrameLibrary::clear() {
  std::unique_ptr<Frame> live = detachLive();  // the window's, not the document's
  frames_.clear();
  problems_.clear();
  folderFormats_.clear();
  opened_.clear();
  attachLive(std::move(live));
  current_ = hasLive_ ? 0 : -1;
  emit framesChanged();
  emit problemsChanged();
  emit currentChanged(current_);
}

FrameLibrary::Contents FrameLibrary::take() {
  const bool liveShown = liveIsCurrent();
  std::unique_ptr<Frame> live = detachLive();
  Contents out{std::move(frames_), std::move(problems_), liveShown ? -1 : current_ - (live ? 1 : 0),
               std::move(opened_)};
  if (out.current < 0 && !out.frames.empty()) out.current = 0;
  frames_.clear();
  problems_.clear();
  opened_.clear();
  attachLive(std::move(live));
  current_ = hasLive_ ? 0 : -1;
  emit framesChanged();
  emit problemsChanged();
  emit currentChanged(current_);
  return out;
}

void FrameLibrary::restore(Contents contents) {
  const bool liveShown = liveIsCurrent();
  std::unique_ptr<Frame> live = detachLive();
  frames_ = std::move(contents.frames);
  problems_ = std::move(contents.problems);
  current_ = frames_.empty() ? -1 : std::clamp(contents.current, 0, count() - 1);
  opened_ = std::move(contents.opened);
  attachLive(std::move(live));
  if (hasLive_) current_ = liveShown || current_ < 0 ? 0 : current_ + 1;
  emit framesChanged();
  emit problemsChanged();
  emit currentChanged(current_);
}

void FrameLibrary::addProblem(const QString& source, const QString& reason) {
  problems_.push_back({source, reason});
  emit problemsChanged();
}

void FrameLibrary::setLiveFrame(ctab::FramePtr captured, const QString& source) {
  if (!captured) return;
  const bool added = !hasLive_;
  if (added) attachLive(std::make_unique<Frame>());
  Frame& live = *frames_.front();
  const bool resized = !live.captured || live.captured->width != captured->width ||
                       live.captured->height != captured->height;
  live.path = source;
  live.captured = std::move(captured);
  live.image.bytes.clear();
  live.image.view = live.captured->view();
  // The display reads the captured bytes in place, no copy per frame; each copy of the
  // image (a canvas keeps one until it is given the next) keeps the captured frame
  // alive, so a frame the history has dropped is never painted from freed memory.
  auto* keeper = new ctab::FramePtr(live.captured);
  // RGB32 is the captured B, G, R, 255 on a little-endian machine, drawn unconverted.
  static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "live frames are B, G, R, 255 in memory");
  live.rgb = QImage(
      static_cast<const uchar*>(live.captured->bgrx.data()), live.captured->width,
      live.captured->height, live.captured->width * 4, QImage::Format_RGB32,
      [](void* info) { delete static_cast<ctab::FramePtr*>(info); }, keeper);
  const auto now = std::chrono::steady_clock::now();
  const bool renewThumbnail =
      added || resized || now - thumbnailAt_ > std::chrono::milliseconds(500);
  if (renewThumbnail) {
    thumbnailAt_ = now;
    live.thumbnail = live.rgb.scaled(120, 90, Qt::KeepAspectRatio, Qt::FastTransformation);
  }
  if (added) {
    if (current_ >= 0) ++current_;  // the same frame stays current, one place on
    emit framesChanged();
    setCurrentIndex(0);  // a source just opened is what the user wants to see
    return;
  }
  emit liveFrameChanged();
  if (renewThumbnail) emit liveThumbnailChanged();
}

void FrameLibrary::removeLiveFrame() {
  if (!hasLive_) return;
  const bool wasCurrent = liveIsCurrent();
  const std::unique_ptr<Frame> gone = detachLive();  // alive until its viewers have moved on
  current_ = frames_.empty() ? -1 : wasCurrent ? 0 : current_ - 1;
  emit framesChanged();
  emit currentChanged(current_);
}

void FrameLibrary::setCurrentIndex(int index) {
  if (frames_.empty()) return;
  index = std::clamp(index, 0, count() - 1);
  if (index == current_) return;
  current_ = index;
  emit currentChanged(index);
}

std::optional<RawFrameFormat> parseRawFrameFormat(const QString& format, const QString& size) {
  RawFrameFormat f;
  if (format == "yuv444")
    f.format = ctab::PixelFormat::Ycbcr444;
  else if (format == "yuyv")
    f.format = ctab::PixelFormat::Yuyv422;
  else if (format == "yuyv-macro")
    f.format = ctab::PixelFormat::YuyvMacroPixel;
  else
    return std::nullopt;
  const QStringList parts = size.toLower().split('x');
  if (parts.size() != 2) return std::nullopt;
  bool okW = false, okH = false;
  f.width = parts[0].toInt(&okW);
  f.height = parts[1].toInt(&okH);
  if (!okW || !okH || f.width < 1 || f.height < 1 || f.width > 65535 || f.height > 65535)
    return std::nullopt;
  return f;
}

QString rawFormatName(ctab::PixelFormat format) {
  switch (format) {
    case ctab::PixelFormat::Ycbcr444:
      return "yuv444";
    case ctab::PixelFormat::Yuyv422:
      return "yuyv";
    case ctab::PixelFormat::YuyvMacroPixel:
      return "yuyv-macro";
  }
  return {};
}

std::vector<std::string> FrameLibrary::paths() const {
  std::vector<std::string> out;
  out.reserve(frames_.size());
  for (const auto& f : frames_)
    out.push_back(f->path.toStdString());
  return out;
}

int FrameLibrary::indexOfClickFrame(const std::string& clickFrame) const {
  const std::vector<std::string> open = paths();
  for (std::size_t i = 0; i < open.size(); ++i)
    if (ctab::clickIsOn(clickFrame, open[i], open)) return static_cast<int>(i);
  return -1;
}

}  // namespace studio
