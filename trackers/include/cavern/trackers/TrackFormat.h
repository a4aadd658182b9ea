// Loads a head track whatever its format (cavern CSV or an MMSys'18 orientation trace), recognised by content, with a repair report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cavern/math/UpAxis.h"
#include "cavern/trackers/HeadTrack.h"

namespace cavern {

enum class TrackFormat {
  CavernCsv,  // HeadTrack.h: '#' comments with "# up:", then "t,px,py,pz,qw,qx,qy,qz"
  Mmsys18,    // Mmsys18Trace.h: first line "timestamp viewpoint w x y z", Unity-recorded orientations
};

const char* trackFormatName(TrackFormat f) noexcept;  // "cavern-csv", "mmsys18"

// Recognises the format from the text's first meaningful line (after a UTF-8 BOM and blank lines):
// a '#' comment or the CSV column header -> CavernCsv; the six MMSys'18 column names -> Mmsys18.
std::optional<TrackFormat> detectTrackFormat(std::string_view text) noexcept;

struct TrackLoadOptions {
  // Orientation-only formats (MMSys'18): the head's pivot in the room (metres) and the head
  // origin's offset from that pivot in head coordinates (neck model). The head origin is at
  // roomPosition + R * neckLever; zero lever: the head turns in place.
  Vec3d roomPosition{0.0};
  Vec3d neckLever{0.0};
  // Samples that repeat the previous pose at a later time: a tracker that missed an update.
  // Auto drops them from MMSys'18 traces (they hold 7 % repeats while the head moves) and keeps
  // them in cavern CSV (a recording's own data: a still head may repeat a pose).
  enum class Repeats { Auto, Keep, Drop };
  Repeats repeats = Repeats::Auto;
  double gapThreshold = 0.1;  // seconds: longer intervals between samples are reported as gaps
  UpAxis roomUp = UpAxis::PosY;  // the returned track's up axis (HeadTrack::withUp)
};

// What loading changed or found, for `cavern replay` to print.
struct TrackRepairReport {
  TrackFormat format = TrackFormat::CavernCsv;
  std::size_t samplesKept = 0;
  uint64_t rejectedRows = 0;         // rows the parser dropped: non-finite, zero quaternion, exact duplicates
  std::size_t repeatedSamples = 0;   // later samples repeating the previous pose, dropped
  std::size_t signFlips = 0;         // quaternions negated to keep the sign continuous (q and -q: one rotation)
  std::size_t gaps = 0;              // intervals longer than gapThreshold (kept; replay interpolates across)
  double longestGap = 0.0;           // seconds
  double longestGapAt = 0.0;         // track time where it starts
  double meanInterval = 0.0;         // seconds between kept samples
  std::vector<std::string> warnings; // the parser's per-row warnings (file:line: why), capped
  bool repaired() const noexcept { return rejectedRows || repeatedSamples || signFlips; }
  std::string summary() const;       // one line: format, samples, each repair and gap count
};

struct LoadedTrack {
  HeadTrack track;
  TrackRepairReport report;
};

// Throws InputError (file:line, what is wrong, which formats are known) on an unknown format or
// on the format's own errors.
LoadedTrack loadAnyTrack(const std::filesystem::path& file, const TrackLoadOptions& options = {});
LoadedTrack parseAnyTrack(const std::string& text, const std::string& name, const TrackLoadOptions& options = {});

}  // namespace cavern
