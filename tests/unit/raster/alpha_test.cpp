// Alpha test (AlphaMode::Mask: base-colour and texture alpha against the cutoff) and alpha
// blending (AlphaMode::Blend: after the opaque draws, back to front by bounding-sphere centre,
// "over" in linear light, depth-tested, no depth write) against independent composites.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "RasterTestUtil.h"
#include "SrgbReference.h"

namespace rastertest {
namespace {

constexpr int W = 80, H = 64;
constexpr double NEAR_PLANE = 0.1;

// A screen-aligned rectangle [x0, x1) x [y0, y1) in pixels (integer edges: pixel centres are
// half a pixel from every edge) at clip w = w, reversed-Z depth n/w; unlit, double-sided.
struct Quad {
  double x0, y0, x1, y1, w;
  Rgb colour;
  double alpha;
  AlphaMode mode;
  uint32_t id;  // of its first triangle; the second one has id + 1
  Mesh mesh;

  Quad(double x0_, double y0_, double x1_, double y1_, double w_, Rgb colour_, double alpha_, AlphaMode mode_,
       uint32_t id_)
      : x0(x0_), y0(y0_), x1(x1_), y1(y1_), w(w_), colour(colour_), alpha(alpha_), mode(mode_), id(id_) {}

  bool covers(int i, int j) const { return i + 0.5 > x0 && i + 0.5 < x1 && j + 0.5 > y0 && j + 0.5 < y1; }
  bool hasId(uint32_t v) const { return v == id || v == id + 1; }
  double depth() const { return NEAR_PLANE / w; }

