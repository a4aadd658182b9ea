// Shared machinery for the accuracy suite: test walls, moved/scaled room frames, eye placement, the
// rasterizer's float path (through SceneDraws) and the ground-truth pixel, and figure reporting.
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "GroundTruth.h"
#include "cavern/display/Projection.h"
#include "cavern/display/Viewer.h"
#include "cavern/frame/SceneDraws.h"
#include "cavern/raster/VertexTransform.h"

namespace cavern::accuracy {

// Pixel pitch at which every pixel threshold is taken: 1920 px across 3 m (1.5625 mm), metres.
inline constexpr double PITCH_M = 3.0 / 1920.0;
// One arc minute in radians.
inline constexpr double ARCMIN_RAD = 3.14159265358979323846 / (180.0 * 60.0);
// The default interocular distance of the tests, metres.
inline constexpr double IPD_M = 0.063;

gt::V3 toGt(const Vec3d& v);
Vec3d fromGt(const gt::V3& v);

// Long-double quaternion helpers written here, independent of the engine's (glm) quaternions.
gt::Q gtAxisAngleDeg(gt::V3 unitAxis, gt::Real degrees);
gt::Q gtMul(gt::Q a, gt::Q b);
gt::Q gtConj(gt::Q q);
gt::Q gtFromEngine(const Quatd& q);

// One rotation step of a wall's "facing" orientation: about a coordinate axis, in degrees.
struct AxisTurn {
  Vec3d axis;      // unit, room frame
  double degrees;  // right-handed
};

// A test wall as specified, at the room origin in metres.
struct WallSpec {
  std::string name;
  Vec3d lowerLeft, lowerRight, upperLeft;  // metres, room frame
  // Rotations (applied left to right as a product R = T0 T1 ...) that take head axes (x right, y
  // up, z backwards) to the wall's (vr, vu, vn): a head with this orientation faces it squarely.
  std::vector<AxisTurn> facing;
};

// The four walls of the suite: cave4's front, left and floor, and a curved-wall segment turned
// 23 degrees in heading and 4 in pitch (not axis-aligned, so no matrix entry is exactly zero).
std::vector<WallSpec> suiteWalls();

// The room frame moved `offsetM` metres from the origin (along a skew direction, so every
// coordinate is large) and expressed in `units` per metre (1: metres, 1000: millimetres).
struct RoomFrame {
  double offsetM = 0;
  double units = 1;

  Vec3d place(const Vec3d& metresAtOrigin) const;  // a room point: offset + units * p
  double len(double metres) const { return metres * units; }
  double pitch() const { return PITCH_M * units; }  // one pixel, in the frame's units
  std::string describe() const;
};

// A wall in a room frame: the engine's Screen and the ground truth's raw corners from the same
// double inputs, its pixel grid at PITCH_M, and its own model frame (origin at the centre, axes
// vr vu vn) in which the corners are exactly (+-w/2, +-h/2, 0) in float.
struct TestWall {
  std::string name;
  Screen screen;
  gt::Wall raw;
  Quatd facing;          // engine quaternion: head axes -> (vr, vu, vn)
  gt::Q facingGt;        // the same rotation built in long double
  double widthPx = 0;    // wall width / pitch
  double heightPx = 0;
  Mat4d roomFromWall{1.0};
  Vec3f cornersInWall[4];  // lower-left, lower-right, upper-left, upper-right, wall frame
  gt::V3 cornersGt[4];     // the same corners from the raw corners (upper-right = lr + ul - ll)
  double expectedCornerPx[4][2];  // where they must land: (0,H) (W,H) (0,0) (W,0)
};

TestWall makeWall(const WallSpec& spec, const RoomFrame& frame);
std::vector<TestWall> suiteWalls(const RoomFrame& frame);

// The default eyes (IPD_M apart on head x) in the frame's units.
EyeModel defaultEyes(const RoomFrame& frame);

// A point on the wall at fractions (u right, v up) of its edges (room frame, double).
Vec3d wallPoint(const TestWall& w, double u, double v);

// A uniformly random rotation (double; |q| = 1 to rounding).
Quatd randomRotation(std::mt19937_64& rng);

// One eye placed at a chosen distance from a wall through the engine's Viewer, and the ground
// truth's eye from the same head pose via gt::eyeInRoom.
struct PlacedEye {
  Eye eye = Eye::Left;
  Viewer viewer;
  Vec3d eyeInRoom{0.0};  // engine: viewer.eyeInRoom(eye)
  gt::V3 eyeGt;          // ground truth
  double distanceGt = 0; // gt::eyeDistance, frame units
};
// The head orientation is `roomFromHead`; its position is chosen so that `eye` sits at
// `distance` (frame units) in front of the wall point at fractions (u, v).
PlacedEye placeEye(const TestWall& w, Eye eye, const Quatd& roomFromHead, const EyeModel& eyes, double u,
                   double v, double distance);

// The ground-truth pixel of `point` seen from `eye` (x right, y down from the top-left, at PITCH_M).
struct GtPixel {
  bool inFront = false;
  gt::Real x = 0, y = 0;
};
GtPixel gtPixel(const TestWall& w, gt::V3 eye, gt::V3 point);

// Clip to pixels at the wall's PITCH_M grid, dividing in double as the rasterizer's set-up does.
Vec2d pixelFromClip(const Vec4f& clip, const TestWall& w);
double pixelError(const Vec2d& px, const GtPixel& truth);

// The float path the rasterizer runs, fed exactly as a frame feeds it: a scene whose instances
// are the measured models, turned into draws by SceneDraws (eyeFromModel = eyeFromRoom *
// roomFromModel in double, rounded to float once per draw), clipFromEye rounded by rasterView,
// then raster::clipFromModelPoint per vertex (clip = clipFromModel p, the draw's double product).
class FloatPath {
public:
  explicit FloatPath(std::size_t models);
  FloatPath(const FloatPath&) = delete;
  FloatPath& operator=(const FloatPath&) = delete;

