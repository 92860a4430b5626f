// NaoTH / Berlin United ColorTable64 (spec section 7): 64^3 raw bytes (our geometry),
// values of ColorClasses::Color; 11 is yellowOrange, the pair yellow|orange. Shares
// the .c64 extension with B-Human's run-length files, which are never 262,144 bytes.
#include "ctab/formats/foreign_formats.h"

namespace ctab {

const ForeignFormat& naothFormat() {
  static const ForeignFormat format{{"naoth",
                                     "NaoTH colortable.c64",
                                     6,
                                     6,
                                     6,
                                     ForeignAxisOrder::YSlowest,
                                     {{"orange", {"orange"}},
                                      {"yellow", {"yellow"}},
                                      {"skyblue", {"skyblue"}},
                                      {"white", {"white"}},
                                      {"red", {"red"}},
                                      {"blue", {"blue"}},
                                      {"green", {"green"}},
                                      {"black", {"black"}},
                                      {"pink", {"pink"}},
                                      {"gray", {"gray"}}},
                                     false,
                                     {},
                                     0,
                                     {{1, {0}},
                                      {2, {1}},
                                      {3, {2}},
                                      {4, {3}},
                                      {5, {4}},
                                      {6, {5}},
                                      {7, {6}},
                                      {8, {7}},
                                      {9, {8}},
                                      {10, {9}},
                                      {11, {1, 0}}},
                                     0},
                                    {"c64"},
                                    detail::decodeRawGrid,
                                    detail::encodeRawGrid};
  return format;
}

}  // namespace ctab
