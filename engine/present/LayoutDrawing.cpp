// Draws a display layout (top view and perspective) with a small line/polygon painter and OpenImageIO text.
#include "cavern/present/LayoutDrawing.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include "cavern/math/Bounds.h"

namespace cavern {

namespace {

using Rgb = std::array<uint8_t, 3>;

constexpr double PI = 3.14159265358979323846;
constexpr Rgb TEXT_COLOUR = {35, 35, 35};
constexpr Rgb CAPTION_COLOUR = {90, 90, 90};
constexpr Rgb RULE_COLOUR = {205, 205, 205};
constexpr Rgb HEAD_FILL = {250, 214, 170};
constexpr Rgb HEAD_LINE = {45, 45, 45};
constexpr Rgb AXIS_X = {200, 40, 40};
constexpr Rgb AXIS_Y = {30, 140, 30};
constexpr Rgb AXIS_Z = {40, 70, 210};
constexpr int TITLE_SIZE = 22;
constexpr int SUBTITLE_SIZE = 14;
constexpr int LABEL_SIZE = 15;
constexpr int CAPTION_SIZE = 14;
// Perspective camera: elevation above the horizontal, azimuth off straight behind the head,
// half the field of view (the walls' bounding sphere fits it).
constexpr double CAMERA_ELEVATION_DEG = 30.0;
constexpr double CAMERA_AZIMUTH_DEG = 12.0;
constexpr double CAMERA_HALF_FOV_DEG = 24.0;
// Coordinates beyond this (pixels) are not drawn (a guard against degenerate projections).
constexpr double MAX_COORD = 1e6;

Rgb darker(Rgb c, double f) {
  return {static_cast<uint8_t>(std::lround(c[0] * f)), static_cast<uint8_t>(std::lround(c[1] * f)),
          static_cast<uint8_t>(std::lround(c[2] * f))};
}

bool finite2(const Vec2d& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) < MAX_COORD && std::abs(p.y) < MAX_COORD;
}

// Paints into one rectangle of the image (the panel), blending per the documented rule.
class Canvas {
public:
  Canvas(Rgb8Image& img, int x0, int y0, int x1, int y1) : mImg(img), mX0(x0), mY0(y0), mX1(x1), mY1(y1) {}

  void blend(int x, int y, const Rgb& c, double a) {
    if (x < mX0 || y < mY0 || x >= mX1 || y >= mY1 || !(a > 0)) return;
    uint8_t* p = &mImg.rgb[(static_cast<size_t>(y) * mImg.width + x) * 3];
    if (a >= 1) {
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
      return;
    }
    for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(p[k] + a * (double(c[k]) - p[k])));
  }

