#include "ctab/file_io.h"

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ctab {
namespace {

std::string reason(int err) {
  return std::strerror(err);
}

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// Why the temporary file beside `path` could not be created, in words about the
// folder: the system's ENOENT for a folder that exists (/proc) read as "no such file".
std::string cannotCreateBeside(const std::string& path, int err) {
  const std::string folder = folderOf(path);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) return "cannot save: the folder " + folder + " does not exist";
  if (!S_ISDIR(st.st_mode)) return "cannot save: " + folder + " is not a folder";
  return "cannot save: cannot create a file in " + folder + " (the system says: " + reason(err) +
         ")";
}

}  // namespace

Result<Bytes> readFileBytes(const std::string& path, std::uint64_t maxBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return fileError(path, "no such file");
    return fileError(path, "cannot open: " + reason(errno));
  }
  if (S_ISDIR(st.st_mode)) return fileError(path, "is a directory, not a file");
  // Pipes and devices could block or never end: tables are regular files.
  if (!S_ISREG(st.st_mode)) return fileError(path, "is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > maxBytes) {
    auto mib = [](std::uint64_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20); };
    return fileError(path, "is " + mib(static_cast<std::uint64_t>(st.st_size)) +
                               " MiB, over the " + mib(maxBytes) + " MiB this kind of file may have");
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fileError(path, "cannot open: " + reason(errno));
  Bytes bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  std::uint8_t buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return fileError(path, "cannot read: " + reason(err));
    }
    if (n == 0) break;
    if (bytes.size() + static_cast<std::size_t>(n) > maxBytes) {  // it grew while read
      ::close(fd);
      return fileError(path, "grew past the size this kind of file may have while being read");
    }
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  ::close(fd);
  return bytes;
}

Status writeFileAtomically(const std::string& path, const Bytes& bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return fileError(path, "is a directory; cannot save a file there");
  // The temporary file sits beside the target so that rename() stays within one
  // file system and is atomic.
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return fileError(path, cannotCreateBeside(path, errno));
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      return fileError(path, "cannot save: " + reason(err));
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    return fileError(path, "cannot save: " + reason(err));
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return fileError(path, "cannot save: " + reason(err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return fileError(path, "cannot save: " + reason(err));
  }
  // The rename itself lasts through a power cut only once the folder is on disk too.
  // The save has happened either way: a folder that cannot be synced is no error.
  const int folder = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder >= 0) {
    ::fsync(folder);
    ::close(folder);
  }
  return {};
}

FileStamp stampFile(const std::string& path) {
  const auto bytes = readFileBytes(path, kMaxTableFileBytes);
  if (!bytes) return {};
  FileStamp stamp;
  stamp.exists = true;
  stamp.size = bytes->size();
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (const std::uint8_t b : bytes.value())
    hash = (hash ^ b) * 1099511628211ull;
  stamp.hash = hash;
  return stamp;
}

std::vector<std::string> removeStaleTemporaries(const std::string& path) {
  namespace fs = std::filesystem;
  std::vector<std::string> removed;
  const fs::path table(path);
  const std::string prefix = table.filename().string() + ".tmp-";
  std::error_code ec;
  const fs::path folder = table.has_parent_path() ? table.parent_path() : fs::path(".");
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    // kill(pid, 0) fails with ESRCH only when no such process runs: the save was
    // killed. It succeeds, or fails with EPERM (another user's), while it runs.
    const long id = std::stol(pid);
    if (id <= 0 || ::kill(pid_t(id), 0) == 0 || errno != ESRCH) continue;
    std::error_code removeError;
    if (fs::remove(it->path(), removeError)) removed.push_back(it->path().string());
  }
  return removed;
}

}  // namespace ctab
