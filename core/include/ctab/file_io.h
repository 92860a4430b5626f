// Whole-file reads with user-facing errors, and saves that never lose the old file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "ctab/result.h"

namespace ctab {

using Bytes = std::vector<std::uint8_t>;

/// The largest files the readers take, checked before a byte is read: a frame (a
/// 100-megapixel raw 4:4:4 frame is 300 MB), a table file (the largest real one, a
/// 128^3 NUbots YAML, is under 20 MB; a .ctab set of 64 tables under 17 MB) and the
/// JSON and text files the tools read (motion files, samples, mappings).
constexpr std::uint64_t kMaxFrameFileBytes = std::uint64_t{512} << 20;
constexpr std::uint64_t kMaxTableFileBytes = std::uint64_t{64} << 20;
constexpr std::uint64_t kMaxTextFileBytes = std::uint64_t{64} << 20;

/// @brief Reads a whole file. Errors name the path: missing, a directory, unreadable,
/// larger than `maxBytes`.
Result<Bytes> readFileBytes(const std::string& path, std::uint64_t maxBytes = kMaxFrameFileBytes);

/// @brief Writes bytes to a temporary file beside path, flushes it to disk and renames
/// it over path. On any failure the temporary file is removed and an existing file at
/// path is left as it was.
Status writeFileAtomically(const std::string& path, const Bytes& bytes);

/// @brief Removes what saves of `path` killed mid-write left beside it: files named
/// `path.tmp-PID` whose process is gone (a save under way in a running process, another
/// editor's, is left alone). Returns the names removed, for the user to be told.
std::vector<std::string> removeStaleTemporaries(const std::string& path);

/// @brief What a file held when it was last read or written: whether it exists, its
/// size and a 64-bit FNV-1a hash of its bytes. Two stamps differ when another program
/// wrote the file in between (an editor on another laptop, on the same USB stick):
/// modification times cannot tell two saves within the file system's time resolution
/// apart. Not a CRC-32: a file that ends with the CRC-32 of what precedes it, as a
/// .ctab does, has the same whole-file CRC-32 as every other such file.
struct FileStamp {
  bool exists = false;
  std::uint64_t size = 0;
  std::uint64_t hash = 0;
  bool operator==(const FileStamp& o) const {
    return exists == o.exists && size == o.size && hash == o.hash;
  }
  bool operator!=(const FileStamp& o) const { return !(*this == o); }
};

/// @brief The file's stamp now; a missing or unreadable file (or one over
/// kMaxTableFileBytes) has exists == false.
FileStamp stampFile(const std::string& path);

}  // namespace ctab
