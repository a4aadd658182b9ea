// Tests the alignment patterns on cave4: grid lines meet at the same room point across every seam, labels read back, gaze and probe markers sit where the geometry says.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cavern/display/DisplayConfig.h"
#include "cavern/present/AlignmentPattern.h"

namespace cavern {
namespace {

const std::string SHIPPED = std::string(CAVERN_SOURCE_DIR) + "/display_configs/";

const DisplayConfig& cave4() {
  static const DisplayConfig c = loadDisplayConfig(SHIPPED + "cave4.json");
  return c;
}

// cave4 with its front wall only (the marker tests look at that wall alone).
const DisplayConfig& cave4Front() {
  static const DisplayConfig c = [] {
    DisplayConfig d = cave4();
    d.walls.erase(d.walls.begin() + 1, d.walls.end());
    return d;
  }();
  return c;
}

const raster::Target& imageOf(const Frame& f, int wall, Eye eye) {
  for (const WallEyeView& v : f.views)
    if (v.wall == wall && v.eye == eye) return v.target;
  throw std::runtime_error("no such view");
}

int wallIndex(const DisplayConfig& d, const std::string& name) {
  for (size_t i = 0; i < d.walls.size(); ++i)
    if (d.walls[i].name == name) return int(i);
  return -1;
}

uint8_t channel(const raster::Target& t, int x, int y, int c) { return (t.colour[size_t(y) * t.width + x] >> (8 * c)) & 0xFF; }

// The room point at continuous pixel (x, y) of a wall, from its corners (independent of the drawing code).
Vec3d roomAt(const WallConfig& w, double x, double y) {
  const Screen& s = w.screen;
  return s.lowerLeft + (x / w.pixelWidth) * (s.lowerRight - s.lowerLeft) + (1.0 - y / w.pixelHeight) * (s.upperLeft - s.lowerLeft);
}

// Where grid line (coordinate `axis` = value) crosses a strip `inset` px inside the wall's edge
// shared with the seam from a to b: the coverage-weighted centroid along the strip, as a room point.
std::optional<Vec3d> lineNearSeam(const WallConfig& w, const raster::Target& t, const Vec3d& a, const Vec3d& b, int axis,
                                  double value, int inset) {
  const Screen& s = w.screen;
  const Vec2d pa = alignmentPixelOf(s, w.pixelWidth, w.pixelHeight, a), pb = alignmentPixelOf(s, w.pixelWidth, w.pixelHeight, b);
  const bool vertical = std::abs(pa.x - pb.x) < 0.5;  // the seam is the left or right edge
  const int along = vertical ? w.pixelHeight : w.pixelWidth;
  int fixed;
  if (vertical) fixed = pa.x < 1 ? inset : w.pixelWidth - 1 - inset;
  else fixed = pa.y < 1 ? inset : w.pixelHeight - 1 - inset;
  const AlignColour colour = axis == 0 ? ALIGN_X_COLOUR : axis == 1 ? ALIGN_Y_COLOUR : ALIGN_Z_COLOUR;
  // Expected position along the strip, to window the measurement (+-8 px; other lines are >= 34 px away).
  double sw = 0, st = 0;
  for (int i = 0; i < along; ++i) {
    const int x = vertical ? fixed : i, y = vertical ? i : fixed;
    const Vec3d p = roomAt(w, x + 0.5, y + 0.5);
    if (std::abs(p[axis] - value) > 8 * 0.003) continue;
    const double cov = (channel(t, x, y, axis) - double(ALIGN_BACKGROUND[axis])) / (colour[axis] - double(ALIGN_BACKGROUND[axis]));
    sw += cov;
    st += cov * (i + 0.5);
  }
  if (sw < 1.0) return std::nullopt;
  const double c = st / sw;
  return vertical ? roomAt(w, fixed + 0.5, c) : roomAt(w, c, fixed + 0.5);
}

TEST(AlignmentPattern, GridLinesMeetAtTheSameRoomPointAcrossEveryCave4Seam) {
  const DisplayConfig& d = cave4();
  // The grid is drawn where the room coordinates are, the same for every eye: one mono image per wall.
  EyeModel mono = d.viewer.eyes;
  mono.stereo = false;
  Frame f;
  drawAlignmentFrame(d, mono, d.viewer.defaultHead, AlignmentOptions{}, f);
  int seams = 0, crossings = 0;
  double worstBetween = 0, worstToValue = 0;
  for (size_t i = 0; i < d.walls.size(); ++i)
    for (size_t j = i + 1; j < d.walls.size(); ++j) {
      const WallConfig &p = d.walls[i], &q = d.walls[j];
      std::vector<Vec3d> shared;
      for (const Vec3d& c : {p.screen.lowerLeft, p.screen.lowerRight, p.screen.upperLeft, p.screen.upperRight()})
        for (const Vec3d& e : {q.screen.lowerLeft, q.screen.lowerRight, q.screen.upperLeft, q.screen.upperRight()})
          if (glm::length(c - e) < 1e-6) shared.push_back(c);
      if (shared.size() != 2) continue;
      ++seams;
      const Vec3d a = shared[0], b = shared[1], dir = glm::normalize(b - a);
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (std::abs(dir[k]) > std::abs(dir[axis])) axis = k;
      const double lo = std::min(a[axis], b[axis]), hi = std::max(a[axis], b[axis]);
      for (double v = std::ceil(lo / 0.5) * 0.5; v <= hi; v += 0.5) {
        if (v - lo < 0.05 || hi - v < 0.05) continue;  // skip lines on the walls' corners
        for (Eye e : {Eye::Mono}) {
          const auto mp = lineNearSeam(p, imageOf(f, int(i), e), a, b, axis, v, 8);
          const auto mq = lineNearSeam(q, imageOf(f, int(j), e), a, b, axis, v, 8);
          ASSERT_TRUE(mp && mq) << p.name << "/" << q.name << " at " << v;
          // The line runs straight across the seam: the same coordinate on both walls, the grid's value.
          worstBetween = std::max(worstBetween, std::abs((*mp)[axis] - (*mq)[axis]));
          worstToValue = std::max({worstToValue, std::abs((*mp)[axis] - v), std::abs((*mq)[axis] - v)});
          ++crossings;
        }
      }
    }
  EXPECT_EQ(seams, 5);  // front-left, front-right, front-floor, left-floor, right-floor
  EXPECT_GT(crossings, 10);
  const double pitch = 3.0 / 1024;  // metres per pixel on every cave4 wall
  EXPECT_LT(worstBetween, 0.1 * pitch);
  EXPECT_LT(worstToValue, 0.1 * pitch);
  std::printf("%d seams, %d crossings: worst mismatch across a seam %.3g px, to the grid value %.3g px\n", seams, crossings,
              worstBetween / pitch, worstToValue / pitch);
}

// Reads the label back from the image: each 5x7 cell sampled at its font pixels' centres and
// matched against the font.
std::string readLabel(const raster::Target& t, std::size_t chars) {
  const AlignmentLabelLayout l = alignmentLabelLayout(t.width, t.height, chars);
  const std::string font = ALIGN_FONT_CHARS;
  std::string out;
  for (std::size_t i = 0; i < chars; ++i) {
    std::array<uint8_t, 7> g{};
    for (int r = 0; r < 7; ++r)
      for (int c = 0; c < 5; ++c) {
        const int x = l.x + 6 * l.scale * int(i) + c * l.scale + l.scale / 2, y = l.y + r * l.scale + l.scale / 2;
        const bool on = channel(t, x, y, 0) == 255 && channel(t, x, y, 1) == 255 && channel(t, x, y, 2) == 255;
        g[r] |= uint8_t(on) << (4 - c);
      }
    char found = '#';
    for (char ch : font)
      if (alignmentGlyph(ch) == g) found = ch;
    out += found;
  }
  return out;
}

TEST(AlignmentPattern, EveryImageCarriesItsWallAndEyeLabel) {
  // cave4 at half its pixels (labels at scale 3), to keep the test quick.
  DisplayConfig d = cave4();
  for (WallConfig& w : d.walls) {
    w.pixelWidth /= 2;
    w.pixelHeight /= 2;
  }
  for (bool swap : {false, true}) {
    AlignmentOptions o;
    o.swapEyes = swap;
    Frame f;
    drawAlignmentFrame(d, d.viewer.eyes, d.viewer.defaultHead, o, f);
    ASSERT_EQ(f.views.size(), d.walls.size() * 2);
    for (const WallEyeView& v : f.views) {
      const Eye shown = swap ? (v.eye == Eye::Left ? Eye::Right : Eye::Left) : v.eye;
      std::string want = d.walls[v.wall].name + " " + std::string(eyeName(shown));
      for (char& c : want) c = char(std::toupper(static_cast<unsigned char>(c)));
      EXPECT_EQ(readLabel(v.target, want.size()), want);
    }
  }
  // The font tells every character apart (so reading back is meaningful).
  const std::string font = ALIGN_FONT_CHARS;
  for (size_t i = 0; i < font.size(); ++i)
    for (size_t j = i + 1; j < font.size(); ++j) EXPECT_NE(alignmentGlyph(font[i]), alignmentGlyph(font[j])) << font[i] << font[j];
  EXPECT_EQ(alignmentGlyph('a'), alignmentGlyph('A'));
  EXPECT_EQ(alignmentGlyph('~'), alignmentGlyph('?'));
}

// Centroid of the pixels exactly of `colour`.
std::optional<Vec2d> colourCentroid(const raster::Target& t, const AlignColour& colour) {
  double n = 0, sx = 0, sy = 0;
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x)
      if (channel(t, x, y, 0) == colour[0] && channel(t, x, y, 1) == colour[1] && channel(t, x, y, 2) == colour[2]) {
        n += 1;
        sx += x + 0.5;
        sy += y + 0.5;
      }
  if (n < 10) return std::nullopt;
  return Vec2d(sx / n, sy / n);
}

TEST(AlignmentPattern, GazeMarkerSitsWhereTheHeadLooks) {
  const DisplayConfig& d = cave4Front();
  AlignmentOptions o;
  o.drawProbe = false;
  // Default head (0, 0.65, 0.3), and one turned 20 degrees left and looking 10 degrees down.
  const Pose turned{Vec3d(0.2, 0.5, 0.1), glm::angleAxis(glm::radians(20.0), Vec3d(0, 1, 0)) *
                                               glm::angleAxis(glm::radians(-10.0), Vec3d(1, 0, 0))};
  for (const Pose& head : {d.viewer.defaultHead, turned}) {
    Frame f;
    drawAlignmentFrame(d, d.viewer.eyes, head, o, f);
    const int front = wallIndex(d, "front");
    const WallConfig& w = d.walls[front];
    // Independent: the gaze ray meets the plane z = -1.5.
    const Vec3d dir = head.orientation * Vec3d(0, 0, -1);
    const Vec3d hit = head.position + ((-1.5 - head.position.z) / dir.z) * dir;
    const Vec2d want((hit.x + 1.5) / 3.0 * 1024, (1.25 - hit.y) / 2.25 * 768);
    const auto got = colourCentroid(imageOf(f, front, Eye::Left), ALIGN_GAZE_COLOUR);
    ASSERT_TRUE(got.has_value());
    EXPECT_NEAR(got->x, want.x, 0.5);
    EXPECT_NEAR(got->y, want.y, 0.5);
    EXPECT_EQ(w.name, "front");
  }
}

TEST(AlignmentPattern, ProbeRingsSeparateByTheIpd) {
  const DisplayConfig& d = cave4Front();
  AlignmentOptions o;
  o.drawGaze = false;
  const int front = wallIndex(d, "front");
  const Pose head = d.viewer.defaultHead;  // (0, 0.65, 0.3) looking -z; the front wall 1.8 m away
  for (double ipd : {0.063, 0.070}) {
    const EyeModel eyes = d.viewer.eyes.withIpd(ipd);
    for (bool swap : {false, true}) {
      o.swapEyes = swap;
      Frame f;
      drawAlignmentFrame(d, eyes, head, o, f);
      const auto left = colourCentroid(imageOf(f, front, swap ? Eye::Right : Eye::Left), ALIGN_LEFT_COLOUR);
      const auto right = colourCentroid(imageOf(f, front, swap ? Eye::Left : Eye::Right), ALIGN_RIGHT_COLOUR);
      ASSERT_TRUE(left && right);
      // Independent: the line from each eye through the probe (1 m ahead) meets z = -1.5 at
      // x = eye + (0 - eye) 1.8 / 1.0, i.e. the rings are ipd (1.8 - 1) / 1 apart, mirrored.
      const double px = 1024 / 3.0;
      EXPECT_NEAR(left->x, 512 + (-ipd / 2 * (1 - 1.8)) * px, 0.5) << ipd;
      EXPECT_NEAR(right->x, 512 + (ipd / 2 * (1 - 1.8)) * px, 0.5) << ipd;
      EXPECT_NEAR(left->x - right->x, ipd * 0.8 * px, 0.5) << ipd;
      EXPECT_NEAR(left->y, (1.25 - 0.65) / 2.25 * 768, 0.5);
      // Each eye's image carries only its own probe colour.
      EXPECT_FALSE(colourCentroid(imageOf(f, front, swap ? Eye::Right : Eye::Left), ALIGN_RIGHT_COLOUR).has_value());
    }
  }
}

TEST(AlignmentPattern, HeadAttachedWallsDrawTheirGridInHeadCoordinates) {
  const DisplayConfig d = loadDisplayConfig(SHIPPED + "hmd_dk2.json");
  const Pose a = d.viewer.defaultHead;
  const Pose b{Vec3d(0.4, 1.5, -0.3), glm::angleAxis(glm::radians(35.0), Vec3d(0, 1, 0))};
  Frame fa, fb;
  AlignmentOptions o;
  o.drawProbe = false;
  o.drawGaze = false;
  EyeModel mono = d.viewer.eyes;
  mono.stereo = false;
  drawAlignmentFrame(d, mono, a, o, fa);
  drawAlignmentFrame(d, mono, b, o, fb);
  // The panels move with the head: their grid images do not change when the head does.
  ASSERT_EQ(fa.views.size(), fb.views.size());
  for (size_t i = 0; i < fa.views.size(); ++i) EXPECT_EQ(fa.views[i].target.colour, fb.views[i].target.colour);
}

}  // namespace
}  // namespace cavern