  // A segment of the given width, antialiased by the distance of each pixel centre.
  void line(const Vec2d& p, const Vec2d& q, double width, const Rgb& c, double alpha = 1.0) {
    if (!finite2(p) || !finite2(q)) return;
    const double hw = 0.5 * width;
    const int xa = std::max(mX0, static_cast<int>(std::floor(std::min(p.x, q.x) - hw - 1)));
    const int xb = std::min(mX1 - 1, static_cast<int>(std::ceil(std::max(p.x, q.x) + hw + 1)));
    const int ya = std::max(mY0, static_cast<int>(std::floor(std::min(p.y, q.y) - hw - 1)));
    const int yb = std::min(mY1 - 1, static_cast<int>(std::ceil(std::max(p.y, q.y) + hw + 1)));
    const Vec2d d = q - p;
    const double len2 = glm::dot(d, d);
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const Vec2d c0(x + 0.5, y + 0.5);
        const double t = len2 > 0 ? std::clamp(glm::dot(c0 - p, d) / len2, 0.0, 1.0) : 0.0;
        const double dist = glm::length(c0 - (p + t * d));
        const double cover = std::clamp(hw + 0.5 - dist, 0.0, 1.0);
        if (cover > 0) blend(x, y, c, alpha * cover);
      }
  }

  void arrow(const Vec2d& p, const Vec2d& q, double width, const Rgb& c, double headPx = 9.0) {
    line(p, q, width, c);
    const Vec2d d = q - p;
    const double len = glm::length(d);
    if (!(len > 1e-9)) return;
    const Vec2d u = d / len, n(-u.y, u.x);
    const double h = std::min(headPx, 0.5 * len);
    polygon({q, q - h * u + 0.5 * h * n, q - h * u - 0.5 * h * n}, c, 1.0);
  }

  // Even-odd fill of a polygon: a pixel is inside when its centre is.
  void polygon(const std::vector<Vec2d>& pts, const Rgb& c, double alpha) {
    if (pts.size() < 3) return;
    double ylo = pts[0].y, yhi = pts[0].y;
    for (const Vec2d& p : pts) {
      if (!finite2(p)) return;
      ylo = std::min(ylo, p.y);
      yhi = std::max(yhi, p.y);
    }
    const int ya = std::max(mY0, static_cast<int>(std::floor(ylo)));
    const int yb = std::min(mY1 - 1, static_cast<int>(std::ceil(yhi)));
    std::vector<double> xs;
    for (int y = ya; y <= yb; ++y) {
      const double yc = y + 0.5;
      xs.clear();
      for (size_t i = 0; i < pts.size(); ++i) {
        const Vec2d& a = pts[i];
        const Vec2d& b = pts[(i + 1) % pts.size()];
        if ((a.y <= yc && yc < b.y) || (b.y <= yc && yc < a.y)) xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
      }
      std::sort(xs.begin(), xs.end());
      for (size_t i = 0; i + 1 < xs.size(); i += 2) {
        const int xa = std::max(mX0, static_cast<int>(std::ceil(xs[i] - 0.5)));
        const int xb = std::min(mX1, static_cast<int>(std::ceil(xs[i + 1] - 0.5)));
        for (int x = xa; x < xb; ++x) blend(x, y, c, alpha);
      }
    }
  }

  void disc(const Vec2d& centre, double r, const Rgb& c, double alpha = 1.0) {
    if (!finite2(centre) || !(r > 0) || r > MAX_COORD) return;
    const int xa = std::max(mX0, static_cast<int>(std::floor(centre.x - r - 1)));
    const int xb = std::min(mX1 - 1, static_cast<int>(std::ceil(centre.x + r + 1)));
    const int ya = std::max(mY0, static_cast<int>(std::floor(centre.y - r - 1)));
    const int yb = std::min(mY1 - 1, static_cast<int>(std::ceil(centre.y + r + 1)));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const double cover = std::clamp(r + 0.5 - glm::length(Vec2d(x + 0.5, y + 0.5) - centre), 0.0, 1.0);
        if (cover > 0) blend(x, y, c, alpha * cover);
      }
  }

  void ring(const Vec2d& centre, double r, double width, const Rgb& c) {
    if (!finite2(centre) || !(r > 0) || r > MAX_COORD) return;
    const double hw = 0.5 * width;
    const int xa = std::max(mX0, static_cast<int>(std::floor(centre.x - r - hw - 1)));
    const int xb = std::min(mX1 - 1, static_cast<int>(std::ceil(centre.x + r + hw + 1)));
    const int ya = std::max(mY0, static_cast<int>(std::floor(centre.y - r - hw - 1)));
    const int yb = std::min(mY1 - 1, static_cast<int>(std::ceil(centre.y + r + hw + 1)));
    for (int y = ya; y <= yb; ++y)
      for (int x = xa; x <= xb; ++x) {
        const double dist = std::abs(glm::length(Vec2d(x + 0.5, y + 0.5) - centre) - r);
        const double cover = std::clamp(hw + 0.5 - dist, 0.0, 1.0);
        if (cover > 0) blend(x, y, c, cover);
      }
  }

private:
  Rgb8Image& mImg;
  int mX0, mY0, mX1, mY1;
};

// Text to draw once the geometry is done. x, y: the anchor; align: 0 left, 1 centred on x.
struct TextItem {
  double x = 0, y = 0;  // pixels; y is the baseline, or the vertical centre when centred
  std::string text;
  int size = LABEL_SIZE;
  Rgb colour = TEXT_COLOUR;
  bool centred = false;
  // When non-zero (unit): the text box is centred on anchor + t away, with t just large enough
  // that the box keeps `gap` pixels from the anchor in that direction (labels beside a line).
  Vec2d away{0.0};
  double gap = 0;
  bool avoid = false;             // moved along `away` (or up) until it overlaps no earlier text
  std::array<int, 4> clip{};      // x0, y0, x1, y1: the box is kept inside (ignored when x1 <= x0)
};

std::string findFont() {
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
                        "/usr/share/fonts/dejavu/DejaVuSans.ttf"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p;
  }
  return "DejaVuSans";  // let OpenImageIO search its font path
}

