#include "ctab/formats/foreign_formats.h"

namespace ctab {

const std::vector<const ForeignFormat*>& foreignFormats() {
  static const std::vector<const ForeignFormat*> all{
      &sslVisionFormat(), &nubotsLutFormat(), &nubotsYamlFormat(), &runswiftFormat(),
      &villaFormat(),     &naothFormat(),     &upennFormat(),      &nbitesFormat()};
  return all;
}

const ForeignFormat* foreignFormatNamed(std::string_view name) {
  for (const ForeignFormat* f : foreignFormats())
    if (f->spec.name == name) return f;
  return nullptr;
}

namespace detail {

Result<ForeignGrid> decodeRawGrid(const Bytes& bytes, const std::string& path,
                                  const ForeignSpec& spec) {
  if (bytes.empty()) return fileError(path, "file is empty");
  const auto cells = static_cast<std::size_t>(spec.cellCount());
  if (bytes.size() != cells)
    return fileError(path, "is " + std::to_string(bytes.size()) + " bytes; " + spec.title +
                               " has exactly " + std::to_string(cells) + " (one byte per cell)");
  return ForeignGrid{bytes};
}

Result<Bytes> encodeRawGrid(const ForeignGrid& grid, const std::string&, const ForeignSpec&) {
  return grid.cells;
}

}  // namespace detail
}  // namespace ctab
