#pragma once
// Samples as the CSV `magcal stream` writes and `magcal fit/train/evaluate` read: columns t,
// t_device, counter, mag_x.., acc_x.., gyr_x.., roll_deg.., qw.., heading_deg, status, each group
// present only when the protocol carries it (decided by the first sample). Written to a temporary
// file and renamed by close(), so an interrupted run never leaves half a file under the name.
#include <cstdio>
#include <string>
#include <vector>

#include "core/common/sample.h"

namespace magcal::device {

struct CsvColumns {
  bool deviceTime = false, counter = false, mag = false, acc = false, gyr = false, euler = false,
       quaternion = false, heading = false, status = false;
  [[nodiscard]] static CsvColumns of(const Sample& s);
  [[nodiscard]] std::string header() const;
};

/// One CSV row (no newline) for `s` with the given columns; absent values stay empty.
[[nodiscard]] std::string csvRow(const Sample& s, const CsvColumns& columns);

class SampleCsvWriter {
 public:
  /// Throws TransportError if `path`'s temporary file cannot be created.
  explicit SampleCsvWriter(std::string path);
  ~SampleCsvWriter();  ///< without close(), the temporary file is removed
  /// Throws TransportError naming the file and the reason (ENOSPC, EIO, EFBIG) when the write
  /// fails; the temporary file is removed then.
  void write(const Sample& s);
  /// Flushes and renames into place; a file with only a header if nothing was written.
  void close();
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  [[noreturn]] void fail(const char* step);  ///< removes the temporary file, throws with errno
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  bool haveColumns_ = false;
  bool inPlace_ = false;  ///< a device or FIFO (/dev/stdout): no temporary file, no rename
  CsvColumns columns_;
  std::size_t rows_ = 0;
};

}  // namespace magcal::device