void drawTexts(Rgb8Image& img, const std::vector<TextItem>& items) {
  if (items.empty()) return;
  OIIO::ImageSpec spec(img.width, img.height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec, img.rgb.data());
  const std::string font = findFont();
  struct Box {
    int x0, y0, x1, y1;
  };
  std::vector<Box> placed;
  auto overlaps = [&](const Box& b) {
    for (const Box& p : placed)
      if (b.x0 < p.x1 + 2 && p.x0 < b.x1 + 2 && b.y0 < p.y1 + 2 && p.y0 < b.y1 + 2) return true;
    return false;
  };
  for (const TextItem& t : items) {
    if (t.text.empty() || !std::isfinite(t.x) || !std::isfinite(t.y) || std::abs(t.x) > MAX_COORD ||
        std::abs(t.y) > MAX_COORD)
      continue;
    const OIIO::ROI roi = OIIO::ImageBufAlgo::text_size(t.text, t.size, font);
    if (!roi.defined()) continue;
    int x = static_cast<int>(std::lround(t.x)), y = static_cast<int>(std::lround(t.y));
    if (t.centred) {
      if (t.away != Vec2d(0.0)) {
        const double hw = 0.5 * (roi.xend - roi.xbegin), hh = 0.5 * (roi.yend - roi.ybegin);
        const double push = t.gap + std::abs(t.away.x) * hw + std::abs(t.away.y) * hh;
        x = static_cast<int>(std::lround(t.x + push * t.away.x));
        y = static_cast<int>(std::lround(t.y + push * t.away.y));
      }
      x -= (roi.xbegin + roi.xend) / 2;
      y -= (roi.ybegin + roi.yend) / 2;
    }
    auto boxAt = [&](int bx, int by) { return Box{bx + roi.xbegin, by + roi.ybegin, bx + roi.xend, by + roi.yend}; };
    auto clamped = [&](int& bx, int& by) {
      if (t.clip[2] <= t.clip[0]) return;
      if (const Box b = boxAt(bx, by); b.x1 > t.clip[2]) bx -= b.x1 - t.clip[2];
      if (const Box b = boxAt(bx, by); b.x0 < t.clip[0]) bx += t.clip[0] - b.x0;
      if (const Box b = boxAt(bx, by); b.y1 > t.clip[3]) by -= b.y1 - t.clip[3];
      if (const Box b = boxAt(bx, by); b.y0 < t.clip[1]) by += t.clip[1] - b.y0;
    };
    clamped(x, y);
    if (t.avoid) {
      const Vec2d dir = t.away != Vec2d(0.0) ? t.away : Vec2d(0, -1);
      const int x0 = x, y0 = y;
      for (int k = 1; k <= 60 && overlaps(boxAt(x, y)); ++k) {
        x = x0 + static_cast<int>(std::lround(3.0 * k * dir.x));
        y = y0 + static_cast<int>(std::lround(3.0 * k * dir.y));
        clamped(x, y);
      }
    }
    placed.push_back(boxAt(x, y));
    const float c[3] = {t.colour[0] / 255.0f, t.colour[1] / 255.0f, t.colour[2] / 255.0f};
    OIIO::ImageBufAlgo::render_text(buf, x, y, t.text, t.size, font, OIIO::cspan<float>(c, 3));
  }
  (void)OIIO::geterror();  // a missing font leaves the drawing without text; nothing else to report
}

std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, std::isfinite(v) ? v : 0.0);
  return b;
}

// "+x", "-z", ... for a vector along a coordinate axis (the dominant component otherwise).
std::string axisName(const Vec3d& v) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[k])) k = i;
  return std::string(v[k] < 0 ? "-" : "+") + "xyz"[k];
}

Vec3d imageRightFor(UpAxis up) {
  return (up == UpAxis::PosX || up == UpAxis::NegX) ? Vec3d(0, 1, 0) : Vec3d(1, 0, 0);
}

struct WallGeom {
  std::array<Vec3d, 4> corners;  // ll, lr, ur, ul in the room frame at the default head
  Screen screen;
  Rgb colour{};
};

std::vector<WallGeom> wallGeometry(const DisplayConfig& cfg) {
  std::vector<WallGeom> out;
  for (size_t i = 0; i < cfg.walls.size(); ++i) {
    const Screen s = cfg.screenInRoom(cfg.walls[i], cfg.viewer.defaultHead);
    WallGeom g;
    g.screen = s;
    g.corners = {s.lowerLeft, s.lowerRight, s.upperRight(), s.upperLeft};
    g.colour = layoutWallColour(i);
    out.push_back(g);
  }
  return out;
}

