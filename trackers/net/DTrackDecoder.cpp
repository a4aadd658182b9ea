// DTrack ASCII packet decoding: a small tokenizer over one datagram, one parse function per line type.
#include "cavern/trackers/net/DTrackDecoder.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "RotationCheck.h"

namespace cavern {
namespace {

constexpr int MAX_ITEMS = 512;  // bodies per line: DTrack systems track far fewer

// Reads numbers and [...] blocks from one line; any failure sets `ok` false and sticks.
class LineReader {
public:
  explicit LineReader(std::string_view s) : mS(s) {}
  bool ok = true;

  void skipSpace() {
    while (mPos < mS.size() && (mS[mPos] == ' ' || mS[mPos] == '\t')) ++mPos;
  }
  std::string_view token() {
    skipSpace();
    const std::size_t b = mPos;
    while (mPos < mS.size() && mS[mPos] != ' ' && mS[mPos] != '\t' && mS[mPos] != '[' && mS[mPos] != ']') ++mPos;
    return mS.substr(b, mPos - b);
  }
  double number() {
    if (!ok) return 0.0;
    const std::string_view t = token();
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) ok = false;
    return ok ? v : 0.0;
  }
  // A non-negative integer that fits int64 (frame counters, ids, counts, button words).
  int64_t integer() {
    if (!ok) return 0;
    const std::string_view t = token();
    int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size() || v < 0) ok = false;
    return ok ? v : 0;
  }
  bool open() {
    skipSpace();
    if (!ok || mPos >= mS.size() || mS[mPos] != '[') return ok = false;
    ++mPos;
    return true;
  }
  // Skips whatever is left in the block (extra values are allowed) and its ']'.
  void close() {
    if (!ok) return;
    while (mPos < mS.size() && mS[mPos] != ']' && mS[mPos] != '[') ++mPos;
    if (mPos >= mS.size() || mS[mPos] != ']') {
      ok = false;
      return;
    }
    ++mPos;
  }
  // `n` numbers in one block.
  void block(double* out, int n) {
    if (!open()) return;
    for (int i = 0; i < n && ok; ++i) out[i] = number();
    close();
  }

private:
  std::string_view mS;
  std::size_t mPos = 0;
};

struct Decoded {
  std::vector<TrackerMeasurement> bodies;
  bool any = false;  // a known line was seen
  double deviceTime = TrackerMeasurement::NONE;
  double latency = TrackerMeasurement::NONE;
};

// Position (mm) + column-wise matrix into a measurement; false if the matrix is no rotation.
bool setPose(TrackerMeasurement& m, const double loc[3], const double rot[9]) {
  const double limit = 1e7;  // 10 km in mm: anything beyond is garbage, not a room
  for (int i = 0; i < 3; ++i)
    if (!(std::fabs(loc[i]) < limit)) return false;
  m.hasPosition = true;
  m.trackerFromSensor.position = Vec3d(loc[0], loc[1], loc[2]) * 0.001;
  // Column-wise: column 0 is (b0, b1, b2). glm's dmat3 constructor also takes columns in order.
  const Mat3d r(rot[0], rot[1], rot[2], rot[3], rot[4], rot[5], rot[6], rot[7], rot[8]);
  const std::optional<Quatd> q = net::rotationFromMatrix(r);
  if (!q) return false;
  m.hasOrientation = true;
  m.trackerFromSensor.orientation = *q;
  return true;
}

const char* parse6d(LineReader& r, Decoded& d) {
  const int64_t n = r.integer();
  if (!r.ok || n > MAX_ITEMS) return "dtrack: bad 6d count";
  for (int64_t i = 0; i < n; ++i) {
    double idq[2], loc[3], rot[9];
    r.block(idq, 2);
    r.block(loc, 3);
    r.block(rot, 9);
    if (!r.ok) return "dtrack: malformed or truncated 6d line";
    if (idq[0] < 0 || idq[0] != std::floor(idq[0]) || idq[0] >= DTRACK_FLYSTICK_BODY) return "dtrack: bad 6d body id";
    if (idq[1] < 0) continue;  // not tracked
    TrackerMeasurement m;
    m.body = static_cast<uint32_t>(idq[0]);
    if (!setPose(m, loc, rot)) return "dtrack: 6d matrix is not a rotation";
    d.bodies.push_back(m);
  }
  return nullptr;
}

