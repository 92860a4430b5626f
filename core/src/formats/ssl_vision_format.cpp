// SSL-Vision's YUV LUT (spec section 2): an XML file whose one `Var` (name "LUT Data",
// type "blob") holds base64 of 131,072 bytes, of which the first 65,536 are the cells
// of a 16x64x64 grid (Y in 4 bits, Y slowest) and the rest are zero.
#include <algorithm>

#include <pugixml.hpp>

#include "ctab/formats/foreign_formats.h"

#include "base64.h"

namespace ctab {
namespace {

constexpr std::size_t kBufferBytes = 131072;  // twice the cells: SSL-Vision's allocation
constexpr std::size_t kLineLength = 72;
constexpr std::size_t kShortSlack = 16;  // bytes a LUT may lack and still be read

Result<ForeignGrid> decodeSslXml(const Bytes& bytes, const std::string& path,
                                 const ForeignSpec& spec) {
  if (bytes.empty()) return fileError(path, "file is empty");
  pugi::xml_document xml;
  const pugi::xml_parse_result parsed = xml.load_buffer(bytes.data(), bytes.size());
  if (!parsed)
    return fileError(path, std::string("broken XML at byte ") + std::to_string(parsed.offset) +
                               ": " + parsed.description());
  const pugi::xml_node root = xml.child("VarXML");
  if (!root) return fileError(path, "no VarXML element: not an SSL-Vision LUT");
  pugi::xml_node lut;
  for (const pugi::xpath_node& n : root.select_nodes(".//Var"))
    if (std::string(n.node().attribute("name").value()) == "LUT Data" &&
        std::string(n.node().attribute("type").value()) == "blob")
      lut = n.node();
  if (!lut) return fileError(path, "no Var named \"LUT Data\" of type blob");
  std::string problem;
  const auto data = detail::decodeBase64(lut.text().get(), problem);
  if (!data) return fileError(path, "broken base64 in the LUT: " + problem);
  // SSL-Vision's own loader decodes into its 131,072-byte buffer, filling what fits, and
  // reads the first 65,536 as the cells: a LUT of any size loads there (a short one with
  // its last cells as the buffer held them, empty), and so it does here, a few bytes
  // short at most, with a warning that says what was mended.
  const auto cells = static_cast<std::size_t>(spec.cellCount());
  // Far short of its cells is damage, not a LUT a few bytes off: refused.
  if (data->size() + kShortSlack < cells)
    return fileError(path, "the LUT holds " + std::to_string(data->size()) +
                               " bytes, far fewer than its 65536 cells (SSL-Vision would read "
                               "the rest as empty)");
  ForeignGrid grid{Bytes(cells, 0)};
  std::copy_n(data->begin(), std::min(cells, data->size()), grid.cells.begin());
  if (data->size() < cells) {
    const std::size_t missing = cells - data->size();
    grid.warnings.push_back(path + ": the LUT holds " + std::to_string(data->size()) +
                            " bytes, " + std::to_string(missing) + " short of its 65536 cells; " +
                            (missing == 1 ? "the last cell" : "the last " + std::to_string(missing) + " cells") +
                            " read as empty, as SSL-Vision fills what fits");
  } else if (data->size() == cells) {
    grid.warnings.push_back(path + ": the LUT holds its 65536 cells without SSL-Vision's unused "
                                   "second half; read as SSL-Vision reads it");
  } else if (data->size() > kBufferBytes) {
    const std::size_t extra = data->size() - kBufferBytes;
    grid.warnings.push_back(path + ": the LUT holds " + std::to_string(data->size()) + " bytes, " +
                            std::to_string(extra) + (extra == 1 ? " byte" : " bytes") +
                            " beyond SSL-Vision's 131072; ignored, as SSL-Vision fills what fits");
  } else if (data->size() < kBufferBytes) {
    grid.warnings.push_back(path + ": the LUT holds " + std::to_string(data->size()) +
                            " bytes, fewer than SSL-Vision's 131072 but all its cells; read as "
                            "SSL-Vision reads it");
  }
  std::size_t junk = 0;
  for (std::size_t i = cells; i < std::min(data->size(), kBufferBytes); ++i) junk += (*data)[i] != 0;
  if (junk > 0)
    grid.warnings.push_back(path + ": " + std::to_string(junk) +
                            (junk == 1 ? " byte of the LUT's unused second half is"
                                       : " bytes of the LUT's unused second half are") +
                            " not zero; ignored, as SSL-Vision ignores them");
  return grid;
}

// The layout SSL-Vision's own writer produces, byte for byte: BOM, declaration, VarXML
// with one Var, base64 broken after every 72 characters. Its XML library's formatted
// output puts an element's text on a line of its own, one tab deeper than the element,
// and the closing tag on the next.
Result<Bytes> encodeSslXml(const ForeignGrid& grid, const std::string&, const ForeignSpec&) {
  std::vector<std::uint8_t> buffer(grid.cells);
  buffer.resize(kBufferBytes, 0);
  std::string text = "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<VarXML>\n";
  text += "\t<Var name=\"LUT Data\" type=\"blob\">\n\t\t";
  text += detail::encodeBase64(buffer, kLineLength);
  text += "\n\t</Var>\n</VarXML>\n";
  return Bytes(text.begin(), text.end());
}

}  // namespace

const ForeignFormat& sslVisionFormat() {
  static const ForeignFormat format{
      {"ssl-vision",
       "SSL-Vision LUT",
       4,
       6,
       6,
       ForeignAxisOrder::YSlowest,
       {{"Field Green", {"green"}},
        {"Orange", {"orange"}},
        {"Yellow", {"yellow"}},
        {"Blue", {"blue", "skyblue"}},
        {"Pink", {"pink", "red", "magenta"}},
        {"Cyan", {"cyan"}},
        {"Green", {"team_green"}},
        {"White", {"white"}},
        {"Black", {"black"}}},
       false,
       {},
       0,
       {{1, {0}}, {2, {1}}, {3, {2}}, {4, {3}}, {5, {4}}, {6, {5}}, {7, {6}}, {8, {7}}, {9, {8}}},
       0},
      {"xml"},
      decodeSslXml,
      encodeSslXml};
  return format;
}

}  // namespace ctab
