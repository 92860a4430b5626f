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

/// How far a file's size may be off NaoTH's 262,144 bytes and still be read as NaoTH's
/// table (one byte cut, a newline appended): the bytes tell it from B-Human's runs.
constexpr std::size_t kNaothSizeSlack = 16;
/// @brief Why the bytes are not a NaoTH table, or empty when they may be one: within
/// the slack of its size, every byte of its cells one of its values (0-11).
std::string whyNotNaothTable(const Bytes& bytes);
/// @brief A NaoTH table a few bytes off its size made whole (missing cells empty,
/// extra bytes dropped), saying what was cut or added in `warnings`.
Bytes mendNaothSize(const Bytes& bytes, const std::string& path, std::vector<std::string>& warnings);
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
