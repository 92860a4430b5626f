// UPennalizers `.raw` (spec section 8): 64^3 raw bytes (our geometry), each a bitmask
// of six classes, so ambiguous sets of them survive as they are.
#include "ctab/formats/foreign_formats.h"

namespace ctab {

const ForeignFormat& upennFormat() {
  static const ForeignFormat format{
      {"upenn",
       "UPennalizers .raw",
       6,
       6,
       6,
       ForeignAxisOrder::YSlowest,
       {{"orange", {"orange"}},
        {"yellow", {"yellow"}},
        {"robot_blue", {"blue", "skyblue"}},
        {"field", {"green"}},
        {"white", {"white"}},
        {"robot_pink", {"pink", "red", "magenta"}}},
       true,
       {0x01, 0x02, 0x04, 0x08, 0x10, 0x20},
       0,
       {},
       0},
      {},  // shares .raw with our own raw tables: chosen with --format upenn
      detail::decodeRawGrid,
      detail::encodeRawGrid};
  return format;
}

}  // namespace ctab
