// B-Human's .c64 colour tables (2009 code release; spec section 13): little-endian
// records `uint32 length, uint8 value` run-length encoding the 64^3 cells in index
// order, ended by a uint32 0. Values are B-Human's fixed ColorClasses enum (1 orange,
// 2 yellow, 3 blue, 4 white, 5 green, 6 black, 7 red, 8 robotBlue); 0x80 plus bit c-1
// per member is an ambiguous set, robotBlue's bit being the flag itself.
#pragma once

#include <string>

#include "ctab/file_io.h"
#include "ctab/formats/foreign_table.h"
#include "ctab/table_document.h"

namespace ctab {

/// @brief B-Human's classes as a format's classes (bit c-1 for enum value c).
const ForeignSpec& bhumanSpec();

/// @brief How strictly a .c64 is read.
enum class C64Reading {
  /// As B-Human's robot loads it, each mending said in a warning: a run that reaches
  /// past the table's end is cut there, a run of no cells with runs after it skipped.
  AsTheRobot,
  /// Only files as B-Human's writer makes them (for telling them from NaoTH's).
  Exact,
};

/// @brief Reads a .c64 table. Without `classes`, the classes that occur, named from
/// B-Human's enum (or by the mapping); with `classes` (--classes), value c is our bit
/// c-1 under those names. A missing, cut or trailing-junk end marker loads (as on the
/// robot) with a warning in `report`; a file cut inside a run is an error.
Result<TableDocument> decodeC64(const Bytes& bytes, const std::string& path,
                                const ClassSet* classes = nullptr,
                                const ImportOptions& options = {},
                                ConversionReport* report = nullptr,
                                C64Reading reading = C64Reading::AsTheRobot);

/// @brief Why the bytes are plainly not B-Human's runs, or empty when they may be:
/// read as the robot reads them, a record with a value B-Human does not define, runs
/// that end before the table does, more runs of no cells than runs of some, or a last
/// run that covers the table's rest and the table again. The robot's mending is for
/// B-Human's own files, not for reading anything as one run.
std::string whyNotBHumanRuns(const Bytes& bytes);

/// @brief Writes a table as B-Human's code reads it: each class by name into the
/// enum (the mapping applies; an unmapped class in use is refused by name). Ambiguous
/// cells, which the 2009 robot gives no meaning, are kept with a warning unless
/// `options.priority` or AmbiguousPolicy::None resolves them; a set of robotBlue with
/// two or more others loses robotBlue, with a warning.
Result<Bytes> encodeC64(const TableDocument& doc, const std::string& path,
                        const ExportOptions& options = {}, ConversionReport* report = nullptr);

}  // namespace ctab
