// What a table file holds: the class set, the cells and free-form metadata.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ctab/class_set.h"
#include "ctab/color_table.h"

namespace ctab {

/// @brief Free metadata, key -> text. Keys in common use: venue, lighting, camera,
/// author, notes, created (ISO 8601 UTC, set on first save).
using Metadata = std::map<std::string, std::string>;

/// @brief A click of the editor's calibrate mode (a first table from clicks): the frame
/// it was made on (its path as opened) and where, the dab's radius, the class taught
/// (-1: none, a colour to stay unclassified), and the colours of the pixels it took,
/// so that the table can be built again without the frame.
struct CalibrationClick {
  std::string frame;
  double x = 0, y = 0, radius = 3;
  int classBit = 0;
  std::vector<Ycbcr> colours;
  bool operator==(const CalibrationClick& o) const;
};

struct TableDocument {
  ClassSet classes = ClassSet::defaults();
  ColorTable table;
  Metadata metadata;
  /// The calibrate mode's clicks on this table's frames (a calibration goes on later).
  std::vector<CalibrationClick> clicks = {};
};

/// @brief One table of a set: e.g. a robot's top or bottom camera, or a venue.
struct NamedTable {
  std::string name;  ///< 1..32 of A-Za-z0-9_- , unique in its set
  ColorTable table;
  Metadata metadata;  ///< its own, beside the set's
  std::vector<CalibrationClick> clicks = {};
};

/// @brief What a .ctab holds: tables sharing one class set and the set's metadata.
/// A set of one table is the plain TableDocument of the previous format version.
struct TableSet {
  ClassSet classes = ClassSet::defaults();
  Metadata metadata;
  std::vector<NamedTable> tables;

  /// @brief The index of the table called `name`, or nullopt.
  std::optional<std::size_t> indexOf(const std::string& name) const;
  /// @brief "top, bottom": the names in order, for messages.
  std::string names() const;
};

/// @brief Table `index` of a set as a document: the set's classes, the table's cells,
/// the set's metadata overlaid by the table's own.
TableDocument documentOf(const TableSet& set, std::size_t index);

/// @brief A set of one table (named `name`) from a document.
TableSet setOf(const TableDocument& doc, const std::string& name = "");

/// @brief Why `name` cannot name one more table of `set` (empty, not A-Za-z0-9_-, or
/// taken), or nullopt. (Only a set's one table may be unnamed.)
std::optional<std::string> invalidTableName(const TableSet& set, const std::string& name);

/// @brief Sets metadata "created" to the current UTC time (ISO 8601) unless present.
void stampCreatedIfMissing(Metadata& metadata);

/// @brief Bits used by some cell that name no class of the set (0 when consistent).
ClassBits unknownBits(const TableDocument& doc);

}  // namespace ctab