// Old Flystick: [id qu bt]; bt bits 0..7 are buttons, bits 4..7 double as the hat (2 axes).
const char* parse6df(LineReader& r, Decoded& d) {
  const int64_t n = r.integer();
  if (!r.ok || n > MAX_ITEMS) return "dtrack: bad 6df count";
  for (int64_t i = 0; i < n; ++i) {
    double head[3], loc[3], rot[9];
    r.block(head, 3);
    r.block(loc, 3);
    r.block(rot, 9);
    if (!r.ok) return "dtrack: malformed or truncated 6df line";
    if (head[0] < 0 || head[0] != std::floor(head[0]) || head[0] >= (DTRACK_MARKER_BODY - DTRACK_FLYSTICK_BODY))
      return "dtrack: bad 6df id";
    if (head[2] < 0 || head[2] > 255 || head[2] != std::floor(head[2])) return "dtrack: bad 6df button word";
    if (head[1] < 0) continue;
    TrackerMeasurement m;
    m.body = DTRACK_FLYSTICK_BODY + static_cast<uint32_t>(head[0]);
    const uint32_t bt = static_cast<uint32_t>(head[2]);
    m.buttons = bt & 0xffu;
    m.axisCount = 2;
    m.axes[0] = (bt & 0x20u) ? -1.0f : (bt & 0x80u) ? 1.0f : 0.0f;
    m.axes[1] = (bt & 0x10u) ? -1.0f : (bt & 0x40u) ? 1.0f : 0.0f;
    if (!setPose(m, loc, rot)) return "dtrack: 6df matrix is not a rotation";
    d.bodies.push_back(m);
  }
  return nullptr;
}

// New Flystick: ndef n, then per stick [id qu nbt nct][loc][rot][buttonwords... controllers...].
const char* parse6df2(LineReader& r, Decoded& d) {
  (void)r.integer();  // number of defined Flysticks
  const int64_t n = r.integer();
  if (!r.ok || n > MAX_ITEMS) return "dtrack: bad 6df2 count";
  for (int64_t i = 0; i < n; ++i) {
    double head[4], loc[3], rot[9];
    r.block(head, 4);
    r.block(loc, 3);
    r.block(rot, 9);
    if (!r.ok) return "dtrack: malformed or truncated 6df2 line";
    if (head[0] < 0 || head[0] != std::floor(head[0]) || head[0] >= (DTRACK_MARKER_BODY - DTRACK_FLYSTICK_BODY))
      return "dtrack: bad 6df2 id";
    // The SDK's limits: 16 buttons, 8 controllers.
    if (head[2] < 0 || head[2] > 16 || head[2] != std::floor(head[2]) || head[3] < 0 || head[3] > 8 ||
        head[3] != std::floor(head[3]))
      return "dtrack: bad 6df2 button or controller count";
    const int nbt = static_cast<int>(head[2]), nct = static_cast<int>(head[3]);
    const int words = (nbt + 31) / 32;
    TrackerMeasurement m;
    if (!r.open()) return "dtrack: malformed or truncated 6df2 line";
    for (int w = 0; w < words; ++w) {
      const int64_t bits = r.integer();
      if (!r.ok || bits > 0xffffffffLL) return "dtrack: bad 6df2 button word";
      if (w == 0) m.buttons = static_cast<uint32_t>(bits) & (nbt >= 32 ? 0xffffffffu : ((1u << nbt) - 1u));
    }
    for (int c = 0; c < nct; ++c) {
      const double v = r.number();
      if (!r.ok) return "dtrack: malformed or truncated 6df2 line";
      if (c < 6) m.axes[c] = static_cast<float>(std::clamp(v, -1.0, 1.0));
    }
    r.close();
    if (!r.ok) return "dtrack: malformed or truncated 6df2 line";
    m.axisCount = std::min(nct, 6);
    if (head[1] < 0) continue;
    m.body = DTRACK_FLYSTICK_BODY + static_cast<uint32_t>(head[0]);
    if (!setPose(m, loc, rot)) return "dtrack: 6df2 matrix is not a rotation";
    d.bodies.push_back(m);
  }
  return nullptr;
}

