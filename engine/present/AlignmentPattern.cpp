// Alignment test patterns: the per-pixel grid in room coordinates, outline, gaze and probe markers, and the bitmap-font labels.
#include "cavern/present/AlignmentPattern.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "cavern/display/Projection.h"

namespace cavern {

namespace {

using Glyph = std::array<uint8_t, 7>;

// 5x7 glyphs, row 0 on top, bit 4 leftmost; in the order of ALIGN_FONT_CHARS.
constexpr Glyph FONT[] = {
    {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // A
    {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E},  // B
    {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E},  // C
    {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E},  // D
    {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F},  // E
    {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10},  // F
    {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F},  // G
    {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // H
    {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E},  // I
    {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C},  // J
    {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11},  // K
    {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F},  // L
    {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11},  // M
    {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11},  // N
    {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // O
    {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10},  // P
    {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D},  // Q
    {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11},  // R
    {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E},  // S
    {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04},  // T
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // U
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04},  // V
    {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A},  // W
    {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11},  // X
    {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04},  // Y
    {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F},  // Z
    {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E},  // 0
    {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},  // 1
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F},  // 2
    {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},  // 3
    {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02},  // 4
    {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},  // 5
    {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E},  // 6
    {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},  // 7
    {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E},  // 8
    {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C},  // 9
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00},  // space
    {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00},  // -
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F},  // _
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C},  // .
    {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00},  // :
    {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00},  // =
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04},  // ?
};
static_assert(sizeof(FONT) / sizeof(FONT[0]) == std::string_view(ALIGN_FONT_CHARS).size());

uint32_t pack(const AlignColour& c) noexcept { return 0xFF000000u | c[0] | uint32_t(c[1]) << 8 | uint32_t(c[2]) << 16; }

// dst + coverage (colour - dst) per channel in sRGB8, rounded half away from zero.
void blend(uint32_t& dst, const AlignColour& c, double coverage) noexcept {
  if (!(coverage > 0.0)) return;
  if (coverage >= 1.0) {
    dst = pack(c);
    return;
  }
  uint32_t out = 0xFF000000u;
  for (int k = 0; k < 3; ++k) {
    const double d = double((dst >> (8 * k)) & 0xFF);
    out |= uint32_t(std::lround(d + coverage * (c[k] - d))) << (8 * k);
  }
  dst = out;
}

double coverageAt(double distPx, double widthPx) noexcept { return std::clamp(0.5 * widthPx + 0.5 - distPx, 0.0, 1.0); }

Eye otherEye(Eye e) noexcept { return e == Eye::Left ? Eye::Right : e == Eye::Right ? Eye::Left : Eye::Mono; }

}  // namespace

const std::array<uint8_t, 7>& alignmentGlyph(char c) noexcept {
  const char u = char(std::toupper(static_cast<unsigned char>(c)));
  const std::string_view chars(ALIGN_FONT_CHARS);
  const auto i = chars.find(u);
  return FONT[i == std::string_view::npos ? chars.size() - 1 : i];
}

AlignmentLabelLayout alignmentLabelLayout(int width, int height, std::size_t chars) noexcept {
  AlignmentLabelLayout l;
  l.scale = std::clamp(width / (12 * (int(chars) + 2)), 1, 6);
  const int w = 6 * l.scale * int(chars) - l.scale;
  l.x = width / 2 - w / 2;
  l.y = 3 * height / 4 - 7 * l.scale / 2;
  return l;
}

