// The camera frames open in the editor: files and whole folders, raw frames read
// with a format asked once per folder, and the files that could not be read with
// their one-line reasons. The segmenter reads a frame's YCbCr view; the views show
// its RGB conversion.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>

#include "ctab/image_io.h"
#include "ctab/live/captured_frame.h"

namespace studio {

/// How a headerless `.yuyv` / `.yuv` frame is laid out.
struct RawFrameFormat {
  ctab::PixelFormat format = ctab::PixelFormat::YuyvMacroPixel;
  int width = 320, height = 240;
};

struct Frame {
  QString path;             ///< a file's path; for the live frame, its source
  ctab::LoadedImage image;  ///< the bytes and the view the segmenter reads
  QImage rgb;               ///< for display
  QImage thumbnail;
  /// The live source's newest frame: its pixels are the captured frame's (shared,
  /// never copied) and change as the source goes on.
  ctab::FramePtr captured;
  bool live() const { return captured != nullptr; }
  const ctab::ImageView& view() const { return image.view; }
};

struct FrameProblem {
  QString path;
  QString reason;  ///< the core's one line
};

class FrameLibrary : public QObject {
  Q_OBJECT
 public:
  /// Asked once per folder for its raw frames' layout; nullopt skips them.
  using RawFormatProvider =
      std::function<std::optional<RawFrameFormat>(const QString& folder, const QString& sample)>;

  explicit FrameLibrary(QObject* parent = nullptr);

  void setRawFormatProvider(RawFormatProvider provider) { rawFormat_ = std::move(provider); }

  /// Opens files and folders (a folder: its images, sorted by name). Unreadable files
  /// are skipped and listed in problems(). Returns how many frames were added.
  int open(const QStringList& paths);
  void clear();

  /// What is open: the frames, the problems and the current frame.
  struct Contents {
    std::vector<std::unique_ptr<Frame>> frames;
    std::vector<FrameProblem> problems;
    int current = -1;
    QStringList opened;
  };
  /// Moves out what is open (the library is left empty) and back, so that each
  /// table of a document keeps its own frames without reading them again. The raw
  /// layouts asked per folder stay.
  Contents take();
  void restore(Contents contents);
  /// The files and folders opened since the last clear (to open them again later).
  const QStringList& opened() const { return opened_; }

  int count() const { return static_cast<int>(frames_.size()); }
  /// The frames read from files: all but the live one.
  int fileCount() const { return count() - (hasLive_ ? 1 : 0); }
  const Frame& at(int index) const { return *frames_.at(static_cast<std::size_t>(index)); }
  /// -1 when there are no frames.
  int currentIndex() const { return current_; }
  const Frame* current() const { return current_ >= 0 ? &at(current_) : nullptr; }
  /// Every open frame's path, in order (what the core matches clicks' frames against).
  std::vector<std::string> paths() const;
  /// The open frame a calibrate click was made on (by path, else by file name), or -1.
  int indexOfClickFrame(const std::string& clickFrame) const;
  void setCurrentIndex(int index);
  void next() { setCurrentIndex(current_ + 1); }
  void previous() { setCurrentIndex(current_ - 1); }

  const std::vector<FrameProblem>& problems() const { return problems_; }
  /// A problem that is not a file's: a live source that failed, say.
  void addProblem(const QString& source, const QString& reason);

  /// The live frame: first in the set while a source plays, its content replaced in
  /// place by each new frame (liveFrameChanged, not framesChanged). take() and
  /// restore() leave it where it is: it belongs to the window, not to a table.
  void setLiveFrame(ctab::FramePtr frame, const QString& source);
  void removeLiveFrame();
  /// 0 while there is a live frame, else -1.
  int liveIndex() const { return hasLive_ ? 0 : -1; }
  const Frame* liveFrame() const { return hasLive_ ? frames_.front().get() : nullptr; }
  bool liveIsCurrent() const { return hasLive_ && current_ == 0; }

  /// Extensions opened as images and as raw frames, for dialogs and drops.
  static QStringList imageSuffixes();
  static QStringList rawSuffixes();
  static bool isFrameFile(const QString& path);

 signals:
  void framesChanged();
  void currentChanged(int index);
  void problemsChanged();
  /// The live frame's pixels changed (the frame is the same object).
  void liveFrameChanged();
  /// Its thumbnail was renewed (a few times a second, not every frame).
  void liveThumbnailChanged();

 private:
  void openFile(const QString& path, std::vector<QString>& added);
  std::optional<RawFrameFormat> rawFormatFor(const QString& path);
  std::unique_ptr<Frame> detachLive();
  void attachLive(std::unique_ptr<Frame> live);

  std::vector<std::unique_ptr<Frame>> frames_;
  std::vector<FrameProblem> problems_;
  int current_ = -1;
  RawFormatProvider rawFormat_;
  std::vector<std::pair<QString, std::optional<RawFrameFormat>>> folderFormats_;
  QStringList opened_;
  bool hasLive_ = false;
  std::chrono::steady_clock::time_point thumbnailAt_;
};

/// A raw frame layout as the command line and settings spell it: a format name
/// (yuv444, yuyv, yuyv-macro) and WxH.
std::optional<RawFrameFormat> parseRawFrameFormat(const QString& format, const QString& size);
QString rawFormatName(ctab::PixelFormat format);

}  // namespace studio
