// Mip chains (engine/scene/Mipmap.cpp) against a long-double area-integral reference and analytic
// checkerboards, sRGB-correct minification, and the glTF loader's sampler state and mip chains.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../../../engine/scene/SrgbDecode.h"
#include "cavern/scene/GltfLoader.h"
#include "cavern/scene/Mipmap.h"
#include "scene_test_support.h"

namespace cavern {
namespace {

using LD = long double;

std::vector<float> randomImage(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::vector<float> t(size_t(w) * size_t(h) * 4);
  for (float& x : t) x = unit(rng);
  return t;
}

// One-texel (cell 1) or larger black/white checker, alpha 1; white where (x / cell + y / cell)
// is odd.
std::vector<float> checker(int w, int h, int cell) {
  std::vector<float> t(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float c = ((x / cell + y / cell) % 2) ? 1.0f : 0.0f;
      float* p = &t[(size_t(y) * size_t(w) + size_t(x)) * 4];
      p[0] = p[1] = p[2] = c;
      p[3] = 1.0f;
    }
  return t;
}

// The reference downsample: the mean of the source over the destination texel's footprint, the
// source constant per texel, integrated in 2D (rectangle overlaps) in long double. The
// destination is floor(w / 2) x floor(h / 2) (at least 1), footprints the source split evenly.
std::vector<LD> referenceDownsample(const std::vector<LD>& src, int w, int h, int& ow, int& oh) {
  ow = std::max(1, w / 2);
  oh = std::max(1, h / 2);
  std::vector<LD> out(size_t(ow) * size_t(oh) * 4, 0.0L);
  const LD sx = LD(w) / ow, sy = LD(h) / oh;
  for (int j = 0; j < oh; ++j)
    for (int i = 0; i < ow; ++i) {
      const LD x0 = i * sx, x1 = (i + 1) * sx, y0 = j * sy, y1 = (j + 1) * sy;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const LD ox = std::min<LD>(x1, x + 1) - std::max<LD>(x0, x);
          const LD oy = std::min<LD>(y1, y + 1) - std::max<LD>(y0, y);
          if (ox <= 0 || oy <= 0) continue;
          for (int c = 0; c < 4; ++c)
            out[(size_t(j) * size_t(ow) + size_t(i)) * 4 + size_t(c)] +=
                ox * oy / (sx * sy) * src[(size_t(y) * size_t(w) + size_t(x)) * 4 + size_t(c)];
        }
    }
  return out;
}

LD srgbEncode(LD linear) {
  return linear <= 0.0031308L ? 12.92L * linear : 1.055L * std::pow(linear, 1.0L / 2.4L) - 0.055L;
}

TEST(Mipmap, SizesAndLevelCountsFloorHalve) {
  EXPECT_EQ(mipLevelCount(1, 1), 1);
  EXPECT_EQ(mipLevelCount(2, 1), 2);
  EXPECT_EQ(mipLevelCount(5, 3), 3);
  EXPECT_EQ(mipLevelCount(211, 211), 8);
  EXPECT_EQ(mipLevelCount(1, 256), 9);
  EXPECT_EQ(mipLevelCount(257, 3), 9);
  EXPECT_EQ(mipLevelCount(0, 4), 0);
  EXPECT_EQ(mipSize(5, 0), 5);
  EXPECT_EQ(mipSize(5, 1), 2);
  EXPECT_EQ(mipSize(5, 2), 1);
  EXPECT_EQ(mipSize(5, 9), 1);
  EXPECT_EQ(mipSize(211, 3), 26);
  EXPECT_EQ(mipSize(3, 1), 1);
}

// Every level of several non-power-of-two chains (5x3 -> 2x1 -> 1x1 among them) equals the
// reference applied to the reference's previous level.
TEST(Mipmap, NonPowerOfTwoChainsMatchTheAreaIntegral) {
  struct Size {
    int w, h;
  };
  for (const Size s : {Size{5, 3}, Size{7, 12}, Size{13, 1}, Size{1, 9}, Size{33, 17}, Size{64, 48}}) {
    SCOPED_TRACE(std::to_string(s.w) + "x" + std::to_string(s.h));
    const std::vector<float> image = randomImage(s.w, s.h, unsigned(s.w * 31 + s.h));
    const std::vector<Texture::Level> chain = buildMipChain(image.data(), s.w, s.h);
    ASSERT_EQ(int(chain.size()), mipLevelCount(s.w, s.h) - 1);
    std::vector<LD> ref(image.begin(), image.end());
    int w = s.w, h = s.h;
    for (size_t k = 0; k < chain.size(); ++k) {
      int ow = 0, oh = 0;
      ref = referenceDownsample(ref, w, h, ow, oh);
      ASSERT_EQ(chain[k].width, ow) << "level " << k + 1;
      ASSERT_EQ(chain[k].height, oh) << "level " << k + 1;
      ASSERT_EQ(chain[k].texels.size(), ref.size());
      for (size_t i = 0; i < ref.size(); ++i)
        ASSERT_NEAR(chain[k].texels[i], double(ref[i]), 2e-6) << "level " << k + 1 << " float " << i;
      w = ow;
      h = oh;
    }
    EXPECT_EQ(chain.back().width, 1);
    EXPECT_EQ(chain.back().height, 1);
  }
}

// The 5x3 chain by hand: level 1 is 2x1, texel 0 reads columns 0, 1, 2 with weights 0.4, 0.4,
// 0.2 and all three rows equally.
TEST(Mipmap, FiveByThreeWeightsByHand) {
  std::vector<float> image(5 * 3 * 4, 0.0f);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) image[size_t(y * 5 + x) * 4] = float(x + 10 * y);
  const std::vector<Texture::Level> chain = buildMipChain(image.data(), 5, 3);
  ASSERT_EQ(chain.size(), 2u);
  ASSERT_EQ(chain[0].width, 2);
  ASSERT_EQ(chain[0].height, 1);
  // Row mean of x + 10 y over y = 0..2 is x + 10; columns weighted 0.4, 0.4, 0.2 | 0.2, 0.4, 0.4.
  EXPECT_NEAR(chain[0].texels[0], 0.4 * 10 + 0.4 * 11 + 0.2 * 12, 1e-5);
  EXPECT_NEAR(chain[0].texels[4], 0.2 * 12 + 0.4 * 13 + 0.4 * 14, 1e-5);
  EXPECT_NEAR(chain[1].texels[0], 12.0, 1e-5);  // the mean of everything
}

