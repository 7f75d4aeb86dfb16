#include "device/codecs/nmea.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "device/codecs/text_fields.h"

namespace magcal::codec::nmea {
namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

double wrap360(double deg) {
  double h = std::fmod(deg, 360.0);
  if (h < 0) h += 360.0;
  return h;
}

// Empty field -> nullopt; a field that is not a plain decimal -> failure.
bool optionalNumber(std::string_view f, std::optional<double>& out) {
  out.reset();
  if (f.empty()) return true;
  const char* p = f.data();
  double v = 0;
  if (!text::parseDecimal(p, f.data() + f.size(), v) || p != f.data() + f.size()) return false;
  out = v;
  return true;
}

bool optionalInt(std::string_view f, std::optional<int>& out) {
  out.reset();
  if (f.empty()) return true;
  int v = 0;
  if (!text::parseInts(f, &v, 1)) return false;
  out = v;
  return true;
}

// East positive; a value without E/W is ambiguous and rejected.
bool signedByHemisphere(std::string_view value, std::string_view hemisphere,
                        std::optional<double>& out) {
  if (!optionalNumber(value, out)) return false;
  if (!out) return hemisphere.empty() || hemisphere == "E" || hemisphere == "W";
  if (hemisphere == "E") return true;
  if (hemisphere == "W") {
    *out = -*out;
    return true;
  }
  return false;
}

bool isUtcTime(std::string_view f) {
  // hhmmss.ss or hhmmss.sss (pynmea2's test for the attitude form).
  if (f.size() < 9 || f.size() > 10 || f[6] != '.') return false;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (i != 6 && (f[i] < '0' || f[i] > '9')) return false;
  return true;
}

std::string number(double v, int decimals) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string optionalField(const std::optional<double>& v, int decimals) {
  return v ? number(*v, decimals) : std::string();
}

}  // namespace

void NmeaDecoder::feed(const std::uint8_t* data, std::size_t size, double hostTime) {
  stats_.bytes += size;
  const char* p = reinterpret_cast<const char*>(data);
  const char* end = p + size;
  while (p != end) {
    if (!inSentence_) {
      const char* dollar =
          static_cast<const char*>(std::memchr(p, '$', static_cast<std::size_t>(end - p)));
      std::size_t junk = 0;
      for (const char* q = p; q != (dollar ? dollar : end); ++q)
        if (*q != '\r' && *q != '\n') ++junk;
      noteSkipped(junk);
      if (!dollar) return;
      p = dollar;
      inSentence_ = true;
      line_.clear();
    }
    // Inside a sentence: it ends at CR/LF; a new '$' restarts it (the old one was cut off).
    const char* q = p + (line_.empty() ? 1 : 0);
    while (q != end && *q != '\r' && *q != '\n' && *q != '$') ++q;
    if (q == end) {
      line_.append(p, end);
      if (line_.size() > kMaxSentence) {
        noteSkipped(line_.size());
        line_.clear();
        inSentence_ = false;
      }
      return;
    }
    if (*q == '$') {
      line_.append(p, q);
      noteSkipped(line_.size());
      line_.clear();
      p = q;
      continue;
    }
    if (line_.empty()) {
      handleSentence(p, q, hostTime);
    } else {
      line_.append(p, q);
      handleSentence(line_.data(), line_.data() + line_.size(), hostTime);
    }
    line_.clear();
    inSentence_ = false;
    p = q;
  }
}

void NmeaDecoder::finish() {
  if (inSentence_) noteSkipped(line_.size());
  line_.clear();
  inSentence_ = false;
}

void NmeaDecoder::reset() {
  line_.clear();
  inSentence_ = false;
}

void NmeaDecoder::handleSentence(const char* begin, const char* end, double hostTime) {
  const std::string_view s(begin, static_cast<std::size_t>(end - begin));
  if (s.size() > kMaxSentence) {
    noteSkipped(s.size());
    return;
  }
  // Checksum first, so that a damaged sentence counts as a checksum error, not as unknown.
  const std::size_t star = s.rfind('*');
  if (star == std::string_view::npos || star + 3 != s.size() || hexDigit(s[star + 1]) < 0 ||
      hexDigit(s[star + 2]) < 0) {
    ++stats_.checksumErrors;
    noteSkipped(s.size());
    return;
  }
  std::uint8_t x = 0;
  for (std::size_t i = 1; i < star; ++i) x ^= static_cast<std::uint8_t>(s[i]);
  if (x != (hexDigit(s[star + 1]) << 4 | hexDigit(s[star + 2]))) {
    ++stats_.checksumErrors;
    noteSkipped(s.size());
    return;
  }
  auto m = parseSentence(s);
  if (!m) {
    // A valid sentence of a type we do not use (GGA, PASHR,POS, ...) or with impossible fields.
    noteFrame();
    return;
  }
  noteFrame();
  m->hostTime = hostTime;
  Sample sample;
  sample.hostTime = hostTime;
  sample.headingDeg = m->trueHeadingDeg ? m->trueHeadingDeg : m->magneticHeadingDeg;
  if (m->kind == Kind::PASHR && m->rollDeg && m->pitchDeg && m->trueHeadingDeg)
    sample.eulerDeg = Eigen::Vector3d(*m->rollDeg, *m->pitchDeg, *m->trueHeadingDeg);
  if (sample.headingDeg || sample.eulerDeg) emitSample(std::move(sample));
  emitMessage(std::move(*m));
}

