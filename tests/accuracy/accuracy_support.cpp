// Shared machinery for the accuracy suite (see accuracy_support.h): walls, eyes, float path, figures.
#include "accuracy_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cavern/math/Quaternion.h"

namespace cavern::accuracy {

namespace {

constexpr double DEG = 3.14159265358979323846 / 180.0;
constexpr gt::Real DEG_L = 3.141592653589793238462643383279502884L / 180.0L;
constexpr double INF = std::numeric_limits<double>::infinity();

Mat4d translation(const Vec3d& t) {
  Mat4d m(1.0);
  m[3] = Vec4d(t, 1.0);
  return m;
}

double logUniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  return lo * std::pow(hi / lo, u01(rng));
}

}  // namespace

gt::V3 toGt(const Vec3d& v) { return {v.x, v.y, v.z}; }
Vec3d fromGt(const gt::V3& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

gt::Q gtAxisAngleDeg(gt::V3 a, gt::Real degrees) {
  const gt::Real h = 0.5L * degrees * DEG_L;
  const gt::Real s = std::sin(h);
  return {std::cos(h), a.x * s, a.y * s, a.z * s};
}

gt::Q gtMul(gt::Q a, gt::Q b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

gt::Q gtConj(gt::Q q) { return {q.w, -q.x, -q.y, -q.z}; }

gt::Q gtFromEngine(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }

std::vector<WallSpec> suiteWalls() {
  std::vector<WallSpec> walls;
  walls.push_back({"front", {-1.5, -1.0, -1.5}, {1.5, -1.0, -1.5}, {-1.5, 1.25, -1.5}, {}});
  walls.push_back({"left", {-1.5, -1.0, 1.5}, {-1.5, -1.0, -1.5}, {-1.5, 1.25, 1.5}, {{{0, 1, 0}, 90.0}}});
  walls.push_back({"floor", {-1.5, -1.0, 1.5}, {1.5, -1.0, 1.5}, {-1.5, -1.0, -1.5}, {{{1, 0, 0}, -90.0}}});
  // A 1.2 m x 2.25 m segment of a curved wall 1.8 m from the room centre, heading 23, pitch 4.
  WallSpec curved{"curved-h23-p4", {}, {}, {}, {{{0, 1, 0}, 23.0}, {{1, 0, 0}, 4.0}}};
  const Quatd q = quatFromAxisAngle(Vec3d(0, 1, 0), 23.0 * DEG) * quatFromAxisAngle(Vec3d(1, 0, 0), 4.0 * DEG);
  const Vec3d vr = q * Vec3d(1, 0, 0), vu = q * Vec3d(0, 1, 0), vn = q * Vec3d(0, 0, 1);
  const Vec3d centre = Vec3d(0.0, 0.125, 0.0) - 1.8 * vn;
  curved.lowerLeft = centre - 0.6 * vr - 1.125 * vu;
  curved.lowerRight = curved.lowerLeft + 1.2 * vr;
  curved.upperLeft = curved.lowerLeft + 2.25 * vu;
  walls.push_back(curved);
  return walls;
}

Vec3d RoomFrame::place(const Vec3d& p) const {
  const Vec3d dir = glm::normalize(Vec3d(1.0, 0.37, -0.61));
  return offsetM * units * dir + units * p;
}

std::string RoomFrame::describe() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "offset %g m, %s", offsetM, units == 1 ? "metres" : units == 1000 ? "millimetres" : "scaled");
  return buf;
}

