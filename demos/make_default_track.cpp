// Generates trackers/data/default_track.csv: a viewer walking about the cave4 CAVE, looking at every wall and the floor.
//
// Deterministic (no random numbers): a scripted walk and gaze through keyframes, interpolated per
// channel with monotone cubic Hermite splines (PCHIP: C1, never overshooting a keyframe, so the
// path stays inside the keyframes' bounds), plus small natural head motion taken from real
// recorded head orientation (the MMSys'18 excerpt in trackers/data/mmsys18/, MIT licence).
//
//   demo_make_default_track [--excerpt PATH] [--out PATH]
// Without --out the CSV goes to stdout; a summary (speeds, bounds) always goes to stderr.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "cavern/base/Error.h"
#include "cavern/math/Quaternion.h"
#include "cavern/trackers/HeadTrack.h"
#include "cavern/trackers/Mmsys18Trace.h"

namespace {

using cavern::Quatd;
using cavern::Vec3d;

constexpr double RATE_HZ = 60.0;
constexpr double DURATION_S = 20.0;
constexpr double DEG = std::numbers::pi / 180.0;
// The eyes' midpoint (the head frame's origin) relative to the neck pivot the head turns about, in
// head coordinates (metres): 0.10 m above and 0.08 m in front.
const Vec3d EYES_FROM_NECK(0.0, 0.10, -0.08);
constexpr double NECK_HEIGHT = 0.55;  // m above the room origin: eyes at 0.65 m (1.65 m above the floor)
// Natural motion: seconds [EXCERPT_START_S, EXCERPT_START_S + DURATION_S] of the excerpt, minus its
// Gaussian-weighted running mean (sigma HIGHPASS_SIGMA_S, over +-3 sigma), rotation vector x JITTER_SCALE.
constexpr double EXCERPT_START_S = 10.0;
constexpr double HIGHPASS_SIGMA_S = 0.25;
constexpr double JITTER_SCALE = 0.35;

// One keyframe of the script: neck pivot x, z (m, room frame) and gaze yaw, pitch (degrees; yaw
// positive turns left about +y, pitch positive looks up), at time t (s).
struct Key {
  double t, x, z, yawDeg, pitchDeg;
};
// What the viewer does: front wall, left wall, right wall, the floor, the front wall again.
constexpr std::array<Key, 12> KEYS = {{
    {0.0, 0.00, 0.80, 0.0, -5.0},     // enters at the open back, looking at the front wall
    {2.0, 0.00, 0.75, 0.0, -3.0},
    {5.0, -0.10, 0.10, 5.0, 0.0},     // walks to the centre, front wall
    {7.0, -0.35, 0.00, 80.0, 0.0},    // turns to the left wall
    {9.0, -0.55, -0.20, 85.0, 5.0},
    {10.5, -0.40, -0.35, 30.0, 0.0},
    {12.0, 0.10, -0.40, -70.0, 0.0},  // turns to the right wall
    {13.5, 0.55, -0.20, -90.0, 0.0},
    {15.0, 0.60, 0.15, -60.0, -35.0}, // starts looking down
    {16.5, 0.35, 0.40, -20.0, -60.0}, // the floor
    {18.0, 0.10, 0.45, 0.0, -55.0},
    {20.0, 0.00, 0.40, 0.0, -5.0},    // back to the front wall
}};

// Monotone cubic Hermite interpolation (Fritsch-Carlson / PCHIP slopes, zero slope at both ends).
class Pchip {
public:
  Pchip(std::vector<double> t, std::vector<double> y) : mT(std::move(t)), mY(std::move(y)), mD(mT.size(), 0.0) {
    const std::size_t n = mT.size();
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double h0 = mT[k] - mT[k - 1], h1 = mT[k + 1] - mT[k];
      const double d0 = (mY[k] - mY[k - 1]) / h0, d1 = (mY[k + 1] - mY[k]) / h1;
      if (d0 * d1 <= 0.0) continue;  // a local extremum or a flat piece: zero slope, no overshoot
      const double w1 = 2.0 * h1 + h0, w2 = h1 + 2.0 * h0;
      mD[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
    }
  }
  double operator()(double t) const {
    if (t <= mT.front()) return mY.front();
    if (t >= mT.back()) return mY.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(mT.begin(), mT.end(), t) - mT.begin()) - 1;
    const double h = mT[k + 1] - mT[k], s = (t - mT[k]) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    return h00 * mY[k] + h10 * h * mD[k] + h01 * mY[k + 1] + h11 * h * mD[k + 1];
  }

private:
  std::vector<double> mT, mY, mD;
};

Pchip channel(double Key::*member) {
  std::vector<double> t, y;
  for (const Key& k : KEYS) {
    t.push_back(k.t);
    y.push_back(k.*member);
  }
  return Pchip(t, y);
}

