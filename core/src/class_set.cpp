#include "ctab/class_set.h"

#include <array>
#include <cstdio>

namespace ctab {
namespace {

struct KnownColor {
  const char* name;
  Rgb color;
};

// Display colours of the classes robot-soccer leagues have used; a user's own name
// falls back to the palette below.
constexpr std::array<KnownColor, 15> kKnownColors{{
    {"orange", {255, 128, 0}},
    {"yellow", {255, 255, 0}},
    {"skyblue", {0, 190, 255}},
    {"red", {220, 0, 0}},
    {"blue", {0, 0, 220}},
    {"green", {0, 160, 0}},
    {"white", {255, 255, 255}},
    {"black", {40, 40, 40}},
    {"robotBlue", {0, 0, 160}},
    {"pink", {255, 105, 180}},
    {"magenta", {255, 0, 255}},
    {"cyan", {0, 255, 255}},
    {"gray", {128, 128, 128}},
    {"grey", {128, 128, 128}},
    {"purple", {128, 0, 160}},
}};

constexpr std::array<Rgb, kMaxClasses> kPalette{{{230, 25, 75},
                                                 {60, 180, 75},
                                                 {255, 225, 25},
                                                 {0, 130, 200},
                                                 {245, 130, 48},
                                                 {145, 30, 180},
                                                 {70, 240, 240},
                                                 {240, 50, 230}}};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

Rgb defaultColorFor(std::string_view name, int bit) {
  for (const auto& known : kKnownColors)
    if (name == known.name) return known.color;
  return kPalette[static_cast<std::size_t>(bit) % kPalette.size()];
}

std::string toHex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::optional<Rgb> parseHexColor(std::string_view text) {
  if (!text.empty() && text.front() == '#') text.remove_prefix(1);
  if (text.size() != 6) return std::nullopt;
  std::uint8_t v[3];
  for (int i = 0; i < 3; ++i) {
    int byte = 0;
    for (int k = 0; k < 2; ++k) {
      const char ch = text[static_cast<std::size_t>(2 * i + k)];
      int d;
      if (ch >= '0' && ch <= '9')
        d = ch - '0';
      else if (ch >= 'a' && ch <= 'f')
        d = ch - 'a' + 10;
      else if (ch >= 'A' && ch <= 'F')
        d = ch - 'A' + 10;
      else
        return std::nullopt;
      byte = byte * 16 + d;
    }
    v[i] = static_cast<std::uint8_t>(byte);
  }
  return Rgb{v[0], v[1], v[2]};
}

std::optional<std::string> invalidClassName(std::string_view name) {
  if (name.empty()) return "class name is empty";
  if (name.size() > 32)
    return "class name '" + std::string(name) + "' is longer than 32 characters";
  for (char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
    if (!ok)
      return "class name '" + std::string(name) + "' may hold only letters, digits, '_' and '-'";
  }
  if (name == "none") return "class name 'none' is reserved for the empty set";
  return std::nullopt;
}

ClassSet ClassSet::defaults() {
  return fromNames({"orange", "yellow", "skyblue", "red", "blue", "green", "white"}).value();
}

ClassSet ClassSet::bhuman() {
  return fromNames({"orange", "yellow", "blue", "white", "green", "black", "red", "robotBlue"})
      .value();
}

Result<ClassSet> ClassSet::fromNames(const std::vector<std::string>& names) {
  if (names.size() > static_cast<std::size_t>(kMaxClasses))
    return Error{std::to_string(names.size()) + " classes given, at most " +
                 std::to_string(kMaxClasses) + " fit in a cell's byte"};
  ClassSet set;
  for (const auto& name : names) {
    Status added = set.add({name, defaultColorFor(name, set.size())});
    if (!added) return added.error();
  }
  return set;
}

Result<ClassSet> ClassSet::fromList(std::string_view list) {
  std::vector<std::string> names;
  while (true) {
    const auto comma = list.find(',');
    names.emplace_back(trim(list.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return fromNames(names);
}

Status ClassSet::add(BaseClass base) {
  if (size() >= kMaxClasses)
    return Error{"class set is full: at most " + std::to_string(kMaxClasses) + " classes"};
  if (auto why = invalidClassName(base.name)) return Error{*why};
  if (indexOf(base.name)) return Error{"class name '" + base.name + "' is given twice"};
  classes_.push_back(std::move(base));
  return {};
}

std::optional<int> ClassSet::indexOf(std::string_view name) const {
  for (int i = 0; i < size(); ++i)
    if (classes_[static_cast<std::size_t>(i)].name == name) return i;
  return std::nullopt;
}

std::string ClassSet::describe(ClassBits bits) const {
  if (bits == 0) return "none";
  std::string out;
  for (int i = 0; i < kMaxClasses; ++i) {
    if (!(bits & (1u << i))) continue;
    if (!out.empty()) out += '|';
    out += i < size() ? at(i).name : "class" + std::to_string(i);
  }
  return out;
}

Result<ClassBits> ClassSet::parse(std::string_view text) const {
  text = trim(text);
  if (text == "none") return ClassBits{0};
  ClassBits bits = 0;
  while (true) {
    const auto bar = text.find('|');
    const std::string_view name = trim(text.substr(0, bar));
    const auto index = indexOf(name);
    if (!index) return Error{"unknown class '" + std::string(name) + "'"};
    bits = static_cast<ClassBits>(bits | (1u << *index));
    if (bar == std::string_view::npos) break;
    text.remove_prefix(bar + 1);
  }
  return bits;
}

Rgb ClassSet::displayColor(ClassBits bits) const {
  int n = 0, r = 0, g = 0, b = 0;
  for (int i = 0; i < size(); ++i) {
    if (!(bits & (1u << i))) continue;
    const Rgb c = at(i).color;
    r += c.r;
    g += c.g;
    b += c.b;
    ++n;
  }
  if (n == 0) return {0, 0, 0};
  return {static_cast<std::uint8_t>(r / n), static_cast<std::uint8_t>(g / n),
          static_cast<std::uint8_t>(b / n)};
}

}  // namespace ctab
