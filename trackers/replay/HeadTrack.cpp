// Reading, writing, sampling and re-orienting cavern's CSV head tracks.
#include "cavern/trackers/HeadTrack.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string_view>

#include "TextParsing.h"
#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"

namespace cavern {

namespace {

using namespace trackers_detail;

constexpr std::size_t FIELD_COUNT = 8;
constexpr std::array<std::string_view, FIELD_COUNT> COLUMNS = {"t", "px", "py", "pz", "qw", "qx", "qy", "qz"};
constexpr std::string_view HEADER = "t,px,py,pz,qw,qx,qy,qz";
constexpr std::string_view UP_ADVICE = "add a comment line such as '# up: y' (the room frame's up axis: x, y, z, "
                                       "+x, +y, +z, -x, -y or -z) before the column header";

std::string lowercase(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

// If `body` (a comment without its '#') is an up line, returns what follows "up:".
bool upLineValue(std::string_view body, std::string_view& value) {
  const std::string low = lowercase(body.substr(0, std::min<std::size_t>(body.size(), 8)));
  if (low.rfind("up", 0) != 0) return false;
  std::string_view rest = trim(body.substr(2));
  if (rest.empty() || rest.front() != ':') return false;
  value = trim(rest.substr(1));
  return true;
}

bool looksNumeric(std::string_view field) {
  double v;
  return parseNumber(field, v) != NumberStatus::NOT_A_NUMBER;
}

void appendFixed(std::string& out, double v, int decimals) {
  char buf[512];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec == std::errc()) {
    out.append(buf, r.ptr);
  } else {
    const auto g = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, g.ptr);
  }
}

}  // namespace

