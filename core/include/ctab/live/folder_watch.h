// A folder that fills as a robot's logs are copied in: each poll reports the frame
// files that have become complete since the last one, oldest name first, each once.
// A file counts as complete when its size and time have stayed the same over two
// polls and its format says it is whole (a PNG's IEND chunk, a JPEG's end marker, a
// BMP's declared size), so that a file still being written is never read in half.
// One renamed into place is whole at once and passes on its next poll.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ctab/result.h"

namespace ctab {

/// @brief Whether a file's bytes end as its format's do. Formats without an end
/// marker (raw frames) are whole by this test; their size is checked when read.
bool frameFileLooksWhole(const std::string& path);

class FolderWatch {
 public:
  using Clock = std::chrono::steady_clock;
  /// @param isFrameFile  which names are frames (by suffix; hidden files never are)
  /// @param giveUpAfter  a file stable this long but never whole is handed over anyway,
  ///                     so that its reader reports it instead of it waiting forever
  FolderWatch(std::string folder, std::function<bool(const std::string&)> isFrameFile,
              Clock::duration giveUpAfter = std::chrono::seconds(5));

  /// @brief The files that became complete (full paths), sorted by name; an error
  /// when the folder cannot be listed (it was removed, say).
  Result<std::vector<std::string>> poll(Clock::time_point now = Clock::now());
  /// @brief Counts the files that were seen but are not complete yet.
  std::size_t waiting() const { return seen_.size(); }
  const std::string& folder() const { return folder_; }

 private:
  struct Seen {
    std::uintmax_t size = 0;
    std::int64_t modified = 0;
    int stablePolls = 0;
    Clock::time_point stableSince;
  };
  std::string folder_;
  std::function<bool(const std::string&)> isFrameFile_;
  Clock::duration giveUpAfter_;
  std::map<std::string, Seen> seen_;
  std::set<std::string> done_;
};

}  // namespace ctab
