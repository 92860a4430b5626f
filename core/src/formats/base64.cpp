#include "base64.h"

#include <array>

namespace ctab::detail {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<int, 256> decodingTable() {
  std::array<int, 256> t{};
  for (int& v : t)
    v = -1;
  for (int i = 0; i < 64; ++i)
    t[static_cast<unsigned char>(kAlphabet[i])] = i;
  return t;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

}  // namespace

std::optional<std::vector<std::uint8_t>> decodeBase64(const std::string& text,
                                                      std::string& problem) {
  static constexpr std::array<int, 256> kDecode = decodingTable();
  std::vector<std::uint8_t> out;
  out.reserve(text.size() * 3 / 4);
  std::uint32_t quad = 0;
  int have = 0, padding = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (isSpace(c)) continue;
    if (c == '=') {
      if (have < 2) {
        problem = "padding '=' at offset " + std::to_string(i) + " inside a group";
        return std::nullopt;
      }
      ++padding;
      ++have;
    } else {
      const int v = kDecode[static_cast<unsigned char>(c)];
      if (v < 0 || padding > 0) {
        problem =
            (v < 0 ? "character '" + std::string(1, c) + "'" : std::string("data after padding")) +
            " at offset " + std::to_string(i);
        return std::nullopt;
      }
      quad = quad << 6 | static_cast<std::uint32_t>(v);
      ++have;
    }
    if (have == 4) {
      quad <<= 6 * padding;
      out.push_back(static_cast<std::uint8_t>(quad >> 16));
      if (padding < 2) out.push_back(static_cast<std::uint8_t>(quad >> 8));
      if (padding < 1) out.push_back(static_cast<std::uint8_t>(quad));
      if (padding > 0) {
        // Only whitespace may follow the padded last group.
        for (std::size_t j = i + 1; j < text.size(); ++j)
          if (!isSpace(text[j])) {
            problem = "data after padding at offset " + std::to_string(j);
            return std::nullopt;
          }
        return out;
      }
      quad = 0;
      have = 0;
    }
  }
  if (have != 0) {
    problem = "ends inside a group of four characters";
    return std::nullopt;
  }
  return out;
}

std::string encodeBase64(const std::vector<std::uint8_t>& bytes, std::size_t lineLength) {
  std::string out;
  out.reserve(bytes.size() * 4 / 3 + bytes.size() / lineLength + 4);
  std::size_t column = 0;
  auto put = [&](char c) {
    if (column == lineLength) {
      out += '\n';
      column = 0;
    }
    out += c;
    ++column;
  };
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16;
    if (n > 1) v |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    if (n > 2) v |= bytes[i + 2];
    put(kAlphabet[(v >> 18) & 63]);
    put(kAlphabet[(v >> 12) & 63]);
    put(n > 1 ? kAlphabet[(v >> 6) & 63] : '=');
    put(n > 2 ? kAlphabet[v & 63] : '=');
  }
  return out;
}

}  // namespace ctab::detail
