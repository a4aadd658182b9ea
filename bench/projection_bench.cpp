// Run time against error for four projection paths, over the stress ranges; prints a table and
// writes it as CSV plus a PNG plot of error against time.
//
//   projection_bench [--out DIR] [--quick]
//
// Variants (all set up the view with cavern's double Kooima code, then differ in what they round):
//   f32-composed-world  P*M*T composed in double, rounded once; float world-space vertices
//   f32-eye-subtract    float world vertices minus a float eye, float M then float P
//   engine-default      clipFromModel = clipFromEye * eyeFromRoom * roomFromModel in double
//                       (eye subtracted first), rounded once per draw; float model-local
//                       vertices (the rasterizer's transform stage, raster/VertexTransform.h)
//   f64                 double throughout
// Errors are in pixels at a pitch of 1.5625 mm (1920 px across 3 m) against the long-double
// ray-plane ground truth (tests/groundtruth), which shares no code with the engine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "GroundTruth.h"
#include "PlotPng.h"
#include "cavern/base/Percentile.h"
#include "cavern/display/Projection.h"
#include "cavern/math/Quaternion.h"
#include "cavern/raster/VertexTransform.h"

using namespace cavern;

namespace {

constexpr double WALL_W = 3.0, WALL_H = 2.25, PITCH = 3.0 / 1920.0;
constexpr int BATCH = 16;  // vertices per model (draw)

enum Variant { COMPOSED, EYE_SUBTRACT, ENGINE, F64, VARIANTS };
const char* VARIANT_NAMES[VARIANTS] = {"f32-composed-world", "f32-eye-subtract", "engine-default", "f64"};
const unsigned VARIANT_COLOURS[VARIANTS] = {0xD62728, 0xFF7F0E, 0x1F77B4, 0x2CA02C};

struct Case {
  const char* name;
  double offset;  // room frame moved this far from the origin (metres, along a skew direction)
  double units;   // lengths expressed in metres * units (1 = m, 1000 = mm)
  double dMin, dMax;  // eye-to-wall distance range, metres
};

const Case CASES[] = {
    {"metres, d 0.3-3 m", 0, 1, 0.3, 3},         {"millimetres, d 0.3-3 m", 0, 1000, 0.3, 3},
    {"offset 1e3 m", 1e3, 1, 0.3, 3},            {"offset 1e4 m", 1e4, 1, 0.3, 3},
    {"offset 1e6 m", 1e6, 1, 0.3, 3},            {"offset 1e7 m", 1e7, 1, 0.3, 3},
    {"offset 1e4 m in mm", 1e4, 1000, 0.3, 3},   {"eye 1-3 cm from wall", 0, 1, 0.01, 0.03},
    {"eye 0.1-1 mm from wall", 0, 1, 1e-4, 1e-3}, {"eye 1-10 um from wall", 0, 1, 1e-6, 1e-5},
    {"eye 30-100 m away", 0, 1, 30, 100},        {"eye 1-10 km away", 0, 1, 1e3, 1e4},
};

// One model: BATCH points with a local frame (room axes, origin at `origin`), or the wall's own
// frame for the four corners.
struct Model {
  Mat4d roomFromModel{1.0};
  std::vector<Vec3d> room;    // the points in the room frame (double, exact input)
  std::vector<Vec3f> local;   // the points in the model frame, rounded to float
  std::vector<gt::V3> truthRoom;
};

struct Sample {
  Screen screen;
  gt::Wall raw;
  Vec3d eye;
  std::vector<Model> models;
};

struct Result {
  std::vector<double> errors;  // px
  double setupNs = 0, vertexNs = 0;
};

Vec2d pixel(const Vec4d& c, double wPx, double hPx) { return {(c.x / c.w + 1) * 0.5 * wPx, (1 - c.y / c.w) * 0.5 * hPx}; }

Sample makeSample(const Case& cs, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
  const double s = cs.units;
  // A wall turned 30 degrees about up and tilted 5 degrees (not axis-aligned: no exact zeros).
  const Quatd q = quatFromAxisAngle(Vec3d(0, 1, 0), 0.5236) * quatFromAxisAngle(Vec3d(1, 0, 0), 0.0873);
  const Vec3d off = cs.offset * glm::normalize(Vec3d(1, 0.37, -0.61)) * s;
  const Vec3d ex = q * Vec3d(WALL_W * s, 0, 0), ey = q * Vec3d(0, WALL_H * s, 0), n = q * Vec3d(0, 0, 1);
  const Vec3d ll = off + q * Vec3d(-1.5 * s, -1.0 * s, -1.5 * s);
  Sample smp;
  smp.screen = *Screen::fromCorners(ll, ll + ex, ll + ey);
  smp.raw = {{ll.x, ll.y, ll.z}, {ll.x + ex.x, ll.y + ex.y, ll.z + ex.z}, {ll.x + ey.x, ll.y + ey.y, ll.z + ey.z},
             1920, 1440};
  const double d = cs.dMin * std::pow(cs.dMax / cs.dMin, u01(rng)) * s;
  smp.eye = ll + (0.1 + 0.8 * u01(rng)) * ex + (0.1 + 0.8 * u01(rng)) * ey + d * n;
  // Model 0: the wall's corners in the wall's own frame (origin at the centre, axes vr vu vn).
  Model corners;
  const Vec3d centre = smp.screen.centre();
  Mat4d wallFrame(1.0);
  wallFrame[0] = Vec4d(smp.screen.right, 0);
  wallFrame[1] = Vec4d(smp.screen.up, 0);
  wallFrame[2] = Vec4d(smp.screen.normal, 0);
  wallFrame[3] = Vec4d(centre, 1);
  corners.roomFromModel = wallFrame;
  for (const Vec3d& c : {smp.screen.lowerLeft, smp.screen.lowerRight, smp.screen.upperLeft, smp.screen.upperRight()}) {
    corners.room.push_back(c);
    const Vec3d r = c - centre;
    corners.local.push_back(Vec3f(float(glm::dot(r, smp.screen.right)), float(glm::dot(r, smp.screen.up)), 0.0f));
  }
  smp.models.push_back(corners);
  // Models 1..3: batches of points 0.3x to 20x the eye-to-wall distance along rays through the
  // wall, each batch in a frame at its centroid (room axes).
  for (int m = 0; m < 3; ++m) {
    Model b;
    const double f = 0.3 * std::pow(20 / 0.3, u01(rng));
    const Vec3d target = ll + (0.05 + 0.9 * u01(rng)) * ex + (0.05 + 0.9 * u01(rng)) * ey;
    const Vec3d centreB = smp.eye + f * (target - smp.eye);
    const double spread = 0.02 * f * d;
    for (int i = 0; i < BATCH; ++i) b.room.push_back(centreB + spread * Vec3d(u(rng), u(rng), u(rng)));
    b.roomFromModel[3] = Vec4d(centreB, 1);
    for (const Vec3d& p : b.room) b.local.push_back(Vec3f(p - centreB));
    smp.models.push_back(b);
  }
  for (Model& m : smp.models)
    for (const Vec3d& p : m.room) m.truthRoom.push_back({p.x, p.y, p.z});
  return smp;
}

template <class F>
double timeNs(const F& f, int reps) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) f();
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / reps;
}