std::string alignmentLabel(const std::string& wallName, Eye eye) {
  std::string s = wallName + " " + std::string(eyeName(eye));
  for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

Vec2d alignmentPixelOf(const Screen& s, int width, int height, const Vec3d& p) noexcept {
  const Vec3d r = p - s.lowerLeft;
  return Vec2d(glm::dot(r, s.right) / s.width * width, (1.0 - glm::dot(r, s.up) / s.height) * height);
}

std::optional<Vec3d> alignmentRayHit(const Screen& s, const Vec3d& origin, const Vec3d& dir) noexcept {
  const double denom = glm::dot(dir, s.normal);
  if (std::abs(denom) < 1e-15) return std::nullopt;
  const double t = glm::dot(s.lowerLeft - origin, s.normal) / denom;
  if (!(t > 0.0)) return std::nullopt;
  const Vec3d p = origin + t * dir;
  const double u = glm::dot(p - s.lowerLeft, s.right), v = glm::dot(p - s.lowerLeft, s.up);
  if (u < 0.0 || u > s.width || v < 0.0 || v > s.height) return std::nullopt;
  return p;
}

void drawAlignmentPattern(const AlignmentView& view, const AlignmentOptions& o, raster::Target& t) {
  const int W = view.width, H = view.height;
  t.width = W;
  t.height = H;
  t.colour.assign(size_t(W) * H, pack(ALIGN_BACKGROUND));
  t.depth.clear();
  t.id.clear();
  if (W <= 0 || H <= 0) return;
  const Screen& g = view.gridScreen;
  const double pitchX = g.width / W, pitchY = g.height / H;
  const double pitch = 0.5 * (pitchX + pitchY);

  // Grid: per axis, the coordinate's change per pixel across and down the image.
  const AlignColour axisColour[3] = {ALIGN_X_COLOUR, ALIGN_Y_COLOUR, ALIGN_Z_COLOUR};
  double gradPx[3];
  for (int a = 0; a < 3; ++a) gradPx[a] = std::hypot(g.right[a] * pitchX, g.up[a] * pitchY);
  const double spacing = o.gridSpacing > 0 ? o.gridSpacing : 0.1;
  const int major = std::max(o.majorEvery, 1);

  // Markers, in pixel coordinates of the room screen (same pixels).
  const Vec3d gazeDir = view.roomFromHead.transformVector(Vec3d(0, 0, -1));
  const Vec3d headPos = view.roomFromHead.position;
  std::optional<Vec2d> gazePx, probePx;
  if (auto h = o.drawGaze ? alignmentRayHit(view.roomScreen, headPos, gazeDir) : std::nullopt) gazePx = alignmentPixelOf(view.roomScreen, W, H, *h);
  const Vec3d probe = headPos + view.probeDistanceM * gazeDir;
  if (auto h = o.drawProbe ? alignmentRayHit(view.roomScreen, view.eyeInRoom, probe - view.eyeInRoom) : std::nullopt)
    probePx = alignmentPixelOf(view.roomScreen, W, H, *h);
  const AlignColour probeColour = view.eye == Eye::Right ? ALIGN_RIGHT_COLOUR : ALIGN_LEFT_COLOUR;

  // Marker bounding boxes (pixels), so the per-pixel marker tests run only near them.
  const double reachPx = 0.5 * o.markerWidthPx + 1.0;
  auto box = [&](const std::optional<Vec2d>& c, double radiusM, int out[4]) {
    if (!c) return;
    const double rx = radiusM / pitchX + reachPx, ry = radiusM / pitchY + reachPx;
    out[0] = std::max(0, int(std::floor(c->x - rx)));
    out[1] = std::min(W, int(std::ceil(c->x + rx)) + 1);
    out[2] = std::max(0, int(std::floor(c->y - ry)));
    out[3] = std::min(H, int(std::ceil(c->y + ry)) + 1);
  };
  int gazeBox[4] = {0, 0, 0, 0}, probeBox[4] = {0, 0, 0, 0};
  box(gazePx, std::max(o.gazeArmM, o.gazeRingM), gazeBox);
  box(probePx, o.probeRingM, probeBox);
  auto inBox = [](const int b[4], int x, int y) { return x >= b[0] && x < b[1] && y >= b[2] && y < b[3]; };

  // Each coordinate is affine in the pixel centre: p[a] = base[a] + x stepX[a] + y stepY[a].
  const double inv = 1.0 / spacing;
  const double reachLine = 0.5 * std::max(o.majorWidthPx, o.minorWidthPx) + 0.5;
  Vec3d base = g.lowerLeft + (0.5 * pitchX) * g.right + ((H - 0.5) * pitchY) * g.up;
  const Vec3d stepX = pitchX * g.right, stepY = -pitchY * g.up;
  for (int y = 0; y < H; ++y) {
    uint32_t* row = t.colour.data() + size_t(y) * W;
    const Vec3d rowStart = base + double(y) * stepY;
    for (int x = 0; x < W; ++x) {
      uint32_t& px = row[x];
      for (int a = 0; a < 3; ++a) {
        if (gradPx[a] < 1e-12) continue;  // the wall's normal axis: constant on the wall
        const double c = rowStart[a] + double(x) * stepX[a];
        const double k = std::floor(c * inv + 0.5);
        const double d = std::abs(c - k * spacing) / gradPx[a];
        if (d >= reachLine) continue;
        const long ki = long(k);
        const double w = ki % major == 0 ? o.majorWidthPx : o.minorWidthPx;
        blend(px, axisColour[a], coverageAt(d, w));
      }
      const int edge = std::min(std::min(x, W - 1 - x), std::min(y, H - 1 - y));
      if (edge < ALIGN_BORDER_WIDTH_PX) px = pack(ALIGN_BORDER_COLOUR);
      const Vec2d c(x + 0.5, y + 0.5);
      if (gazePx && inBox(gazeBox, x, y)) {
        const double dx = (c.x - gazePx->x) * pitchX, dy = (c.y - gazePx->y) * pitchY;
        double cov = coverageAt(std::abs(std::hypot(dx, dy) - o.gazeRingM) / pitch, o.markerWidthPx);
        if (std::abs(dx) <= o.gazeArmM) cov = std::max(cov, coverageAt(std::abs(dy) / pitchY, o.markerWidthPx));
        if (std::abs(dy) <= o.gazeArmM) cov = std::max(cov, coverageAt(std::abs(dx) / pitchX, o.markerWidthPx));
        blend(px, ALIGN_GAZE_COLOUR, cov);
      }
      if (probePx && inBox(probeBox, x, y)) {
        const double dx = (c.x - probePx->x) * pitchX, dy = (c.y - probePx->y) * pitchY;
        blend(px, probeColour, coverageAt(std::abs(std::hypot(dx, dy) - o.probeRingM) / pitch, o.markerWidthPx));
      }
    }
  }

  // Label: a black box, then the glyphs.
  const AlignmentLabelLayout l = alignmentLabelLayout(W, H, view.label.size());
  const int s = l.scale, n = int(view.label.size());
  const int bx0 = l.x - 2 * s, by0 = l.y - 2 * s, bx1 = l.x + 6 * s * n - s + 2 * s, by1 = l.y + 7 * s + 2 * s;
  for (int y = std::max(by0, 0); y < std::min(by1, H); ++y)
    for (int x = std::max(bx0, 0); x < std::min(bx1, W); ++x) t.colour[size_t(y) * W + x] = pack(ALIGN_LABEL_BOX);
  for (int i = 0; i < n; ++i) {
    const Glyph& gl = alignmentGlyph(view.label[i]);
    for (int r = 0; r < 7; ++r)
      for (int col = 0; col < 5; ++col) {
        if (!((gl[r] >> (4 - col)) & 1)) continue;
        for (int yy = 0; yy < s; ++yy)
          for (int xx = 0; xx < s; ++xx) {
            const int x = l.x + 6 * s * i + col * s + xx, y = l.y + r * s + yy;
            if (x >= 0 && x < W && y >= 0 && y < H) t.colour[size_t(y) * W + x] = pack(ALIGN_LABEL_COLOUR);
          }
      }
  }
}

void drawAlignmentFrame(const DisplayConfig& d, const EyeModel& eyes, const Pose& roomFromHead, const AlignmentOptions& o,
                        Frame& frame) {
  const Viewer viewer{roomFromHead, eyes};
  const std::vector<Eye> list = eyes.eyes();
  frame.roomFromHead = roomFromHead;
  frame.views.resize(d.walls.size() * list.size());
  frame.renderMs = 0.0;
  size_t k = 0;
  for (size_t w = 0; w < d.walls.size(); ++w) {
    const WallConfig& wall = d.walls[w];
    const Screen screen = d.screenInRoom(wall, roomFromHead);
    for (Eye e : list) {
      WallEyeView& v = frame.views[k++];
      v.wall = int(w);
      v.eye = e;
      v.view = computeViewSpec(screen, viewer.eyeInRoom(e), e, d.viewer.nearCap);
      v.stats = raster::Stats{};
      v.renderMs = 0.0;
      const Eye shown = o.swapEyes ? otherEye(e) : e;
      AlignmentView av;
      av.gridScreen = wall.headAttached ? wall.screen : screen;
      av.roomScreen = screen;
      av.width = wall.pixelWidth;
      av.height = wall.pixelHeight;
      av.label = alignmentLabel(wall.name, shown);
      av.eyeInRoom = viewer.eyeInRoom(shown);
      av.eye = shown;
      av.roomFromHead = roomFromHead;
      av.probeDistanceM = o.probeDistanceM;
      drawAlignmentPattern(av, o, v.target);
    }
  }
}

}  // namespace cavern
