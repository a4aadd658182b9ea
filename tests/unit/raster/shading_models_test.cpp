// Shading models (flat, Gouraud, Phong) and View::shadingOverride on a curved triangle in
// perspective, against double-precision Blinn-Phong references evaluated the way each model says.
#include <gtest/gtest.h>

#include <array>

#include "RasterTestUtil.h"
#include "SrgbReference.h"

namespace rastertest {
namespace {

D3 toD3(const float* p) { return D3{double(p[0]), double(p[1]), double(p[2])}; }

// The lights and material of every test here, in double.
struct Lighting {
  Rgb ambient{0.05, 0.05, 0.06};
  D3 towards = normalize(D3{0.3, 0.5, 0.8});
  Rgb directional{0.55, 0.5, 0.45};
  D3 lamp{0.3, 0.6, -1.2};
  Rgb point{0.6, 0.55, 0.5};
  Rgb base{0.7, 0.45, 0.3};
  double specular = 0.5, shininess = 30.0;

  // Blinn-Phong of a surface point p (eye frame) with unit normal n, written from the spec:
  // base * ambient + sum over lights with N.L > 0 of colour * atten * (base N.L + ks max(N.H,0)^s).
  Rgb light(D3 p, D3 n) const {
    Rgb rgb;
    for (int c = 0; c < 3; ++c) rgb[c] = base[c] * ambient[c];
    const D3 v = normalize(p * -1.0);
    auto add = [&](D3 l, const Rgb& colour, double atten) {
      const double ndl = dot(n, l);
      if (ndl <= 0) return;
      const double spec = specular * std::pow(std::max(dot(n, normalize(l + v)), 0.0), shininess);
      for (int c = 0; c < 3; ++c) rgb[c] += colour[c] * atten * (base[c] * ndl + spec);
    };
    add(towards, directional, 1.0);
    const D3 toLamp = lamp - p;
    add(normalize(toLamp), point, 1.0 / dot(toLamp, toLamp));
    return rgb;
  }

  void apply(View& view, Material& m) const {
    view.lights.ambient = Vec3f(float(ambient[0]), float(ambient[1]), float(ambient[2]));
    view.lights.directional.towardsLight = Vec3f(float(towards.x), float(towards.y), float(towards.z));
    view.lights.directional.colour = Vec3f(float(directional[0]), float(directional[1]), float(directional[2]));
    view.lights.point.position = Vec3f(float(lamp.x), float(lamp.y), float(lamp.z));
    view.lights.point.colour = Vec3f(float(point[0]), float(point[1]), float(point[2]));
    m.baseColour = Vec4f(float(base[0]), float(base[1]), float(base[2]), 1.0f);
    m.specular = float(specular);
    m.shininess = float(shininess);
  }
};

constexpr int W = 128, H = 96;
constexpr uint32_t TRIANGLE_ID = 42;

// One triangle in the eye frame (eyeFromModel = identity) spanning depths 2 to 3.5 m, with
// vertex normals 40 to 60 degrees apart (a strongly curved patch), counter-clockwise on screen.
struct CurvedTriangle {
  Frustum frustum{-0.05, 0.05, -0.0375, 0.0375, 0.05};
  Lighting lighting;
  Mesh mesh;
  D3 p[3];  // vertex positions as the rasterizer receives them (float), eye frame
  D3 n[3];  // unit vertex normals, likewise

  explicit CurvedTriangle(bool clockwise = false) {
    const D3 pos[3] = {{-1.2, -0.9, -2.0}, {1.3, -0.7, -3.5}, {-0.2, 1.0, -2.6}};
    const D3 nor[3] = {normalize(D3{-0.7, -0.3, 0.65}), normalize(D3{0.6, -0.4, 0.7}), normalize(D3{0.1, 0.8, 0.6})};
    for (int k = 0; k < 3; ++k) {
      mesh.addVertex(pos[k]);
      mesh.normals.insert(mesh.normals.end(), {float(nor[k].x), float(nor[k].y), float(nor[k].z)});
      p[k] = toD3(&mesh.positions[3 * k]);
      n[k] = toD3(&mesh.normals[3 * k]);
    }
    mesh.indices = clockwise ? std::vector<uint32_t>{0, 2, 1} : std::vector<uint32_t>{0, 1, 2};
  }