  // The quad's eye-frame corners (the identity-like view: eye = (ndc * w, -w)); uv from (0, 0)
  // at (x0, y0) to (1, 1) at (x1, y1).
  DrawItem draw() {
    mesh = Mesh{};
    const double xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
    for (int k = 0; k < 4; ++k) {
      addPixelVertex(mesh, xs[k], ys[k], w, W, H);
      mesh.normals.insert(mesh.normals.end(), {0.0f, 0.0f, 1.0f});
      mesh.uvs.insert(mesh.uvs.end(), {float(k == 1 || k == 2), float(k >= 2)});
    }
    mesh.indices = {0, 1, 2, 0, 2, 3};
    DrawItem d = mesh.draw();
    d.firstPrimitiveId = id;
    d.material.unlit = true;
    d.material.doubleSided = true;
    d.material.baseColour = Vec4f(float(colour[0]), float(colour[1]), float(colour[2]), float(alpha));
    d.material.alphaMode = mode;
    // An honest bounding sphere: the corners' centre and farthest corner.
    D3 centre{};
    for (int k = 0; k < 4; ++k) centre = centre + eyeCorner(k) * 0.25;
    double radius = 0;
    for (int k = 0; k < 4; ++k) radius = std::max(radius, length(eyeCorner(k) - centre));
    d.boundsCentre = Vec3f(float(centre.x), float(centre.y), float(centre.z));
    d.boundsRadius = float(radius * 1.001 + 1e-6);
    return d;
  }
  D3 eyeCorner(int k) const {
    return D3{double(mesh.positions[3 * k]), double(mesh.positions[3 * k + 1]), double(mesh.positions[3 * k + 2])};
  }
};

View makeAlphaView(const Rgb& clear, double clearAlpha = 1.0) {
  View v = makeView(W, H, ShadingMode::Lit, identityLikeClipFromEye(float(NEAR_PLANE)));
  v.clearColour = Vec4f(float(clear[0]), float(clear[1]), float(clear[2]), float(clearAlpha));
  return v;
}

Target renderQuads(const View& view, std::vector<DrawItem> draws) {
  Target t;
  Rasterizer().render(view, draws, t);
  return t;
}

// "Over" in linear light, one layer at a time (straight alpha): C = a c + (1 - a) C_behind.
struct Pixel {
  Rgb rgb;
  double alpha;
};
Pixel over(const Pixel& behind, const Rgb& c, double a) {
  Pixel out;
  for (int k = 0; k < 3; ++k) out.rgb[k] = a * c[k] + (1 - a) * behind.rgb[k];
  out.alpha = a + (1 - a) * behind.alpha;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Blending.

TEST(AlphaBlend, SubmittedNearFirstCompositesBackToFront) {
  const Rgb bg{0.05, 0.08, 0.1};
  Quad nearQ{10, 8, 50, 44, 1.2, {0.1, 0.8, 0.2}, 0.45, AlphaMode::Blend, 10};
  Quad midQ{22, 16, 66, 52, 2.0, {0.2, 0.3, 0.9}, 0.6, AlphaMode::Blend, 20};
  Quad farQ{30, 4, 74, 36, 3.5, {0.9, 0.15, 0.1}, 0.5, AlphaMode::Blend, 30};
  // The wrong order: near, far, mid.
  std::vector<Quad*> submitted = {&nearQ, &farQ, &midQ};
  const Quad* backToFront[3] = {&farQ, &midQ, &nearQ};
  for (double clearAlpha : {1.0, 0.0}) {
    std::vector<DrawItem> draws;
    for (Quad* q : submitted) draws.push_back(q->draw());
    // The sort key (centre distance) agrees with depth here.
    ASSERT_GT(glm::length(draws[1].boundsCentre), glm::length(draws[2].boundsCentre));
    ASSERT_GT(glm::length(draws[2].boundsCentre), glm::length(draws[0].boundsCentre));
    const Target t = renderQuads(makeAlphaView(bg, clearAlpha), draws);
    int triple = 0, worst = 0, orderMatters = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const size_t k = size_t(j) * W + i;
        Pixel want{bg, clearAlpha}, submissionOrder{bg, clearAlpha};
        int layers = 0;
        for (const Quad* q : backToFront)
          if (q->covers(i, j)) want = over(want, q->colour, q->alpha), ++layers;
        for (const Quad* q : submitted)
          if (q->covers(i, j)) submissionOrder = over(submissionOrder, q->colour, q->alpha);
        const int d = codeDiff(t.colour[k], want.rgb);
        worst = std::max(worst, d);
        EXPECT_LE(d, 2) << "pixel " << i << "," << j << " layers " << layers;
        EXPECT_LE(std::abs(channel(t.colour[k], 3) - int(std::lround(255 * want.alpha))), 2) << i << "," << j;
        EXPECT_EQ(t.depth[k], 0.0f) << "blended draws write no depth: " << i << "," << j;
        triple += layers == 3;
        if (layers >= 2) orderMatters += codeDiff(want.rgb, submissionOrder.rgb) > 4;
      }
    EXPECT_GT(triple, 200);
    EXPECT_GT(orderMatters, 300);  // sensitivity: the submission order gives another image
    std::cout << "blend, clear alpha " << clearAlpha << ": worst " << worst << " codes\n";
  }
}

// Blending in linear light, not on sRGB codes.
TEST(AlphaBlend, OverIsInLinearLight) {
  const Rgb bg{0.9, 0.9, 0.9};
  Quad q{0, 0, W, H, 2.0, {0.01, 0.02, 0.4}, 0.5, AlphaMode::Blend, 1};
  const Target t = renderQuads(makeAlphaView(bg), {q.draw()});
  const Pixel want = over(Pixel{bg, 1.0}, q.colour, q.alpha);
  for (uint32_t c : t.colour) ASSERT_LE(codeDiff(c, want.rgb), 1);
  // Sensitivity: averaging the codes is far off in red and green (blue's two values are close).
  for (int c = 0; c < 3; ++c) {
    const double codeMix = 0.5 * srgbByte(bg[c]) + 0.5 * srgbByte(q.colour[c]);
    if (c < 2) {
      EXPECT_GT(std::fabs(codeMix - channel(t.colour[0], c)), 15);
    }
  }
}

// Blended draws come after every opaque draw whatever the submission order, are depth-tested
// against them, and write no depth.
TEST(AlphaBlend, OpaqueFirstThenBlendedDepthTestedWithoutDepthWrite) {
  const Rgb bg{0.02, 0.02, 0.02};
  Quad glass{10, 10, 70, 54, 2.0, {0.2, 0.5, 0.9}, 0.4, AlphaMode::Blend, 10};
  Quad behind{4, 4, 40, 30, 3.0, {0.9, 0.7, 0.1}, 1.0, AlphaMode::Opaque, 20};
  Quad inFront{44, 30, 76, 60, 1.25, {0.8, 0.1, 0.6}, 1.0, AlphaMode::Opaque, 30};
  // Blended first, then the opaque ones.
  const Target t = renderQuads(makeAlphaView(bg), {glass.draw(), behind.draw(), inFront.draw()});
  int throughGlass = 0, hidden = 0, glassOnly = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t k = size_t(j) * W + i;
      Pixel want{bg, 1.0};
      double depth = 0.0;
      const Quad* opaque = inFront.covers(i, j) ? &inFront : behind.covers(i, j) ? &behind : nullptr;
      if (opaque) {
        want = Pixel{opaque->colour, 1.0};
        depth = opaque->depth();
        EXPECT_TRUE(opaque->hasId(t.id[k])) << t.id[k] << " at " << i << "," << j;
      }
      if (glass.covers(i, j) && glass.depth() > depth) want = over(want, glass.colour, glass.alpha);
      EXPECT_LE(codeDiff(t.colour[k], want.rgb), 2) << i << "," << j;
      EXPECT_NEAR(t.depth[k], depth, 1e-6) << i << "," << j;
      if (!glass.covers(i, j)) continue;
      if (opaque == &behind) {
        ++throughGlass;
        // Sensitivity: drawn in submission order the opaque quad would overwrite the glass.
        EXPECT_GT(codeDiff(behind.colour, want.rgb), 4);
      }
      hidden += opaque == &inFront;
      glassOnly += opaque == nullptr;
    }
  EXPECT_GT(throughGlass, 300);
  EXPECT_GT(hidden, 300);
  EXPECT_GT(glassOnly, 300);
}

// The order is that of the bounding spheres' centres, farthest first; a blended draw does not
// write depth, so a later one behind it still blends over it. The near quad gets a valid but
// loose bounding sphere centred 10 m away: it sorts first, and the far quad (drawn second,
// behind it) is composited over it.
TEST(AlphaBlend, SortedByBoundingSphereCentreAndNoDepthWrite) {
  const Rgb bg{0.05, 0.05, 0.05};
  Quad nearQ{8, 8, 56, 48, 1.5, {0.1, 0.9, 0.1}, 0.5, AlphaMode::Blend, 10};
  Quad farQ{24, 16, 72, 56, 3.0, {0.9, 0.1, 0.6}, 0.5, AlphaMode::Blend, 20};
  DrawItem nearD = nearQ.draw(), farD = farQ.draw();
  const D3 centre{0.0, 0.0, -10.0};
  double radius = 0;
  for (int k = 0; k < 4; ++k) radius = std::max(radius, length(nearQ.eyeCorner(k) - centre));
  nearD.boundsCentre = Vec3f(0.0f, 0.0f, -10.0f);
  nearD.boundsRadius = float(radius * 1.001);
  const Target t = renderQuads(makeAlphaView(bg), {farD, nearD});
  int both = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t k = size_t(j) * W + i;
      Pixel want{bg, 1.0};
      if (nearQ.covers(i, j)) want = over(want, nearQ.colour, nearQ.alpha);
      if (farQ.covers(i, j)) want = over(want, farQ.colour, farQ.alpha);
      EXPECT_LE(codeDiff(t.colour[k], want.rgb), 2) << i << "," << j;
      if (!(nearQ.covers(i, j) && farQ.covers(i, j))) continue;
      ++both;
      // Sensitivity: sorted by true depth, or with a depth write by the near quad, it differs.
      const Pixel byDepth = over(over(Pixel{bg, 1.0}, farQ.colour, farQ.alpha), nearQ.colour, nearQ.alpha);
      const Pixel depthWritten = over(Pixel{bg, 1.0}, nearQ.colour, nearQ.alpha);
      EXPECT_GT(codeDiff(want.rgb, byDepth.rgb), 4);
      EXPECT_GT(codeDiff(want.rgb, depthWritten.rgb), 4);
    }
  EXPECT_GT(both, 500);
}

