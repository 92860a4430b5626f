// English plural forms for the editor's "%n cell(s)" messages: without a translation
// Qt shows "(s)" as written ("1 cell(s)"). This translator answers only messages that
// have a count, giving "cell" for one and "cells" otherwise; Qt then puts in the number.
#pragma once

#include <QTranslator>

namespace studio {

class EnglishPlurals : public QTranslator {
 public:
  using QTranslator::QTranslator;
  bool isEmpty() const override { return false; }
  QString translate(const char* context, const char* sourceText, const char* disambiguation,
                    int n) const override;
};

/// Installs one EnglishPlurals in the application (once; later calls do nothing).
void installEnglishPlurals();

}  // namespace studio
