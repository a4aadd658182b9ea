// The oracle suite's cases: scenes, cave4 views, the rasterizer run through the public API, and the id comparison.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "RayCaster.h"
#include "cavern/display/DisplayConfig.h"
#include "cavern/display/ViewSpec.h"
#include "cavern/raster/RasterTypes.h"
#include "cavern/scene/Scene.h"

namespace cavern::oracle {

// The largest image the suite renders: 512 x 384 (walls are scaled to fit, keeping the aspect).
inline constexpr int MAX_WIDTH_PX = 512;
inline constexpr int MAX_HEIGHT_PX = 384;
// Hits nearer each other than this relative depth are ambiguous for a float depth buffer.
inline constexpr double DEPTH_GAP_REL = 1e-5;
// The overall share of pixels whose ids must agree.
inline constexpr double OVERALL_AGREEMENT = 0.999;

enum class OracleScene {
  Default,              // makeDefaultScene(): 8k triangles on, before and behind the walls,
                        // with coplanar overlaps (its floor grid)
  Engine,               // 2CylinderEngine.glb, default placement (1 m box at the room origin:
                        // seen on the floor and side walls, below the front wall's view)
  EngineFront,          // the same, 1 m box centred 0.5 m before the front wall
  EngineMirroredFront,  // EngineFront mirrored in the plane x = 0 (every instance mirrored:
                        // the file itself has no mirrored node)
  EngineNear,           // the same, 2 m box reaching through the near plane of the eye 5 cm
                        // from the front wall
  BoxTextured,          // BoxTextured.glb, default placement
  BoxTexturedNear,      // the same, 0.6 m box 3 cm in front of the eye 5 cm from the front wall
  Interpenetrating,     // generated: intersecting boxes, crossing quads, mirrored boxes, random
                        // triangle soups and a quad through the near plane
};
std::string sceneName(OracleScene s);
Scene makeOracleScene(OracleScene s);

// cave4.json as shipped.
DisplayConfig loadCave4();

// One eye in front of one wall.
struct OracleView {
  std::string name;
  int wall = 0;          // index into DisplayConfig::walls
  Vec3d eyeInRoom{0.0};  // metres
  Eye eye = Eye::Mono;
};
// The suite's views of cave4: centred (default head, mono, front), the eye 5 cm from the front
// wall, the eye in the front-left top corner (right wall and floor), the floor from the default
// head's left eye, and both eyes of a turned, tilted head on the front wall.
std::vector<OracleView> caveViews(const DisplayConfig& cave);
OracleView findView(const DisplayConfig& cave, const std::string& name);

// The wall's pixel size scaled to fit MAX_WIDTH_PX x MAX_HEIGHT_PX.
void scaledWallSize(const WallConfig& wall, int& width, int& height);

// A rendered view: the projection, the wall's pixel grid and the rasterizer's target.
struct RasterResult {
  ViewSpec view;
  WallPixels wall;
  raster::Target target;
  raster::Stats stats;
};
// Renders the view as a frame does (SceneDraws::build, rasterView, Rasterizer::render), one
// sample per pixel, ids written. For controls only, `imageShiftPx` moves the whole image by that
// many pixels (x right, y down) through clipFromEye, as a rasterizer sampling off the pixel
// centres would.
RasterResult rasterizeView(const Scene& scene, const DisplayConfig& cave, const OracleView& v,
                           const Vec2d& imageShiftPx = Vec2d(0.0));

// One pixel where the two disagree, with what each saw.
struct Mismatch {
  int x = 0, y = 0;
  uint32_t oracleId = NO_HIT, rasterId = NO_HIT;
  double oracleDepth = 0;         // nearest hit, metres along the wall's normal from the eye (+inf none)
  double oracleSecondDepth = 0;   // second-nearest, same units
  double rasterDepth = 0;         // n / (the rasterizer's reversed-Z depth), metres (+inf none)
  double rasterIdDepth = 0;       // where the oracle's ray meets the rasterizer's triangle (NaN: misses it)
  bool rasterIdAccepted = false;  // and the oracle could return it there (front side, beyond near)
  bool nearEdge = false;
  double relativeGap = 0;
};

struct Comparison {
  size_t pixels = 0;
  size_t agreeRaw = 0;  // ids equal
  size_t agree = 0;     // ids equal, or the rasterizer's triangle is one the oracle's ray meets
                        // (front side, beyond the near plane) within DEPTH_GAP_REL of the
                        // nearest hit: coplanar or nearly coplanar surfaces, either is right
  size_t strict = 0;    // centre > EDGE_RADIUS_PX from every edge and gap > DEPTH_GAP_REL
  size_t strictAgree = 0;
  size_t nearEdge = 0;        // excluded from the strict set by the edge rule
  size_t depthAmbiguous = 0;  // excluded by the depth rule (not near an edge)
  size_t oracleCovered = 0;   // pixels where the oracle hit something
  size_t rasterCovered = 0;
  std::vector<Mismatch> strictMismatches;  // the first few
  std::vector<Mismatch> otherMismatches;   // the first few outside the strict set

  double agreement() const { return pixels ? double(agree) / double(pixels) : 0.0; }
};

// Compares ids pixel by pixel; `caster`, the eye and the near distance judge ambiguous pixels
// and describe mismatches.
Comparison compareIds(const OracleImage& oracle, const RasterResult& raster, const RayCaster& caster,
                      const Vec3d& eyeInRoom, double nearDistance, size_t keep = 8);

// Prints the figures (and the kept mismatches) and records them as test properties.
void reportComparison(const std::string& what, const Comparison& c);

}  // namespace cavern::oracle