// ---------------------------------------------------------------------------------------------
// Alpha test.

// An opaque quad behind, a masked quad in front: what the opaque quad alone gives where the
// masked one is discarded (colour, depth, id), the masked quad where it is kept.
struct MaskScene {
  Rgb bg{0.1, 0.1, 0.3};
  Quad back{4, 4, 76, 60, 3.0, {0.8, 0.6, 0.2}, 1.0, AlphaMode::Opaque, 10};
  Quad front{8, 10, 56, 50, 1.5, {0.2, 0.7, 0.9}, 1.0, AlphaMode::Mask, 20};

  // Checks every pixel: keep(i, j) says whether the front quad's fragment survives there, and
  // frontColour(i, j) what it looks like then.
  template <class Keep, class Colour>
  void check(const Target& t, Keep&& keep, Colour&& frontColour, const std::string& what, int& kept,
             int& discarded) {
    kept = discarded = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const size_t k = size_t(j) * W + i;
        const bool inFront = front.covers(i, j) && keep(i, j);
        const Quad* q = inFront ? &front : back.covers(i, j) ? &back : nullptr;
        ASSERT_TRUE(q ? q->hasId(t.id[k]) : t.id[k] == NO_PRIMITIVE) << what << " " << t.id[k] << " at " << i << "," << j;
        ASSERT_NEAR(t.depth[k], q ? q->depth() : 0.0, 1e-6) << what << " " << i << "," << j;
        const Rgb want = inFront ? frontColour(i, j) : q ? q->colour : bg;
        ASSERT_LE(codeDiff(t.colour[k], want), 1) << what << " " << i << "," << j;
        kept += inFront;
        discarded += front.covers(i, j) && !inFront;
      }
  }
};