volatile double gSink = 0;

// Pixel errors of one variant on one sample.
void measure(Variant var, const Sample& smp, std::vector<double>& errors) {
  const ViewSpec v = computeViewSpec(smp.screen, smp.eye, Eye::Mono);
  const double wPx = WALL_W / PITCH, hPx = WALL_H / PITCH;  // 1920 x 1440 whatever the units
  const gt::V3 eyeGt{smp.eye.x, smp.eye.y, smp.eye.z};
  const Mat4f clipFromEyeF(v.clipFromEye);
  const Mat4f clipFromRoomF(v.clipFromEye * v.eyeFromRoom);
  const Mat3f rotF(Mat3d(v.eyeFromRoom));
  const Vec3f eyeF(smp.eye);
  for (const Model& m : smp.models) {
    const Mat4f clipFromModelF(v.clipFromEye * (v.eyeFromRoom * m.roomFromModel));
    for (size_t i = 0; i < m.room.size(); ++i) {
      Vec4d clip;
      switch (var) {
        case COMPOSED: clip = Vec4d(clipFromRoomF * Vec4f(Vec3f(m.room[i]), 1.0f)); break;
        case EYE_SUBTRACT: {
          const Vec3f e = rotF * (Vec3f(m.room[i]) - eyeF);
          clip = Vec4d(clipFromEyeF * Vec4f(e, 1.0f));
          break;
        }
        case ENGINE: clip = Vec4d(raster::clipFromModelPoint(clipFromModelF, m.local[i])); break;
        default: clip = v.clipFromEye * (v.eyeFromRoom * Vec4d(m.room[i], 1.0)); break;
      }
      const Vec2d px = pixel(clip, wPx, hPx);
      const gt::Pixel g = gt::hitPixel(smp.raw, eyeGt, m.truthRoom[i]);
      const double err = std::hypot(px.x - static_cast<double>(g.x), px.y - static_cast<double>(g.y));
      errors.push_back(std::isfinite(err) && clip.w > 0 ? err : 1e9);
    }
  }
}

