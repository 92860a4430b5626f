// Whole-file reads with user-facing errors, and saves that never lose the old file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ctab/result.h"

namespace ctab {

using Bytes = std::vector<std::uint8_t>;

/// @brief Reads a whole file. Errors name the path: missing, a directory, unreadable.
Result<Bytes> readFileBytes(const std::string& path);

/// @brief Writes bytes to a temporary file beside path, flushes it to disk and renames
/// it over path. On any failure the temporary file is removed and an existing file at
/// path is left as it was.
Status writeFileAtomically(const std::string& path, const Bytes& bytes);

}  // namespace ctab
