// UT Austin Villa `.col` (spec section 6): 128^3 raw bytes, Y slowest, one class
// per cell (their 2018 Colors enum).
#include "ctab/formats/foreign_formats.h"

namespace ctab {

const ForeignFormat& villaFormat() {
  static const ForeignFormat format{
      {"villa",
       "UT Austin Villa .col",
       7,
       7,
       7,
       ForeignAxisOrder::YSlowest,
       {{"FIELD_GREEN", {"green"}},
        {"WHITE", {"white"}},
        {"ORANGE", {"orange"}},
        {"PINK", {"pink", "red", "magenta"}},
        {"BLUE", {"blue", "skyblue"}},
        {"YELLOW", {"yellow"}},
        {"ROBOT_WHITE", {"robot_white"}}},
       false,
       {},
       0,
       {{1, {0}}, {2, {1}}, {3, {2}}, {4, {3}}, {5, {4}}, {6, {5}}, {7, {6}}},
       0},
      {"col"},
      detail::decodeRawGrid,
      detail::encodeRawGrid};
  return format;
}

}  // namespace ctab
