// The thumbnail strip of the open frames; a click opens one.
#pragma once

#include <QListWidget>

namespace studio {

class FrameLibrary;

class FrameStrip : public QListWidget {
  Q_OBJECT
 public:
  FrameStrip(FrameLibrary* frames, QWidget* parent = nullptr);

 private:
  void rebuild();
  FrameLibrary* frames_;
};

}  // namespace studio
