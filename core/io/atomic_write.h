#pragma once
// Files are written to a temporary name beside the target and renamed into place, so a failure
// (bad input found half way, a full disk, a crash) never leaves a half-written output.
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace magcal::io {

/// Calls write(stream) on a temporary file in the target's folder, then renames it to `path`.
/// If write throws or the stream fails, the temporary file is removed and the error propagates
/// (std::runtime_error naming the path and the reason, e.g. ENOSPC, for I/O failures).
/// A special file (isSpecialFile) is written directly instead.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);
void writeFileAtomically(const std::string& path, const std::string& content);

struct FileContent {
  std::string path;
  std::string content;
};

/// A set of files that belong together (the wizard's calibration, session and reports), all or
/// none: each is written to its temporary file first; only when every one is complete are they
/// renamed into place. A failed write removes all the temporaries and throws like
/// writeFileAtomically, naming the file and the reason: no file of the set appears and files
/// already under those names are unchanged. Special files are not supported here.
void writeFilesAtomically(const std::vector<FileContent>& files);

/// True when `path` exists and is not a regular file (a device such as /dev/stdout or /dev/full,
/// a FIFO): such a target is written in place, never replaced by a rename (as root that would
/// put a plain file where the device node was).
[[nodiscard]] bool isSpecialFile(const std::string& path);

}  // namespace magcal::io
