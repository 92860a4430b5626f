// NUbots 2009-2013 `.lut` (spec section 3): 128^3 raw bytes, Y slowest, values of
// Vision::Colour; 5 and 7 are the pairs pink|orange and yellow|orange.
#include "ctab/formats/foreign_formats.h"

namespace ctab {

const ForeignFormat& nubotsLutFormat() {
  static const ForeignFormat format{{"nubots-lut",
                                     "NUbots .lut",
                                     7,
                                     7,
                                     7,
                                     ForeignAxisOrder::YSlowest,
                                     {{"white", {"white"}},
                                      {"green", {"green"}},
                                      {"shadow_object", {"shadow_object"}},
                                      {"pink", {"pink", "red", "magenta"}},
                                      {"orange", {"orange"}},
                                      {"yellow", {"yellow"}},
                                      {"blue", {"blue", "skyblue"}},
                                      {"shadow_blue", {"shadow_blue"}}},
                                     false,
                                     {},
                                     0,
                                     {{1, {0}},
                                      {2, {1}},
                                      {3, {2}},
                                      {4, {3}},
                                      {5, {3, 4}},
                                      {6, {4}},
                                      {7, {5, 4}},
                                      {8, {5}},
                                      {9, {6}},
                                      {10, {7}}},
                                     0},
                                    {"lut"},
                                    detail::decodeRawGrid,
                                    detail::encodeRawGrid};
  return format;
}

}  // namespace ctab