TestWall makeWall(const WallSpec& spec, const RoomFrame& frame) {
  TestWall w;
  w.name = spec.name;
  const Vec3d ll = frame.place(spec.lowerLeft), lr = frame.place(spec.lowerRight), ul = frame.place(spec.upperLeft);
  const auto s = Screen::fromCorners(ll, lr, ul);
  if (!s) throw std::logic_error("test wall " + spec.name + " is degenerate");
  w.screen = *s;
  w.raw.lowerLeft = toGt(ll);
  w.raw.lowerRight = toGt(lr);
  w.raw.upperLeft = toGt(ul);
  w.facing = Quatd(1, 0, 0, 0);
  w.facingGt = gt::Q{1, 0, 0, 0};
  for (const AxisTurn& t : spec.facing) {
    w.facing = w.facing * quatFromAxisAngle(t.axis, t.degrees * DEG);
    w.facingGt = gtMul(w.facingGt, gtAxisAngleDeg(toGt(t.axis), t.degrees));
  }
  const gt::V3 ex = gt::sub(w.raw.lowerRight, w.raw.lowerLeft), ey = gt::sub(w.raw.upperLeft, w.raw.lowerLeft);
  w.widthPx = static_cast<double>(gt::length(ex) / frame.pitch());
  w.heightPx = static_cast<double>(gt::length(ey) / frame.pitch());
  w.roomFromWall[0] = Vec4d(w.screen.right, 0);
  w.roomFromWall[1] = Vec4d(w.screen.up, 0);
  w.roomFromWall[2] = Vec4d(w.screen.normal, 0);
  w.roomFromWall[3] = Vec4d(w.screen.centre(), 1);
  const float hw = static_cast<float>(0.5 * w.screen.width), hh = static_cast<float>(0.5 * w.screen.height);
  w.cornersInWall[0] = Vec3f(-hw, -hh, 0.0f);
  w.cornersInWall[1] = Vec3f(hw, -hh, 0.0f);
  w.cornersInWall[2] = Vec3f(-hw, hh, 0.0f);
  w.cornersInWall[3] = Vec3f(hw, hh, 0.0f);
  w.cornersGt[0] = w.raw.lowerLeft;
  w.cornersGt[1] = w.raw.lowerRight;
  w.cornersGt[2] = w.raw.upperLeft;
  w.cornersGt[3] = gt::add(w.raw.lowerRight, ey);
  const double expected[4][2] = {{0, w.heightPx}, {w.widthPx, w.heightPx}, {0, 0}, {w.widthPx, 0}};
  for (int c = 0; c < 4; ++c) {
    w.expectedCornerPx[c][0] = expected[c][0];
    w.expectedCornerPx[c][1] = expected[c][1];
  }
  return w;
}

std::vector<TestWall> suiteWalls(const RoomFrame& frame) {
  std::vector<TestWall> out;
  for (const WallSpec& s : suiteWalls()) out.push_back(makeWall(s, frame));
  return out;
}

EyeModel defaultEyes(const RoomFrame& frame) {
  EyeModel e;
  e.leftEyeInHead = Vec3d(-0.5 * frame.len(IPD_M), 0, 0);
  e.rightEyeInHead = Vec3d(0.5 * frame.len(IPD_M), 0, 0);
  return e;
}

Vec3d wallPoint(const TestWall& w, double u, double v) {
  return w.screen.lowerLeft + u * (w.screen.lowerRight - w.screen.lowerLeft) + v * (w.screen.upperLeft - w.screen.lowerLeft);
}

Quatd randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (;;) {
    const double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    if (n > 1e-3) return Quatd(w / n, x / n, y / n, z / n);
  }
}

PlacedEye placeEye(const TestWall& w, Eye eye, const Quatd& roomFromHead, const EyeModel& eyes, double u, double v,
                   double distance) {
  PlacedEye p;
  p.eye = eye;
  const Vec3d target = wallPoint(w, u, v) + distance * w.screen.normal;
  const Vec3d headPosition = target - roomFromHead * eyes.eyeInHead(eye);
  p.viewer = Viewer{Pose{headPosition, roomFromHead}, eyes};
  p.eyeInRoom = p.viewer.eyeInRoom(eye);
  p.eyeGt = gt::eyeInRoom(toGt(headPosition), gtFromEngine(roomFromHead), toGt(eyes.eyeInHead(eye)));
  p.distanceGt = static_cast<double>(gt::eyeDistance(w.raw, p.eyeGt));
  return p;
}

GtPixel gtPixel(const TestWall& w, gt::V3 eye, gt::V3 point) {
  const gt::Hit h = gt::hitWall(w.raw, eye, point);
  GtPixel px;
  px.inFront = h.inFront;
  px.x = h.u * static_cast<gt::Real>(w.widthPx);
  px.y = (1 - h.v) * static_cast<gt::Real>(w.heightPx);
  return px;
}

Vec2d pixelFromClip(const Vec4f& clip, const TestWall& w) {
  const double x = clip.x, y = clip.y, cw = clip.w;
  return {(x / cw + 1.0) * 0.5 * w.widthPx, (1.0 - y / cw) * 0.5 * w.heightPx};
}

double pixelError(const Vec2d& px, const GtPixel& truth) {
  if (!truth.inFront) return INF;
  const gt::Real dx = static_cast<gt::Real>(px.x) - truth.x, dy = static_cast<gt::Real>(px.y) - truth.y;
  const double e = static_cast<double>(std::sqrt(dx * dx + dy * dy));
  return std::isfinite(e) ? e : INF;
}

