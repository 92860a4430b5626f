// Asks once per folder how its headerless frames are laid out, with a guess from the
// file size (a 307,200-byte file is a Nao's 320x240 macro-pixel frame).
#pragma once

#include <QDialog>
#include <optional>

#include "document/frame_library.h"

class QComboBox;
class QSpinBox;

namespace studio {

class RawFormatDialog : public QDialog {
  Q_OBJECT
 public:
  RawFormatDialog(const QString& folder, const RawFrameFormat& guess, QWidget* parent = nullptr);
  RawFrameFormat format() const;

 private:
  QComboBox* format_;
  QSpinBox* width_;
  QSpinBox* height_;
};

/// A likely layout for a raw frame of this many bytes.
RawFrameFormat guessRawFormat(qint64 bytes);

}  // namespace studio
