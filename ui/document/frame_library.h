// The camera frames open in the editor: files and whole folders, raw frames read
// with a format asked once per folder, and the files that could not be read with
// their one-line reasons. The segmenter reads a frame's YCbCr view; the views show
// its RGB conversion.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <QImage>
#include <QObject>
#include <QString>
#include <QStringList>

#include "ctab/image_io.h"

namespace studio {

/// How a headerless `.yuyv` / `.yuv` frame is laid out.
struct RawFrameFormat {
  ctab::PixelFormat format = ctab::PixelFormat::YuyvMacroPixel;
  int width = 320, height = 240;
};

struct Frame {
  QString path;
  ctab::LoadedImage image;  ///< the bytes and the view the segmenter reads
  QImage rgb;               ///< for display
  QImage thumbnail;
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
  const Frame& at(int index) const { return *frames_.at(static_cast<std::size_t>(index)); }
  /// -1 when there are no frames.
  int currentIndex() const { return current_; }
  const Frame* current() const { return current_ >= 0 ? &at(current_) : nullptr; }
  void setCurrentIndex(int index);
  void next() { setCurrentIndex(current_ + 1); }
  void previous() { setCurrentIndex(current_ - 1); }

  const std::vector<FrameProblem>& problems() const { return problems_; }

  /// Extensions opened as images and as raw frames, for dialogs and drops.
  static QStringList imageSuffixes();
  static QStringList rawSuffixes();
  static bool isFrameFile(const QString& path);

 signals:
  void framesChanged();
  void currentChanged(int index);
  void problemsChanged();

 private:
  void openFile(const QString& path, std::vector<QString>& added);
  std::optional<RawFrameFormat> rawFormatFor(const QString& path);

  std::vector<std::unique_ptr<Frame>> frames_;
  std::vector<FrameProblem> problems_;
  int current_ = -1;
  RawFormatProvider rawFormat_;
  std::vector<std::pair<QString, std::optional<RawFrameFormat>>> folderFormats_;
  QStringList opened_;
};

/// A raw frame layout as the command line and settings spell it: a format name
/// (yuv444, yuyv, yuyv-macro) and WxH.
std::optional<RawFrameFormat> parseRawFrameFormat(const QString& format, const QString& size);
QString rawFormatName(ctab::PixelFormat format);

}  // namespace studio
