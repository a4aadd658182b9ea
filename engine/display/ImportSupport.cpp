// Shared importer machinery: units, number parsing, and finishing a raw site description into a validated DisplayConfig.
#include "ImportSupport.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "ConfigText.h"
#include "ConfigValidation.h"
#include "cavern/display/Viewer.h"

namespace cavern::import {

namespace {

constexpr std::string_view STANDARD_UNITS[] = {"m", "cm", "mm", "in", "ft"};

std::string fmt(double v) { return config::num(v, 9); }

std::string vecText(const Vec3d& v) { return "(" + fmt(v.x) + ", " + fmt(v.y) + ", " + fmt(v.z) + ")"; }

// Length conversion: through cavern's own unit table for the standard units (so an import and a
// cavern JSON in the same unit give the same bits), else a plain scale.
struct Converter {
  SourceUnit unit;
  double operator()(double v) const {
    if (auto u = config::findLengthUnit(unit.name)) return u->toMetres(v);
    return v * unit.metresPerUnit;
  }
  Vec3d operator()(const Vec3d& v) const { return Vec3d((*this)(v.x), (*this)(v.y), (*this)(v.z)); }
};

}  // namespace

SourceUnit standardUnit(std::string_view name, const std::string& how, bool assumed) {
  SourceUnit u;
  u.name = std::string(name);
  u.metresPerUnit = metresPerUnit(name).value_or(1.0);
  u.how = how;
  u.assumed = assumed;
  return u;
}

SourceUnit unitFromScale(double mpu, const std::string& how, bool assumed) {
  for (std::string_view n : STANDARD_UNITS) {
    const double m = *metresPerUnit(n);
    if (std::abs(mpu - m) <= 1e-9 * m) return standardUnit(n, how, assumed);
  }
  SourceUnit u;
  u.metresPerUnit = mpu;
  u.name = fmt(mpu) + " m";
  u.how = how;
  u.assumed = assumed;
  return u;
}

std::string lower(std::string_view s) {
  std::string t;
  for (char c : s) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t;
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

double parseNumber(std::string_view s, const std::string& file, int line, const std::string& path, const std::string& what) {
  const std::string t = trim(s);
  double v = 0;
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (b != e && *b == '+') ++b;  // config files write "+1.5"; from_chars does not take '+'
  const auto r = std::from_chars(b, e, v);
  if (t.empty() || r.ec != std::errc() || r.ptr != e)
    throw InputError(file, line, path, what + ": '" + t + "' is not a number");
  if (!std::isfinite(v)) throw InputError(file, line, path, what + ": '" + t + "' is not a finite number");
  return v;
}

int parsePositiveInt(std::string_view s, const std::string& file, int line, const std::string& path, const std::string& what) {
  const double v = parseNumber(s, file, line, path, what);
  if (!(v >= 1) || v != std::floor(v) || v > 1e6)
    throw InputError(file, line, path, what + ": '" + trim(s) + "' is not a positive whole number of pixels");
  return static_cast<int>(v);
}

std::vector<double> parseNumberList(std::string_view s, const std::string& file, int line, const std::string& path,
                                    const std::string& what) {
  std::vector<double> out;
  std::string tok;
  auto flush = [&] {
    if (!tok.empty()) out.push_back(parseNumber(tok, file, line, path, what));
    tok.clear();
  };
  for (char c : s) {
    if (c == ',' || std::isspace(static_cast<unsigned char>(c))) flush();
    else tok += c;
  }
  flush();
  return out;
}

Vec3d parseVec3(std::string_view s, const std::string& file, int line, const std::string& path, const std::string& what) {
  const std::vector<double> v = parseNumberList(s, file, line, path, what);
  if (v.size() != 3)
    throw InputError(file, line, path, what + ": expected 3 numbers \"x y z\", got " + std::to_string(v.size()) +
                                           " in '" + trim(s) + "'");
  return Vec3d(v[0], v[1], v[2]);
}

std::optional<bool> parseBool(std::string_view s) {
  const std::string t = lower(trim(s));
  if (t == "true" || t == "on" || t == "yes" || t == "1") return true;
  if (t == "false" || t == "off" || t == "no" || t == "0") return false;
  return std::nullopt;
}

std::string readTextFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the file for reading (check the path and permissions)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const XmlAttribute& requireAttribute(const XmlElement& e, std::string_view name, const std::string& file,
                                     const std::string& hint) {
  if (const XmlAttribute* a = e.attribute(name)) return *a;
  throw InputError(file, e.line, e.path, "<" + e.name + "> has no " + std::string(name) + " attribute" +
                                             (hint.empty() ? "" : "; " + hint));
}

Quatd rotationDeg(const Vec3d& axis, double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  const double half = r * (std::numbers::pi / 360.0);
  const Vec3d a = glm::normalize(axis);
  return glm::normalize(Quatd(std::cos(half), a.x * std::sin(half), a.y * std::sin(half), a.z * std::sin(half)));
}

UpAxis nearestUpAxis(const Vec3d& dir, bool& exact) {
  const Vec3d d = glm::normalize(dir);
  UpAxis best = UpAxis::PosY;
  double bestDot = -2;
  for (UpAxis a : {UpAxis::PosX, UpAxis::NegX, UpAxis::PosY, UpAxis::NegY, UpAxis::PosZ, UpAxis::NegZ}) {
    const double c = glm::dot(d, upVector(a));
    if (c > bestDot) {
      bestDot = c;
      best = a;
    }
  }
  exact = bestDot >= 1.0 - 1e-9;
  return best;
}

Quatd headLookingAlong(const Vec3d& forward, const Vec3d& up) {
  const Vec3d f = glm::normalize(forward);
  const Vec3d r = glm::normalize(glm::cross(f, up));
  const Vec3d u = glm::cross(r, f);
  Mat3d m(r, u, -f);  // columns: head x, y, z in the room
  return glm::normalize(glm::quat_cast(m));
}

DisplayConfig finishImport(RawDisplay raw, SiteFormat format, const std::string& file, const ImportOptions& opts) {
  DisplayConfig cfg;
  cfg.file = file;
  cfg.name = raw.name.empty() ? std::filesystem::path(file).stem().string() : raw.name;
  cfg.sourceFormat = siteFormatName(format);
  cfg.up = raw.up;
  std::vector<std::string> notes = std::move(raw.notes);

  // Units.
  SourceUnit unit = raw.unit;
  if (opts.units) {
    const std::string asked = trim(*opts.units);
    std::optional<std::string_view> canonical = config::unitAlias(asked);
    if (!canonical)
      throw InputError(file, 0, "", "--units '" + asked + "' is not a length unit; use one of " +
                                        std::string(config::UNIT_LIST));
    unit = standardUnit(*canonical, "given by --units", false);
    notes.push_back("lengths read as " + unit.name + " (--units), overriding the source's " + raw.unit.name + " (" +
                    raw.unit.how + ")");
  } else if (raw.unit.assumed) {
    notes.push_back("the file states no length unit: lengths read as " + raw.unit.name + " (" + raw.unit.how +
                    "); pass --units m|cm|mm|in|ft if the site measured in another unit");
  }
  cfg.sourceUnits = unit.name;
  const Converter toM{unit};

  if (!raw.upHow.empty()) notes.push_back("up axis " + upAxisName(raw.up) + " (" + raw.upHow + ")");

  if (raw.walls.empty())
    throw InputError(file, 0, "", "no screens found in this " + siteFormatName(format) +
                                      " file; nothing to render (check that it is the display configuration)");

  // Walls with the same corners (a passive-stereo pair, one per eye, or a duplicate): once.
  for (size_t i = 0; i < raw.walls.size(); ++i)
    for (size_t j = i + 1; j < raw.walls.size();) {
      const RawWall& a = raw.walls[i];
      const RawWall& b = raw.walls[j];
      const double size = glm::length(a.lowerRight - a.lowerLeft) + glm::length(a.upperLeft - a.lowerLeft);
      auto same = [&](const Vec3d& p, const Vec3d& q) { return glm::length(p - q) <= 1e-9 * size; };
      if (a.headAttached == b.headAttached && same(a.lowerLeft, b.lowerLeft) && same(a.lowerRight, b.lowerRight) &&
          same(a.upperLeft, b.upperLeft)) {
        notes.push_back("screens \"" + a.name + "\" (" + file + ":" + std::to_string(a.line) + ") and \"" + b.name +
                        "\" (" + file + ":" + std::to_string(b.line) +
                        ") have the same corners (a passive-stereo pair or a duplicate): imported once, as \"" +
                        a.name + "\"");
        raw.walls.erase(raw.walls.begin() + long(j));
      } else {
        ++j;
      }
    }

  // Unique wall names.
  std::map<std::string, int> seen;
  for (RawWall& w : raw.walls) {
    if (w.name.empty()) w.name = "wall";
    const std::string base = w.name;
    if (int n = ++seen[base]; n > 1) {
      w.name = base + "_" + std::to_string(n);
      while (seen.count(w.name)) w.name += "_";
      seen[w.name] = 1;
      notes.push_back("two screens are named \"" + base + "\"; the one at " + file + ":" + std::to_string(w.line) +
                      " is called \"" + w.name + "\"");
    }
  }

  // The display's centre (the middle of the box around the room-attached walls' corners) and
  // whether the display is flat.
  Vec3d centroid(0.0);
  std::vector<const RawWall*> room;
  Vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const RawWall& w : raw.walls)
    if (!w.headAttached) {
      for (const Vec3d& p : {w.lowerLeft, w.lowerRight, w.upperLeft, w.lowerRight + (w.upperLeft - w.lowerLeft)}) {
        lo = glm::min(lo, toM(p));
        hi = glm::max(hi, toM(p));
      }
      room.push_back(&w);
    }
  bool flat = true;
  Vec3d flatNormal(0.0);
  if (!room.empty()) {
    centroid = 0.5 * (lo + hi);
    const RawWall& w0 = *room.front();
    const Vec3d n = glm::cross(toM(w0.lowerRight) - toM(w0.lowerLeft), toM(w0.upperLeft) - toM(w0.lowerLeft));
    const double nl = glm::length(n);
    flatNormal = nl > 0 ? n / nl : Vec3d(0.0);
    const double size = std::sqrt(nl);
    for (const RawWall* w : room)
      for (const Vec3d& p : {w->lowerLeft, w->lowerRight, w->upperLeft})
        flat = flat && std::abs(glm::dot(flatNormal, toM(p) - toM(w0.lowerLeft))) <= 1e-6 * size;
  }

  // Default head: the source's, else the display's centre (1.5 m in front of a flat display).
  Vec3d headPos(0.0);
  if (raw.headPosition) {
    headPos = toM(*raw.headPosition);
  } else if (!room.empty()) {
    headPos = flat ? centroid + 1.5 * flatNormal : centroid;
    notes.push_back("the file gives no viewer position: default head at " + vecText(headPos) + " m (" +
                    (flat ? std::string("1.5 m in front of the centre of the flat display")
                          : std::string("the centre of the display, the middle of the box around its corners")) +
                    "); give --head to place the viewer");
  }
  cfg.viewer.defaultHead = Pose{headPos, glm::normalize(raw.headOrientation)};

  // The point every room-attached wall must face, so that none is mirrored: the viewer the source
  // states, or else the display's centre (inside any CAVE); a flat display with no stated viewer
  // has no known front, so there the corner order (Kooima's convention) decides. A wall passes
  // when it faces the stated viewer or the centre: a mirrored wall faces neither.
  const std::string centreText = "the centre of the display (the middle of the box around its corners) at " +
                                 vecText(centroid) + " m";
  const bool trustCornerOrder = flat && !raw.headPosition;

  // Viewer.
  if (raw.ipd) {
    const double ipdM = toM(*raw.ipd);
    if (!(ipdM > 0) || !(ipdM < 1.0))
      throw InputError(file, 0, "", "the eye separation " + fmt(*raw.ipd) + " " + unit.name + " (" + raw.ipdHow + ") is " +
                                        fmt(ipdM) + " m; it must be between 0 and 1 m (typically 0.063 m): check the "
                                        "value or the units (--units)");
    cfg.viewer.eyes = EyeModel{}.withIpd(ipdM);
  } else {
    cfg.viewer.eyes = EyeModel{}.withIpd(0.063);
    notes.push_back("the file gives no eye separation: IPD 0.063 m (cavern's default)");
  }
  if (raw.stereo) {
    cfg.viewer.eyes.stereo = *raw.stereo;
  } else {
    cfg.viewer.eyes.stereo = true;
    notes.push_back("the file does not say whether it renders stereo: stereo on");
  }
  if (!raw.stereoHow.empty()) notes.push_back(raw.stereoHow);

  // Walls.
  const std::optional<config::LengthUnit> printUnit = config::findLengthUnit(unit.name);
  for (const RawWall& w : raw.walls) {
    WallConfig wc;
    wc.name = w.name;
    wc.output = w.output.empty() ? w.name : w.output;
    wc.headAttached = w.headAttached;
    wc.source = SourceRef{file, w.line, w.path};

    config::WallCorners c;
    c.lowerLeft = toM(w.lowerLeft);
    c.lowerRight = toM(w.lowerRight);
    c.upperLeft = toM(w.upperLeft);
    if (w.upperRight) c.upperRight = toM(*w.upperRight);
    c.lowerLeftRef = c.lowerRightRef = c.upperLeftRef = c.upperRightRef = c.wallRef = config::ValueRef{w.line, w.path};

    const double width = glm::length(c.lowerRight - c.lowerLeft), height = glm::length(c.upperLeft - c.lowerLeft);
    if (w.pixelWidth && w.pixelHeight) {
      wc.pixelWidth = *w.pixelWidth;
      wc.pixelHeight = *w.pixelHeight;
    } else if (width > 0 && height > 0 && std::isfinite(width) && std::isfinite(height)) {
      const bool wide = width >= height;
      const double other = std::round(DEFAULT_LONG_SIDE_PX * (wide ? height / width : width / height));
      const int otherPx = static_cast<int>(std::clamp(other, 1.0, double(DEFAULT_LONG_SIDE_PX)));
      wc.pixelWidth = wide ? DEFAULT_LONG_SIDE_PX : otherPx;
      wc.pixelHeight = wide ? otherPx : DEFAULT_LONG_SIDE_PX;
      notes.push_back("wall \"" + w.name + "\": the file gives no pixel size; " + std::to_string(wc.pixelWidth) + "x" +
                      std::to_string(wc.pixelHeight) + " assumed (" + std::to_string(DEFAULT_LONG_SIDE_PX) +
                      " px along the longer side, square pixels)");
    } else {
      wc.pixelWidth = wc.pixelHeight = 1;  // the corner check below rejects the wall
    }

    config::WallCheckContext ctx;
    ctx.file = file;
    ctx.wallName = w.name;
    ctx.unit = printUnit.value_or(config::LengthUnit{"m"});
    ctx.pixelWidth = wc.pixelWidth;
    ctx.pixelHeight = wc.pixelHeight;
    ctx.toleranceMm = opts.cornerToleranceMm;
    if (w.headAttached) {
      ctx.viewerPoint = Vec3d(0.0);
      ctx.viewerDescription = "the head origin (this wall is fixed to the head)";
    } else if (trustCornerOrder) {
      const Vec3d n = glm::cross(c.lowerRight - c.lowerLeft, c.upperLeft - c.lowerLeft);
      const double nl = glm::length(n);
      ctx.viewerPoint = nl > 0 ? 0.5 * (c.lowerRight + c.upperLeft) + (n / nl) * std::max(width, height) : headPos;
      ctx.viewerDescription = "the side the corner order puts in front";
    } else {
      const Vec3d n = glm::cross(c.lowerRight - c.lowerLeft, c.upperLeft - c.lowerLeft);
      const bool facesViewer = raw.headPosition && glm::dot(n, headPos - c.lowerLeft) > 0;
      ctx.viewerPoint = facesViewer || flat ? headPos : centroid;
      ctx.viewerDescription = facesViewer || flat ? "the viewer at " + vecText(headPos) + " m (" + raw.headHow + ")" : centreText;
    }
    config::CheckedWall checked = config::checkWallCorners(c, ctx);
    wc.screen = checked.screen;
    wc.residuals = checked.residuals;
    if (!checked.note.empty()) notes.push_back(checked.note);
    cfg.walls.push_back(std::move(wc));
  }

  cfg.description = "Imported from " + std::filesystem::path(file).filename().string() + " (" + cfg.sourceFormat +
                    "): the source's axes kept, up " + upAxisName(cfg.up) + ", lengths converted from " + unit.name +
                    " to metres.";
  cfg.notes = std::move(notes);
  return cfg;
}

}  // namespace cavern::import

namespace cavern {

std::optional<double> metresPerUnit(std::string_view unit) {
  const std::optional<std::string_view> u = config::unitAlias(unit);
  if (!u) return std::nullopt;
  if (*u == "m") return 1.0;
  if (*u == "cm") return 0.01;
  if (*u == "mm") return 0.001;
  if (*u == "in") return 0.0254;
  if (*u == "ft") return 0.3048;
  return std::nullopt;
}

}  // namespace cavern