TEST(AlphaMask, BaseColourAlphaAgainstCutoff) {
  for (double alpha : {0.3, 0.5, 0.7}) {
    MaskScene s;
    s.front.alpha = alpha;
    DrawItem front = s.front.draw();
    front.material.alphaCutoff = 0.5f;
    const Target t = renderQuads(makeAlphaView(s.bg), {s.back.draw(), front});
    int kept, discarded;
    const bool keeps = alpha >= 0.5;  // alpha == cutoff is kept
    s.check(t, [&](int, int) { return keeps; }, [&](int, int) { return s.front.colour; },
            "alpha " + std::to_string(alpha), kept, discarded);
    EXPECT_GT(keeps ? kept : discarded, 1500);
    // The masked quad's own alpha channel where kept.
    if (keeps) {
      EXPECT_EQ(channel(t.colour[size_t(30) * W + 30], 3), int(std::lround(255 * alpha)));
    }
    // Sensitivity: Opaque ignores alpha, so the quad is drawn whatever its alpha.
    front.material.alphaMode = AlphaMode::Opaque;
    const Target opaque = renderQuads(makeAlphaView(s.bg), {s.back.draw(), front});
    EXPECT_TRUE(s.front.hasId(opaque.id[size_t(30) * W + 30]));
  }
}

// The alpha test on the lit shading models: alpha is the base colour's in each.
TEST(AlphaMask, EveryShadingModelTestsAlpha) {
  for (ShadingModel model : {ShadingModel::Flat, ShadingModel::Gouraud, ShadingModel::Phong}) {
    for (double alpha : {0.35, 0.65}) {
      MaskScene s;
      s.front.alpha = alpha;
      DrawItem front = s.front.draw();
      front.material.unlit = false;
      front.material.shading = model;
      front.material.alphaCutoff = 0.5f;
      View view = makeAlphaView(s.bg);
      view.lights.directional.colour = Vec3f(0.7f);
      const Target t = renderQuads(view, {s.back.draw(), front});
      const size_t inside = size_t(30) * W + 30;
      if (alpha < 0.5) {
        // Discarded: exactly what the opaque quad alone gives.
        const Target alone = renderQuads(view, {s.back.draw()});
        EXPECT_EQ(t.colour, alone.colour) << int(model);
        EXPECT_EQ(t.depth, alone.depth) << int(model);
        EXPECT_EQ(t.id, alone.id) << int(model);
      } else {
        front.material.alphaMode = AlphaMode::Opaque;
        const Target opaque = renderQuads(view, {s.back.draw(), front});
        EXPECT_EQ(t.colour, opaque.colour) << int(model);
        EXPECT_TRUE(s.front.hasId(t.id[inside])) << int(model);
        EXPECT_NE(t.colour[inside], renderQuads(view, {s.back.draw()}).colour[inside]);  // sensitivity
      }
    }
  }
}

// Texture alpha (nearest texels, 4 x 1) times the factor against the cutoff, at the quad's four
// texel columns: alphas 0.2, 0.8, 0.45, 0.55.
TEST(AlphaMask, TextureAlphaAgainstCutoff) {
  const float texels[16] = {1.0f, 0.0f, 0.0f, 0.2f, 0.0f, 1.0f, 0.0f, 0.8f,
                            0.0f, 0.0f, 1.0f, 0.45f, 1.0f, 1.0f, 0.0f, 0.55f};
  TextureView tex;
  tex.texels = texels;
  tex.width = 4;
  tex.height = 1;
  tex.filter = TextureFilter::Nearest;
  tex.wrapS = tex.wrapT = WrapMode::ClampToEdge;
  struct Case {
    float cutoff;
    bool keep[4];
  };
  const Case cases[] = {{0.5f, {false, true, false, true}}, {0.45f, {false, true, true, true}},
                        {0.9f, {false, false, false, false}}, {0.1f, {true, true, true, true}}};
  for (const Case& c : cases) {
    MaskScene s;
    s.front.colour = {1, 1, 1};
    DrawItem front = s.front.draw();
    front.material.baseColourTexture = &tex;
    front.material.alphaCutoff = c.cutoff;
    const Target t = renderQuads(makeAlphaView(s.bg), {s.back.draw(), front});
    auto column = [&](int i) { return std::clamp(int((i + 0.5 - s.front.x0) / (s.front.x1 - s.front.x0) * 4), 0, 3); };
    int kept, discarded;
    s.check(
        t, [&](int i, int) { return c.keep[column(i)]; },
        [&](int i, int) {
          const float* texel = texels + 4 * column(i);
          return Rgb{texel[0], texel[1], texel[2]};
        },
        "cutoff " + std::to_string(c.cutoff), kept, discarded);
    const int expectedKept = int(std::count(std::begin(c.keep), std::end(c.keep), true));
    EXPECT_EQ(kept, expectedKept * 12 * 40) << c.cutoff;  // 12 x 40 pixels per texel column
    EXPECT_EQ(discarded, (4 - expectedKept) * 12 * 40) << c.cutoff;
  }
}

}  // namespace
}  // namespace rastertest
