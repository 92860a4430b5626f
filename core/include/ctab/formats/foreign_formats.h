// Every other team's table format we read and write, by name
// (../shared/spec/foreign-formats.md; one source file each in core/src/formats/).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ctab/formats/foreign_table.h"

namespace ctab {

struct ForeignFormat {
  ForeignSpec spec;
  /// Lower-case file name endings that name the format, longest first ("nnmc.bz2").
  std::vector<std::string> extensions;
  /// The file's bytes as its grid; one-line errors naming `path`.
  Result<ForeignGrid> (*decode)(const Bytes& bytes, const std::string& path,
                                const ForeignSpec& spec);
  /// The grid as the file's bytes.
  Result<Bytes> (*encode)(const ForeignGrid& grid, const std::string& path,
                          const ForeignSpec& spec);
};

const ForeignFormat& sslVisionFormat();
const ForeignFormat& nubotsLutFormat();
const ForeignFormat& nubotsYamlFormat();
const ForeignFormat& runswiftFormat();
const ForeignFormat& villaFormat();
const ForeignFormat& naothFormat();
const ForeignFormat& upennFormat();
const ForeignFormat& nbitesFormat();

/// @brief All of them, in the spec's order (A to H).
const std::vector<const ForeignFormat*>& foreignFormats();

/// @brief The format of a --format name, or nullptr.
const ForeignFormat* foreignFormatNamed(std::string_view name);

namespace detail {
/// @brief Headerless formats: exactly one byte per grid cell.
Result<ForeignGrid> decodeRawGrid(const Bytes& bytes, const std::string& path,
                                  const ForeignSpec& spec);
Result<Bytes> encodeRawGrid(const ForeignGrid& grid, const std::string& path,
                            const ForeignSpec& spec);
}  // namespace detail

}  // namespace ctab