// Set-up cost per view (projection + what the variant composes per draw), and per-vertex cost of
// the transform stage as the rasterizer runs it: a large vertex array (1M vertices, beyond the
// caches, as in real scenes) read and its clip-space positions stored, float or double.
constexpr size_t STREAM_VERTICES = size_t(1) << 20;

template <class F>
double bestOf(int runs, const F& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) best = std::min(best, f());
  return best;
}

void timeVariant(Variant var, const Sample& smp, Result& r, int reps) {
  static std::vector<Vec3f> worldF, localF;
  static std::vector<Vec3d> worldD;
  static std::vector<Vec4f> outF;
  static std::vector<Vec4d> outD;
  worldF.resize(STREAM_VERTICES);
  localF.resize(STREAM_VERTICES);
  worldD.resize(STREAM_VERTICES);
  outF.resize(STREAM_VERTICES);
  outD.resize(STREAM_VERTICES);
  for (size_t i = 0; i < STREAM_VERTICES; ++i) {
    const Model& m = smp.models[1 + i % 3];
    worldD[i] = m.room[i % BATCH];
    worldF[i] = Vec3f(worldD[i]);
    localF[i] = m.local[i % BATCH];
  }
  const int draws = 8;
  const Mat4d roomFromModel = smp.models[1].roomFromModel;
  r.setupNs = bestOf(5, [&] {
    return timeNs(
        [&] {
          const ViewSpec v = computeViewSpec(smp.screen, smp.eye, Eye::Mono);
          double acc = 0;
          if (var == COMPOSED) acc += Mat4f(v.clipFromEye * v.eyeFromRoom)[3][0];
          else if (var == EYE_SUBTRACT) acc += Mat3f(Mat3d(v.eyeFromRoom))[0][0] + Mat4f(v.clipFromEye)[0][0];
          else if (var == ENGINE)
            for (int k = 0; k < draws; ++k) acc += Mat4f(v.clipFromEye * (v.eyeFromRoom * roomFromModel))[3][k & 3];
          else acc += v.clipFromEye[0][0];
          gSink = gSink + acc;
        },
        reps);
  });
  const ViewSpec v = computeViewSpec(smp.screen, smp.eye, Eye::Mono);
  const Mat4f clipFromEyeF(v.clipFromEye), clipFromRoomF(v.clipFromEye * v.eyeFromRoom);
  const Mat3f rotF(Mat3d(v.eyeFromRoom));
  const Vec3f eyeF(smp.eye);
  const Mat4f clipFromModelF(v.clipFromEye * (v.eyeFromRoom * roomFromModel));
  const Mat4d clipFromRoomD = v.clipFromEye * v.eyeFromRoom;
  const size_t n = STREAM_VERTICES;
  const double total = bestOf(5, [&] {
    return timeNs(
        [&] {
          for (size_t i = 0; i < n; ++i) {
            if (var == COMPOSED) outF[i] = clipFromRoomF * Vec4f(worldF[i], 1.0f);
            else if (var == EYE_SUBTRACT) outF[i] = clipFromEyeF * Vec4f(rotF * (worldF[i] - eyeF), 1.0f);
            else if (var == ENGINE) outF[i] = raster::clipFromModelPoint(clipFromModelF, localF[i]);
            else outD[i] = clipFromRoomD * Vec4d(worldD[i], 1.0);
          }
          gSink = gSink + outF[n / 2].x + outD[n / 3].y;
        },
        1);
  });
  r.vertexNs = total / n;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = ".";
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
    else if (!std::strcmp(argv[i], "--quick")) quick = true;
    else {
      std::fprintf(stderr, "usage: projection_bench [--out DIR] [--quick]\n");
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  std::filesystem::create_directories(out);
  const int samplesPerCase = quick ? 200 : 2000;
  const int reps = quick ? 2000 : 20000;
  std::mt19937_64 rng(20261214);
  std::vector<Result> overall(VARIANTS);
  std::vector<bench::PlotPoint> casePoints;  // p99 error of each variant in each stress range
  std::ofstream csv(out / "projection_bench.csv");
  csv << "case,variant,max_px,p99_px,setup_ns,vertex_ns\n";
  std::printf("%-26s %-20s %12s %12s %10s %10s\n", "case", "variant", "max px", "p99 px", "setup ns", "vertex ns");
  for (const Case& cs : CASES) {
    std::vector<Sample> samples;
    for (int i = 0; i < samplesPerCase; ++i) samples.push_back(makeSample(cs, rng));
    for (int var = 0; var < VARIANTS; ++var) {
      Result r;
      for (const Sample& s : samples) measure(Variant(var), s, r.errors);
      timeVariant(Variant(var), samples[0], r, reps);  // min of 5 runs each
      const double mx = *std::max_element(r.errors.begin(), r.errors.end()), p99 = percentile(r.errors, 99);
      std::printf("%-26s %-20s %12.3e %12.3e %10.1f %10.2f\n", cs.name, VARIANT_NAMES[var], mx, p99, r.setupNs, r.vertexNs);
      csv << '"' << cs.name << "\"," << VARIANT_NAMES[var] << "," << mx << "," << p99 << "," << r.setupNs << ","
          << r.vertexNs << "\n";
      overall[var].errors.insert(overall[var].errors.end(), r.errors.begin(), r.errors.end());
      casePoints.push_back({r.vertexNs, std::max(p99, 1e-16), "", VARIANT_COLOURS[var], false});
      overall[var].setupNs += r.setupNs / std::size(CASES);
      overall[var].vertexNs += r.vertexNs / std::size(CASES);
    }
  }
  std::printf("\n%-26s %-20s %12s %12s %10s %10s  %s\n", "all stress ranges", "variant", "max px", "p99 px", "setup ns",
              "vertex ns", "Pareto");
  std::vector<bench::PlotPoint> pts = casePoints;
  std::vector<bench::LegendEntry> legend;
  std::vector<double> maxErr(VARIANTS);
  for (int var = 0; var < VARIANTS; ++var) maxErr[var] = *std::max_element(overall[var].errors.begin(), overall[var].errors.end());
  for (int var = 0; var < VARIANTS; ++var) {
    const Result& r = overall[var];
    // On the Pareto front when no other variant is both faster per vertex and more accurate.
    bool dominated = false;
    for (int o = 0; o < VARIANTS; ++o)
      if (o != var && overall[o].vertexNs <= r.vertexNs && maxErr[o] <= maxErr[var] &&
          (overall[o].vertexNs < r.vertexNs || maxErr[o] < maxErr[var]))
        dominated = true;
    const double p99 = percentile(r.errors, 99);
    std::printf("%-26s %-20s %12.3e %12.3e %10.1f %10.2f  %s\n", "", VARIANT_NAMES[var], maxErr[var], p99, r.setupNs,
                r.vertexNs, dominated ? "dominated" : "on the front");
    csv << "\"all\"," << VARIANT_NAMES[var] << "," << maxErr[var] << "," << p99 << "," << r.setupNs << "," << r.vertexNs
        << "\n";
    char label[128];
    std::snprintf(label, sizeof label, "%s: p99 %.1e, max %.1e px", VARIANT_NAMES[var], p99, maxErr[var]);
    legend.push_back({label, VARIANT_COLOURS[var]});
  }
  bench::writeScatterPng(out / "projection_bench.png",
                         {"cavern projection: p99 pixel error per stress range vs time per vertex",
                          "ns per projected vertex, 1M-vertex stream (log)", "p99 px error", 900, 600, legend},
                         pts);
  std::printf("\nwrote %s and %s\n", (out / "projection_bench.csv").string().c_str(),
              (out / "projection_bench.png").string().c_str());
  return 0;
}