bool finite3(const Vec3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

double niceScaleLength(double pxPerM, double maxPx) {
  double best = 0.01;
  for (double l : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
    if (l * pxPerM <= maxPx) best = l;
  return best;
}

std::string lengthLabel(double m) {
  if (m < 1.0) return fixed(m * 100.0, 0) + " cm";
  return fixed(m, 0) + " m";
}

// The order to paint walls in: ascending key, file order among equals.
std::vector<size_t> orderBy(const std::vector<double>& key) {
  std::vector<size_t> idx(key.size());
  std::iota(idx.begin(), idx.end(), size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
  return idx;
}

// A small triangle in the lower-left corner of each wall, so the image's orientation shows.
std::vector<Vec3d> lowerLeftMark(const Screen& s) {
  const double m = 0.08 * std::min(s.width, s.height);
  return {s.lowerLeft, s.lowerLeft + m * s.right, s.lowerLeft + m * s.up};
}

// Head glyph points in the room frame.
struct HeadGlyph {
  Vec3d skullCentre{0.0}, eyeMid{0.0}, leftEye{0.0}, rightEye{0.0}, gaze{0, 0, -1};
};

HeadGlyph headGlyph(const DisplayConfig& cfg) {
  const Pose& h = cfg.viewer.defaultHead;
  HeadGlyph g;
  g.eyeMid = h.transformPoint(cfg.viewer.eyes.monoEyeInHead());
  g.skullCentre = h.transformPoint(Vec3d(0, 0, 0.8 * LAYOUT_HEAD_RADIUS_M));
  g.leftEye = h.transformPoint(cfg.viewer.eyes.leftEyeInHead);
  g.rightEye = h.transformPoint(cfg.viewer.eyes.rightEyeInHead);
  g.gaze = h.transformVector(Vec3d(0, 0, -1));
  return g;
}

void drawTopView(Rgb8Image& img, const DisplayConfig& cfg, const LayoutDrawingOptions& opts,
                 const std::vector<WallGeom>& walls, std::vector<TextItem>& texts) {
  const int panelW = opts.width / 2;
  const int y0 = LAYOUT_TITLE_HEIGHT, y1 = LAYOUT_TITLE_HEIGHT + opts.panelHeight;
  Canvas cv(img, 0, y0, panelW, y1);
  const TopViewMapping map = layoutTopView(cfg, opts);
  const Vec3d up = upVector(cfg.up);
  auto px = [&](const Vec3d& p) { return map.pixel(p); };

  // Outlines: walls seen face-on from above (floors, ceilings) first, then the walls seen
  // edge-on, whose outline is all that shows of them; each set lowest top first.
  std::vector<double> fillKey, faceOnKey, edgeOnKey;
  std::vector<size_t> faceOnIdx, edgeOnIdx;
  for (size_t i = 0; i < walls.size(); ++i) {
    const WallGeom& w = walls[i];
    fillKey.push_back(glm::dot(w.screen.centre(), up));
    double top = -std::numeric_limits<double>::infinity();
    for (const Vec3d& c : w.corners) top = std::max(top, glm::dot(c, up));
    const bool faceOn = std::abs(glm::dot(w.screen.normal, up)) > 0.5;
    (faceOn ? faceOnKey : edgeOnKey).push_back(top);
    (faceOn ? faceOnIdx : edgeOnIdx).push_back(i);
  }
  std::vector<size_t> lineOrder;
  for (size_t k : orderBy(faceOnKey)) lineOrder.push_back(faceOnIdx[k]);
  for (size_t k : orderBy(edgeOnKey)) lineOrder.push_back(edgeOnIdx[k]);
  for (size_t i : orderBy(fillKey)) {
    std::vector<Vec2d> q;
    for (const Vec3d& c : walls[i].corners) q.push_back(px(c));
    cv.polygon(q, walls[i].colour, LAYOUT_FILL_ALPHA);
  }
  for (size_t i : lineOrder) {
    const WallGeom& w = walls[i];
    std::vector<Vec2d> mark;
    for (const Vec3d& c : lowerLeftMark(w.screen)) mark.push_back(px(c));
    cv.polygon(mark, darker(w.colour, 0.8), 1.0);
    for (int k = 0; k < 4; ++k) cv.line(px(w.corners[k]), px(w.corners[(k + 1) % 4]), LAYOUT_OUTLINE_WIDTH_PX, w.colour);
  }

  // Caption first, so that the labels keep clear of it.
  const std::string rName = axisName(map.imageRight), dName = axisName(map.imageDown);
  texts.push_back({12, y0 + 22.0, "top view, looking down " + axisName(-up) + ": " + rName + " to the right, " + dName +
                                      " down",
                   CAPTION_SIZE, CAPTION_COLOUR, false});

  // The default head, to scale: skull, eyes, gaze.
  const HeadGlyph h = headGlyph(cfg);
  const Vec2d skull = px(h.skullCentre), eyeMid = px(h.eyeMid);
  const double r = std::max(5.0, LAYOUT_HEAD_RADIUS_M * map.scale);
  Vec2d gaze2(glm::dot(h.gaze, map.imageRight), glm::dot(h.gaze, map.imageDown));
  const double g2 = glm::length(gaze2);
  cv.disc(skull, r, HEAD_FILL);
  cv.ring(skull, r, 1.5, HEAD_LINE);
  const double eyeR = std::max(2.0, 0.007 * map.scale);
  cv.disc(px(h.leftEye), eyeR, HEAD_LINE);
  cv.disc(px(h.rightEye), eyeR, HEAD_LINE);
  if (g2 > 0.2) {
    gaze2 /= g2;
    const double len = std::clamp(0.4 * map.scale, 36.0, 140.0);
    cv.arrow(eyeMid, eyeMid + len * gaze2, 2.0, HEAD_LINE);
  } else {  // looking straight up or down: a cross
    cv.line(eyeMid - Vec2d(6, 6), eyeMid + Vec2d(6, 6), 2.0, HEAD_LINE);
    cv.line(eyeMid - Vec2d(6, -6), eyeMid + Vec2d(6, -6), 2.0, HEAD_LINE);
  }
  texts.push_back({skull.x + r + 6, skull.y + r + 4, "default head", CAPTION_SIZE, TEXT_COLOUR, false});

  // Wall names: outside an edge-on wall, beside the centre of a face-on one.
  const Vec2d panelCentre(panelW / 2.0, y0 + opts.panelHeight / 2.0);
  for (size_t i = 0; i < walls.size(); ++i) {
    const WallGeom& w = walls[i];
    const Vec2d c = px(w.screen.centre());
    double area = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec2d a = px(w.corners[k]), b = px(w.corners[(k + 1) % 4]);
      area += a.x * b.y - b.x * a.y;
    }
    area = 0.5 * std::abs(area);
    TextItem label{c.x, c.y, cfg.walls[i].name, LABEL_SIZE, darker(w.colour, 0.6), true};
    if (area < 400.0) {  // edge-on (a wall seen from above): beside it, away from the middle
      Vec2d d = c - panelCentre;
      const double dl = glm::length(d);
      label.away = dl > 1e-6 ? d / dl : Vec2d(0, -1);
    } else {  // face-on: below the centre (ceilings above it)
      label.away = Vec2d(0, glm::dot(w.screen.normal, up) < 0 ? -1.0 : 1.0);
    }
    label.gap = 8.0;
    label.avoid = true;
    label.clip = {4, y0 + 4, panelW - 4, y1 - 4};
    texts.push_back(label);
  }

  // Caption, scale bar, axes.
  const double bar = niceScaleLength(map.scale, 160.0);
  const Vec2d b0(16, y1 - 14.0), b1(16 + bar * map.scale, y1 - 14.0);
  cv.line(b0, b1, 2.0, TEXT_COLOUR);
  cv.line(b0 - Vec2d(0, 5), b0 + Vec2d(0, 5), 2.0, TEXT_COLOUR);
  cv.line(b1 - Vec2d(0, 5), b1 + Vec2d(0, 5), 2.0, TEXT_COLOUR);
  texts.push_back({b1.x + 8, y1 - 9.0, lengthLabel(bar), CAPTION_SIZE, TEXT_COLOUR, false});
  const Vec2d o(panelW - 78.0, y1 - 32.0);
  cv.arrow(o, o + Vec2d(28, 0), 2.0, TEXT_COLOUR, 7.0);
  cv.arrow(o, o + Vec2d(0, 26), 2.0, TEXT_COLOUR, 7.0);
  texts.push_back({o.x + 34, o.y + 5, rName, CAPTION_SIZE, TEXT_COLOUR, false});
  texts.push_back({o.x + 6, o.y + 28, dName, CAPTION_SIZE, TEXT_COLOUR, false});
}

struct Camera {
  Vec3d position{0.0}, right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, -1};
  double focal = 1;  // pixels
  Vec2d centre{0.0};

  // Pixel of p, or nothing when p is not in front of the camera.
  std::optional<Vec2d> project(const Vec3d& p) const {
    const Vec3d d = p - position;
    const double z = glm::dot(d, forward);
    if (!(z > 1e-6)) return std::nullopt;
    return centre + focal * Vec2d(glm::dot(d, right) / z, -glm::dot(d, up) / z);
  }
  double depth(const Vec3d& p) const { return glm::dot(p - position, forward); }
};

void drawPerspective(Rgb8Image& img, const DisplayConfig& cfg, const LayoutDrawingOptions& opts,
                     const std::vector<WallGeom>& walls, std::vector<TextItem>& texts) {
  const int x0 = opts.width / 2, x1 = opts.width;
  const int y0 = LAYOUT_TITLE_HEIGHT, y1 = LAYOUT_TITLE_HEIGHT + opts.panelHeight;
  Canvas cv(img, x0, y0, x1, y1);
  const Vec3d up = upVector(cfg.up);
  const HeadGlyph h = headGlyph(cfg);
  const Vec3d headPos = cfg.viewer.defaultHead.position;

  // Target: centre of the walls' box; radius: the sphere about it holding walls and head.
  Aabb box;
  for (const WallGeom& w : walls)
    for (const Vec3d& c : w.corners)
      if (finite3(c)) box.extend(c);
  if (box.empty() && finite3(headPos)) box.extend(headPos);
  const Vec3d target = box.empty() ? Vec3d(0.0) : box.centre();
  double radius = 0.1;
  for (const WallGeom& w : walls)
    for (const Vec3d& c : w.corners)
      if (finite3(c)) radius = std::max(radius, glm::length(c - target));
  if (finite3(headPos)) radius = std::max(radius, glm::length(headPos - target) + LAYOUT_HEAD_CLEARANCE_M);

  // Camera behind (against the gaze, levelled) and above the head, a little to its right.
  Vec3d gazeLevel = h.gaze - glm::dot(h.gaze, up) * up;
  if (!(glm::length(gazeLevel) > 1e-6) || !finite3(gazeLevel)) gazeLevel = -glm::cross(imageRightFor(cfg.up), up);
  gazeLevel = glm::normalize(gazeLevel);
  const Vec3d back = -gazeLevel;
  const double az = CAMERA_AZIMUTH_DEG * PI / 180.0, el = CAMERA_ELEVATION_DEG * PI / 180.0;
  const Vec3d backTurned = std::cos(az) * back + std::sin(az) * glm::cross(up, back);
  const Vec3d dir = std::cos(el) * backTurned + std::sin(el) * up;
  const double halfFov = CAMERA_HALF_FOV_DEG * PI / 180.0;
  Camera cam;
  cam.position = target + dir * (1.05 * radius / std::sin(halfFov));
  cam.forward = -dir;
  cam.right = glm::normalize(glm::cross(cam.forward, up));
  cam.up = glm::cross(cam.right, cam.forward);
  const double panelW = x1 - x0, panelH = opts.panelHeight;
  cam.focal = (0.5 * std::min(panelW, panelH) - LAYOUT_MARGIN) / std::tan(halfFov);
  cam.centre = Vec2d(x0 + 0.5 * panelW, y0 + 0.5 * panelH + 10.0);

  auto seg = [&](const Vec3d& a, const Vec3d& b, double width, const Rgb& c) {
    auto pa = cam.project(a), pb = cam.project(b);
    if (pa && pb) cv.line(*pa, *pb, width, c);
  };
  auto poly = [&](const std::vector<Vec3d>& pts, const Rgb& c, double alpha) {
    std::vector<Vec2d> q;
    for (const Vec3d& p : pts) {
      auto pp = cam.project(p);
      if (!pp) return;
      q.push_back(*pp);
    }
    cv.polygon(q, c, alpha);
  };

  texts.push_back({x0 + 12.0, y0 + 22.0, "perspective, from behind and above the default head (arrows: wall normals, gaze)",
                   CAPTION_SIZE, CAPTION_COLOUR, false});

  // Room axes: at the origin when it is near the display, else as a compass in the corner.
  const bool originNear = glm::length(target) <= 1.2 * radius;
  const double axisLen = 0.15 * radius;
  const std::array<Vec3d, 3> axisDir = {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1)};
  const std::array<Rgb, 3> axisColour = {AXIS_X, AXIS_Y, AXIS_Z};
  const char* axisLabel[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    std::optional<Vec2d> pa, pb;
    if (originNear) {
      pa = cam.project(Vec3d(0.0));
      pb = cam.project(axisLen * axisDir[k]);
    } else {
      pa = Vec2d(x0 + 56.0, y1 - 56.0);
      pb = *pa + 32.0 * Vec2d(glm::dot(axisDir[k], cam.right), -glm::dot(axisDir[k], cam.up));
    }
    if (!pa || !pb) continue;
    cv.arrow(*pa, *pb, 2.0, axisColour[k], 7.0);
    const Vec2d d = *pb - *pa;
    const double l = glm::length(d);
    const Vec2d at = *pb + (l > 1e-6 ? 10.0 * d / l : Vec2d(0, -10));
    texts.push_back({at.x, at.y, axisLabel[k], CAPTION_SIZE, axisColour[k], true});
  }
  if (!originNear) texts.push_back({x0 + 16.0, y1 - 10.0, "room axes", CAPTION_SIZE, CAPTION_COLOUR, false});

  // Far to near (painter's order), the head among the walls: each wall's fill, outline,
  // lower-left mark and normal; the head's skull (to scale), eyes and gaze.
  std::vector<double> key;
  for (const WallGeom& w : walls) key.push_back(-cam.depth(w.screen.centre()));
  key.push_back(-cam.depth(h.skullCentre));
  for (size_t i : orderBy(key)) {
    if (i == walls.size()) {
      auto ps = cam.project(h.skullCentre);
      if (!ps) continue;
      const double r = std::max(4.0, cam.focal * LAYOUT_HEAD_RADIUS_M / cam.depth(h.skullCentre));
      cv.disc(*ps, r, HEAD_FILL, 0.6);  // translucent: what is in front of the eyes shows through
      cv.ring(*ps, r, 1.5, HEAD_LINE);
      const double eyeR = std::max(1.5, 0.08 * r);
      if (auto pl = cam.project(h.leftEye)) cv.disc(*pl, eyeR, HEAD_LINE);
      if (auto pr = cam.project(h.rightEye)) cv.disc(*pr, eyeR, HEAD_LINE);
      auto pm = cam.project(h.eyeMid), pg = cam.project(h.eyeMid + 0.35 * radius * h.gaze);
      if (pm && pg) cv.arrow(*pm, *pg, 2.0, HEAD_LINE, 9.0);
      TextItem label{ps->x, ps->y, "default head", CAPTION_SIZE, TEXT_COLOUR, true};
      label.away = Vec2d(-0.8, -0.6);
      label.gap = r + 4;
      label.avoid = true;
      label.clip = {x0 + 4, y0 + 4, x1 - 4, y1 - 4};
      texts.push_back(label);
      continue;
    }
    const WallGeom& w = walls[i];
    poly({w.corners.begin(), w.corners.end()}, w.colour, LAYOUT_FILL_ALPHA);
    poly(lowerLeftMark(w.screen), darker(w.colour, 0.8), 1.0);
    for (int k = 0; k < 4; ++k) seg(w.corners[k], w.corners[(k + 1) % 4], LAYOUT_OUTLINE_WIDTH_PX - 1.0, w.colour);
    const Vec3d c = w.screen.centre();
    const double nl = std::min(0.12 * radius, 0.5 * std::max(w.screen.width, w.screen.height));
    auto pc = cam.project(c), pn = cam.project(c + nl * w.screen.normal);
    if (pc && pn) cv.arrow(*pc, *pn, 2.0, darker(w.colour, 0.7), 7.0);
    if (pc) {
      TextItem label{pc->x, pc->y - 12.0, cfg.walls[i].name, LABEL_SIZE, darker(w.colour, 0.55), true};
      label.avoid = true;
      label.clip = {x0 + 4, y0 + 4, x1 - 4, y1 - 4};
      texts.push_back(label);
    }
  }
}

}  // namespace

