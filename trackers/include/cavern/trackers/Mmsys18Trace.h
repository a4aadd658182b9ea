// Reader for the MMSys'18 multi-viewpoint 360-video head traces and their conversion to Unity's and cavern's axes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cavern/math/Types.h"
#include "cavern/trackers/HeadTrack.h"

namespace cavern {

// Format (Corbillon et al., MMSys 2018, rawNavigationTrace/): space-separated text, first line the
// column names "timestamp viewpoint w x y z", then one row per sample: timestamp in seconds from
// the start, the viewpoint index (integer), and a unit quaternion (w x y z) of head orientation.
// Times must increase strictly; a row that repeats the previous one exactly (same time too) is
// rejected and counted, as are rows with non-finite values or a zero quaternion. Quaternions are
// normalized (signs are kept as written: q and -q are one rotation). Orientation only.
//
// Axes of the quaternions (checked against the upstream rawNavigationTrace/user1_euler.txt, which
// holds the same samples as Euler angles "using the Unity convention"; its columns are labelled
// "yaw pitch roll" but, by their values, hold Unity's eulerAngles x (pitch, + looks down), y (yaw,
// + turns right, the one that sweeps the full circle) and z (roll)): each file quaternion equals
// Rx(-x) * Rz(y) * Ry(-z) of those angles (to 4e-16 on the rows checked; tests/data/tracks holds
// them). So the file's z axis is the vertical (Unity's y): the components are NOT in Unity's axes,
// although the traces come from a Unity player. unityFromMmsys18 maps them to Unity's axes; it is
// exact for a yaw, a pitch or a roll alone. The authors composed the three in another order than
// Unity's (y * x * z), so where the head is both yawed and tilted, pitch and roll can trade a few
// degrees against the Euler file (at 90 degrees of yaw a tilt shows as pitch where the file has roll).
struct Mmsys18Sample {
  double time = 0.0;                          // seconds from the start of the trace
  int viewpoint = 0;                          // index of the video viewpoint being watched
  Quatd fileOrientation{1.0, 0.0, 0.0, 0.0};  // unit, as written (the trace's own axes, above)
};

struct Mmsys18Trace {
  std::string file;
  std::vector<Mmsys18Sample> samples;
  uint64_t rejectedRows = 0;
  std::vector<std::string> warnings;  // one per rejected row (file:line: why), capped like HeadTrack's
};

// Throws InputError (file:line, what is wrong, what would be right) when the text cannot be used.
Mmsys18Trace loadMmsys18Trace(const std::filesystem::path& file);
Mmsys18Trace parseMmsys18Trace(const std::string& text, const std::string& name);

// The trace's quaternion (w, x, y, z) in Unity's axes (left-handed, x right, y up, z forward, the
// head looking along its +z): (w, -x, z, -y). Exact for a single rotation about one axis (yaw
// about Unity +y, pitch about +x, roll about +z, each with Unity's sign); see above for mixtures.
Quatd unityFromMmsys18(const Quatd& file) noexcept;

// Unity's left-handed head orientation (worldFromHead) as a cavern roomFromHead orientation.
// Both Unity frames (world and head: x right, y up, z forward) become cavern frames by mirroring z
// (M = diag(1, 1, -1)): the cavern room is right-handed, y up, with Unity's forward as -z, and the
// cavern head looks along its -z as the convention asks. The rotation matrix is R' = M R M;
// conjugating by a mirror keeps the axis' component in the mirror plane and flips the angle, so
// (w, x, y, z) becomes (w, -x, -y, z). Unity's positive yaw (about +y, turning right) becomes a
// negative rotation about cavern's +y, which also turns the gaze to the right (+x).
Quatd cavernFromUnityOrientation(const Quatd& unity) noexcept;

// Both steps: the trace's quaternion as a cavern roomFromHead orientation, (w, x, -z, -y).
Quatd cavernFromMmsys18(const Quatd& file) noexcept;

// The trace as a cavern head track in a y-up room: orientations by cavernFromMmsys18 (signs made
// continuous), the head held at
// `roomPosition` (metres; the trace has no position). Times as in the trace.
HeadTrack toHeadTrack(const Mmsys18Trace& trace, const Vec3d& roomPosition = Vec3d(0.0));

}  // namespace cavern
