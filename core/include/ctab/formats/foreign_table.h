// Other teams' colour tables (../shared/spec/foreign-formats.md): what every format
// shares. A format is described as data (its grid, its axis order, its classes and the
// values that stand for them); decoding a file gives its grid of values, and the
// conversion to and from our 64^3 bitset cells is done once, here, for all of them.
//
// Conversions that lose something are policies the caller chooses, and each one
// counts the cells it decided, for the one line of report the user sees.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ctab/file_io.h"
#include "ctab/table_document.h"

namespace ctab {

/// @brief One of a format's classes: its own name (as in that team's code) and the
/// names of ours it stands for, the first being the class an import creates.
struct ForeignClass {
  std::string name;
  std::vector<std::string> ours;
};

/// @brief A cell value of a one-value-per-cell format and the classes it means: one,
/// or two for the few values that stand for a pair (NUbots' pink_orange).
struct ForeignValue {
  std::uint8_t value = 0;
  std::vector<int> classes;  // indices into ForeignSpec::classes
};

enum class ForeignAxisOrder {
  YSlowest,   ///< [Y][Cb][Cr], as ours
  CrSlowest,  ///< [Cr][Cb][Y] (rUNSWift, Northern Bites)
};

/// @brief A format's grid and value coding.
struct ForeignSpec {
  std::string name;   ///< as --format takes it, e.g. "nubots-lut"
  std::string title;  ///< for messages, e.g. "NUbots .lut"
  int bitsY = 6, bitsCb = 6, bitsCr = 6;
  ForeignAxisOrder order = ForeignAxisOrder::YSlowest;
  std::vector<ForeignClass> classes;
  /// Bitmask formats: class i is bit `bits[i]` of the cell (any combination allowed).
  /// Otherwise each cell is one of `values`, or `empty`.
  bool bitmask = false;
  std::vector<std::uint8_t> bits;
  std::uint8_t ignoredBits = 0;  ///< bits with no meaning for classification (tool state)
  std::vector<ForeignValue> values;
  std::uint8_t empty = 0;
  /// Bitmask formats whose robot code reads single classes only: whose code it is
  /// ("B-Human's 2009 code"). Their sets are written as they are, with a warning,
  /// unless --priority or --ambiguous none resolves them. Null: sets mean what they say.
  const char* singleClassReader = nullptr;

