#include "device/stream/sample_csv.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "core/io/atomic_write.h"
#include "device/transport/transport.h"

namespace magcal::device {

CsvColumns CsvColumns::of(const Sample& s) {
  CsvColumns c;
  c.deviceTime = !std::isnan(s.deviceTime);
  c.counter = s.counter.has_value();
  c.mag = s.mag.has_value();
  c.acc = s.acc.has_value();
  c.gyr = s.gyr.has_value();
  c.euler = s.eulerDeg.has_value();
  c.quaternion = s.orientation.has_value();
  c.heading = s.headingDeg.has_value();
  c.status = s.status.has_value();
  return c;
}

std::string CsvColumns::header() const {
  std::string h = "t";
  if (deviceTime) h += ",t_device";
  if (counter) h += ",counter";
  if (mag) h += ",mag_x,mag_y,mag_z";
  if (acc) h += ",acc_x,acc_y,acc_z";
  if (gyr) h += ",gyr_x,gyr_y,gyr_z";
  if (euler) h += ",roll_deg,pitch_deg,yaw_deg";
  if (quaternion) h += ",qw,qx,qy,qz";
  if (heading) h += ",heading_deg";
  if (status) h += ",status";
  return h;
}

namespace {

void number(std::string& out, double v, const char* format = "%.9g") {
  char text[40];
  std::snprintf(text, sizeof text, format, v);
  out += ',';
  out += text;
}

void vector3(std::string& out, const std::optional<Eigen::Vector3d>& v) {
  if (!v) {
    out += ",,,";
    return;
  }
  for (int i = 0; i < 3; ++i) number(out, (*v)[i]);
}

}  // namespace

std::string csvRow(const Sample& s, const CsvColumns& c) {
  std::string row;
  char t[40];
  std::snprintf(t, sizeof t, "%.6f", s.hostTime);
  row = t;
  if (c.deviceTime) {
    if (std::isnan(s.deviceTime))
      row += ',';
    else
      number(row, s.deviceTime, "%.6f");
  }
  if (c.counter) row += s.counter ? "," + std::to_string(*s.counter) : ",";
  if (c.mag) vector3(row, s.mag);
  if (c.acc) vector3(row, s.acc);
  if (c.gyr) vector3(row, s.gyr);
  if (c.euler) vector3(row, s.eulerDeg);
  if (c.quaternion) {
    if (s.orientation) {
      number(row, s.orientation->w());
      number(row, s.orientation->x());
      number(row, s.orientation->y());
      number(row, s.orientation->z());
    } else {
      row += ",,,,";
    }
  }
  if (c.heading) {
    if (s.headingDeg)
      number(row, *s.headingDeg);
    else
      row += ',';
  }
  if (c.status) row += s.status ? "," + std::to_string(*s.status) : ",";
  return row;
}

SampleCsvWriter::SampleCsvWriter(std::string path) : path_(std::move(path)), tmp_(path_ + ".part") {
  inPlace_ = io::isSpecialFile(path_);  // e.g. /dev/stdout: written directly, never renamed over
  if (inPlace_) tmp_ = path_;
  file_ = std::fopen(tmp_.c_str(), "w");
  if (!file_) throw TransportError(tmp_ + ": cannot create: " + std::strerror(errno));
}

SampleCsvWriter::~SampleCsvWriter() {
  if (file_) {
    std::fclose(file_);
    if (!inPlace_) ::unlink(tmp_.c_str());
  }
}

void SampleCsvWriter::write(const Sample& s) {
  if (!file_) throw TransportError(path_ + ": the CSV file is already closed");
  std::string text;
  if (!haveColumns_) {
    columns_ = CsvColumns::of(s);
    haveColumns_ = true;
    text = columns_.header() + "\n";
  }
  text += csvRow(s, columns_);
  text += '\n';
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write");
  ++rows_;
}

void SampleCsvWriter::fail(const char* step) {
  const int e = errno;  // before fclose/unlink can change it
  std::fclose(file_);
  file_ = nullptr;
  if (!inPlace_) ::unlink(tmp_.c_str());
  throw TransportError(path_ + ": cannot " + step + " the CSV file: " + std::strerror(e) +
                       (inPlace_ ? "" : " (nothing written under that name)"));
}

void SampleCsvWriter::close() {
  if (!file_) return;
  if (!haveColumns_ && std::fputs("t\n", file_) == EOF) fail("write");
  if (std::fflush(file_) != 0) fail("write");
  if (!inPlace_ && ::fsync(fileno(file_)) != 0) fail("write");
  if (std::fclose(file_) != 0) {
    file_ = nullptr;
    const int e = errno;
    if (inPlace_) throw TransportError(path_ + ": cannot write the CSV file: " + std::strerror(e));
    ::unlink(tmp_.c_str());
    throw TransportError(path_ + ": cannot write the CSV file: " + std::strerror(e));
  }
  file_ = nullptr;
  if (inPlace_) return;
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp_.c_str());
    throw TransportError(path_ + ": cannot rename " + tmp_ + " into place: " + std::strerror(e));
  }
}

}  // namespace magcal::device