  Target render(ShadingModel model, std::optional<ShadingModel> override = std::nullopt,
                bool doubleSided = false) const {
    DrawItem d = mesh.draw();
    d.firstPrimitiveId = TRIANGLE_ID;
    d.material.shading = model;
    d.material.doubleSided = doubleSided;
    View view = makeView(W, H, ShadingMode::Lit, frustum.clipFromEye());
    view.clearColour = Vec4f(0.0f, 0.0f, 0.0f, 1.0f);
    view.shadingOverride = override;
    lighting.apply(view, d.material);
    Target t;
    Rasterizer().render(view, std::span<const DrawItem>(&d, 1), t);
    return t;
  }

  // Perspective-correct barycentrics of the pixel centre (i, j): where the eye ray through it
  // meets the triangle's plane, as areas of the sub-triangles (the same as interpolating
  // lambda/w and dividing by the interpolated 1/w).
  std::array<double, 3> barycentrics(int i, int j, D3& hit) const {
    const D3 dir = rayThroughPixel(frustum, W, H, i + 0.5, j + 0.5);
    const D3 normal = cross(p[1] - p[0], p[2] - p[0]);
    hit = dir * (dot(normal, p[0]) / dot(normal, dir));
    const double area = dot(cross(p[1] - p[0], p[2] - p[0]), normal);
    return {dot(cross(p[1] - hit, p[2] - hit), normal) / area, dot(cross(p[2] - hit, p[0] - hit), normal) / area,
            dot(cross(p[0] - hit, p[1] - hit), normal) / area};
  }

  // Screen-space (affine, not perspective-correct) barycentrics of the pixel centre.
  std::array<double, 3> affineBarycentrics(int i, int j) const {
    double x[3], y[3];
    for (int k = 0; k < 3; ++k) projectToPixel(frustum, W, H, p[k], x[k], y[k]);
    const double px = i + 0.5, py = j + 0.5;
    auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
      return (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    };
    const double whole = area(x[0], y[0], x[1], y[1], x[2], y[2]);
    return {area(px, py, x[1], y[1], x[2], y[2]) / whole, area(x[0], y[0], px, py, x[2], y[2]) / whole,
            area(x[0], y[0], x[1], y[1], px, py) / whole};
  }

  // The three models' references, written from their definitions.
  Rgb flat() const {
    const D3 centroid = (p[0] + p[1] + p[2]) * (1.0 / 3.0);
    D3 face = normalize(cross(p[1] - p[0], p[2] - p[0]));
    if (dot(face, centroid) > 0) face = face * -1.0;  // towards the eye
    return lighting.light(centroid, face);
  }
  Rgb gouraud(const std::array<double, 3>& b) const {
    Rgb out{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const Rgb vertex = lighting.light(p[k], n[k]);
      for (int c = 0; c < 3; ++c) out[c] += b[size_t(k)] * vertex[c];
    }
    return out;
  }
  Rgb phong(const std::array<double, 3>& b) const {
    D3 pos{}, nor{};
    for (int k = 0; k < 3; ++k) {
      pos = pos + p[k] * b[size_t(k)];
      nor = nor + n[k] * b[size_t(k)];
    }
    return lighting.light(pos, normalize(nor));
  }