// Each level keeps the mean, so the 1x1 level is the mean of level 0 (any size).
TEST(Mipmap, LastLevelIsTheMeanOfLevelZero) {
  for (const int w : {5, 37, 211})
    for (const int h : {3, 23, 211}) {
      const std::vector<float> image = randomImage(w, h, unsigned(w * h));
      const std::vector<Texture::Level> chain = buildMipChain(image.data(), w, h);
      ASSERT_FALSE(chain.empty());
      for (int c = 0; c < 4; ++c) {
        LD sum = 0;
        for (size_t i = size_t(c); i < image.size(); i += 4) sum += image[i];
        EXPECT_NEAR(chain.back().texels[size_t(c)], double(sum / (LD(w) * h)), 2e-6) << w << "x" << h;
      }
    }
}

// A 32x32 checker of 4-texel cells: levels 1 and 2 (cells of 2 and 1 texel) stay pure black and
// white; from level 3 on every texel averages a whole black/white pair, exactly 0.5.
TEST(Mipmap, CheckerboardTurnsUniformGreyExactlyWhereExpected) {
  const std::vector<float> image = checker(32, 32, 4);
  const std::vector<Texture::Level> chain = buildMipChain(image.data(), 32, 32);
  ASSERT_EQ(chain.size(), 5u);
  for (size_t k = 0; k < chain.size(); ++k) {
    const int level = int(k) + 1, cell = 4 >> level;
    const Texture::Level& l = chain[k];
    for (int y = 0; y < l.height; ++y)
      for (int x = 0; x < l.width; ++x) {
        const float* p = &l.texels[(size_t(y) * size_t(l.width) + size_t(x)) * 4];
        const float want = cell >= 1 ? (((x / cell + y / cell) % 2) ? 1.0f : 0.0f) : 0.5f;
        ASSERT_EQ(p[0], want) << "level " << level << " texel " << x << "," << y;
        ASSERT_EQ(p[3], 1.0f);
      }
  }
}