HeadTrack parseHeadTrack(const std::string& text, const std::string& name) {
  HeadTrack track;
  track.file = name;

  LineReader reader(text);
  std::string_view line;
  int number = 0;
  int lastLine = 0;
  bool haveUp = false;
  int upLine = 0;
  bool haveHeader = false;
  int headerLine = 0;
  std::string description;
  std::vector<std::string_view> fields;
  fields.reserve(FIELD_COUNT + 4);

  bool havePrev = false;
  std::array<double, FIELD_COUNT> prevRaw{};
  int prevLine = 0;

  auto reject = [&](int lineNo, const std::string& why) {
    ++track.rejectedRows;
    addWarning(track.warnings, HeadTrack::MAX_WARNINGS,
               name + ":" + std::to_string(lineNo) + ": " + why + "; row skipped");
  };

  while (reader.next(line, number)) {
    lastLine = number;
    const std::string_view t = trim(line);
    if (t.empty()) continue;
    if (t.front() == '#') {
      const std::string_view body = trim(t.substr(1));
      std::string_view value;
      if (upLineValue(body, value)) {
        if (haveHeader)
          throw InputError(name, number, "up", "'# up:' line after the column header (line " +
                                                   std::to_string(headerLine) + "); move it before the header");
        const auto axis = parseUpAxis(value);
        if (!axis)
          throw InputError(name, number, "up", "unknown up axis " + quoted(value) +
                                                   "; expected one of x, y, z, +x, +y, +z, -x, -y, -z");
        if (haveUp && *axis != track.up)
          throw InputError(name, number, "up", "second up line says " + upAxisName(*axis) + " but line " +
                                                   std::to_string(upLine) + " says " + upAxisName(track.up) +
                                                   "; keep exactly one '# up:' line");
        haveUp = true;
        upLine = number;
        track.up = *axis;
      } else if (!haveHeader) {
        if (!description.empty()) description += '\n';
        description += body;
      }
      continue;
    }

    if (!haveHeader) {
      if (!haveUp) throw InputError(name, number, "", "missing '# up: <axis>' line; " + std::string(UP_ADVICE));
      splitOn(t, ',', fields);
      bool matches = fields.size() == FIELD_COUNT;
      for (std::size_t i = 0; matches && i < FIELD_COUNT; ++i) matches = lowercase(fields[i]) == COLUMNS[i];
      if (!matches) {
        const bool numeric = !fields.empty() && looksNumeric(fields[0]);
        throw InputError(name, number, "",
                         std::string(numeric ? "missing column header (found a data row " : "wrong column header ") +
                             quoted(t) + (numeric ? ")" : "") + "; expected the line '" + std::string(HEADER) +
                             "' after the comment lines");
      }
      haveHeader = true;
      headerLine = number;
      continue;
    }

    // A data row.
    splitOn(t, ',', fields);
    if (fields.size() != FIELD_COUNT)
      throw InputError(name, number, "",
                       "row has " + std::to_string(fields.size()) + " fields; expected " + std::to_string(FIELD_COUNT) +
                           " (" + std::string(HEADER) + ")");
    std::array<double, FIELD_COUNT> raw{};
    std::string rejectWhy;
    if (const std::size_t i = parseRowNumbers(fields, COLUMNS, raw, rejectWhy); i < FIELD_COUNT)
      throw InputError(name, number, std::string(COLUMNS[i]),
                       (fields[i].empty() ? std::string("empty field") : quoted(fields[i]) + " is not a number") +
                           "; expected a decimal number such as -0.25 (" +
                           (i == 0 ? "seconds" : i < 4 ? "metres" : "quaternion component") + ")");
    if (!rejectWhy.empty()) {
      reject(number, rejectWhy);
      continue;
    }
    const auto q = normalizedRotation(Quatd(raw[4], raw[5], raw[6], raw[7]));
    if (!q) {
      reject(number, "zero quaternion (qw, qx, qy, qz all near 0) is not a rotation");
      continue;
    }
    if (havePrev) {
      if (raw == prevRaw) {
        reject(number, "repeats line " + std::to_string(prevLine) + " exactly (same time and pose)");
        continue;
      }
      requireLaterTime(name, number, COLUMNS[0], raw[0], prevRaw[0], prevLine);
    }
    TrackSample s;
    s.time = raw[0];
    s.pose.position = Vec3d(raw[1], raw[2], raw[3]);
    Quatd qq = *q;
    if (!track.samples.empty() && glm::dot(track.samples.back().pose.orientation, qq) < 0.0) qq = -qq;
    s.pose.orientation = qq;
    track.samples.push_back(s);
    havePrev = true;
    prevRaw = raw;
    prevLine = number;
  }

  const int endLine = std::max(lastLine, 1);
  if (!haveHeader) {
    if (!haveUp) throw InputError(name, endLine, "", "missing '# up: <axis>' line; " + std::string(UP_ADVICE));
    throw InputError(name, endLine, "", "missing column header; expected the line '" + std::string(HEADER) +
                                            "' after the comment lines");
  }
  if (track.samples.empty())
    throw InputError(name, endLine, "",
                     "no valid sample (" + std::to_string(track.rejectedRows) +
                         " rows rejected); expected at least one row with finite values and a non-zero quaternion");
  track.description = std::move(description);
  return track;
}

HeadTrack loadHeadTrack(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(name, 0, "", "is a directory; expected a CSV head track file (" + std::string(HEADER) + ")");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, 0, "", "cannot open the head track file; check the path");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(name, 0, "", "cannot read the head track file");
  return parseHeadTrack(text, name);
}

namespace {

// The location of t in segment i (samples[i].time <= t < samples[i + 1].time).
TrackLocation inSegment(const std::vector<TrackSample>& samples, double t, std::size_t i) noexcept {
  const double t0 = samples[i].time, t1 = samples[i + 1].time;
  const double f = (t - t0) / (t1 - t0);
  if (!(f >= 0.0)) return {i, 0.0};     // NaN (a span that overflows) or rounding below the start
  if (!(f < 1.0)) return {i + 1, 0.0};  // rounded up to the next sample
  return {i, f};
}

}  // namespace