  void setRoomFromModel(std::size_t model, const Mat4d& roomFromModel);
  void build(const ViewSpec& view);  // one frame's draws for this view
  // raster::clipFromModelPoint with the draw's clipFromModel (raster::drawClipFromModel).
  Vec4f clip(std::size_t model, const Vec3f& pointInModel) const;
  // raster::eyeFromModelPoint: the vertex in the eye frame, as the transform stage computes it.
  Vec4f eye(std::size_t model, const Vec3f& pointInModel) const;
  const Mat4f& clipFromEye() const { return mClipFromEye; }
  const raster::DrawItem& draw(std::size_t model) const { return mDraws[model]; }

private:
  std::unique_ptr<Scene> mScene;
  std::unique_ptr<SceneDraws> mSceneDraws;
  std::vector<raster::DrawItem> mDraws;
  Mat4f mClipFromEye{1.0f};
};

// The path naive engines use, as a control: clipFromRoom = clipFromEye * eyeFromRoom composed
// (in double), rounded to float, applied to room-frame points rounded to float.
Vec4f composedWorldClip(const ViewSpec& view, const Vec3d& pointInRoom);

// Which float path a measurement runs.
enum class PathKind { Engine, ComposedWorldControl };

// Error figures of one measurement.
struct Figures {
  double worst = 0;
  double p99 = 0;
  std::size_t count = 0;
};
class ErrorStats {
public:
  void add(double e);  // non-finite counts as infinite
  Figures figures() const;

private:
  std::vector<double> mValues;
};

// Prints "name = value" for the closing note and records it as a test property.
void report(const std::string& key, double value);
void report(const std::string& key, const Figures& f, const char* unit);

// True when every field of the view is finite.
bool allFinite(const ViewSpec& v);

// Check 1 on every suite wall: `headsPerWall` random head orientations, each eye placed at a
// log-uniform distance in [dMin, dMax] metres (both eyes per head); the four corners' pixel error.
// Views that are not visible count as infinite error.
// `besideMax` > 0 instead puts each eye's foot point on the wall plane 0..besideMax wall extents
// outside a random edge of the wall (beside it: a strongly sheared, asymmetric frustum).
Figures measureCornerIdentity(const RoomFrame& frame, int headsPerWall, double dMinM, double dMaxM, uint64_t seed,
                              PathKind path = PathKind::Engine, double besideMax = 0);

// Check 2 on every suite wall: `viewsPerWall` views (random orientation, eyes alternating, d
// log-uniform in 0.3..3 m), each with 3 models of 16 points 0.3x..20x the eye-to-wall distance
// along rays through the wall, each model with its own local origin (as in bench/projection_bench).
Figures measureReprojection(const RoomFrame& frame, int viewsPerWall, uint64_t seed, PathKind path = PathKind::Engine);

// Check 6: pairs at eye depth z (log-uniform 0.05 m .. 10 km) and z (1 + r), r >= 1e-6, with
// n = 0.01 m; the fraction ordered correctly, overall and per decade of z.
enum class DepthKind {
  ReversedFloat,  // the engine: reversed-Z, infinite far, float z_c / w_c on the float path
  Integer24,      // control: conventional [0,1] depth with far = 10 km, quantized to 24 bits
};
struct DepthFigures {
  std::size_t pairs = 0;
  double correctRate = 0;
  double worstDecadeRate = 1;
  std::vector<std::pair<double, double>> decades;  // (lowest z of the decade in metres, rate)
  std::size_t tightPairs = 0;                       // pairs with dz/z in [1e-6, 1.1e-6]
  double tightRate = 0;
};
DepthFigures measureDepthOrder(const RoomFrame& frame, int pairs, uint64_t seed, DepthKind kind);

}  // namespace cavern::accuracy