FloatPath::FloatPath(std::size_t models) : mScene(std::make_unique<Scene>()) {
  Mesh m;
  m.name = "accuracy-probe";
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.indices = {0, 1, 2};
  mScene->meshes.push_back(m);
  for (std::size_t i = 0; i < models; ++i) {
    Instance inst;
    inst.mesh = 0;
    mScene->instances.push_back(inst);
  }
  mSceneDraws = std::make_unique<SceneDraws>(*mScene);
}

void FloatPath::setRoomFromModel(std::size_t model, const Mat4d& roomFromModel) {
  mScene->instances.at(model).roomFromModel = roomFromModel;
}

void FloatPath::build(const ViewSpec& view) {
  mSceneDraws->build(view, mDraws, DrawCulling{false, false});
  if (mDraws.size() != mScene->instances.size()) throw std::logic_error("SceneDraws dropped a probe instance");
  mClipFromEye = rasterView(view, 1, 1, raster::Lights{}, Vec4f(0, 0, 0, 1)).clipFromEye;
}

Vec4f FloatPath::clip(std::size_t model, const Vec3f& p) const {
  return raster::clipFromModelPoint(raster::drawClipFromModel(mDraws[model], mClipFromEye), p);
}

Vec4f FloatPath::eye(std::size_t model, const Vec3f& p) const {
  return raster::eyeFromModelPoint(mDraws[model].eyeFromModel, p);
}

Vec4f composedWorldClip(const ViewSpec& view, const Vec3d& p) {
  const Mat4f clipFromRoom(view.clipFromEye * view.eyeFromRoom);
  return clipFromRoom * Vec4f(Vec3f(p), 1.0f);
}

void ErrorStats::add(double e) { mValues.push_back(std::isfinite(e) ? e : INF); }

Figures ErrorStats::figures() const {
  Figures f;
  f.count = mValues.size();
  if (mValues.empty()) return f;
  std::vector<double> v = mValues;
  f.worst = *std::max_element(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(0.99 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  f.p99 = v[k];
  return f;
}

void report(const std::string& key, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.7g", value);
  std::printf("[accuracy] %-72s %s\n", key.c_str(), buf);
  std::fflush(stdout);
  ::testing::Test::RecordProperty(key, buf);
}

void report(const std::string& key, const Figures& f, const char* unit) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "worst %.4g %s, p99 %.4g %s, n %zu", f.worst, unit, f.p99, unit, f.count);
  std::printf("[accuracy] %-72s %s\n", key.c_str(), buf);
  std::fflush(stdout);
  ::testing::Test::RecordProperty(key, buf);
}

bool allFinite(const ViewSpec& v) {
  bool ok = isFinite(v.eyeInRoom) && isFinite(v.eyeFromRoom) && isFinite(v.clipFromEye);
  for (double x : {v.left, v.right, v.bottom, v.top, v.nearPlane, v.distance}) ok = ok && std::isfinite(x);
  for (const Plane& p : v.roomPlanes) ok = ok && isFinite(p.normal) && std::isfinite(p.offset);
  return ok;
}

Figures measureCornerIdentity(const RoomFrame& frame, int headsPerWall, double dMinM, double dMaxM, uint64_t seed,
                              PathKind path, double besideMax) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const EyeModel eyes = defaultEyes(frame);
  FloatPath fp(1);
  ErrorStats stats;
  for (const TestWall& w : suiteWalls(frame)) {
    fp.setRoomFromModel(0, w.roomFromWall);
    const Vec3d cornersRoom[4] = {w.screen.lowerLeft, w.screen.lowerRight, w.screen.upperLeft, w.screen.upperRight()};
    for (int i = 0; i < headsPerWall; ++i) {
      const Quatd q = randomRotation(rng);
      const double d = logUniform(rng, dMinM, dMaxM);
      double u = -0.25 + 1.5 * u01(rng), v = -0.25 + 1.5 * u01(rng);
      if (besideMax > 0) {
        const double out = besideMax * u01(rng);
        switch (i % 4) {
          case 0: u = -out; break;
          case 1: u = 1 + out; break;
          case 2: v = -out; break;
          default: v = 1 + out; break;
        }
      }
      for (Eye e : {Eye::Left, Eye::Right}) {
        const PlacedEye pe = placeEye(w, e, q, eyes, u, v, frame.len(d));
        const ViewSpec view = computeViewSpec(w.screen, pe.eyeInRoom, e, frame.len(DEFAULT_NEAR_CAP));
        if (!view.visible) {
          for (int c = 0; c < 4; ++c) stats.add(INF);
          continue;
        }
        if (path == PathKind::Engine) fp.build(view);
        for (int c = 0; c < 4; ++c) {
          const Vec4f clip =
              path == PathKind::Engine ? fp.clip(0, w.cornersInWall[c]) : composedWorldClip(view, cornersRoom[c]);
          const Vec2d px = pixelFromClip(clip, w);
          const double toTruth = pixelError(px, gtPixel(w, pe.eyeGt, w.cornersGt[c]));
          const double toCorner = std::hypot(px.x - w.expectedCornerPx[c][0], px.y - w.expectedCornerPx[c][1]);
          stats.add(clip.w > 0 ? std::max(toTruth, toCorner) : INF);
        }
      }
    }
  }
  return stats.figures();
}

