// Format recognition for head tracks (cavern CSV, MMSys'18 traces), conversion at the edge, and the repair report.
#include "cavern/trackers/TrackFormat.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "TextParsing.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/Mmsys18Trace.h"

namespace cavern {
namespace {

using namespace trackers_detail;

constexpr std::string_view CSV_HEADER = "t,px,py,pz,qw,qx,qy,qz";
constexpr std::array<std::string_view, 6> MMSYS_COLUMNS = {"timestamp", "viewpoint", "w", "x", "y", "z"};

// Sign flips between consecutive usable rows of a cavern CSV (the reader makes signs continuous
// without counting them): rows with 8 finite numbers and a non-zero quaternion.
std::size_t csvSignFlips(std::string_view text) {
  LineReader lines(text);
  std::string_view line;
  int number = 0;
  bool header = false, havePrev = false;
  std::array<double, 4> prev{};
  std::vector<std::string_view> fields;
  std::size_t flips = 0;
  while (lines.next(line, number)) {
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    splitOn(t, ',', fields);
    if (fields.size() != 8) continue;
    std::array<double, 8> v{};
    bool ok = true;
    for (int i = 0; i < 8 && ok; ++i) ok = parseNumber(fields[i], v[i]) == NumberStatus::OK && std::isfinite(v[i]);
    if (!ok) continue;
    const std::array<double, 4> q{v[4], v[5], v[6], v[7]};
    if (std::fabs(q[0]) + std::fabs(q[1]) + std::fabs(q[2]) + std::fabs(q[3]) < 1e-12) continue;
    if (havePrev && prev[0] * q[0] + prev[1] * q[1] + prev[2] * q[2] + prev[3] * q[3] < 0.0) {
      ++flips;
      prev = {-q[0], -q[1], -q[2], -q[3]};
    } else {
      prev = q;
    }
    havePrev = true;
  }
  return flips;
}

bool samePose(const Pose& a, const Pose& b) {
  return a.position == b.position && (a.orientation == b.orientation || a.orientation == -b.orientation);
}

}  // namespace

const char* trackFormatName(TrackFormat f) noexcept {
  return f == TrackFormat::Mmsys18 ? "mmsys18" : "cavern-csv";
}

std::optional<TrackFormat> detectTrackFormat(std::string_view text) noexcept {
  LineReader lines(text);
  std::string_view line;
  int number = 0;
  std::vector<std::string_view> fields;
  while (lines.next(line, number)) {
    const std::string_view t = trim(line);
    if (t.empty()) continue;
    if (t.front() == '#') return TrackFormat::CavernCsv;
    std::string compact;
    for (char c : t)
      if (!isSpace(c)) compact += c;
    if (compact == CSV_HEADER) return TrackFormat::CavernCsv;
    splitOnBlanks(t, fields);
    if (fields.size() == MMSYS_COLUMNS.size() && std::equal(fields.begin(), fields.end(), MMSYS_COLUMNS.begin()))
      return TrackFormat::Mmsys18;
    return std::nullopt;
  }
  return std::nullopt;
}

std::string TrackRepairReport::summary() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s track: %zu samples (mean interval %.1f ms); repaired: %llu rows rejected, %zu repeated samples "
                "dropped, %zu quaternion sign flips made continuous; %zu gaps over the threshold (longest %.0f ms at "
                "t = %.3f s)",
                trackFormatName(format), samplesKept, meanInterval * 1e3, (unsigned long long)rejectedRows,
                repeatedSamples, signFlips, gaps, longestGap * 1e3, longestGapAt);
  return buf;
}

LoadedTrack parseAnyTrack(const std::string& text, const std::string& name, const TrackLoadOptions& options) {
  const std::optional<TrackFormat> format = detectTrackFormat(text);
  if (!format) {
    int line = 1;
    LineReader lines(text);
    std::string_view l;
    while (lines.next(l, line) && trim(l).empty()) {
    }
    throw InputError(name, std::max(line, 1), "",
                     "unrecognised head-track format; expected cavern's CSV ('#' comments with '# up: y', then '" +
                         std::string(CSV_HEADER) + "') or an MMSys'18 trace (first line 'timestamp viewpoint w x y z')");
  }
  LoadedTrack out;
  TrackRepairReport& report = out.report;
  report.format = *format;
  bool dropRepeats = options.repeats == TrackLoadOptions::Repeats::Drop;
  if (*format == TrackFormat::CavernCsv) {
    out.track = parseHeadTrack(text, name);
    report.signFlips = csvSignFlips(text);
  } else {
    if (options.repeats == TrackLoadOptions::Repeats::Auto) dropRepeats = true;
    const Mmsys18Trace trace = parseMmsys18Trace(text, name);
    for (std::size_t i = 1; i < trace.samples.size(); ++i)
      if (glm::dot(trace.samples[i].fileOrientation, trace.samples[i - 1].fileOrientation) < 0.0) ++report.signFlips;
    out.track = toHeadTrack(trace, options.roomPosition);
    if (options.neckLever != Vec3d(0.0)) {
      for (TrackSample& s : out.track.samples)
        s.pose.position = options.roomPosition + s.pose.orientation * options.neckLever;
      out.track.description += "; head on a neck pivot";
    }
  }
  // Sign flips of the MMSys'18 conversion: toHeadTrack keeps the hemisphere of the previous
  // sample; the count above is of the file's own quaternions (the conversion keeps dot products).
  if (dropRepeats && out.track.samples.size() > 1) {
    std::vector<TrackSample> kept;
    kept.reserve(out.track.samples.size());
    for (const TrackSample& s : out.track.samples) {
      if (!kept.empty() && samePose(kept.back().pose, s.pose)) {
        ++report.repeatedSamples;
        continue;
      }
      kept.push_back(s);
    }
    out.track.samples = std::move(kept);
  }
  if (options.roomUp != out.track.up) out.track = out.track.withUp(options.roomUp);
  const auto& samples = out.track.samples;
  report.samplesKept = samples.size();
  report.rejectedRows = out.track.rejectedRows;
  report.warnings = out.track.warnings;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double dt = samples[i].time - samples[i - 1].time;
    if (dt > options.gapThreshold) ++report.gaps;
    if (dt > report.longestGap) {
      report.longestGap = dt;
      report.longestGapAt = samples[i - 1].time;
    }
  }
  if (samples.size() > 1) report.meanInterval = out.track.duration() / double(samples.size() - 1);
  return out;
}

LoadedTrack loadAnyTrack(const std::filesystem::path& file, const TrackLoadOptions& options) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(name, 0, "", "is a directory; expected a head-track file (cavern CSV or an MMSys'18 trace)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, 0, "", "cannot open the head-track file; check the path");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(name, 0, "", "cannot read the head-track file");
  return parseAnyTrack(text, name, options);
}

}  // namespace cavern