  int cellCount() const { return 1 << (bitsY + bitsCb + bitsCr); }
  /// @brief The grid index of a cell of the grid's own resolution.
  std::uint32_t index(int y, int cb, int cr) const;
};

/// @brief A file's cells on its own grid (one byte each, in the format's index order).
struct ForeignGrid {
  ForeignGrid() = default;
  explicit ForeignGrid(std::vector<std::uint8_t> gridCells) : cells(std::move(gridCells)) {}
  std::vector<std::uint8_t> cells;
  /// Set by formats whose files say their own resolution (NUbots' YAML): 0 keeps
  /// the spec's.
  int bitsY = 0, bitsCb = 0, bitsCr = 0;
  /// What the decoder mended, as the team's own loader does (one line each).
  std::vector<std::string> warnings;
};

/// @brief Class names mapped across a format boundary: lines `theirs = ours` of a
/// --class-map file, and classes of either side to leave out.
struct ForeignClassMap {
  std::vector<std::pair<std::string, std::string>> pairs;  ///< (theirs, ours)
  std::vector<std::string> drop;  ///< names of theirs (import) or ours (export)
};

/// @brief Reads a class-map file's text: `theirs = ours` per line, # comments.
Result<ForeignClassMap> parseClassMap(const std::string& text, const std::string& path);

/// @brief Reads and parses a class-map file (ctab convert --class-map, the editor's
/// conversion dialog).
Result<ForeignClassMap> loadClassMap(const std::string& path);

/// @brief How 8 cells of a 128^3 grid (or any finer grid) become one of ours.
enum class MergePolicy {
  Union,     ///< every class kept; disagreement becomes an ambiguous set
  Majority,  ///< the most frequent value (ties: the first of them)
};

/// @brief How several of our Y levels become one of a coarser grid (SSL-Vision: 4).
enum class YMergePolicy {
  /// The most frequent value, empty included. Ties: a class beats the empty value, and
  /// of tied classes the one first in the priority list (then the lowest level) wins.
  Majority,
  Priority,  ///< the highest-priority class present in any of them
  /// The most frequent non-empty value: a class in any level survives. Ties as for
  /// Majority: the class first in the priority list.
  Any,
};

/// @brief What becomes of an ambiguous set that a format cannot store.
enum class AmbiguousPolicy {
  Priority,  ///< its member first in the priority list (else the table's order)
  None,      ///< the cell is left empty
  /// Nothing asked for: Priority, except where the file can hold the set but its robot
  /// reads single classes (B-Human's .c64): there the set is kept, with a warning,
  /// unless a priority list is given.
  Unasked,
};

struct ImportOptions {
  ForeignClassMap mapping;
  MergePolicy merge = MergePolicy::Union;
};

struct ExportOptions {
  ForeignClassMap mapping;
  /// Our class names, highest priority first; classes not listed follow in the
  /// table's order. Empty: the table's order.
  std::vector<std::string> priority;
  AmbiguousPolicy ambiguous = AmbiguousPolicy::Unasked;
  YMergePolicy yMerge = YMergePolicy::Majority;
};

/// @brief How many cells a lossy step decided, e.g. {"--merge union", 1204}, and the
/// warnings of a conversion, one line each.
struct ConversionReport {
  struct Decided {
    std::string policy;
    std::size_t cells = 0;
    std::size_t ties = 0;  ///< of them, decided by the policy's tie rule
  };
  std::vector<Decided> decided;
  std::vector<std::string> warnings;
  /// One line per class that crossed the format boundary, in use: "red -> NUbots .lut's
  /// pink", "skyblue left out", on import "UPennalizers .raw's field -> green".
  std::vector<std::string> mappings;
  /// Our classes that became one of the format's: "skyblue, blue -> UT Austin Villa
  /// .col's BLUE". Not exact, though no policy decided a cell.
  std::vector<std::string> merged;

  void count(const std::string& policy, std::size_t cells, std::size_t ties = 0);
  /// @brief "--merge union decided 1204 cells, --y-merge majority decided 90 cells (12
  /// ties)" or "" when nothing was.
  std::string policyLine() const;
};

/// @brief A foreign grid as our table: classes that occur, in the format's order,
/// named by the mapping or by their first counterpart of ours.
Result<TableDocument> importForeign(const ForeignSpec& spec, const ForeignGrid& grid,
                                    const ImportOptions& options, const std::string& path,
                                    ConversionReport& report);

/// @brief Our table on a format's grid. Fails, naming them, on classes in use that map
/// to none of the format's (unless dropped). The one order for every format: each
/// cell's classes are dropped and mapped onto the format's first, and only the set
/// of the format's classes that leaves is decided by the ambiguity policy (a set of
/// ours that a drop or a merge leaves as one class is that class).
Result<ForeignGrid> exportForeign(const ForeignSpec& spec, const TableDocument& doc,
                                  const ExportOptions& options, const std::string& path,
                                  ConversionReport& report);

/// @brief Per class bit, its place in a --priority list (0 first): the listed classes
/// first, the rest after them in the table's order. Fails on a name not in `classes`.
Result<std::vector<int>> priorityRanks(const ClassSet& classes,
                                       const std::vector<std::string>& priority);

/// @brief Names equal for mapping: case, spaces, '_' and '-' ignored ("Field Green"
/// matches "field_green").
bool sameClassName(const std::string& a, const std::string& b);

/// @brief Whether `name` is one of the format's classes (or an alias of one), as
/// --drop and a class map match them on import.
bool formatNamesClass(const ForeignSpec& spec, const std::string& name);

/// @brief For export: the index of the format's class that our class `ours` maps to,
/// by the mapping or else by name; -1 when none, -2 when the mapping drops it.
int foreignClassFor(const ForeignSpec& spec, const ForeignClassMap& mapping,
                    const std::string& ours);

}  // namespace ctab
