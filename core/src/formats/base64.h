// Standard base64 (RFC 4648 alphabet, '=' padding), as SSL-Vision's XML stores its LUT.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ctab::detail {

/// @brief The bytes of base64 text, whitespace skipped; nullopt and `problem` set
/// (e.g. "character '!' at offset 812") on anything else.
std::optional<std::vector<std::uint8_t>> decodeBase64(const std::string& text,
                                                      std::string& problem);

/// @brief Base64 of the bytes, a newline after every `lineLength` characters (none
/// after the last line).
std::string encodeBase64(const std::vector<std::uint8_t>& bytes, std::size_t lineLength);

}  // namespace ctab::detail
