#include "ctab/live/folder_watch.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace ctab {
namespace {

std::string lowerSuffix(const std::string& path) {
  std::string s = std::filesystem::path(path).extension().string();
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

bool frameFileLooksWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::string suffix = lowerSuffix(path);
  auto tail = [&](std::size_t n) {
    std::string bytes(n, '\0');
    if (size < static_cast<std::streamoff>(n)) return std::string();
    in.seekg(size - static_cast<std::streamoff>(n));
    in.read(&bytes[0], static_cast<std::streamsize>(n));
    return bytes;
  };
  if (suffix == ".png") {
    // The last chunk: length 0, "IEND", its CRC.
    static const char iend[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', char(0xAE), 0x42, 0x60, char(0x82)};
    return tail(12) == std::string(iend, 12);
  }
  if (suffix == ".jpg" || suffix == ".jpeg") {
    // FF D9 ends the image; some cameras pad a few bytes after it.
    const std::string end = tail(static_cast<std::size_t>(std::min<std::streamoff>(size, 64)));
    return end.find("\xFF\xD9") != std::string::npos;
  }
  if (suffix == ".bmp") {
    char header[6];
    in.seekg(0);
    if (size < 6 || !in.read(header, 6)) return false;
    std::uint32_t declared;
    std::memcpy(&declared, header + 2, 4);  // little-endian bfSize
    return declared == 0 || static_cast<std::streamoff>(declared) <= size;
  }
  return size > 0;
}

FolderWatch::FolderWatch(std::string folder, std::function<bool(const std::string&)> isFrameFile,
                         Clock::duration giveUpAfter)
    : folder_(std::move(folder)), isFrameFile_(std::move(isFrameFile)), giveUpAfter_(giveUpAfter) {}

Result<std::vector<std::string>> FolderWatch::poll(Clock::time_point now) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::directory_iterator it(folder_, ec);
  if (ec) return fileError(folder_, "cannot be watched: " + ec.message());
  std::vector<std::string> ready;
  std::set<std::string> present;
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || !isFrameFile_(name)) continue;
    const std::string path = entry.path().string();
    if (done_.count(path)) continue;
    std::error_code e1, e2;
    if (!entry.is_regular_file(e1)) continue;
    const std::uintmax_t size = entry.file_size(e1);
    const auto modified = entry.last_write_time(e2).time_since_epoch().count();
    if (e1 || e2) continue;  // gone between listing and looking
    present.insert(path);
    Seen& seen = seen_[path];
    if (seen.stablePolls == 0 || seen.size != size || seen.modified != modified) {
      seen = {size, static_cast<std::int64_t>(modified), 1, now};
      continue;
    }
    ++seen.stablePolls;
    if (size == 0) continue;
    if (frameFileLooksWhole(path) || now - seen.stableSince >= giveUpAfter_) {
      ready.push_back(path);
      done_.insert(path);
      seen_.erase(path);
    }
  }
  for (auto s = seen_.begin(); s != seen_.end();)  // deleted before they were whole
    s = present.count(s->first) ? std::next(s) : seen_.erase(s);
  std::sort(ready.begin(), ready.end());
  return ready;
}

}  // namespace ctab