  // Calls judge(i, j, barycentrics, hit) for every pixel whose centre lies inside the triangle
  // with every barycentric above margin (away from the edges, where coverage is the fill rule's).
  template <class F>
  int forInterior(const Target& t, double margin, F&& judge) const {
    int judged = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        D3 hit;
        const auto b = barycentrics(i, j, hit);
        if (b[0] < margin || b[1] < margin || b[2] < margin) continue;
        EXPECT_EQ(t.id[size_t(j) * W + i], TRIANGLE_ID) << i << "," << j;
        judge(i, j, b, hit);
        ++judged;
      }
    return judged;
  }
};

TEST(ShadingModels, FlatIsOneColourLitAtTheCentroidWithTheFaceNormal) {
  const CurvedTriangle tri;
  const Target t = tri.render(ShadingModel::Flat);
  // Every pixel of the triangle, edges included, has one colour.
  uint32_t colour = 0;
  int covered = 0;
  for (size_t k = 0; k < t.id.size(); ++k) {
    if (t.id[k] != TRIANGLE_ID) continue;
    if (covered++ == 0) colour = t.colour[k];
    ASSERT_EQ(t.colour[k], colour) << "pixel " << k % W << "," << k / W;
  }
  ASSERT_GT(covered, 800);
  const Rgb want = tri.flat();
  EXPECT_LE(codeDiff(colour, want), 1);

  // Sensitivity: the flat colour is not the centroid lit with the mean vertex normal, and per-pixel
  // Phong on this curved triangle is far from one colour.
  const D3 centroid = (tri.p[0] + tri.p[1] + tri.p[2]) * (1.0 / 3.0);
  EXPECT_GT(codeDiff(colour, tri.lighting.light(centroid, normalize(tri.n[0] + tri.n[1] + tri.n[2]))), 3);
  const Target phong = tri.render(ShadingModel::Phong);
  int worstFromFlat = 0;
  tri.forInterior(phong, 0.03, [&](int i, int j, const auto&, const D3&) {
    worstFromFlat = std::max(worstFromFlat, codeDiff(phong.colour[size_t(j) * W + i], want));
  });
  EXPECT_GT(worstFromFlat, 20);
}

// A back face of a double-sided material: the face normal is turned towards the eye.
TEST(ShadingModels, FlatBackFaceUsesTheNormalFacingTheEye) {
  const CurvedTriangle tri(/*clockwise=*/true);
  const Target single = tri.render(ShadingModel::Flat);
  for (uint32_t id : single.id) ASSERT_EQ(id, NO_PRIMITIVE);  // culled when single-sided
  const Target t = tri.render(ShadingModel::Flat, std::nullopt, /*doubleSided=*/true);
  int covered = 0;
  uint32_t colour = 0;
  for (size_t k = 0; k < t.id.size(); ++k) {
    if (t.id[k] != TRIANGLE_ID) continue;
    if (covered++ == 0) colour = t.colour[k];
    ASSERT_EQ(t.colour[k], colour);
  }
  ASSERT_GT(covered, 800);
  const Rgb want = tri.flat();  // turned towards the eye whatever the winding
  EXPECT_LE(codeDiff(colour, want), 1);
  // Sensitivity: the normal turned away from the eye (ambient only) is far from it.
  const D3 centroid = (tri.p[0] + tri.p[1] + tri.p[2]) * (1.0 / 3.0);
  D3 away = normalize(cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
  if (dot(away, centroid) < 0) away = away * -1.0;
  EXPECT_GT(codeDiff(tri.lighting.light(centroid, away), want), 10);
}

TEST(ShadingModels, GouraudInterpolatesVertexColoursPerspectiveCorrectly) {
  const CurvedTriangle tri;
  const Target t = tri.render(ShadingModel::Gouraud);
  int worst = 0, worstAffine = 0, worstPhong = 0;
  const int judged = tri.forInterior(t, 0.03, [&](int i, int j, const auto& b, const D3&) {
    const uint32_t got = t.colour[size_t(j) * W + i];
    const int d = codeDiff(got, tri.gouraud(b));
    worst = std::max(worst, d);
    EXPECT_LE(d, 2) << "pixel " << i << "," << j;
    worstAffine = std::max(worstAffine, codeDiff(got, tri.gouraud(tri.affineBarycentrics(i, j))));
    worstPhong = std::max(worstPhong, codeDiff(got, tri.phong(b)));
  });
  EXPECT_GT(judged, 800);
  // Sensitivity: screen-space interpolation and per-pixel lighting are both measurably different.
  EXPECT_GT(worstAffine, 3);
  EXPECT_GT(worstPhong, 10);
  std::cout << "Gouraud: " << judged << " px, worst " << worst << " codes (affine reference: " << worstAffine
            << ", Phong reference: " << worstPhong << ")\n";
}

TEST(ShadingModels, PhongLightsInterpolatedPositionAndNormalPerPixel) {
  const CurvedTriangle tri;
  const Target t = tri.render(ShadingModel::Phong);
  int worst = 0, worstGouraud = 0, worstUnnormalized = 0;
  const int judged = tri.forInterior(t, 0.03, [&](int i, int j, const auto& b, const D3& hit) {
    const uint32_t got = t.colour[size_t(j) * W + i];
    const Rgb want = tri.phong(b);
    // The interpolated position is the ray's hit point.
    const D3 interpolated = tri.p[0] * b[0] + tri.p[1] * b[1] + tri.p[2] * b[2];
    EXPECT_LT(length(interpolated - hit), 1e-9);
    const int d = codeDiff(got, want);
    worst = std::max(worst, d);
    EXPECT_LE(d, 2) << "pixel " << i << "," << j;
    worstGouraud = std::max(worstGouraud, codeDiff(got, tri.gouraud(b)));
    const D3 raw = tri.n[0] * b[0] + tri.n[1] * b[1] + tri.n[2] * b[2];  // not renormalized
    worstUnnormalized = std::max(worstUnnormalized, codeDiff(got, tri.lighting.light(hit, raw)));
  });
  EXPECT_GT(judged, 800);
  EXPECT_GT(worstGouraud, 10);
  EXPECT_GT(worstUnnormalized, 3);
  std::cout << "Phong: " << judged << " px, worst " << worst << " codes (Gouraud reference: " << worstGouraud
            << ", unnormalized normal: " << worstUnnormalized << ")\n";
}

TEST(ShadingModels, ShadingOverrideForcesTheModelForEveryMaterial) {
  const CurvedTriangle tri;
  const ShadingModel models[3] = {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong};
  for (ShadingModel forced : models) {
    const Target plain = tri.render(forced);
    for (ShadingModel material : models) {
      const Target t = tri.render(material, forced);
      // The forced model's reference, whatever the material says.
      int worst = 0;
      tri.forInterior(t, 0.03, [&](int i, int j, const auto& b, const D3&) {
        const Rgb want = forced == ShadingModel::Flat ? tri.flat()
                         : forced == ShadingModel::Gouraud ? tri.gouraud(b)
                                                           : tri.phong(b);
        worst = std::max(worst, codeDiff(t.colour[size_t(j) * W + i], want));
      });
      EXPECT_LE(worst, 2) << "forced " << int(forced) << " material " << int(material);
      EXPECT_EQ(t.colour, plain.colour) << "forced " << int(forced) << " material " << int(material);
    }
  }
  // Sensitivity: without the override the material's own model shows (Flat != Phong).
  EXPECT_NE(tri.render(ShadingModel::Flat).colour, tri.render(ShadingModel::Phong).colour);
}

// Two draws with different materials (Phong, Gouraud) in one view, side by side: a Flat
// override gives each one colour, its own centroid lit with its face normal.
TEST(ShadingModels, ShadingOverrideAppliesToEveryDrawOfTheView) {
  const CurvedTriangle tri;
  Mesh halves[2] = {tri.mesh, tri.mesh};
  for (int h = 0; h < 2; ++h)
    for (size_t k = 0; k < halves[h].positions.size(); k += 3)
      halves[h].positions[k] = halves[h].positions[k] * 0.5f + (h == 0 ? -0.55f : 0.55f);
  View view = makeView(W, H, ShadingMode::Lit, tri.frustum.clipFromEye());
  DrawItem draws[2];
  for (int h = 0; h < 2; ++h) {
    draws[h] = halves[h].draw();
    draws[h].firstPrimitiveId = uint32_t(h + 1);
    tri.lighting.apply(view, draws[h].material);
    draws[h].material.shading = h == 0 ? ShadingModel::Phong : ShadingModel::Gouraud;
  }
  view.shadingOverride = ShadingModel::Flat;
  Target t;
  Rasterizer().render(view, draws, t);
  for (int h = 0; h < 2; ++h) {
    D3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = toD3(&halves[h].positions[3 * size_t(k)]);
    const D3 centroid = (p[0] + p[1] + p[2]) * (1.0 / 3.0);
    D3 face = normalize(cross(p[1] - p[0], p[2] - p[0]));
    if (dot(face, centroid) > 0) face = face * -1.0;
    const Rgb want = tri.lighting.light(centroid, face);
    int covered = 0;
    uint32_t colour = 0;
    for (size_t k = 0; k < t.id.size(); ++k) {
      if (t.id[k] != uint32_t(h + 1)) continue;
      if (covered++ == 0) colour = t.colour[k];
      ASSERT_EQ(t.colour[k], colour) << "draw " << h;
    }
    EXPECT_GT(covered, 200) << "draw " << h;
    EXPECT_LE(codeDiff(colour, want), 1) << "draw " << h;
  }
}

}  // namespace
}  // namespace rastertest
