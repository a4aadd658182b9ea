// The correctness oracle: an independent double-precision ray caster producing a wall's primitive-id image.
#pragma once

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "Bvh.h"
#include "WallPixels.h"
#include "cavern/scene/Scene.h"

namespace cavern::oracle {

// The id of a pixel where nothing is hit (the rasterizer's NO_PRIMITIVE).
inline constexpr uint32_t NO_HIT = 0xFFFFFFFFu;
// Pixel centres this close to a projected edge (pixels) are ambiguous: snapping to the 1/256 px
// sub-pixel grid may move an edge across them.
inline constexpr double EDGE_RADIUS_PX = 1.0 / 256.0;

// One triangle of the scene in the room frame (double, from the mesh's float positions through
// Instance::roomFromModel).
struct OracleTriangle {
  Vec3d v0{0.0}, v1{0.0}, v2{0.0};  // metres, room frame, in the mesh's index order
  Vec3d frontNormal{0.0};           // (v1-v0) x (v2-v0), negated for mirrored instances: points to the front side
  uint32_t primitiveId = 0;         // Instance::firstPrimitiveId + triangle index in the mesh
  bool doubleSided = false;         // the material's doubleSided
};

// The two nearest accepted hits along one ray (different triangles).
struct RayHits {
  uint32_t nearestId = NO_HIT;
  double nearestT = std::numeric_limits<double>::infinity();  // in units of the ray's direction
  uint32_t secondId = NO_HIT;
  double secondT = std::numeric_limits<double>::infinity();
};

// One wall's oracle image, row 0 at the top.
struct OracleImage {
  int width = 0;
  int height = 0;
  std::vector<uint32_t> id;        // nearest primitive id per pixel, NO_HIT where none
  std::vector<double> nearestT;    // ray parameter of the nearest hit (1 = on the wall), +inf none
  std::vector<double> secondT;     // the next hit of another triangle, +inf none
  std::vector<uint32_t> secondId;  // its primitive id, NO_HIT where none
  std::vector<uint8_t> nearEdge;   // 1: centre within EDGE_RADIUS_PX of a projected edge

  size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
  // (second - nearest) / nearest: the relative depth gap at the pixel (+inf with < 2 hits).
  double relativeGap(size_t i) const {
    if (!(secondT[i] < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::infinity();
    return (secondT[i] - nearestT[i]) / nearestT[i];
  }
};

struct RayCasterOptions {
  // Controls only (tests that show the comparison is sensitive): false ignores
  // Instance::mirrored, false draws back faces of single-sided materials too.
  bool honourMirrored = true;
  bool cullBackFaces = true;
};

class RayCaster {
public:
  explicit RayCaster(const Scene& scene, RayCasterOptions options = {});

  // Casts one ray per pixel from `eyeInRoom` through the pixel's physical centre on the wall.
  // Hits nearer than nearDistance along the wall's normal (the rasterizer's near plane) are
  // ignored, as are back faces of single-sided materials (front: counter-clockwise seen from the
  // eye, clockwise for mirrored instances). Marks pixels near projected edges of every triangle.
  OracleImage castWall(const WallPixels& wall, const Vec3d& eyeInRoom, double nearDistance) const;

  // The two nearest accepted hits of the ray origin + t direction with t >= tMin (facing judged
  // from the origin).
  RayHits cast(const Vec3d& origin, const Vec3d& direction, double tMin) const;

  // Where the ray meets one primitive (by id), whatever the others: for judging what the
  // rasterizer drew at a pixel.
  struct PrimitiveHit {
    bool found = false;     // the scene has this primitive
    bool hit = false;       // the ray crosses it (watertight test, edges included)
    double t = 0;           // ray parameter when hit
    bool accepted = false;  // hit, t >= tMin and not a culled back face: cast() could return it
  };
  PrimitiveHit hitPrimitive(uint32_t primitiveId, const Vec3d& origin, const Vec3d& direction, double tMin) const;

  const std::vector<OracleTriangle>& triangles() const noexcept { return mTriangles; }
  const Bvh& bvh() const noexcept { return mBvh; }

private:
  bool culled(const OracleTriangle& t, const Vec3d& eye) const;

  std::vector<OracleTriangle> mTriangles;
  std::unordered_map<uint32_t, uint32_t> mByPrimitive;  // primitive id -> index into mTriangles
  Bvh mBvh;
  RayCasterOptions mOptions;
};

}  // namespace cavern::oracle