// Rotation vector (axis * angle, radians) of a unit quaternion, on the short arc.
Vec3d rotationVector(Quatd q) {
  if (q.w < 0.0) q = -q;
  const Vec3d v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-15) return Vec3d(0.0);
  return v * (2.0 * std::atan2(s, q.w) / s);
}

Quatd fromRotationVector(const Vec3d& r) {
  const double a = glm::length(r);
  if (a < 1e-15) return Quatd(1, 0, 0, 0);
  return cavern::quatFromAxisAngle(r / a, a);
}

double angleBetween(const Quatd& a, const Quatd& b) {
  const double c = std::min(1.0, std::abs(glm::dot(a, b)));
  return 2.0 * std::acos(c);
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path excerpt =
      std::filesystem::path(__FILE__).parent_path().parent_path() / "trackers/data/mmsys18/user1_first60s.txt";
  std::filesystem::path out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--excerpt" || a == "--out") && i + 1 < argc) {
      (a == "--excerpt" ? excerpt : out) = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: demo_make_default_track [--excerpt PATH] [--out PATH]\n"
                   "Writes cavern's default head track (CSV) to PATH or stdout; see trackers/data/default_track.csv.\n";
      return 0;
    } else {
      std::cerr << "demo_make_default_track: unknown argument '" << a << "'; try --help\n";
      return 2;
    }
  }

  cavern::HeadTrack real;
  try {
    real = cavern::toHeadTrack(cavern::loadMmsys18Trace(excerpt));
  } catch (const cavern::Error& e) {
    std::cerr << "demo_make_default_track: " << e.what() << "\n(give the MMSys'18 excerpt with --excerpt PATH)\n";
    return 1;
  }
  if (real.samples.back().time < EXCERPT_START_S + DURATION_S + 4.0 * HIGHPASS_SIGMA_S) {
    std::cerr << "demo_make_default_track: " << excerpt.string() << " is too short; expected at least "
              << EXCERPT_START_S + DURATION_S + 1.0 << " s of head motion\n";
    return 1;
  }

  const Pchip px = channel(&Key::x), pz = channel(&Key::z), yaw = channel(&Key::yawDeg), pitch = channel(&Key::pitchDeg);
  const int count = static_cast<int>(std::lround(DURATION_S * RATE_HZ)) + 1;
  const int halfWindow = static_cast<int>(std::lround(3.0 * HIGHPASS_SIGMA_S * RATE_HZ));

  cavern::HeadTrack track;
  track.up = cavern::UpAxis::PosY;
  double jitterSumSq = 0.0, jitterMax = 0.0;
  for (int k = 0; k < count; ++k) {
    const double t = k / RATE_HZ;
    // Natural motion: the real orientation relative to its running mean, in head coordinates.
    const double tr = EXCERPT_START_S + t;
    const Quatd q = real.poseAt(tr).orientation;
    Quatd sum(0, 0, 0, 0);
    for (int j = -halfWindow; j <= halfWindow; ++j) {
      const double dt = j / RATE_HZ;
      Quatd qj = real.poseAt(tr + dt).orientation;
      if (glm::dot(qj, q) < 0.0) qj = -qj;
      const double w = std::exp(-0.5 * (dt / HIGHPASS_SIGMA_S) * (dt / HIGHPASS_SIGMA_S));
      sum = Quatd(sum.w + w * qj.w, sum.x + w * qj.x, sum.y + w * qj.y, sum.z + w * qj.z);
    }
    const Quatd mean = *cavern::normalizedRotation(sum);
    const Vec3d jitter = JITTER_SCALE * rotationVector(glm::conjugate(mean) * q);
    const double jitterAngle = glm::length(jitter);
    jitterSumSq += jitterAngle * jitterAngle;
    jitterMax = std::max(jitterMax, jitterAngle);

    const Quatd gaze = cavern::quatFromAxisAngle(Vec3d(0, 1, 0), yaw(t) * DEG) *
                       cavern::quatFromAxisAngle(Vec3d(1, 0, 0), pitch(t) * DEG);
    cavern::TrackSample s;
    s.time = t;
    s.pose.orientation = *cavern::normalizedRotation(gaze * fromRotationVector(jitter));
    s.pose.position = Vec3d(px(t), NECK_HEIGHT, pz(t)) + s.pose.orientation * EYES_FROM_NECK;
    track.samples.push_back(s);
  }

  // Checks and summary: bounds, speeds.
  double maxSpeed = 0.0, maxAngular = 0.0, maxAbsXZ = 0.0, minY = 1e9, maxY = -1e9;
  for (std::size_t i = 0; i < track.samples.size(); ++i) {
    const auto& p = track.samples[i].pose;
    maxAbsXZ = std::max({maxAbsXZ, std::abs(p.position.x), std::abs(p.position.z)});
    minY = std::min(minY, p.position.y);
    maxY = std::max(maxY, p.position.y);
    if (i == 0) continue;
    const auto& a = track.samples[i - 1];
    const double dt = track.samples[i].time - a.time;
    maxSpeed = std::max(maxSpeed, glm::length(p.position - a.pose.position) / dt);
    maxAngular = std::max(maxAngular, angleBetween(p.orientation, a.pose.orientation) / dt);
  }
  const double jitterRms = std::sqrt(jitterSumSq / count);

  std::string keys;
  for (const Key& k : KEYS)
    keys += "  t " + fixed(k.t, 1) + ": neck x " + fixed(k.x, 2) + " z " + fixed(k.z, 2) + ", yaw " +
            fixed(k.yawDeg, 0) + ", pitch " + fixed(k.pitchDeg, 0) + "\n";
  track.description =
      "cavern default head track: a viewer walking about the cave4 CAVE (display_configs/cave4.json), looking at\n"
      "the front wall, the left wall, the right wall, the floor and the front wall again.\n"
      "Room frame: cave4's (origin at the CAVE centre 1.0 m above the floor, y up, right-handed, metres; front wall\n"
      "z = -1.5, left x = -1.5, right x = +1.5, floor y = -1). Rows: roomFromHead (head x right ear, y up, looking\n"
      "along -z, origin between the eyes), seconds and metres, quaternion w x y z.\n"
      "Made by demos/make_default_track.cpp (target demo_make_default_track), deterministic, no random numbers:\n"
      "  demo_make_default_track --out trackers/data/default_track.csv\n"
      "Parameters: " + fixed(RATE_HZ, 0) + " Hz for " + fixed(DURATION_S, 0) + " s; the neck pivot at height " +
      fixed(NECK_HEIGHT, 2) + " m moves and the gaze turns through\n"
      "these keyframes (yaw degrees about +y, positive turns left; pitch degrees, positive looks up), each channel a\n"
      "monotone cubic (PCHIP) spline with zero end slopes:\n" + keys +
      "orientation = Ry(yaw) * Rx(pitch) * natural; eyes 0.10 m above and 0.08 m in front of the neck pivot.\n"
      "Natural head motion: real head orientation, seconds " + fixed(EXCERPT_START_S, 0) + " to " +
      fixed(EXCERPT_START_S + DURATION_S, 0) + " of trackers/data/mmsys18/user1_first60s.txt,\n"
      "converted with cavernFromMmsys18, minus its Gaussian-weighted running mean (sigma " + fixed(HIGHPASS_SIGMA_S, 2) +
      " s), rotation vector scaled by " + fixed(JITTER_SCALE, 2) + "\n"
      "(natural motion rms " + fixed(jitterRms / DEG, 2) + " deg, max " + fixed(jitterMax / DEG, 2) +
      " deg). Measured: max speed " + fixed(maxSpeed, 2) + " m/s, max angular speed " + fixed(maxAngular / DEG, 0) +
      " deg/s,\n"
      "|x|, |z| <= " + fixed(maxAbsXZ, 3) + " m, head height " + fixed(minY, 3) + " to " + fixed(maxY, 3) + " m.\n"
      "Real-motion source: X. Corbillon, F. De Simone, G. Simon, P. Frossard, \"Dynamic Adaptive Streaming for\n"
      "Multi-Viewpoint Omnidirectional Videos\", ACM MMSys 2018; github.com/xmar/MultiViewpoint360_MMSys18,\n"
      "rawNavigationTrace/user1_quaternion.txt. MIT licence, Copyright (c) 2018 Xavier Corbillon\n"
      "(trackers/data/mmsys18/LICENSE).";

  const std::string csv = cavern::formatHeadTrack(track, 6, 6, 9);
  std::cerr << "demo_make_default_track: " << track.samples.size() << " samples, max speed " << fixed(maxSpeed, 3)
            << " m/s, max angular speed " << fixed(maxAngular / DEG, 1) << " deg/s, |x|,|z| <= " << fixed(maxAbsXZ, 3)
            << " m, height " << fixed(minY, 3) << ".." << fixed(maxY, 3) << " m, natural motion rms "
            << fixed(jitterRms / DEG, 2) << " deg max " << fixed(jitterMax / DEG, 2) << " deg, " << csv.size()
            << " bytes\n";
  if (maxAbsXZ > 1.1 || maxSpeed > 1.5 || maxAngular > 300.0 * DEG) {
    std::cerr << "demo_make_default_track: the track leaves its limits (|x|,|z| <= 1.1 m, speed < 1.5 m/s, "
                 "angular speed < 300 deg/s); change the keyframes or JITTER_SCALE\n";
    return 1;
  }
  if (out.empty()) {
    std::cout << csv;
  } else {
    std::ofstream f(out, std::ios::binary);
    f << csv;
    if (!f) {
      std::cerr << "demo_make_default_track: cannot write " << out.string() << "\n";
      return 1;
    }
  }
  return 0;
}
