// Every reader as the fuzz targets call it (issue 24): the input written to a scratch
// file with the reader's file name ending and read as a user's file would be. The
// contract checked: a valid value or one error line naming the file. A breach is a
// finding: by default it aborts (libFuzzer keeps the input); a test sets a handler.
// A crash, a hang (libFuzzer's -timeout) or an allocation over the limit
// (-malloc_limit_mb) is a finding of libFuzzer's own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ctab::fuzz {

/// Called with what was found; it must not return (a test's throws).
using FindingHandler = void (*)(const std::string& what);
void setFindingHandler(FindingHandler handler);

/// The readers by name, as the fuzz_<name> programs and tests/fuzz/regressions/ use them.
std::vector<std::string> readerNames();

/// Runs reader `name` on the bytes; false when there is no such reader.
bool runReader(const std::string& name, const std::uint8_t* data, std::size_t size);

}  // namespace ctab::fuzz
