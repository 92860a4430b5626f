// The .cdt text format for Colour Detection Tables (documented in
// docs/cdt-format.md): one class per line, one rectangle per class and level range.
#pragma once

#include <string>

#include "ctab/color_detection_table.h"
#include "ctab/table_document.h"

namespace ctab {

struct CdtDocument {
  ColorDetectionTable cdt;
  Metadata metadata;
};

std::string formatCdt(const CdtDocument& doc);

/// @brief Parses .cdt text; errors say "path:line: what".
Result<CdtDocument> parseCdt(const std::string& text, const std::string& path);

}  // namespace ctab
