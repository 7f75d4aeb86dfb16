#include "device/codecs/mahrs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/common/input_error.h"
#include "device/codecs/bytes.h"
#include "device/codecs/crc.h"

namespace magcal::codec::mahrs {
namespace {

const char* const kFrameSource = "mahrs frame";
const char* const kImageSource = "mahrs calibration image";
constexpr std::uint8_t kImageMagic[4] = {'M', 'C', 'A', 'L'};
constexpr std::uint16_t kImageVersion = 1;
constexpr std::size_t kImageDoubles = 22;
constexpr std::size_t kImageFixed = 4 + 2 + 2 + kImageDoubles * 8 + 4;  // before the blob

[[noreturn]] void bad(const std::string& what) { throw InputError(kFrameSource, 0, what); }

std::string typeName(Type t) {
  char s[8];
  std::snprintf(s, sizeof s, "0x%02X", static_cast<unsigned>(t));
  return s;
}

void expectSize(Type t, std::size_t got, std::size_t want) {
  if (got != want)
    bad("type " + typeName(t) + " payload is " + std::to_string(got) + " bytes, expected " +
        std::to_string(want));
}

void putString(std::vector<std::uint8_t>& out, const std::string& s, std::size_t max,
               const char* what) {
  if (s.size() > max)
    bad(std::string(what) + " is " + std::to_string(s.size()) + " bytes, at most " +
        std::to_string(max));
  out.push_back(static_cast<std::uint8_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

std::string getString(const std::uint8_t* p, std::size_t size, std::size_t& pos, const char* what) {
  if (pos >= size) bad(std::string("device info ends before ") + what);
  const std::size_t n = p[pos++];
  if (size - pos < n) bad(std::string("device info ") + what + " overruns the payload");
  std::string s(reinterpret_cast<const char*>(p + pos), n);
  pos += n;
  return s;
}

void putVec(std::vector<std::uint8_t>& out, const Eigen::Vector3f& v) {
  for (int i = 0; i < 3; ++i) bytes::putLeFloat(out, v[i]);
}
Eigen::Vector3f getVec(const std::uint8_t* p) {
  return {bytes::bitsToFloat(bytes::le32(p)), bytes::bitsToFloat(bytes::le32(p + 4)),
          bytes::bitsToFloat(bytes::le32(p + 8))};
}

Slot toSlot(std::uint8_t v) {
  if (v > 1) bad("slot " + std::to_string(v) + " is neither staging (0) nor active (1)");
  return static_cast<Slot>(v);
}

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

}  // namespace

const char* errorText(ErrorCode code) {
  switch (code) {
    case ErrorCode::None:
      return "no error";
    case ErrorCode::UnknownType:
      return "frame type not supported";
    case ErrorCode::BadLength:
      return "payload length wrong for its type";
    case ErrorCode::NoTransaction:
      return "no calibration transaction is open";
    case ErrorCode::WrongTransaction:
      return "transaction id does not match the open transaction";
    case ErrorCode::OutOfRange:
      return "offset or length outside the announced image";
    case ErrorCode::TooLarge:
      return "image larger than the device accepts";
    case ErrorCode::Incomplete:
      return "commit before the whole image was written";
    case ErrorCode::CrcMismatch:
      return "staging CRC-32 differs from the announced one";
    case ErrorCode::BadImage:
      return "image content invalid";
    case ErrorCode::FlashError:
      return "device storage write or read failed";
    case ErrorCode::Busy:
      return "another transaction is in progress";
  }
  return "unknown error code";
}

Type typeOf(const Body& body) {
  return std::visit(
      Overload{[](const SensorFrame&) { return Type::Sensor; },
               [](const InfoRequest&) { return Type::InfoRequest; },
               [](const DeviceInfo&) { return Type::Info; },
               [](const CalBegin&) { return Type::CalBegin; },
               [](const CalWrite&) { return Type::CalWrite; },
               [](const CalRead&) { return Type::CalRead; },
               [](const CalData&) { return Type::CalData; },
               [](const CalStatusRequest&) { return Type::CalStatusRequest; },
               [](const CalStatus&) { return Type::CalStatus; },
               [](const CalCommit&) { return Type::CalCommit; },
               [](const CalAbort&) { return Type::CalAbort; }, [](const Ack&) { return Type::Ack; },
               [](const Nack&) { return Type::Nack; }},
      body);
}

std::vector<std::uint8_t> encode(const Body& body, std::uint8_t sequence) {
  std::vector<std::uint8_t> out(kHeaderSize);
  out.reserve(96);
  using namespace bytes;
  std::visit(
      Overload{[&](const SensorFrame& s) {
                 putLe32(out, s.counter);
                 putLe64(out, s.deviceTimeUs);
                 putVec(out, s.mag);
                 putVec(out, s.acc);
                 putVec(out, s.gyr);
                 putLeFloat(out, s.temperatureC);
                 putLe32(out, s.status);
               },
               [&](const InfoRequest&) {},
               [&](const DeviceInfo& d) {
                 putLe16(out, d.protocolVersion);
                 putLe16(out, d.maxChunk);
                 putLe32(out, d.maxImageSize);
                 putString(out, d.model, 64, "model");
                 putString(out, d.serial, 64, "serial");
                 putString(out, d.firmware, 64, "firmware");
               },
               [&](const CalBegin& b) {
                 putLe32(out, b.transaction);
                 putLe32(out, b.imageSize);
                 putLe32(out, b.imageCrc);
               },
               [&](const CalWrite& w) {
                 if (w.data.empty() || w.data.size() > kMaxChunk)
                   bad("CalWrite carries " + std::to_string(w.data.size()) +
                       " bytes, allowed 1..512");
                 putLe32(out, w.transaction);
                 putLe32(out, w.offset);
                 out.insert(out.end(), w.data.begin(), w.data.end());
               },
               [&](const CalRead& r) {
                 putLe32(out, r.transaction);
                 out.push_back(static_cast<std::uint8_t>(r.slot));
                 putLe32(out, r.offset);
                 putLe16(out, r.length);
               },
               [&](const CalData& d) {
                 if (d.data.size() > kMaxChunk)
                   bad("CalData carries " + std::to_string(d.data.size()) + " bytes, at most 512");
                 putLe32(out, d.transaction);
                 out.push_back(static_cast<std::uint8_t>(d.slot));
                 putLe32(out, d.offset);
                 out.insert(out.end(), d.data.begin(), d.data.end());
               },
               [&](const CalStatusRequest&) {},
               [&](const CalStatus& s) {
                 for (std::uint32_t v :
                      {s.activeGeneration, s.activeSize, s.activeCrc, s.stagingTransaction,
                       s.stagingSize, s.stagingWritten, s.stagingCrc})
                   putLe32(out, v);
               },
               [&](const CalCommit& c) {
                 putLe32(out, c.transaction);
                 putLe32(out, c.imageCrc);
               },
               [&](const CalAbort& a) { putLe32(out, a.transaction); },
               [&](const Ack& a) {
                 out.push_back(static_cast<std::uint8_t>(a.type));
                 out.push_back(a.sequence);
               },
               [&](const Nack& n) {
                 out.push_back(static_cast<std::uint8_t>(n.type));
                 out.push_back(n.sequence);
                 putLe16(out, static_cast<std::uint16_t>(n.code));
                 putString(out, n.reason, 128, "nack reason");
               }},
      body);
  const std::size_t length = out.size() - kHeaderSize;
  out[0] = kSync0;
  out[1] = kSync1;
  out[2] = static_cast<std::uint8_t>(length);
  out[3] = static_cast<std::uint8_t>(length >> 8);
  out[4] = static_cast<std::uint8_t>(typeOf(body));
  out[5] = sequence;
  out[6] = crc8(out.data() + 2, 4);
  bytes::putLe32(out, crc32(out.data() + 2, out.size() - 2));
  return out;
}

Body decodeBody(Type type, const std::uint8_t* p, std::size_t size) {
  using namespace bytes;
  switch (type) {
    case Type::Sensor: {
      expectSize(type, size, 56);
      SensorFrame s;
      s.counter = le32(p);
      s.deviceTimeUs = le64(p + 4);
      s.mag = getVec(p + 12);
      s.acc = getVec(p + 24);
      s.gyr = getVec(p + 36);
      s.temperatureC = bitsToFloat(le32(p + 48));
      s.status = le32(p + 52);
      return s;
    }
    case Type::InfoRequest:
      expectSize(type, size, 0);
      return InfoRequest{};
    case Type::Info: {
      if (size < 8) bad("device info payload is " + std::to_string(size) + " bytes, at least 11");
      DeviceInfo d;
      d.protocolVersion = le16(p);
      d.maxChunk = le16(p + 2);
      d.maxImageSize = le32(p + 4);
      std::size_t pos = 8;
      d.model = getString(p, size, pos, "model");
      d.serial = getString(p, size, pos, "serial");
      d.firmware = getString(p, size, pos, "firmware");
      if (pos != size) bad("device info has " + std::to_string(size - pos) + " trailing bytes");
      return d;
    }
    case Type::CalBegin:
      expectSize(type, size, 12);
      return CalBegin{le32(p), le32(p + 4), le32(p + 8)};
    case Type::CalWrite: {
      if (size < 9 || size > 8 + kMaxChunk)
        bad("CalWrite payload is " + std::to_string(size) + " bytes, expected 9..520");
      CalWrite w;
      w.transaction = le32(p);
      w.offset = le32(p + 4);
      w.data.assign(p + 8, p + size);
      return w;
    }
    case Type::CalRead: {
      expectSize(type, size, 11);
      CalRead r;
      r.transaction = le32(p);
      r.slot = toSlot(p[4]);
      r.offset = le32(p + 5);
      r.length = le16(p + 9);
      return r;
    }
    case Type::CalData: {
      if (size < 9 || size > 9 + kMaxChunk)
        bad("CalData payload is " + std::to_string(size) + " bytes, expected 9..521");
      CalData d;
      d.transaction = le32(p);
      d.slot = toSlot(p[4]);
      d.offset = le32(p + 5);
      d.data.assign(p + 9, p + size);
      return d;
    }
    case Type::CalStatusRequest:
      expectSize(type, size, 0);
      return CalStatusRequest{};
    case Type::CalStatus: {
      expectSize(type, size, 28);
      return CalStatus{le32(p),      le32(p + 4),  le32(p + 8), le32(p + 12),
                       le32(p + 16), le32(p + 20), le32(p + 24)};
    }
    case Type::CalCommit:
      expectSize(type, size, 8);
      return CalCommit{le32(p), le32(p + 4)};
    case Type::CalAbort:
      expectSize(type, size, 4);
      return CalAbort{le32(p)};
    case Type::Ack:
      expectSize(type, size, 2);
      return Ack{static_cast<Type>(p[0]), p[1]};
    case Type::Nack: {
      if (size < 5) bad("Nack payload is " + std::to_string(size) + " bytes, at least 5");
      const std::size_t n = p[4];
      if (size != 5 + n) bad("Nack reason length does not match its payload");
      return Nack{static_cast<Type>(p[0]), p[1], static_cast<ErrorCode>(le16(p + 2)),
                  std::string(reinterpret_cast<const char*>(p + 5), n)};
    }
  }
  bad("unknown frame type " + typeName(type));
}

void MahrsDecoder::feed(const std::uint8_t* data, std::size_t size, double hostTime) {
  stats_.bytes += size;
  hostTime_ = hostTime;
  framer_.append(data, size);
  parse(false);
}

void MahrsDecoder::finish() { parse(true); }

void MahrsDecoder::parse(bool final) {
  for (;;) {
    const std::uint8_t* p = framer_.data();
    const std::size_t n = framer_.size();
    if (n == 0) return;
    if (p[0] != kSync0) {
      const void* at = std::memchr(p, kSync0, n);
      const std::size_t skip =
          at ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(at) - p) : n;
      noteSkipped(skip);
      framer_.consume(skip);
      continue;
    }
    auto dropSync = [&] {
      noteSkipped(1);
      framer_.consume(1);
    };
    if (n >= 2 && p[1] != kSync1) {
      dropSync();
      continue;
    }
    if (n < kHeaderSize) {
      if (final) {
        dropSync();
        continue;
      }
      return;
    }
    // The header CRC lets garbage with a sync pair be rejected without waiting for its "payload".
    const std::size_t length = bytes::le16(p + 2);
    if (crc8(p + 2, 4) != p[6] || length > kMaxPayload) {
      dropSync();
      continue;
    }
    const std::size_t total = kHeaderSize + length + kTrailerSize;
    if (n < total) {
      if (final) {
        dropSync();
        continue;
      }
      return;
    }
    if (crc32(p + 2, total - 2 - kTrailerSize) != bytes::le32(p + total - kTrailerSize)) {
      ++stats_.checksumErrors;
      dropSync();
      continue;
    }
    const auto type = static_cast<Type>(p[4]);
    const std::uint8_t sequence = p[5];
    Body body;
    try {
      body = decodeBody(type, p + kHeaderSize, length);
    } catch (const InputError&) {
      ++stats_.malformed;
      noteFrame();
      --stats_.frames;  // intact framing but unusable content: not a decoded frame
      framer_.consume(total);
      continue;
    }
    framer_.consume(total);
    noteFrame();
    if (const auto* s = std::get_if<SensorFrame>(&body)) {
      noteCounter(s->counter, std::uint64_t(1) << 32);
      Sample sample;
      sample.hostTime = hostTime_;
      sample.deviceTime = static_cast<double>(s->deviceTimeUs) * 1e-6;
      sample.counter = s->counter;
      sample.mag = s->mag.cast<double>();
      sample.acc = s->acc.cast<double>();
      sample.gyr = s->gyr.cast<double>();
      sample.temperature = s->temperatureC;
      sample.status = s->status;
      emitSample(std::move(sample));
      if (!emitSensor_) continue;
    }
    emitMessage(Message{hostTime_, sequence, std::move(body)});
  }
}

bool CalibrationImage::operator==(const CalibrationImage& o) const {
  return misalignment == o.misalignment && nonOrthogonality == o.nonOrthogonality &&
         scale == o.scale && softIron == o.softIron && hardIron == o.hardIron &&
         fieldStrengthUt == o.fieldStrengthUt && neuralModel == o.neuralModel;
}

std::vector<std::uint8_t> encodeImage(const CalibrationImage& image) {
  std::vector<std::uint8_t> out(kImageMagic, kImageMagic + 4);
  bytes::putLe16(out, kImageVersion);
  bytes::putLe16(out, 0);  // flags, reserved
  auto put3 = [&](const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) bytes::putLeDouble(out, v[i]);
  };
  put3(image.misalignment);
  put3(image.nonOrthogonality);
  put3(image.scale);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) bytes::putLeDouble(out, image.softIron(r, c));
  put3(image.hardIron);
  bytes::putLeDouble(out, image.fieldStrengthUt);
  bytes::putLe32(out, static_cast<std::uint32_t>(image.neuralModel.size()));
  out.insert(out.end(), image.neuralModel.begin(), image.neuralModel.end());
  bytes::putLe32(out, crc32(out.data(), out.size()));
  return out;
}