// A 5x5 one-texel checker halves to 2x2 with 2.5-texel footprints: texel (0, 0) weighs columns
// and rows 0, 1, 2 by 0.4, 0.4, 0.2, so the white (odd x + y) share is 0.4 * 0.6 + 0.6 * 0.4.
TEST(Mipmap, OddCheckerWeighsPartialTexels) {
  const std::vector<float> image = checker(5, 5, 1);
  const std::vector<Texture::Level> chain = buildMipChain(image.data(), 5, 5);
  ASSERT_EQ(chain[0].width, 2);
  EXPECT_NEAR(chain[0].texels[0], 0.48, 1e-6);
  EXPECT_NEAR(chain[0].texels[(1 * 2 + 1) * 4], 0.48, 1e-6);  // symmetric
  EXPECT_NEAR(chain[1].texels[0], 12.0 / 25.0, 1e-6);         // 12 of 25 texels white
}

// sRGB-correct minification: a black/white checker of sRGB bytes 0 and 255, decoded as the
// loader decodes, averages to linear 0.5, which encodes to sRGB 188; averaging the encoded bytes
// would give 128.
TEST(Mipmap, SrgbCheckerMipIsLinearHalf) {
  std::vector<unsigned char> bytes(4 * 4 * 4);
  for (int i = 0; i < 16; ++i) {
    const unsigned char v = ((i % 4 + i / 4) % 2) ? 255 : 0;
    bytes[size_t(i) * 4] = bytes[size_t(i) * 4 + 1] = bytes[size_t(i) * 4 + 2] = v;
    bytes[size_t(i) * 4 + 3] = 255;
  }
  Texture t;
  t.width = t.height = 4;
  t.texels = decodeSrgbRgba(bytes.data(), 16, 8);
  buildMips(t);
  ASSERT_EQ(t.mips.size(), 2u);
  for (const Texture::Level& l : t.mips)
    for (size_t i = 0; i < l.texels.size(); ++i) {
      ASSERT_EQ(l.texels[i], i % 4 == 3 ? 1.0f : 0.5f);
      if (i % 4 != 3) {
        ASSERT_EQ(std::lround(255.0L * srgbEncode(l.texels[i])), 188);
      }
    }
}

TEST(Mipmap, BuildMipsNeedsMatchingTexels) {
  Texture one;
  one.width = one.height = 1;
  one.texels = {0.1f, 0.2f, 0.3f, 1.0f};
  buildMips(one);
  EXPECT_TRUE(one.mips.empty());  // 1x1 is its own chain
  Texture broken;
  broken.width = 4;
  broken.height = 4;
  broken.texels.resize(10);
  broken.mips.resize(3);
  buildMips(broken);
  EXPECT_TRUE(broken.mips.empty());
}