TopViewMapping layoutTopView(const DisplayConfig& cfg, const LayoutDrawingOptions& opts) {
  TopViewMapping m;
  const Vec3d up = upVector(cfg.up);
  m.imageRight = imageRightFor(cfg.up);
  m.imageDown = glm::cross(m.imageRight, up);
  double loR = std::numeric_limits<double>::infinity(), hiR = -loR, loD = loR, hiD = -loR;
  auto add = [&](const Vec3d& p) {
    if (!finite3(p)) return;
    const double r = glm::dot(p, m.imageRight), d = glm::dot(p, m.imageDown);
    loR = std::min(loR, r);
    hiR = std::max(hiR, r);
    loD = std::min(loD, d);
    hiD = std::max(hiD, d);
  };
  for (const WallGeom& w : wallGeometry(cfg))
    for (const Vec3d& c : w.corners) add(c);
  const Vec3d head = cfg.viewer.defaultHead.position;
  for (double sr : {-1.0, 1.0})
    for (double sd : {-1.0, 1.0})
      add(head + LAYOUT_HEAD_CLEARANCE_M * (sr * m.imageRight + sd * m.imageDown));
  if (!(loR <= hiR)) loR = hiR = loD = hiD = 0;
  m.mid = Vec2d(0.5 * (loR + hiR), 0.5 * (loD + hiD));
  const double eR = std::max(hiR - loR, LAYOUT_MIN_EXTENT_M), eD = std::max(hiD - loD, LAYOUT_MIN_EXTENT_M);
  const int panelW = opts.width / 2;
  m.scale = std::min((panelW - 2.0 * LAYOUT_MARGIN) / eR, (opts.panelHeight - 2.0 * LAYOUT_MARGIN) / eD);
  m.pixelOfMid = Vec2d(panelW / 2.0, LAYOUT_TITLE_HEIGHT + opts.panelHeight / 2.0);
  return m;
}

