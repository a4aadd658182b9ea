// Reading MMSys'18 head-orientation traces and converting their orientations to Unity's and cavern's axes.
#include "cavern/trackers/Mmsys18Trace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>

#include "TextParsing.h"
#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"

namespace cavern {

namespace {

using namespace trackers_detail;

constexpr std::size_t FIELD_COUNT = 6;
constexpr std::array<std::string_view, FIELD_COUNT> COLUMNS = {"timestamp", "viewpoint", "w", "x", "y", "z"};
constexpr std::string_view HEADER = "timestamp viewpoint w x y z";

}  // namespace

Quatd unityFromMmsys18(const Quatd& file) noexcept { return Quatd(file.w, -file.x, file.z, -file.y); }

Quatd cavernFromUnityOrientation(const Quatd& unity) noexcept {
  return Quatd(unity.w, -unity.x, -unity.y, unity.z);
}

Quatd cavernFromMmsys18(const Quatd& file) noexcept { return cavernFromUnityOrientation(unityFromMmsys18(file)); }

Mmsys18Trace parseMmsys18Trace(const std::string& text, const std::string& name) {
  Mmsys18Trace trace;
  trace.file = name;
  LineReader reader(text);
  std::string_view line;
  int number = 0, lastLine = 0;
  bool haveHeader = false;
  bool havePrev = false;
  std::array<double, FIELD_COUNT> prevRaw{};
  int prevLine = 0;
  std::vector<std::string_view> fields;

  auto reject = [&](int lineNo, const std::string& why) {
    ++trace.rejectedRows;
    addWarning(trace.warnings, HeadTrack::MAX_WARNINGS,
               name + ":" + std::to_string(lineNo) + ": " + why + "; row skipped");
  };

  while (reader.next(line, number)) {
    lastLine = number;
    const std::string_view t = trim(line);
    if (t.empty()) continue;
    splitOnBlanks(t, fields);
    if (!haveHeader) {
      bool matches = fields.size() == FIELD_COUNT;
      for (std::size_t i = 0; matches && i < FIELD_COUNT; ++i) matches = fields[i] == COLUMNS[i];
      if (!matches)
        throw InputError(name, number, "",
                         "wrong or missing column header " + quoted(t) + "; expected the first line '" +
                             std::string(HEADER) + "' (an MMSys'18 head-orientation trace)");
      haveHeader = true;
      continue;
    }
    if (fields.size() != FIELD_COUNT)
      throw InputError(name, number, "",
                       "row has " + std::to_string(fields.size()) + " fields; expected " +
                           std::to_string(FIELD_COUNT) + " separated by spaces (" + std::string(HEADER) + ")");
    std::array<double, FIELD_COUNT> raw{};
    std::string rejectWhy;
    if (const std::size_t i = parseRowNumbers(fields, COLUMNS, raw, rejectWhy); i < FIELD_COUNT)
      throw InputError(name, number, std::string(COLUMNS[i]),
                       quoted(fields[i]) + " is not a number; expected a decimal number such as 0.25");
    if (!rejectWhy.empty()) {
      reject(number, rejectWhy);
      continue;
    }
    if (raw[1] != std::floor(raw[1]) || std::abs(raw[1]) > 1e9)
      throw InputError(name, number, "viewpoint",
                       quoted(fields[1]) + " is not a viewpoint index; expected a whole number such as 0");
    const auto q = normalizedRotation(Quatd(raw[2], raw[3], raw[4], raw[5]));
    if (!q) {
      reject(number, "zero quaternion (w, x, y, z all near 0) is not a rotation");
      continue;
    }
    if (havePrev) {
      if (raw == prevRaw) {
        reject(number, "repeats line " + std::to_string(prevLine) + " exactly (same time and orientation)");
        continue;
      }
      requireLaterTime(name, number, COLUMNS[0], raw[0], prevRaw[0], prevLine);
    }
    Mmsys18Sample s;
    s.time = raw[0];
    s.viewpoint = static_cast<int>(raw[1]);
    s.fileOrientation = *q;
    trace.samples.push_back(s);
    havePrev = true;
    prevRaw = raw;
    prevLine = number;
  }
  const int endLine = std::max(lastLine, 1);
  if (!haveHeader)
    throw InputError(name, endLine, "", "empty trace; expected the first line '" + std::string(HEADER) + "'");
  if (trace.samples.empty())
    throw InputError(name, endLine, "",
                     "no valid sample (" + std::to_string(trace.rejectedRows) +
                         " rows rejected); expected at least one row with finite values and a non-zero quaternion");
  return trace;
}

Mmsys18Trace loadMmsys18Trace(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(name, 0, "", "is a directory; expected an MMSys'18 trace file (" + std::string(HEADER) + ")");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, 0, "", "cannot open the trace file; check the path");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(name, 0, "", "cannot read the trace file");
  return parseMmsys18Trace(text, name);
}

HeadTrack toHeadTrack(const Mmsys18Trace& trace, const Vec3d& roomPosition) {
  HeadTrack track;
  track.file = trace.file;
  track.up = UpAxis::PosY;
  track.description = "converted from the MMSys'18 trace " + trace.file +
                      " (orientation only; the trace's axes mapped to Unity's, then z mirrored to cavern's right-handed frame)";
  track.rejectedRows = trace.rejectedRows;
  track.warnings = trace.warnings;
  track.samples.reserve(trace.samples.size());
  for (const Mmsys18Sample& m : trace.samples) {
    TrackSample s;
    s.time = m.time;
    s.pose.position = roomPosition;
    Quatd q = cavernFromMmsys18(m.fileOrientation);
    if (!track.samples.empty() && glm::dot(track.samples.back().pose.orientation, q) < 0.0) q = -q;
    s.pose.orientation = q;
    track.samples.push_back(s);
  }
  return track;
}

}  // namespace cavern