Figures measureReprojection(const RoomFrame& frame, int viewsPerWall, uint64_t seed, PathKind path) {
  constexpr int MODELS = 3, POINTS = 16;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const EyeModel eyes = defaultEyes(frame);
  FloatPath fp(MODELS);
  ErrorStats stats;
  Vec3d centre[MODELS];
  Vec3f local[MODELS][POINTS];
  for (const TestWall& w : suiteWalls(frame)) {
    for (int i = 0; i < viewsPerWall; ++i) {
      const Quatd q = randomRotation(rng);
      const Eye e = i % 2 ? Eye::Right : Eye::Left;
      const double d = logUniform(rng, 0.3, 3.0);
      const double u = 0.1 + 0.8 * u01(rng), v = 0.1 + 0.8 * u01(rng);
      const PlacedEye pe = placeEye(w, e, q, eyes, u, v, frame.len(d));
      const ViewSpec view = computeViewSpec(w.screen, pe.eyeInRoom, e, frame.len(DEFAULT_NEAR_CAP));
      if (!view.visible) {
        for (int k = 0; k < MODELS * POINTS; ++k) stats.add(INF);
        continue;
      }
      for (int m = 0; m < MODELS; ++m) {
        const double f = logUniform(rng, 0.3, 20.0);
        const Vec3d target = wallPoint(w, 0.05 + 0.9 * u01(rng), 0.05 + 0.9 * u01(rng));
        centre[m] = pe.eyeInRoom + f * (target - pe.eyeInRoom);
        const double spread = 0.02 * f * frame.len(d);
        for (int k = 0; k < POINTS; ++k)
          local[m][k] = Vec3f(Vec3d(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1) * spread);
        fp.setRoomFromModel(m, translation(centre[m]));
      }
      if (path == PathKind::Engine) fp.build(view);
      for (int m = 0; m < MODELS; ++m) {
        const gt::V3 c = toGt(centre[m]);
        for (int k = 0; k < POINTS; ++k) {
          const Vec3f& p = local[m][k];
          const Vec4f clip =
              path == PathKind::Engine ? fp.clip(m, p) : composedWorldClip(view, centre[m] + Vec3d(p));
          const gt::V3 truthPoint = gt::add(c, gt::V3{p.x, p.y, p.z});
          const double err = pixelError(pixelFromClip(clip, w), gtPixel(w, pe.eyeGt, truthPoint));
          stats.add(clip.w > 0 ? err : INF);
        }
      }
    }
  }
  return stats.figures();
}