TrackLocation HeadTrack::locate(double t) const noexcept {
  const std::size_t n = samples.size();
  if (n == 0 || !(t > samples.front().time)) return {0, 0.0};
  if (t >= samples.back().time) return {n - 1, 0.0};
  // First sample after t; its predecessor starts the segment (index in [0, n - 2]).
  const auto it = std::upper_bound(samples.begin(), samples.end(), t,
                                   [](double v, const TrackSample& s) { return v < s.time; });
  return inSegment(samples, t, static_cast<std::size_t>(std::distance(samples.begin(), it)) - 1);
}

TrackLocation HeadTrack::locate(double t, std::size_t hint) const noexcept {
  const std::size_t n = samples.size();
  if (n == 0 || !(t > samples.front().time)) return {0, 0.0};
  if (t >= samples.back().time) return {n - 1, 0.0};
  // Here n >= 2 and t0 < t < t(n-1): try the hinted segment and the next two, else search.
  for (std::size_t k = hint; k < hint + 3 && k + 1 < n; ++k)
    if (samples[k].time <= t && t < samples[k + 1].time) return inSegment(samples, t, k);
  return locate(t);
}

Pose HeadTrack::poseAt(TrackLocation where) const noexcept {
  const std::size_t n = samples.size();
  if (n == 0) return Pose{};
  const std::size_t i = std::min(where.index, n - 1);
  const double s = where.fraction;
  if (i == n - 1 || !(s > 0.0)) return samples[i].pose;
  if (!(s < 1.0)) return samples[i + 1].pose;
  const Pose& a = samples[i].pose;
  const Pose& b = samples[i + 1].pose;
  Pose p;
  // (1 - s) a + s b cannot overflow for finite a, b and is exact at both ends.
  p.position = (1.0 - s) * a.position + s * b.position;
  p.orientation = slerpShortest(a.orientation, b.orientation, s);
  return p;
}

HeadTrack HeadTrack::withUp(UpAxis roomUp) const {
  HeadTrack out = *this;
  out.up = roomUp;
  if (roomUp == up) return out;
  const Quatd r = rotationBetweenUpAxes(up, roomUp);
  for (std::size_t i = 0; i < out.samples.size(); ++i) {
    TrackSample& s = out.samples[i];
    s.pose.position = r * s.pose.position;
    const auto q = normalizedRotation(r * s.pose.orientation);
    s.pose.orientation = q ? *q : r * s.pose.orientation;
    // Rounding can tip neighbours that were exactly 90 degrees apart in quaternion space (dot 0)
    // onto opposite hemispheres: keep the signs continuous in the new frame too.
    if (i > 0 && glm::dot(s.pose.orientation, out.samples[i - 1].pose.orientation) < 0.0)
      s.pose.orientation = -s.pose.orientation;
  }
  if (!out.description.empty()) out.description += '\n';
  out.description += "re-expressed for a room with up " + upAxisName(roomUp) + " (rotated from up " + upAxisName(up) + ")";
  return out;
}

std::string formatHeadTrack(const HeadTrack& track, int timeDecimals, int positionDecimals, int quaternionDecimals) {
  std::string out;
  out.reserve(128 + track.description.size() + track.samples.size() * 96);
  std::size_t start = 0;
  while (start < track.description.size() || (start == 0 && !track.description.empty())) {
    std::size_t end = track.description.find('\n', start);
    if (end == std::string::npos) end = track.description.size();
    const std::string_view l(track.description.data() + start, end - start);
    std::string_view v;
    out += '#';
    if (!l.empty()) {
      out += ' ';
      if (upLineValue(l, v)) out += "note, ";  // never a second up line
      out += l;
    }
    out += '\n';
    start = end + 1;
  }
  out += "# up: " + upAxisName(track.up) + "\n";
  out += HEADER;
  out += '\n';
  for (const TrackSample& s : track.samples) {
    appendFixed(out, s.time, timeDecimals);
    for (int k = 0; k < 3; ++k) {
      out += ',';
      appendFixed(out, s.pose.position[k], positionDecimals);
    }
    const Quatd& q = s.pose.orientation;
    for (double c : {q.w, q.x, q.y, q.z}) {
      out += ',';
      appendFixed(out, c, quaternionDecimals);
    }
    out += '\n';
  }
  return out;
}

}  // namespace cavern
