// File > Open Source: one line for what to play (a URL, a camera, a video file or a
// folder to watch), with the recent ones, the cameras this machine has and browse
// buttons, so that a robot's stream is two keystrokes away the second time.
#pragma once

#include <QDialog>

class QCheckBox;
class QComboBox;
class QLabel;

namespace studio {

class OpenSourceDialog : public QDialog {
  Q_OBJECT
 public:
  OpenSourceDialog(const QString& current, bool loop, QWidget* parent = nullptr);

  QString source() const;
  bool loop() const;

  /// The camera devices present (/dev/video*), sorted.
  static QStringList cameraDevices();

 private:
  void describe();

  QComboBox* source_;
  QCheckBox* loop_;
  QLabel* kind_;
};

}  // namespace studio
