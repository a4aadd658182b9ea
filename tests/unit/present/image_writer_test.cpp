// Tests image output by reading the files back with OpenImageIO.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "cavern/base/Error.h"
#include "cavern/present/ContactSheet.h"
#include "cavern/present/ImageWriter.h"

namespace cavern {
namespace {

namespace fs = std::filesystem;

TEST(ImageWriter, ColourPngRoundTripsTopRowFirst) {
  raster::Target t;
  t.width = 5;
  t.height = 3;
  t.colour.assign(15, 0xFF000000u);
  t.colour[0] = 0xFF0000FFu;       // top-left red (R in the low byte)
  t.colour[14] = 0xFFFF0000u;      // bottom-right blue
  const fs::path p = fs::temp_directory_path() / "cavern_writer_test.png";
  writeColourPng(p, t);
  auto in = OIIO::ImageInput::open(p.string());
  ASSERT_TRUE(in);
  ASSERT_EQ(in->spec().width, 5);
  ASSERT_EQ(in->spec().nchannels, 3);
  std::vector<uint8_t> px(5 * 3 * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data());
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 0);
  EXPECT_EQ(px[14 * 3 + 2], 255);
  EXPECT_EQ(px[14 * 3 + 0], 0);
  fs::remove(p);
}

TEST(ImageWriter, UintExrKeepsFull32BitIds) {
  std::vector<uint32_t> ids = {0u, 1u, 0xFFFFFFFFu, 16777217u};  // 2^24 + 1 is not a float
  const fs::path p = fs::temp_directory_path() / "cavern_writer_test_id.exr";
  writeUintExr(p, 2, 2, ids);
  auto in = OIIO::ImageInput::open(p.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT32);
  std::vector<uint32_t> back(4);
  in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT32, back.data());
  EXPECT_EQ(back, ids);
  fs::remove(p);
}

TEST(ImageWriter, UnwritablePathThrowsANamedError) {
  raster::Target t;
  t.width = t.height = 1;
  t.colour = {0};
  try {
    writeColourPng("/nonexistent-dir/x.png", t);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
}

TEST(ContactSheet, TilesAreLaidOutInRowsWithTheirPixels) {
  raster::Target a, b;
  a.width = b.width = 64;
  a.height = b.height = 32;
  a.colour.assign(64 * 32, 0xFF0000FFu);  // red
  b.colour.assign(64 * 32, 0xFF00FF00u);  // green
  const Rgb8Image img = makeContactSheet({{&a, "a"}, {&b, "b"}}, 2, 64, "title");
  // Two tiles side by side: margins 6, tile 64 wide.
  EXPECT_EQ(img.width, 6 + 2 * (64 + 6));
  auto at = [&](int x, int y, int c) { return img.rgb[(static_cast<size_t>(y) * img.width + x) * 3 + c]; };
  // Centre of tile a (x 6..70, y from 36) is red, of tile b green.
  EXPECT_EQ(at(38, 36 + 16, 0), 255);
  EXPECT_EQ(at(38, 36 + 16, 1), 0);
  EXPECT_EQ(at(6 + 70 + 32, 36 + 16, 1), 255);
  EXPECT_EQ(at(6 + 70 + 32, 36 + 16, 0), 0);
  // The labels put some bright pixels below the tiles.
  int bright = 0;
  for (int y = 36 + 32; y < 36 + 32 + 22; ++y)
    for (int x = 0; x < img.width; ++x) bright += at(x, y, 0) > 200 && at(x, y, 1) > 200;
  EXPECT_GT(bright, 5);
}

}  // namespace
}  // namespace cavern
