// Writes a DisplayConfig as cavern display JSON (metres, four corners, round-trip numbers).
#include <string>

#include "cavern/base/Json.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {

namespace {

std::string vec3(const Vec3d& v) {
  return "[" + jsonNumber(v.x) + ", " + jsonNumber(v.y) + ", " + jsonNumber(v.z) + "]";
}

std::string quat(const Quatd& q) {
  return "[" + jsonNumber(q.w) + ", " + jsonNumber(q.x) + ", " + jsonNumber(q.y) + ", " + jsonNumber(q.z) + "]";
}

std::string pose(const Pose& p) {
  return "{\"position\": " + vec3(p.position) + ", \"orientation\": " + quat(p.orientation) + "}";
}

}  // namespace

std::string writeDisplayConfigJson(const DisplayConfig& cfg) {
  std::string s = "{\n";
  s += "  \"cavern_display\": 1,\n";
  s += "  \"name\": " + jsonQuote(cfg.name) + ",\n";
  if (!cfg.description.empty()) s += "  \"description\": " + jsonQuote(cfg.description) + ",\n";
  s += "  \"units\": \"m\",\n";
  s += "  \"up\": " + jsonQuote(upAxisName(cfg.up)) + ",\n";
  const ViewerConfig& v = cfg.viewer;
  s += "  \"viewer\": {\n";
  s += "    \"eyes\": {\"left\": " + vec3(v.eyes.leftEyeInHead) + ", \"right\": " + vec3(v.eyes.rightEyeInHead) + "},\n";
  s += "    \"sensor_to_head\": " + pose(v.tracking.sensorFromHead) + ",\n";
  s += "    \"tracker_to_room\": " + pose(v.tracking.roomFromTracker) + ",\n";
  s += "    \"near\": " + jsonNumber(v.nearCap) + ",\n";
  s += std::string("    \"stereo\": ") + (v.eyes.stereo ? "true" : "false") + ",\n";
  s += "    \"rate_hz\": " + jsonNumber(v.rateHz) + ",\n";
  s += "    \"default_head\": " + pose(v.defaultHead) + "\n";
  s += "  },\n";
  s += "  \"walls\": [";
  for (std::size_t i = 0; i < cfg.walls.size(); ++i) {
    const WallConfig& w = cfg.walls[i];
    const Screen& sc = w.screen;
    s += i ? ",\n" : "\n";
    s += "    {\n";
    s += "      \"name\": " + jsonQuote(w.name) + ",\n";
    s += "      \"output\": " + jsonQuote(w.output) + ",\n";
    s += "      \"resolution\": [" + std::to_string(w.pixelWidth) + ", " + std::to_string(w.pixelHeight) + "],\n";
    s += std::string("      \"attached_to\": ") + (w.headAttached ? "\"head\"" : "\"room\"") + ",\n";
    s += "      \"corners\": {\n";
    s += "        \"lower_left\": " + vec3(sc.lowerLeft) + ",\n";
    s += "        \"lower_right\": " + vec3(sc.lowerRight) + ",\n";
    s += "        \"upper_left\": " + vec3(sc.upperLeft) + ",\n";
    s += "        \"upper_right\": " + vec3(sc.upperRight()) + "\n";
    s += "      }\n";
    s += "    }";
  }
  s += "\n  ]\n}\n";
  return s;
}

}  // namespace cavern