DepthFigures measureDepthOrder(const RoomFrame& frame, int pairs, uint64_t seed, DepthKind kind) {
  constexpr int PAIRS_PER_VIEW = 50;
  constexpr int DECADES = 6;  // lowest z 0.05, 0.5, 5, 50, 500, 5000 m
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const EyeModel eyes = defaultEyes(frame);
  const std::vector<TestWall> walls = suiteWalls(frame);
  const double nearM = 0.01, farM = 1e4;
  const double n = frame.len(nearM), far = frame.len(farM);
  FloatPath fp(PAIRS_PER_VIEW);
  Vec3d origin[PAIRS_PER_VIEW];
  Vec3f local[PAIRS_PER_VIEW][2];
  std::size_t total = 0, correct = 0, tight = 0, tightCorrect = 0;
  std::size_t binTotal[DECADES] = {}, binCorrect[DECADES] = {};
  const int views = (pairs + PAIRS_PER_VIEW - 1) / PAIRS_PER_VIEW;
  for (int i = 0; i < views; ++i) {
    const TestWall& w = walls[static_cast<std::size_t>(i) % walls.size()];
    const gt::V3 ex = gt::sub(w.raw.lowerRight, w.raw.lowerLeft), ey = gt::sub(w.raw.upperLeft, w.raw.lowerLeft);
    const gt::V3 nrm = gt::cross(ex, ey);
    const gt::V3 vn = gt::scale(nrm, 1 / gt::length(nrm));
    const Quatd q = randomRotation(rng);
    const Eye e = i % 2 ? Eye::Right : Eye::Left;
    const double d = logUniform(rng, 0.3, 3.0);
    const PlacedEye pe = placeEye(w, e, q, eyes, 0.1 + 0.8 * u01(rng), 0.1 + 0.8 * u01(rng), frame.len(d));
    const ViewSpec view = computeViewSpec(w.screen, pe.eyeInRoom, e, n);
    if (!view.visible || view.nearPlane != n) {
      total += PAIRS_PER_VIEW;  // counted as wrong: the set-up must give n = 0.01 m here
      continue;
    }
    for (int p = 0; p < PAIRS_PER_VIEW; ++p) {
      const Vec3d ray = wallPoint(w, 0.05 + 0.9 * u01(rng), 0.05 + 0.9 * u01(rng)) - pe.eyeInRoom;  // depth d
      const double z = frame.len(logUniform(rng, 0.05, 1e4));
      const double r = p % 2 == 0 ? 1e-6 * (1.0 + 0.1 * u01(rng)) : logUniform(rng, 1e-6, 1e-3);
      const Vec3d jitter = 0.1 * z * Vec3d(2 * u01(rng) - 1, 2 * u01(rng) - 1, 2 * u01(rng) - 1);
      // The pair's model origin sits near (not at) the first point, like any object's origin.
      origin[p] = pe.eyeInRoom + (z / view.distance) * ray + jitter;
      local[p][0] = Vec3f(-jitter);
      local[p][1] = Vec3f(-jitter + (z * r / view.distance) * ray);
      fp.setRoomFromModel(p, translation(origin[p]));
    }
    fp.build(view);
    for (int p = 0; p < PAIRS_PER_VIEW; ++p) {
      // True depths of the points the models represent (origin + float local), long double.
      gt::Real zTrue[2];
      for (int k = 0; k < 2; ++k) {
        const gt::V3 pt = gt::add(toGt(origin[p]), gt::V3{local[p][k].x, local[p][k].y, local[p][k].z});
        zTrue[k] = -gt::dot(vn, gt::sub(pt, pe.eyeGt));
      }
      const gt::Real rel = (zTrue[1] - zTrue[0]) / zTrue[0];
      if (!(rel >= 1e-6L)) continue;  // rounding of the model data made the pair closer than 1e-6
      bool ok;
      if (kind == DepthKind::ReversedFloat) {
        const Vec4f c0 = fp.clip(p, local[p][0]), c1 = fp.clip(p, local[p][1]);
        const float d0 = c0.z / c0.w, d1 = c1.z / c1.w;
        ok = c0.w > 0 && c1.w > 0 && d0 > d1 && d0 <= 1.0f && d1 > 0.0f;  // nearer is larger
      } else {
        uint32_t qd[2];
        for (int k = 0; k < 2; ++k) {
          const double zEye = -static_cast<double>(fp.eye(p, local[p][k]).z);
          double depth = (far / (far - n)) * (1.0 - n / zEye);  // 0 at near, 1 at far
          depth = std::clamp(depth, 0.0, 1.0);
          qd[k] = static_cast<uint32_t>(std::floor(depth * 16777215.0 + 0.5));
        }
        ok = qd[0] < qd[1];  // nearer is smaller; a tie is a z-fight
      }
      ++total;
      correct += ok;
      if (rel <= 1.1e-6L) {
        ++tight;
        tightCorrect += ok;
      }
      const double zm = static_cast<double>(zTrue[0]) / frame.units;
      const int bin = std::clamp(static_cast<int>(std::floor(std::log10(zm / 0.05))), 0, DECADES - 1);
      ++binTotal[bin];
      binCorrect[bin] += ok;
    }
  }
  DepthFigures f;
  f.pairs = total;
  f.correctRate = total ? static_cast<double>(correct) / static_cast<double>(total) : 0.0;
  f.tightPairs = tight;
  f.tightRate = tight ? static_cast<double>(tightCorrect) / static_cast<double>(tight) : 0.0;
  for (int b = 0; b < DECADES; ++b) {
    if (!binTotal[b]) continue;
    const double rate = static_cast<double>(binCorrect[b]) / static_cast<double>(binTotal[b]);
    f.decades.push_back({0.05 * std::pow(10.0, b), rate});
    f.worstDecadeRate = std::min(f.worstDecadeRate, rate);
  }
  return f;
}

}  // namespace cavern::accuracy
