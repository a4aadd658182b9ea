// Culling: whole draws by bounding sphere against each frustum plane; back faces by winding,
// with the mirrored flag and double-sided materials, on the plain and the clipped path.
#include <gtest/gtest.h>

#include "RasterTestUtil.h"

namespace rastertest {
namespace {

const Frustum FRUSTUM{-0.08, 0.03, -0.02, 0.05, 0.1};
constexpr int W = 96, H = 64;

// An octahedron of radius r around the model origin (counter-clockwise outside faces).
Mesh octahedron(double r) {
  Mesh m;
  m.addVertex(r, 0, 0);
  m.addVertex(-r, 0, 0);
  m.addVertex(0, r, 0);
  m.addVertex(0, -r, 0);
  m.addVertex(0, 0, r);
  m.addVertex(0, 0, -r);
  const uint32_t faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& f : faces) m.addTriangle(f[0], f[1], f[2]);
  return m;
}

struct Result {
  Stats stats;
  size_t pixels = 0;
};

Result renderAt(const Mesh& mesh, D3 centre, double scale, double radius, ShadingMode mode) {
  DrawItem d = mesh.draw();
  d.eyeFromModel = Mat4f(float(scale));
  d.eyeFromModel[3] = Vec4f(float(centre.x), float(centre.y), float(centre.z), 1.0f);
  d.eyeNormalFromModel = Mat3f(1.0f);
  d.boundsCentre = Vec3f(0.0f);
  d.boundsRadius = float(radius);
  d.material.doubleSided = true;
  const View view = makeView(W, H, mode, FRUSTUM.clipFromEye());
  Target t;
  Result r;
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t, &r.stats);
  for (uint32_t id : t.id) r.pixels += id != NO_PRIMITIVE;
  for (uint32_t c : t.count) r.pixels += c;
  return r;
}

// Planes through the eye and two near-rectangle corners (independent of the matrix), with unit
// normals pointing inside; plus the near plane z = -n.
struct TestPlane {
  D3 normal;
  double offset;  // normal . p + offset >= 0 inside
};

std::vector<TestPlane> frustumPlanes(const Frustum& f) {
  const D3 bl{f.l, f.b, -f.n}, br{f.r, f.b, -f.n}, tl{f.l, f.t, -f.n}, tr{f.r, f.t, -f.n};
  const D3 inside{(f.l + f.r) / 2, (f.b + f.t) / 2, -f.n * 2};
  std::vector<TestPlane> planes{{D3{0, 0, -1}, -f.n}};
  for (auto [a, b] : {std::pair{tl, bl}, std::pair{br, tr}, std::pair{bl, br}, std::pair{tr, tl}}) {
    D3 nrm = normalize(cross(a, b));
    if (dot(nrm, inside) < 0) nrm = nrm * -1.0;
    planes.push_back({nrm, 0.0});
  }
  return planes;
}

TEST(Cull, SphereOutsideEachPlaneIsCulledIntersectingIsDrawn) {
  const Mesh mesh = octahedron(1.0);
  const double radius = 0.3;
  int planeIndex = 0;
  for (const TestPlane& p : frustumPlanes(FRUSTUM)) {
    // A point on the plane well inside the other planes' range: the near-rectangle centre, or a
    // point 2 m deep projected onto the side plane.
    D3 onPlane = p.offset != 0.0 ? D3{(FRUSTUM.l + FRUSTUM.r) / 2, (FRUSTUM.b + FRUSTUM.t) / 2, -FRUSTUM.n}
                                 : D3{(FRUSTUM.l + FRUSTUM.r) * 10, (FRUSTUM.b + FRUSTUM.t) * 10, -2.0};
    if (p.offset == 0.0) onPlane = onPlane - p.normal * dot(p.normal, onPlane);
    const D3 outside = onPlane - p.normal * (1.2 * radius);
    const D3 straddling = onPlane - p.normal * (0.5 * radius);
    for (ShadingMode mode : {ShadingMode::Lit, ShadingMode::CoverageCount}) {
      // The unit octahedron scaled to `radius`; its bounds: the unit sphere in the model frame.
      const Result out = renderAt(mesh, outside, radius, 1.0, mode);
      EXPECT_EQ(out.stats.drawsCulled, 1u) << "plane " << planeIndex;
      EXPECT_EQ(out.stats.trianglesIn, 0u);
      EXPECT_EQ(out.pixels, 0u);
      const Result in = renderAt(mesh, straddling, radius, 1.0, mode);
      EXPECT_EQ(in.stats.drawsCulled, 0u) << "plane " << planeIndex;
      EXPECT_EQ(in.stats.trianglesIn, 8u);
      EXPECT_GT(in.pixels, 0u) << "plane " << planeIndex;
      // Without bounds nothing is culled as a whole.
      const Result unbounded = renderAt(mesh, outside, radius, -1.0, mode);
      EXPECT_EQ(unbounded.stats.drawsCulled, 0u);
      EXPECT_EQ(unbounded.pixels, 0u);
    }
    ++planeIndex;
  }
}

