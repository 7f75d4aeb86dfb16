#include "core/io/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace magcal::io {
namespace {

/// Writes all of `text` to `fd`; 0 or the errno of the write that failed (ENOSPC, EIO, EFBIG).
int writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

[[noreturn]] void failWith(const std::string& path, const char* step, int error) {
  throw std::runtime_error(path + ": cannot " + step + ": " + std::strerror(error) +
                           " (nothing written under that name)");
}

/// A device or FIFO: there is no half-written file to avoid, only the write to report.
void writeInPlace(const std::string& path, const std::string& content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) failWith(path, "open", errno);
  int error = writeAll(fd, content);
  if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
  if (error != 0) throw std::runtime_error(path + ": cannot write: " + std::strerror(error));
}

}  // namespace

bool isSpecialFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  // Rendered in memory first: the outputs are small (calibrations, reports, CSVs of a session),
  // and a failure of `write` itself (bad input found half way) then never touches the disk.
  std::ostringstream text;
  write(text);
  if (!text) throw std::runtime_error(path + ": cannot render the file's content");
  writeFileAtomically(path, text.str());
}

namespace {

/// Writes `content` to a new temporary file beside `path` and fsyncs it; returns its name. On
/// failure the temporary is removed and the error names `path` and the reason.
std::filesystem::path writeTemporary(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temp = target.parent_path() /
                        ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) failWith(path, ("create " + temp.string()).c_str(), errno);
  int error = writeAll(fd, content);
  // fsync before the rename: otherwise a crash right after can leave an empty file under the name.
  if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL) error = errno;
  if (::close(fd) != 0 && error == 0 && errno != EINTR) error = errno;
  if (error != 0) {
    ::unlink(temp.c_str());
    failWith(path, "write", error);
  }
  return temp;
}

void renameIntoPlace(const std::filesystem::path& temp, const std::string& path) {
  if (::rename(temp.c_str(), path.c_str()) == 0) return;
  const int error = errno;
  ::unlink(temp.c_str());
  failWith(path, "rename the temporary file into place", error);
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  if (isSpecialFile(path)) return writeInPlace(path, content);
  renameIntoPlace(writeTemporary(path, content), path);
}

void writeFilesAtomically(const std::vector<FileContent>& files) {
  std::vector<std::filesystem::path> temps;
  try {
    for (const auto& f : files) temps.push_back(writeTemporary(f.path, f.content));
  } catch (...) {
    for (const auto& t : temps) ::unlink(t.c_str());
    throw;
  }
  // Renames do not allocate space, so they do not fail on a full disk; one that fails anyway
  // (the folder removed meanwhile) reports its file, and the later temporaries go too.
  for (std::size_t i = 0; i < files.size(); ++i) {
    try {
      renameIntoPlace(temps[i], files[i].path);
    } catch (...) {
      for (std::size_t j = i + 1; j < temps.size(); ++j) ::unlink(temps[j].c_str());
      throw;
    }
  }
}

}  // namespace magcal::io