const char* parse3d(LineReader& r, Decoded& d) {
  const int64_t n = r.integer();
  if (!r.ok || n > 4 * MAX_ITEMS) return "dtrack: bad 3d count";
  for (int64_t i = 0; i < n; ++i) {
    double idq[2], loc[3];
    r.block(idq, 2);
    r.block(loc, 3);
    if (!r.ok) return "dtrack: malformed or truncated 3d line";
    if (idq[0] < 0 || idq[0] != std::floor(idq[0]) || idq[0] > 1e9) return "dtrack: bad 3d marker id";
    if (idq[1] < 0) continue;
    for (double v : loc)
      if (!(std::fabs(v) < 1e7)) return "dtrack: 3d position out of range";
    TrackerMeasurement m;
    m.body = DTRACK_MARKER_BODY + static_cast<uint32_t>(idq[0]);
    m.hasPosition = true;
    m.trackerFromSensor.position = Vec3d(loc[0], loc[1], loc[2]) * 0.001;
    d.bodies.push_back(m);
  }
  return nullptr;
}

const char* parseLine(std::string_view line, Decoded& d) {
  LineReader r(line);
  const std::string_view tag = r.token();
  if (tag == "fr") {
    (void)r.integer();
    if (!r.ok) return "dtrack: bad fr line";
  } else if (tag == "ts") {
    const double t = r.number();
    if (!r.ok || t < 0.0 || t > 86401.0) return "dtrack: bad ts line";
    d.deviceTime = t;
  } else if (tag == "ts2") {
    const int64_t sec = r.integer(), usec = r.integer(), lat = r.integer();
    if (!r.ok || usec >= 1000000 || sec > (int64_t(1) << 40) || lat > 10000000) return "dtrack: bad ts2 line";
    d.deviceTime = static_cast<double>(sec) + static_cast<double>(usec) * 1e-6;
    d.latency = static_cast<double>(lat) * 1e-6;
  } else if (tag == "6dcal") {
    (void)r.integer();
    if (!r.ok) return "dtrack: bad 6dcal line";
  } else if (tag == "6d") {
    if (const char* e = parse6d(r, d)) return e;
  } else if (tag == "6df") {
    if (const char* e = parse6df(r, d)) return e;
  } else if (tag == "6df2") {
    if (const char* e = parse6df2(r, d)) return e;
  } else if (tag == "3d") {
    if (const char* e = parse3d(r, d)) return e;
  } else {
    return nullptr;  // other and future line types are ignored, as the SDK does
  }
  d.any = true;
  return nullptr;
}

}  // namespace

int decodeDTrackPacket(std::string_view packet, double arrivalTime, std::optional<uint32_t> body,
                       MeasurementSink& sink) {
  if (packet.size() > DTRACK_MAX_PACKET) {
    sink.reject("dtrack: datagram too large");
    return -1;
  }
  if (!std::isfinite(arrivalTime)) {
    sink.reject("dtrack: no arrival time");
    return -1;
  }
  Decoded d;
  std::size_t pos = 0;
  while (pos < packet.size()) {
    std::size_t end = packet.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = packet.size();
    const std::string_view line = packet.substr(pos, end - pos);
    if (line.find('\0') != std::string_view::npos) {
      sink.reject("dtrack: binary data in packet");
      return -1;
    }
    if (const char* why = parseLine(line, d)) {
      sink.reject(why);
      return -1;
    }
    pos = end + 1;
  }
  if (!d.any) {
    sink.reject("dtrack: no DTrack line in packet");
    return -1;
  }
  int pushed = 0;
  for (TrackerMeasurement& m : d.bodies) {
    if (body && m.body != *body) continue;
    m.arrivalTime = arrivalTime;
    m.deviceTime = d.deviceTime;
    m.latency = d.latency;
    m.hostTime = std::isfinite(d.latency) ? arrivalTime - d.latency : arrivalTime;
    sink.push(m);
    ++pushed;
  }
  return pushed;
}

}  // namespace cavern
