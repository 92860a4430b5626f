// A share of a whole as people read it: one decimal, and never rounded to all or
// nothing when it is neither ("< 0.1 %" for 28 pixels of 76,800, "> 99.9 %" for all
// but those).
#pragma once

#include <QString>

namespace studio {

/// @param share 0..1
inline QString shareText(double share) {
  if (share <= 0) return QStringLiteral("0 %");
  if (share >= 1) return QStringLiteral("100 %");
  if (share < 0.0005) return QStringLiteral("< 0.1 %");
  if (share > 0.9995) return QStringLiteral("> 99.9 %");
  return QString::number(100.0 * share, 'f', 1) + QStringLiteral(" %");
}

}  // namespace studio
