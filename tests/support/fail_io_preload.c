/* Test-only LD_PRELOAD shim: makes writes to chosen files fail like a dying disk (EIO) or a full
 * one (ENOSPC), which a file size limit or a small tmpfs cannot show for EIO.
 *
 * Environment (read on every call, so a test sets it for one child process):
 *   MAGCAL_FAIL_IO_PATH   substring of the file's path (resolved through /proc/self/fd) that
 *                         selects the files, or with a trailing '$' the path's end (so a
 *                         database is selected without its journal); unset or empty: no effect.
 *   MAGCAL_FAIL_IO_AFTER  bytes the selected files may take in total (process-wide) before every
 *                         further write fails; the write crossing the budget is cut short to it,
 *                         as a real device error mid-file does. Default 0 (the first write fails).
 *   MAGCAL_FAIL_IO_ERRNO  the errno: a number or EIO / ENOSPC / EFBIG / EDQUOT. Default EIO.
 *   MAGCAL_FAIL_IO_FSYNC  1: fsync/fdatasync of a selected file fails with the errno even when
 *                         every write succeeded (the error a write-back cache reports late).
 * Wrapped: write, pwrite, pwrite64, writev, fsync, fdatasync. Writes glibc makes internally
 * (fwrite/printf) bypass the shim; the project's writers use write(2) or libstdc++/Qt/SQLite, all
 * of which call these through the dynamic linker. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/uio.h>
#include <unistd.h>

static atomic_llong written_to_selected;

static int selected(int fd) {
  const char* pattern = getenv("MAGCAL_FAIL_IO_PATH");
  if (pattern == NULL || pattern[0] == '\0') return 0;
  char link[64];
  char path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  const size_t length = strlen(pattern);
  if (pattern[length - 1] == '$') { /* "hist.db$": the path ends so (not hist.db-journal) */
    const size_t stem = length - 1;
    return (size_t)n >= stem && strncmp(path + n - stem, pattern, stem) == 0;
  }
  return strstr(path, pattern) != NULL;
}

static int chosen_errno(void) {
  const char* text = getenv("MAGCAL_FAIL_IO_ERRNO");
  if (text == NULL || text[0] == '\0' || strcmp(text, "EIO") == 0) return EIO;
  if (strcmp(text, "ENOSPC") == 0) return ENOSPC;
  if (strcmp(text, "EFBIG") == 0) return EFBIG;
  if (strcmp(text, "EDQUOT") == 0) return EDQUOT;
  const int number = atoi(text);
  return number > 0 ? number : EIO;
}

static long long budget(void) {
  const char* text = getenv("MAGCAL_FAIL_IO_AFTER");
  return text ? atoll(text) : 0;
}

/* How many of `count` bytes the next write to `fd` may pass on; -1 (errno set) when none.
 * The budget is reserved here so concurrent writers (the recorder's thread) share it. */
static ssize_t allowed(int fd, size_t count) {
  if (count == 0 || !selected(fd)) return (ssize_t)count;
  const long long limit = budget();
  const long long before = atomic_fetch_add(&written_to_selected, (long long)count);
  if (before >= limit) {
    errno = chosen_errno();
    return -1;
  }
  const long long room = limit - before;
  return (ssize_t)((long long)count < room ? (long long)count : room);
}

/* The wrapped functions of the next library (libc), looked up once. */
typedef ssize_t (*write_fn)(int, const void*, size_t);
typedef ssize_t (*pwrite_fn)(int, const void*, size_t, off_t);
typedef ssize_t (*pwrite64_fn)(int, const void*, size_t, off64_t);
typedef ssize_t (*writev_fn)(int, const struct iovec*, int);
typedef int (*sync_fn)(int);

static void* next_symbol(const char* name) { return dlsym(RTLD_NEXT, name); }

/* dlsym returns an object pointer; POSIX guarantees it converts to a function pointer. */
#define NEXT_AS(var, name, type) \
  static type var = NULL;        \
  if (var == NULL) *(void**)(&var) = next_symbol(name)
#define NEXT(name, type) NEXT_AS(real, name, type)

ssize_t write(int fd, const void* data, size_t count) {
  NEXT("write", write_fn);
  const ssize_t n = allowed(fd, count);
  return n < 0 ? -1 : real(fd, data, (size_t)n);
}

ssize_t pwrite(int fd, const void* data, size_t count, off_t offset) {
  NEXT("pwrite", pwrite_fn);
  const ssize_t n = allowed(fd, count);
  return n < 0 ? -1 : real(fd, data, (size_t)n, offset);
}

ssize_t pwrite64(int fd, const void* data, size_t count, off64_t offset) {
  NEXT("pwrite64", pwrite64_fn);
  const ssize_t n = allowed(fd, count);
  return n < 0 ? -1 : real(fd, data, (size_t)n, offset);
}

ssize_t writev(int fd, const struct iovec* parts, int partCount) {
  NEXT("writev", writev_fn);
  size_t count = 0;
  for (int i = 0; i < partCount; ++i) count += parts[i].iov_len;
  const ssize_t n = allowed(fd, count);
  if (n < 0) return -1;
  if ((size_t)n == count) return real(fd, parts, partCount);
  /* Cut short: pass on the allowed prefix only (callers loop on short writes), through the real
   * write so the budget is not counted twice. */
  NEXT_AS(real_write, "write", write_fn);
  ssize_t done = 0;
  for (int i = 0; i < partCount && done < n; ++i) {
    size_t take = parts[i].iov_len;
    if ((ssize_t)take > n - done) take = (size_t)(n - done);
    const ssize_t w = real_write(fd, parts[i].iov_base, take);
    if (w < 0) return done > 0 ? done : -1;
    done += w;
  }
  return done;
}

static int fsync_fails(int fd) {
  const char* flag = getenv("MAGCAL_FAIL_IO_FSYNC");
  return flag != NULL && strcmp(flag, "1") == 0 && selected(fd);
}

int fsync(int fd) {
  NEXT("fsync", sync_fn);
  if (fsync_fails(fd)) {
    errno = chosen_errno();
    return -1;
  }
  return real(fd);
}

int fdatasync(int fd) {
  NEXT("fdatasync", sync_fn);
  if (fsync_fails(fd)) {
    errno = chosen_errno();
    return -1;
  }
  return real(fd);
}
