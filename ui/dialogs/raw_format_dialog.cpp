#include "dialogs/raw_format_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace studio {

RawFrameFormat guessRawFormat(qint64 bytes) {
  struct Known {
    qint64 bytes;
    RawFrameFormat format;
  };
  const Known known[] = {
      {320 * 240 * 4, {ctab::PixelFormat::YuyvMacroPixel, 320, 240}},  // Nao, B-Human's view
      {640 * 480 * 2, {ctab::PixelFormat::Yuyv422, 640, 480}},
      {640 * 480 * 3, {ctab::PixelFormat::Ycbcr444, 640, 480}},
      {320 * 240 * 2, {ctab::PixelFormat::Yuyv422, 320, 240}},
      {208 * 160 * 3, {ctab::PixelFormat::Ycbcr444, 208, 160}},  // AIBO ERS-7
  };
  for (const Known& k : known)
    if (k.bytes == bytes) return k.format;
  return {};
}

RawFormatDialog::RawFormatDialog(const QString& folder, const RawFrameFormat& guess,
                                 QWidget* parent)
    : QDialog(parent), format_(new QComboBox(this)), width_(new QSpinBox(this)), height_(new QSpinBox(this)) {
  setWindowTitle(tr("Raw frame format"));
  auto* form = new QFormLayout(this);
  auto* text = new QLabel(tr("How are the raw frames in\n%1\nlaid out? (asked once per folder)").arg(folder), this);
  form->addRow(text);
  format_->addItem(tr("YCbCr 4:4:4 (yuv444)"), "yuv444");
  format_->addItem(tr("YUYV 4:2:2 (yuyv)"), "yuyv");
  format_->addItem(tr("YUYV macro-pixels, one pixel each (yuyv-macro)"), "yuyv-macro");
  format_->setCurrentIndex(format_->findData(rawFormatName(guess.format)));
  width_->setRange(1, 65535);
  height_->setRange(1, 65535);
  width_->setValue(guess.width);
  height_->setValue(guess.height);
  form->addRow(tr("Format"), format_);
  form->addRow(tr("Width"), width_);
  form->addRow(tr("Height"), height_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

RawFrameFormat RawFormatDialog::format() const {
  return parseRawFrameFormat(format_->currentData().toString(),
                             QString("%1x%2").arg(width_->value()).arg(height_->value()))
      .value_or(RawFrameFormat{});
}

}  // namespace studio