// The bounding sphere is scaled with eyeFromModel: a radius-1 model sphere scaled by 0.3 just
// outside a plane is culled; scaled by 3 it reaches inside and is kept.
TEST(Cull, SphereRadiusFollowsScale) {
  const Mesh mesh = octahedron(1.0);
  const D3 centre{0, 0, 0.25};  // behind the eye, 0.35 m from the near plane
  EXPECT_EQ(renderAt(mesh, centre, 0.3, 1.0, ShadingMode::Lit).stats.drawsCulled, 1u);
  const Result big = renderAt(mesh, centre, 3.0, 1.0, ShadingMode::Lit);
  EXPECT_EQ(big.stats.drawsCulled, 0u);
  EXPECT_GT(big.pixels, 0u);
}

struct FacingCase {
  bool reversed;     // clockwise in the model (as seen from the eye)
  bool mirrored;     // DrawItem::mirrored
  bool doubleSided;  // Material::doubleSided
  bool expectDrawn;
};

// One triangle facing the eye, plain (in front of the near plane) or crossing it (clipped path).
void checkFacing(bool crossNear) {
  const FacingCase cases[] = {
      {false, false, false, true}, {true, false, false, false}, {false, true, false, false},
      {true, true, false, true},   {false, false, true, true},  {true, false, true, true},
      {false, true, true, true},   {true, true, true, true},
  };
  for (const FacingCase& c : cases) {
    Mesh m;
    // Counter-clockwise as seen from the eye (x right, y up, looking down -z).
    m.addVertex(-0.5, -0.4, -1.0);
    m.addVertex(0.5, -0.4, -1.0);
    m.addVertex(0.0, 0.5, crossNear ? 0.5 : -1.0);
    if (c.reversed)
      m.addTriangle(0, 2, 1);
    else
      m.addTriangle(0, 1, 2);
    DrawItem d = m.draw();
    d.mirrored = c.mirrored;
    d.material.doubleSided = c.doubleSided;
    const View view = makeView(W, H, ShadingMode::Lit, FRUSTUM.clipFromEye());
    Target t;
    Stats s;
    Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t, &s);
    size_t pixels = 0;
    for (uint32_t id : t.id) pixels += id == 0;
    EXPECT_EQ(pixels > 0, c.expectDrawn) << "reversed " << c.reversed << " mirrored " << c.mirrored
                                         << " double " << c.doubleSided << " crossNear " << crossNear;
    EXPECT_EQ(s.trianglesBackfacing, c.expectDrawn ? 0u : 1u);
    EXPECT_EQ(s.trianglesClipped, crossNear ? 1u : 0u);

    // CoverageCount mode never culls back faces.
    Target ct;
    View cv = view;
    cv.mode = ShadingMode::CoverageCount;
    Rasterizer().render(cv, std::span<const DrawItem>(&d, 1), ct);
    EXPECT_GT(totalCount(ct), 0u);
  }
}

TEST(Cull, BackFacesByWindingMirroredAndDoubleSided) { checkFacing(false); }
TEST(Cull, BackFacesOnTheClippedPath) { checkFacing(true); }

// A double-sided back face is lit on the side the viewer sees: its normal is flipped.
TEST(Cull, DoubleSidedBackFaceShadedWithFlippedNormal) {
  Mesh m;
  m.addVertex(-0.5, -0.4, -1.0);
  m.addVertex(0.5, -0.4, -1.0);
  m.addVertex(0.0, 0.5, -1.0);
  for (int k = 0; k < 3; ++k) m.normals.insert(m.normals.end(), {0.0f, 0.0f, -1.0f});  // away from the eye
  m.addTriangle(0, 2, 1);  // clockwise: the back face is towards the eye
  DrawItem d = m.draw();
  d.material.doubleSided = true;
  d.material.specular = 0.0f;
  View view = makeView(W, H, ShadingMode::Lit, FRUSTUM.clipFromEye());
  view.lights.ambient = Vec3f(0.0f);
  view.lights.directional.towardsLight = Vec3f(0.0f, 0.0f, 1.0f);
  view.lights.directional.colour = Vec3f(1.0f);
  view.writeSurface = true;
  Target t;
  Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t);
  size_t lit = 0;
  for (size_t i = 0; i < t.id.size(); ++i)
    if (t.id[i] == 0) {
      EXPECT_EQ(t.colour[i] & 0xFFFFFFu, 0xFFFFFFu);  // white base, N.L = 1
      EXPECT_NEAR(t.surface[i].eyeNormal.z, 1.0f, 1e-6f);
      ++lit;
    }
  EXPECT_GT(lit, 100u);
}

}  // namespace
}  // namespace rastertest