// A glTF whose five textures share a 4x4 sRGB black/white checker PNG and differ in sampler:
// wraps and minFilter reach Texture, the legacy flags follow the wraps, and the chain is built
// in linear light.
TEST(GltfSampler, WrapsFilterAndMipsReachTheTexture) {
  test::TempDir dir;
  {
    const std::filesystem::path png = dir.path() / "checker.png";
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(png.string());
    ASSERT_TRUE(out);
    std::vector<unsigned char> px(4 * 4 * 4);
    for (int i = 0; i < 16; ++i) {
      const unsigned char v = ((i % 4 + i / 4) % 2) ? 255 : 0;
      px[size_t(i) * 4] = px[size_t(i) * 4 + 1] = px[size_t(i) * 4 + 2] = v;
      px[size_t(i) * 4 + 3] = 255;
    }
    ASSERT_TRUE(out->open(png.string(), OIIO::ImageSpec(4, 4, 4, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    ASSERT_TRUE(out->close());
  }
  using Json = nlohmann::json;
  const std::string bin = test::floatBytes({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1});
  Json samplers = Json::array({Json{{"wrapS", 33648}, {"wrapT", 33071}, {"minFilter", 9728}},
                               Json{{"wrapS", 33071}, {"wrapT", 10497}, {"minFilter", 9729}, {"magFilter", 9728}},
                               Json{{"minFilter", 9984}}, Json::object()});
  Json textures = Json::array(), materials = Json::array(), prims = Json::array();
  for (int k = 0; k < 5; ++k) {
    Json t = {{"source", 0}};
    if (k < 4) t["sampler"] = k;
    textures.push_back(t);
    materials.push_back({{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", k}}}}}});
    prims.push_back({{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"material", k}});
  }
  const Json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", Json::array({Json{{"nodes", Json::array({0})}}})},
      {"nodes", Json::array({Json{{"mesh", 0}}})},
      {"meshes", Json::array({Json{{"primitives", prims}}})},
      {"materials", materials},
      {"textures", textures},
      {"samplers", samplers},
      {"images", Json::array({Json{{"uri", "checker.png"}}})},
      {"accessors", Json::array({Json{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                      {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                                 Json{{"bufferView", 0}, {"byteOffset", 36}, {"componentType", 5126}, {"count", 3},
                                      {"type", "VEC2"}}})},
      {"bufferViews", Json::array({Json{{"buffer", 0}, {"byteLength", bin.size()}}})},
      {"buffers", Json::array({Json{{"byteLength", bin.size()},
                                    {"uri", "data:application/octet-stream;base64," + test::base64(bin)}}})}};
  Placement p;
  p.asAuthored = true;
  const Scene s = loadGltf(dir.write("samplers.gltf", doc.dump()), p);
  ASSERT_EQ(s.textures.size(), 5u);
  using W = Texture::Wrap;
  using F = Texture::Filter;
  const W wrapS[5] = {W::MirroredRepeat, W::ClampToEdge, W::Repeat, W::Repeat, W::Repeat};
  const W wrapT[5] = {W::ClampToEdge, W::Repeat, W::Repeat, W::Repeat, W::Repeat};
  const F filter[5] = {F::Nearest, F::Bilinear, F::Trilinear, F::Trilinear, F::Trilinear};
  for (size_t k = 0; k < 5; ++k) {
    SCOPED_TRACE("texture " + std::to_string(k));
    const Texture& t = s.textures[k];
    EXPECT_EQ(t.wrapS, wrapS[k]);
    EXPECT_EQ(t.wrapT, wrapT[k]);
    EXPECT_EQ(t.filter, filter[k]);
    EXPECT_EQ(t.repeatS, wrapS[k] != W::ClampToEdge);
    EXPECT_EQ(t.repeatT, wrapT[k] != W::ClampToEdge);
    ASSERT_EQ(t.width, 4);
    ASSERT_EQ(t.mips.size(), 2u);
    EXPECT_EQ(t.mips[0].width, 2);
    EXPECT_EQ(t.mips[1].width, 1);
    for (const Texture::Level& l : t.mips)
      for (size_t i = 0; i < l.texels.size(); ++i) EXPECT_NEAR(l.texels[i], i % 4 == 3 ? 1.0f : 0.5f, 1e-6f);
    EXPECT_EQ(std::lround(255.0L * srgbEncode(t.mips[1].texels[0])), 188);
  }
  for (const std::string& n : s.notes) EXPECT_EQ(n.find("MIRRORED_REPEAT"), std::string::npos) << n;
}

}  // namespace
}  // namespace cavern
