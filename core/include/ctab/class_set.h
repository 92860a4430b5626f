// The base colour classes of a table: up to eight, each a bit of a cell's byte.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ctab/result.h"

namespace ctab {

/// @brief A cell's or pixel's class set: bit i = base class i; 0 = none.
using ClassBits = std::uint8_t;

constexpr int kMaxClasses = 8;

/// @brief True when two or more classes are set (the decision is left to the image).
constexpr bool isAmbiguous(ClassBits bits) {
  return (bits & (bits - 1)) != 0;
}

/// @brief Number of classes in a set.
constexpr int classCount(ClassBits bits) {
  int n = 0;
  for (; bits; bits &= bits - 1)
    ++n;
  return n;
}

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// @brief "#rrggbb".
std::string toHex(Rgb color);
/// @brief Parses "#rrggbb" (or "rrggbb"); nullopt when malformed.
std::optional<Rgb> parseHexColor(std::string_view text);

struct BaseClass {
  std::string name;
  Rgb color;
  bool operator==(const BaseClass& o) const { return name == o.name && color == o.color; }
};

/// @brief The ordered base classes of a table. Bit i of a cell is class i.
///
/// Names are 1..32 characters of letters, digits, '_' and '-', unique within the set
/// ('|' and ',' separate names in ambiguous sets and in --classes lists).
class ClassSet {
 public:
  ClassSet() = default;

  /// @brief The 2007 Four-Legged League classes of Röfer's paper, in this bit order:
  /// orange, yellow, skyblue, red, blue, green, white.
  static ClassSet defaults();

  /// @brief B-Human 2009's classes (their .c64 value c is bit c-1): orange, yellow,
  /// blue (the sky-blue goal), white, green, black, red, robotBlue.
  static ClassSet bhuman();

  /// @brief A set from names; well-known names get their usual display colours,
  /// others a distinct colour from a fixed palette.
  static Result<ClassSet> fromNames(const std::vector<std::string>& names);

  /// @brief Parses "a,b,c" as given to --classes.
  static Result<ClassSet> fromList(std::string_view commaSeparated);

  /// @brief Appends a class; fails when the set is full or the name is invalid or taken.
  Status add(BaseClass base);

  int size() const { return static_cast<int>(classes_.size()); }
  bool empty() const { return classes_.empty(); }
  const BaseClass& at(int bit) const { return classes_.at(static_cast<std::size_t>(bit)); }
  const std::vector<BaseClass>& all() const { return classes_; }

  std::optional<int> indexOf(std::string_view name) const;

  /// @brief Bits that name a class of this set (the others are unknown).
  ClassBits validBits() const { return static_cast<ClassBits>((1u << size()) - 1u); }

  /// @brief "none", "orange", or members lowest bit first: "orange|red". Bits beyond
  /// the set are written "class7".
  std::string describe(ClassBits bits) const;

  /// @brief Inverse of describe(): "none", "red", "orange|red" (any order).
  Result<ClassBits> parse(std::string_view text) const;

  /// @brief Display colour of a class set: a base class's colour, the mean of the
  /// members' colours for an ambiguous set, black for none.
  Rgb displayColor(ClassBits bits) const;

  bool operator==(const ClassSet& o) const { return classes_ == o.classes_; }
  bool operator!=(const ClassSet& o) const { return !(*this == o); }

 private:
  std::vector<BaseClass> classes_;
};

/// @brief The display colour fromNames() gives a class: a well-known name's usual
/// colour, else the fixed palette's colour for the bit.
Rgb defaultColorFor(std::string_view name, int bit);

/// @brief Empty when the name is usable, else why not.
std::optional<std::string> invalidClassName(std::string_view name);

}  // namespace ctab
