// Strict numbers from the command line and from text input: the whole field must be
// a finite decimal number, so "1,2,,3", "nan" and "1.5x" are errors, never zeros.
#pragma once

#include <string>
#include <vector>

#include "ctab/result.h"

namespace ctab::cli {

/// A finite number that fills the whole text (surrounding blanks allowed).
bool parseFiniteNumber(const std::string& text, double& out);

/// Exactly `count` comma-separated finite numbers; the error names `what`.
Result<std::vector<double>> parseNumberList(const std::string& text, std::size_t count,
                                            const std::string& what);

}  // namespace ctab::cli
