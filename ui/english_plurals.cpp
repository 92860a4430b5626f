#include "english_plurals.h"

#include <QCoreApplication>

namespace studio {

QString EnglishPlurals::translate(const char*, const char* sourceText, const char*, int n) const {
  if (n < 0 || !sourceText) return {};  // no count: the text as written
  QString text = QString::fromUtf8(sourceText);
  if (!text.contains(QLatin1String("(s)"))) return {};
  text.replace(QLatin1String("(s)"), n == 1 ? QString() : QStringLiteral("s"));
  return text;
}

void installEnglishPlurals() {
  static EnglishPlurals* installed = nullptr;
  if (installed || !QCoreApplication::instance()) return;
  installed = new EnglishPlurals(QCoreApplication::instance());
  QCoreApplication::installTranslator(installed);
}

}  // namespace studio