CalibrationImage decodeImage(const std::uint8_t* data, std::size_t size) {
  auto fail = [](const std::string& what) { throw InputError(kImageSource, 0, what); };
  if (size < kImageFixed + 4)
    fail("image is " + std::to_string(size) + " bytes, at least " +
         std::to_string(kImageFixed + 4));
  if (std::memcmp(data, kImageMagic, 4) != 0) fail("image does not start with \"MCAL\"");
  const std::uint16_t version = bytes::le16(data + 4);
  if (version != kImageVersion) fail("image version " + std::to_string(version) + ", expected 1");
  const std::uint32_t blob = bytes::le32(data + kImageFixed - 4);
  if (size != kImageFixed + blob + 4)
    fail("image is " + std::to_string(size) + " bytes but its neural model length says " +
         std::to_string(kImageFixed + blob + 4));
  const std::uint32_t stored = bytes::le32(data + size - 4);
  const std::uint32_t actual = crc32(data, size - 4);
  if (stored != actual) {
    char what[80];
    std::snprintf(what, sizeof what, "image CRC-32 is 0x%08X, bytes give 0x%08X", stored, actual);
    fail(what);
  }
  double d[kImageDoubles];
  for (std::size_t i = 0; i < kImageDoubles; ++i) {
    d[i] = bytes::bitsToDouble(bytes::le64(data + 8 + 8 * i));
    if (!std::isfinite(d[i])) fail("image value " + std::to_string(i + 1) + " is not finite");
  }
  CalibrationImage image;
  image.misalignment = Eigen::Vector3d(d[0], d[1], d[2]);
  image.nonOrthogonality = Eigen::Vector3d(d[3], d[4], d[5]);
  image.scale = Eigen::Vector3d(d[6], d[7], d[8]);
  image.softIron << d[9], d[10], d[11], d[12], d[13], d[14], d[15], d[16], d[17];
  image.hardIron = Eigen::Vector3d(d[18], d[19], d[20]);
  image.fieldStrengthUt = d[21];
  image.neuralModel.assign(data + kImageFixed, data + kImageFixed + blob);
  return image;
}

std::vector<CalWrite> chunkImage(std::uint32_t transaction, const std::vector<std::uint8_t>& image,
                                 std::size_t chunk) {
  if (chunk == 0 || chunk > kMaxChunk) chunk = kMaxChunk;
  std::vector<CalWrite> writes;
  for (std::size_t off = 0; off < image.size(); off += chunk) {
    const std::size_t n = std::min(chunk, image.size() - off);
    CalWrite w;
    w.transaction = transaction;
    w.offset = static_cast<std::uint32_t>(off);
    w.data.assign(image.begin() + static_cast<std::ptrdiff_t>(off),
                  image.begin() + static_cast<std::ptrdiff_t>(off + n));
    writes.push_back(std::move(w));
  }
  return writes;
}

}  // namespace magcal::codec::mahrs
