// Northern Bites `.mtb` (spec section 9): 128^3 raw bytes in [Cr][Cb][Y] order, each a
// bitmask of seven classes; 0x80 is their tool's drawing state, not a class.
#include "ctab/formats/foreign_formats.h"

namespace ctab {

const ForeignFormat& nbitesFormat() {
  static const ForeignFormat format{{"nbites",
                                     "Northern Bites .mtb",
                                     7,
                                     7,
                                     7,
                                     ForeignAxisOrder::CrSlowest,
                                     {{"white", {"white"}},
                                      {"green", {"green"}},
                                      {"blue", {"blue", "skyblue"}},
                                      {"yellow", {"yellow"}},
                                      {"orange", {"orange"}},
                                      {"red", {"red", "pink", "magenta"}},
                                      {"navy", {"navy"}}},
                                     true,
                                     {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40},
                                     0x80,
                                     {},
                                     0},
                                    {"mtb"},
                                    detail::decodeRawGrid,
                                    detail::encodeRawGrid};
  return format;
}

}  // namespace ctab
