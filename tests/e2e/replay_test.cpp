// End-to-end tests of `cavern replay` and `cavern render`: outputs, determinism, AOVs vs ray casting.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "E2eSupport.h"

namespace cavern::e2e {
namespace {

namespace fs = std::filesystem;

TEST(CliReplay, WritesImagesContactSheetFramesCsvAndSummary) {
  const fs::path out = freshTempDir("replay_outputs");
  const CommandResult r = runCavern("replay --frames 4 --images all --quiet --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* wall : {"front", "left", "right", "floor"})
    for (const char* eye : {"left", "right"})
      for (int k = 0; k < 4; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "frame_%05d_%s_%s.png", k, wall, eye);
        EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
      }
  EXPECT_TRUE(fs::is_regular_file(out / "contact_sheet.png"));
  // frames.csv: a header and one row per frame, 8 view columns + total + flag.
  std::ifstream csv(out / "frames.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("frame,t_s,front_left_ms,front_right_ms", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 1 + 8 + 2) << line;
  }
  EXPECT_EQ(rows, 4);
  const auto s = nlohmann::json::parse(readFile(out / "summary.json"));
  EXPECT_EQ(s.at("frames"), 4);
  EXPECT_EQ(s.at("walls"), 4);
  EXPECT_EQ(s.at("eyes"), 2);
  const auto& ms = s.at("frame_ms");
  EXPECT_LE(ms.at("p50").get<double>(), ms.at("p95").get<double>());
  EXPECT_LE(ms.at("p95").get<double>(), ms.at("p99").get<double>());
  EXPECT_LE(ms.at("p99").get<double>(), ms.at("max").get<double>());
  EXPECT_GT(ms.at("p50").get<double>(), 0.0);
  const double share = s.at("share_over_budget");
  EXPECT_GE(share, 0.0);
  EXPECT_LE(share, 1.0);
  EXPECT_NEAR(s.at("budget_ms").get<double>(), 1000.0 / 90.0, 1e-9);
  fs::remove_all(out);
}

TEST(CliReplay, TwoRunsAndThreadCountsGiveByteIdenticalImages) {
  const fs::path a = freshTempDir("replay_a"), b = freshTempDir("replay_b"), c = freshTempDir("replay_c");
  const std::string common = "replay --seconds 0.5 --images every:15 --quiet --contact-frame 30 ";
  ASSERT_EQ(runCavern(common + "--out " + a.string()).exitCode, 0);
  ASSERT_EQ(runCavern(common + "--out " + b.string()).exitCode, 0);
  ASSERT_EQ(runCavern(common + "--threads 0 --out " + c.string()).exitCode, 0);
  int compared = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    if (e.path().extension() != ".png") continue;
    const std::string name = e.path().filename().string();
    const std::string bytes = readFile(e.path());
    EXPECT_EQ(bytes, readFile(b / name)) << name;
    EXPECT_EQ(bytes, readFile(c / name)) << name << " (threads 0)";
    ++compared;
  }
  EXPECT_EQ(compared, 4 * 2 * 4 + 1);  // frames 0, 15, 30, 45 x 8 views + contact sheet
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(CliReplay, BadArgumentsFailWithAdvice) {
  EXPECT_NE(runCavern("replay --frames 0").exitCode, 0);
  EXPECT_NE(runCavern("replay --images sometimes").exitCode, 0);
  EXPECT_NE(runCavern("replay --frames 3 --seconds 1").exitCode, 0);
  const CommandResult missing = runCavern("replay --track /nonexistent/track.csv");
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.output.find("/nonexistent/track.csv"), std::string::npos) << missing.output;
}

std::string base64(const std::string& bytes) {
  static const char* A = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    out += A[v >> 18];
    out += A[(v >> 12) & 63];
    out += A[(v >> 6) & 63];
    out += A[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const uint32_t v = uint8_t(bytes[i]) << 16;
    out += A[v >> 18];
    out += A[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8);
    out += A[v >> 18];
    out += A[(v >> 12) & 63];
    out += A[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

// A glTF with one 1 x 1 m quad (x, y in [-0.5, 0.5]) in the plane z = zPlane facing +z (towards a viewer at the origin).
void writeQuadGltf(const fs::path& file, float zPlane) {
  const float pos[12] = {-0.5f, -0.5f, zPlane, 0.5f, -0.5f, zPlane, 0.5f, 0.5f, zPlane, -0.5f, 0.5f, zPlane};
  const uint16_t idx[6] = {0, 1, 2, 0, 2, 3};
  std::string buf(reinterpret_cast<const char*>(pos), sizeof pos);
  buf.append(reinterpret_cast<const char*>(idx), sizeof idx);
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"buffers", {{{"byteLength", buf.size()}, {"uri", "data:application/octet-stream;base64," + base64(buf)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", sizeof pos}},
        {{"buffer", 0}, {"byteOffset", sizeof pos}, {"byteLength", sizeof idx}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
         {"min", {-0.5, -0.5, zPlane}}, {"max", {0.5, 0.5, zPlane}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}}};
  std::ofstream(file) << j.dump(1);
}

std::vector<float> readChannel(const fs::path& file, OIIO::TypeDesc type, int& w, int& h) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  w = spec.width;
  h = spec.height;
  std::vector<float> data(static_cast<size_t>(w) * h);
  in->read_image(0, 0, 0, 1, type, data.data());
  return data;
}

TEST(CliRender, DepthAndIdAovsMatchARayCastOfAKnownQuad) {
  const fs::path out = freshTempDir("render_aov");
  writeQuadGltf(out / "quad.gltf", -1.0f);
  const gt::V3 eye{-0.0315L, 0.0L, 0.0L};  // left eye of a head at the origin, IPD 0.063
  const CommandResult r = runCavern("render --display " + sourcePath("display_configs/cave4.json") + " --scene " +
                                    (out / "quad.gltf").string() +
                                    " --as-authored --head \"0 0 0 1 0 0 0\" --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out / "front_left_color.png"));
  int w = 0, h = 0, w2 = 0, h2 = 0;
  const std::vector<float> depth = readChannel(out / "front_left_depth.exr", OIIO::TypeDesc::FLOAT, w, h);
  std::vector<uint32_t> id(static_cast<size_t>(1024) * 768);
  {
    auto in = OIIO::ImageInput::open((out / "front_left_id.exr").string());
    ASSERT_TRUE(in);
    w2 = in->spec().width;
    h2 = in->spec().height;
    ASSERT_EQ(in->spec().format, OIIO::TypeDesc::UINT32);
    in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT32, id.data());
  }
  ASSERT_EQ(w, 1024);
  ASSERT_EQ(h, 768);
  ASSERT_EQ(w2, 1024);
  ASSERT_EQ(h2, 768);
  // Ray-cast every pixel centre of the front wall (z = -1.5, x -1.5..1.5, y -1..1.25) onto z = -1.
  int inside = 0, outside = 0;
  double worstRel = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const gt::V3 onWall{-1.5L + 3.0L * (x + 0.5L) / w, 1.25L - 2.25L * (y + 0.5L) / h, -1.5L};
      const gt::Real t = (-1.0L - eye.z) / (onWall.z - eye.z);
      const gt::V3 q = gt::add(eye, gt::scale(gt::sub(onWall, eye), t));
      const gt::Real margin = 4 * 3.0L / 1024;  // stay clear of the quad's edges
      const size_t i = static_cast<size_t>(y) * w + x;
      if (std::abs(q.x) < 0.5L - margin && std::abs(q.y) < 0.5L - margin) {
        ++inside;
        EXPECT_LE(id[i], 1u) << x << "," << y;
        const double truth = static_cast<double>(gt::length(gt::sub(q, eye)));
        worstRel = std::max(worstRel, std::abs(depth[i] - truth) / truth);
      } else if (std::abs(q.x) > 0.5L + margin || std::abs(q.y) > 0.5L + margin) {
        ++outside;
        EXPECT_EQ(id[i], 0xFFFFFFFFu) << x << "," << y;
        EXPECT_TRUE(std::isinf(depth[i]) && depth[i] > 0) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 100000);
  EXPECT_GT(outside, 100000);
  EXPECT_LT(worstRel, 1e-5);
  fs::remove_all(out);
}

}  // namespace
}  // namespace cavern::e2e
