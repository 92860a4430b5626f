#include "panels/class_palette.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QToolButton>

#include "panels/class_button.h"
#include "render/class_overlay.h"
#include "tools/brush_state.h"

namespace studio {

ClassPalette::ClassPalette(BrushState* brush, QWidget* parent)
    : QWidget(parent), brush_(brush), buttonsLayout_(new QHBoxLayout), current_(new QLabel(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  buttonsLayout_->setSpacing(2);
  layout->addLayout(buttonsLayout_);
  current_->setObjectName("paletteCurrent");
  current_->setMinimumWidth(160);
  layout->addWidget(current_);
  connect(brush_, &BrushState::changed, this, &ClassPalette::sync);
}

void ClassPalette::setClasses(const ctab::ClassSet& classes) {
  classes_ = classes;
  for (QToolButton* b : buttons_)
    delete b;
  buttons_.clear();
  for (int bit = 0; bit < classes.size(); ++bit) {
    auto* button = new ClassButton(this);
    button->setObjectName(QString("classButton%1").arg(bit + 1));
    button->setCheckable(true);
    button->setIcon(QPixmap::fromImage(classSwatch(ctab::ClassBits(1u << bit), classes, 16)));
    connect(button, &QToolButton::clicked, this, [this, bit] {
      choose(bit, QApplication::keyboardModifiers() & Qt::ControlModifier);
    });
    buttonsLayout_->addWidget(button);
    buttons_.push_back(button);
  }
  labelButtons();
  // Keep the brush's classes within the set (a removed class cannot be painted).
  const ctab::ClassBits valid = static_cast<ctab::ClassBits>(brush_->classes() & classes.validBits());
  brush_->setClasses(valid ? valid : ctab::ClassBits{1});
  sync();
}

void ClassPalette::setTeachQualities(const std::vector<ctab::TeachQuality>& qualities) {
  qualities_ = qualities;
  labelButtons();
}

void ClassPalette::labelButtons() {
  for (int bit = 0; bit < static_cast<int>(buttons_.size()) && bit < classes_.size(); ++bit) {
    const QString name = QString::fromStdString(classes_.at(bit).name);
    QString text = QString("%1 %2").arg(bit + 1).arg(name);
    QString tip = tr("Paint %1 (%2). Ctrl+click adds it to an ambiguous set, e.g. red|orange.")
                      .arg(name)
                      .arg(bit + 1);
    for (const ctab::TeachQuality& q : qualities_) {
      if (q.classBit != bit) continue;
      // Pixy's teach quality: how much of what was clicked as this class is it alone.
      text += QString("  %1%").arg(q.quality);
      tip += "\n" + tr("Teach quality %1: %2 of its %3 clicked pixels are in cells of %4 alone")
                        .arg(q.quality)
                        .arg(QString::number(q.quality) + "%")
                        .arg(q.samples)
                        .arg(name);
      if (q.collidesWith >= 0 && q.collidesWith < classes_.size())
        tip += tr("; the rest share cells with %1: click more of both, or where they differ")
                   .arg(QString::fromStdString(classes_.at(q.collidesWith).name));
    }
    buttons_[static_cast<std::size_t>(bit)]->setText(text);
    buttons_[static_cast<std::size_t>(bit)]->setToolTip(tip);
  }
}

void ClassPalette::choose(int bit, bool addToSet) {
  if (bit < 0 || bit >= classes_.size()) return;
  const auto b = static_cast<ctab::ClassBits>(1u << bit);
  if (addToSet) {
    const auto toggled = static_cast<ctab::ClassBits>(brush_->classes() ^ b);
    brush_->setClasses(toggled ? toggled : b);
  } else {
    brush_->setClasses(b);
  }
  sync();
}

QToolButton* ClassPalette::button(int bit) const {
  return bit >= 0 && bit < static_cast<int>(buttons_.size()) ? buttons_[static_cast<std::size_t>(bit)]
                                                            : nullptr;
}

void ClassPalette::sync() {
  const ctab::ClassBits set = brush_->classes();
  for (int bit = 0; bit < static_cast<int>(buttons_.size()); ++bit)
    buttons_[static_cast<std::size_t>(bit)]->setChecked(set & (1u << bit));
  current_->setText(tr("Painting: <b>%1</b>").arg(QString::fromStdString(classes_.describe(set))));
}

}  // namespace studio
