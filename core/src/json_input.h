// JSON as the tools read it from files (motion files, autocalibration samples): one
// parse with a nesting limit, so that a hostile file cannot exhaust the stack (the
// parser is iterative, but freeing a deeply nested value is not), and one-line errors.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "ctab/result.h"

namespace ctab::detail {

/// Deeper than any file the tools write (a motion file nests 3 levels).
constexpr int kMaxJsonDepth = 64;

Result<nlohmann::json> parseJsonText(const std::string& text, const std::string& path);

}  // namespace ctab::detail