std::optional<Message> parseSentence(std::string_view s) {
  if (s.size() < 7 || s[0] != '$') return std::nullopt;
  const std::size_t star = s.rfind('*');
  const std::string_view body = s.substr(1, (star == std::string_view::npos ? s.size() : star) - 1);
  std::vector<std::string_view> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = body.find(',', start);
    f.push_back(body.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  const std::string_view address = f[0];
  Message m;
  if (address == "PASHR") {
    // Attitude form only: field 1 is a time or field 3 is 'T' (the other forms have a subtype).
    if (f.size() < 6 || !(isUtcTime(f[1]) || f[3] == "T")) return std::nullopt;
    m.kind = Kind::PASHR;
    m.talker = "ASH";
    m.utcTime = std::string(f[1]);
    std::optional<double> heading;
    if (!optionalNumber(f[2], heading) || !heading || !optionalNumber(f[4], m.rollDeg) ||
        !optionalNumber(f[5], m.pitchDeg))
      return std::nullopt;
    m.trueHeadingDeg = wrap360(*heading);
    if (f.size() > 6 && !optionalNumber(f[6], m.heaveM)) return std::nullopt;
    if (f.size() > 7 && !optionalNumber(f[7], m.rollSigmaDeg)) return std::nullopt;
    if (f.size() > 8 && !optionalNumber(f[8], m.pitchSigmaDeg)) return std::nullopt;
    if (f.size() > 9 && !optionalNumber(f[9], m.headingSigmaDeg)) return std::nullopt;
    if (f.size() > 10 && !optionalInt(f[10], m.gnssQuality)) return std::nullopt;
    if (f.size() > 11 && !optionalInt(f[11], m.imuAlignment)) return std::nullopt;
    return m;
  }
  if (address.size() != 5) return std::nullopt;
  m.talker = std::string(address.substr(0, 2));
  const std::string_view type = address.substr(2);
  std::optional<double> v;
  if (type == "HDT" || type == "HDM") {
    if (f.size() < 2 || !optionalNumber(f[1], v) || !v) return std::nullopt;
    const char unit = type == "HDT" ? 'T' : 'M';
    if (f.size() > 2 && !(f[2].empty() || (f[2].size() == 1 && f[2][0] == unit)))
      return std::nullopt;
    if (type == "HDT") {
      m.kind = Kind::HDT;
      m.trueHeadingDeg = wrap360(*v);
    } else {
      m.kind = Kind::HDM;
      m.magneticHeadingDeg = wrap360(*v);
    }
    return m;
  }
  if (type == "HDG") {
    if (f.size() < 6 || !optionalNumber(f[1], v) || !v) return std::nullopt;
    m.kind = Kind::HDG;
    m.sensorHeadingDeg = *v;
    if (!signedByHemisphere(f[2], f[3], m.deviationDeg) ||
        !signedByHemisphere(f[4], f[5], m.variationDeg))
      return std::nullopt;
    // NMEA: magnetic = sensor + easterly deviation; true = magnetic + easterly variation.
    m.magneticHeadingDeg = wrap360(*v + m.deviationDeg.value_or(0.0));
    if (m.variationDeg) m.trueHeadingDeg = wrap360(*m.magneticHeadingDeg + *m.variationDeg);
    return m;
  }
  return std::nullopt;
}

std::string withChecksum(std::string_view body) {
  std::uint8_t x = 0;
  for (char c : body) x ^= static_cast<std::uint8_t>(c);
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", x);
  return "$" + std::string(body) + tail;
}

std::string encodeHdt(double deg, std::string_view talker) {
  return withChecksum(std::string(talker) + "HDT," + number(deg, 2) + ",T");
}

std::string encodeHdm(double deg, std::string_view talker) {
  return withChecksum(std::string(talker) + "HDM," + number(deg, 2) + ",M");
}

std::string encodeHdg(double sensorDeg, std::optional<double> deviation,
                      std::optional<double> variation, std::string_view talker) {
  auto pair = [](const std::optional<double>& v) {
    if (!v) return std::string(",");
    return number(std::fabs(*v), 2) + (*v < 0 ? ",W" : ",E");
  };
  return withChecksum(std::string(talker) + "HDG," + number(sensorDeg, 2) + "," + pair(deviation) +
                      "," + pair(variation));
}

std::string encodePashr(const Message& a) {
  auto intField = [](const std::optional<int>& v) {
    return v ? std::to_string(*v) : std::string();
  };
  return withChecksum("PASHR," + a.utcTime + "," + optionalField(a.trueHeadingDeg, 2) + ",T," +
                      optionalField(a.rollDeg, 2) + "," + optionalField(a.pitchDeg, 2) + "," +
                      optionalField(a.heaveM, 2) + "," + optionalField(a.rollSigmaDeg, 3) + "," +
                      optionalField(a.pitchSigmaDeg, 3) + "," +
                      optionalField(a.headingSigmaDeg, 3) + "," + intField(a.gnssQuality) + "," +
                      intField(a.imuAlignment));
}

}  // namespace magcal::codec::nmea