Rgb8Image drawDisplayLayout(const DisplayConfig& cfg, const LayoutDrawingOptions& optsIn) {
  LayoutDrawingOptions opts = optsIn;
  opts.width = std::max(opts.width, 200);
  opts.panelHeight = std::max(opts.panelHeight, 200);
  const int legendRows = static_cast<int>((cfg.walls.size() + LAYOUT_LEGEND_COLUMNS - 1) / LAYOUT_LEGEND_COLUMNS);
  Rgb8Image img;
  img.width = opts.width;
  img.height = LAYOUT_TITLE_HEIGHT + opts.panelHeight + legendRows * LAYOUT_LEGEND_ROW_HEIGHT + LAYOUT_MARGIN;
  img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
  for (size_t i = 0; i < img.rgb.size(); i += 3)
    for (int k = 0; k < 3; ++k) img.rgb[i + k] = LAYOUT_BACKGROUND[k];

  const std::vector<WallGeom> walls = wallGeometry(cfg);
  std::vector<TextItem> texts;
  drawTopView(img, cfg, opts, walls, texts);
  drawPerspective(img, cfg, opts, walls, texts);

  // Rules between the bands and the panels.
  Canvas whole(img, 0, 0, img.width, img.height);
  const int yTop = LAYOUT_TITLE_HEIGHT, yBottom = LAYOUT_TITLE_HEIGHT + opts.panelHeight;
  for (int x = 0; x < img.width; ++x) {
    whole.blend(x, yTop - 1, RULE_COLOUR, 1.0);
    whole.blend(x, yBottom, RULE_COLOUR, 1.0);
  }
  for (int y = yTop; y < yBottom; ++y) whole.blend(opts.width / 2, y, RULE_COLOUR, 1.0);

  // Title and subtitle.
  const Pose& head = cfg.viewer.defaultHead;
  texts.push_back({14, 28, cfg.name + "   " + cfg.file, TITLE_SIZE, TEXT_COLOUR, false});
  std::string sub = cfg.sourceFormat + " config, units " + cfg.sourceUnits + ", up " + upAxisName(cfg.up) + ", " +
                    std::to_string(cfg.walls.size()) + (cfg.walls.size() == 1 ? " wall" : " walls") +
                    "; default head at (" + fixed(head.position.x, 3) + ", " + fixed(head.position.y, 3) + ", " +
                    fixed(head.position.z, 3) + ") m, IPD " + fixed(cfg.viewer.eyes.ipd() * 1000.0, 1) + " mm, " +
                    (cfg.viewer.eyes.stereo ? "stereo" : "mono");
  texts.push_back({14, 48, sub, SUBTITLE_SIZE, CAPTION_COLOUR, false});

  // Legend: swatch, name, size, resolution, frame.
  const double colW = (opts.width - 28.0) / LAYOUT_LEGEND_COLUMNS;
  for (size_t i = 0; i < cfg.walls.size(); ++i) {
    const WallConfig& w = cfg.walls[i];
    const int col = static_cast<int>(i % LAYOUT_LEGEND_COLUMNS), row = static_cast<int>(i / LAYOUT_LEGEND_COLUMNS);
    const double x = 14 + col * colW, y = yBottom + 8 + row * LAYOUT_LEGEND_ROW_HEIGHT;
    const Rgb c = layoutWallColour(i);
    whole.polygon({Vec2d(x, y + 4), Vec2d(x + 14, y + 4), Vec2d(x + 14, y + 18), Vec2d(x, y + 18)}, c, 1.0);
    std::string s = w.name + "  " + fixed(w.screen.width, 3) + " x " + fixed(w.screen.height, 3) + " m";
    if (w.pixelWidth > 0 && w.pixelHeight > 0)
      s += ", " + std::to_string(w.pixelWidth) + " x " + std::to_string(w.pixelHeight) + " px";
    s += w.headAttached ? ", on the head" : "";
    texts.push_back({x + 20, y + 17, s, CAPTION_SIZE, TEXT_COLOUR, false});
  }

  if (opts.text) drawTexts(img, texts);
  return img;
}

}  // namespace cavern
