// Display JSON writing and message-number reading for the calibration checks (see config_support.h).
#include "config_support.h"

#include <cstdio>
#include <cstdlib>

namespace cavern::accuracy {

namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(const Vec3d& v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

}  // namespace

std::string displayJson(const std::vector<MeasuredWall>& walls, const Vec3d& head, std::optional<double> toleranceMm) {
  std::string s = "{\n  \"cavern_display\": 1,\n  \"name\": \"measured\",\n  \"units\": \"m\",\n  \"up\": \"+y\",\n";
  if (toleranceMm) s += "  \"corner_tolerance_mm\": " + num(*toleranceMm) + ",\n";
  s += "  \"viewer\": {\"default_head\": {\"position\": " + vec(head) + ", \"orientation\": [1, 0, 0, 0]}},\n";
  s += "  \"walls\": [\n";
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const MeasuredWall& w = walls[i];
    s += "    {\"name\": \"" + w.name + "\", \"resolution\": [" + std::to_string(w.pixelsX) + ", " +
         std::to_string(w.pixelsY) + "],\n     \"corners\": {\"lower_left\": " + vec(w.lowerLeft) +
         ", \"lower_right\": " + vec(w.lowerRight) + ", \"upper_left\": " + vec(w.upperLeft);
    if (w.upperRight) s += ", \"upper_right\": " + vec(*w.upperRight);
    s += "}}";
    s += i + 1 < walls.size() ? ",\n" : "\n";
  }
  s += "  ]\n}\n";
  return s;
}

MeasuredWall rectangleWall(const Vec3d& centre, const Vec3d& right, const Vec3d& up, double w, double h, int pixelsX,
                           int pixelsY) {
  MeasuredWall m;
  m.pixelsX = pixelsX;
  m.pixelsY = pixelsY;
  m.lowerLeft = centre - 0.5 * w * right - 0.5 * h * up;
  m.lowerRight = m.lowerLeft + w * right;
  m.upperLeft = m.lowerLeft + h * up;
  m.upperRight = m.lowerLeft + w * right + h * up;
  return m;
}

std::optional<MmPx> findMmPx(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find(prefix);
  if (at == std::string::npos) return std::nullopt;
  const char* p = text.c_str() + at + prefix.size();
  char* end = nullptr;
  MmPx r;
  r.mm = std::strtod(p, &end);
  if (end == p || std::string(end).rfind(" mm (", 0) != 0) return std::nullopt;
  p = end + 5;
  r.px = std::strtod(p, &end);
  if (end == p || std::string(end).rfind(" px)", 0) != 0) return std::nullopt;
  return r;
}

std::optional<double> numberBefore(const std::string& text, const std::string& suffix) {
  const std::size_t at = text.find(suffix);
  if (at == std::string::npos || at == 0) return std::nullopt;
  std::size_t b = at;
  while (b > 0 && std::string("0123456789.eE+-").find(text[b - 1]) != std::string::npos) --b;
  if (b == at) return std::nullopt;
  return std::strtod(text.substr(b, at - b).c_str(), nullptr);
}

}  // namespace cavern::accuracy
