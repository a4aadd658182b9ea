// Reads cavern's own JSON display configuration into a validated DisplayConfig.
//
// THE FORMAT: cavern display JSON, version 1 (display_configs/README.md says the same, with examples).
//
//   {
//     "cavern_display": 1,              required: the format version (this reader reads 1)
//     "name": "cave4",                  required, non-empty
//     "description": "...",             optional
//     "units": "m",                     required: m, cm, mm, in or ft. Every length in the file
//                                       (corners, centres, widths, heights, eye positions, ipd, near,
//                                       pose positions) is in these units and is converted to metres
//                                       at load (cm, mm: divided by 100, 1000; in, ft: multiplied by
//                                       0.0254, 0.3048). Lengths beyond 1e12 m are rejected.
//     "up": "+y",                       required: the room's up axis: y, +y, -y, z, +z, -z, x, +x, -x
//     "corner_tolerance_mm": 1.0,       optional, millimetres whatever "units" says: the largest
//                                       accepted corner-angle error (as displacement of the far
//                                       corner) and fourth-corner residual. Default: 1 pixel at the
//                                       wall's pitch (the smaller of its x and y pitch), at most
//                                       1.5625 mm (1 px at the reference pitch, 1920 px across 3 m).
//                                       LoadOptions::cornerToleranceMm overrides it.
//     "viewer": {                       optional; every field optional
//       "ipd": 0.063,                   length > 0: rescales the eye positions about their midpoint
//                                       along their own axis (EyeModel::withIpd), after "eyes"
//       "eyes": {"left": [x,y,z], "right": [x,y,z]},   head coordinates (x right ear, y up,
//                                       z backwards), lengths, both required when "eyes" is given;
//                                       default +-0.0315 m on x. Distinct, left of right on head x.
//       "sensor_to_head": {"position": [x,y,z], "orientation": [w,x,y,z]},  the head frame's pose
//                                       in the sensor frame (TrackingCalibration::sensorFromHead)
//       "tracker_to_room": {...},       the tracker frame's pose in the room (roomFromTracker)
//       "near": 0.05,                   n0, length > 0, default 0.05 m
//       "stereo": true,                 default true
//       "rate_hz": 90,                  number > 0, default 90
//       "default_head": {...}           the head pose in the room used when none is given;
//                                       default: origin, identity
//     },
//     "walls": [                        required, at least one, kept in file order
//       {"name": "front",               required, unique, non-empty
//        "output": "front",             optional, default = name; unique; [A-Za-z0-9_-]+
//        "resolution": [1024, 768],     required: whole numbers 1..16384 (pixels across, up)
//        "attached_to": "room",         optional: "room" (default) or "head" (HMD-style: the wall's
//                                       geometry is in head coordinates and moves with the head)
//        "corners": {"lower_left": [..], "lower_right": [..], "upper_left": [..],
//                    "upper_right": [..]}          upper_right optional; when given it is checked
//        OR, instead of "corners":
//        "center": [x,y,z], "width": w, "height": h,        lengths, w and h > 0
//        "heading": 0, "pitch": 0, "roll": 0                degrees, optional, default 0
//       }]
//   }
//
// Poses are {"position": [x,y,z] (lengths, default 0), "orientation": [w,x,y,z] (default
// [1,0,0,0])}. Quaternions are normalized (a norm within 4.4e-16 of 1 is kept as written, so a
// written config reads back bit for bit); a zero quaternion is an error. JSON has no NaN/Inf.
//
// Centre form rotation order. Reference basis for the up axis U: vu0 = U; vr0 = +x when U is
// +-y or +-z, +y when U is +-x; vn0 = vr0 x vu0 (+y up: vr0 = +x, vu0 = +y, vn0 = +z, a wall facing
// +z; +z up: vr0 = +x, vu0 = +z, vn0 = -y). R = R(vu0, heading) R(vr0, pitch) R(vn0, roll), i.e.
// intrinsic: heading about up first, then pitch about the turned right axis, then roll about the
// resulting normal; all right-handed, in degrees. The wall's basis is (R vr0, R vu0, R vn0),
// centred at "center": lower_left = center - w/2 vr - h/2 vu, and so on. With +y up, heading +90
// turns the normal from +z to +x (a left wall at x = -1.5 faces +x); pitch -90 gives a floor
// facing +y whose image "up" runs along -z.
//
// Validation, before anything renders; every failure is one InputError naming the file, the line,
// the JSON path, what is wrong, the residual where there is one, and what would be right:
// syntax; types; missing and unknown fields (with the allowed names and the nearest one);
// units; up axis; names and outputs; resolution; corners vs centre form; coincident corners
// (an edge < 1e-9 m); collinear corners (sine of the angle at lower_left < 1e-6); a wall whose
// normal vr x vu points away from the default head (the head origin for head-attached walls),
// which would be mirrored, with the corner exchange that fixes it; corners that are not a
// rectangle beyond the tolerance (angle error in degrees and mm at the far corner, fourth-corner
// residual in mm and px, planarity in mm, and the right corners). Within the tolerance the
// corners are orthonormalized (lower_left and the lower edge's direction kept, vu = vn x vr, the
// left edge's length kept as the height), recorded in WallResiduals::repair and DisplayConfig::notes.
#include "cavern/display/DisplayConfig.h"

#include <cerrno>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "ConfigText.h"
#include "ConfigValidation.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern {

namespace {

using config::LengthUnit;

// Lengths beyond this (metres) are rejected: products of coordinates stay far from overflow.
constexpr double MAX_LENGTH_M = 1e12;
constexpr int MAX_RESOLUTION = 16384;

const std::vector<std::string_view> ROOT_FIELDS = {"cavern_display", "name", "description", "units", "up",
                                                   "corner_tolerance_mm", "viewer", "walls", "outputs",
                                                   "tracking", "cluster"};
const std::vector<std::string_view> VIEWER_FIELDS = {"ipd", "eyes", "sensor_to_head", "tracker_to_room",
                                                     "near", "stereo", "rate_hz", "default_head"};
const std::vector<std::string_view> EYES_FIELDS = {"left", "right"};
const std::vector<std::string_view> POSE_FIELDS = {"position", "orientation"};
const std::vector<std::string_view> WALL_FIELDS = {"name", "output", "resolution", "attached_to", "corners",
                                                   "center", "width", "height", "heading", "pitch", "roll",
                                                   "lens"};
const std::vector<std::string_view> CORNER_FIELDS = {"lower_left", "lower_right", "upper_left", "upper_right"};
const std::vector<std::string_view> CENTRE_ONLY_FIELDS = {"width", "height", "heading", "pitch", "roll"};

bool isValidOutputName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string sanitizedOutputName(std::string_view s) {
  std::string t;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    t += ok ? c : '_';
  }
  return t.empty() ? "wall" : t;
}

class Reader {
public:
  Reader(std::string file, const LoadOptions& opts) : mFile(std::move(file)), mOpts(opts) {}

  DisplayConfig read(const std::string& text) {
    const JsonValue root = parseJson(text, mFile);
    DisplayConfig cfg;
    cfg.file = mFile;
    cfg.sourceFormat = "cavern";
    if (!root.isObject())
      fail(root.line, "", "expected an object {...} at the top of the file, found " +
                              std::string(jsonTypeName(root.type)) + "; a cavern display file starts with {\"cavern_display\": 1, ...}");

    // Version first, so a file of another format is told apart before its fields are listed.
    const JsonMember* version = root.findMember("cavern_display");
    if (!version)
      fail(root.line, "/cavern_display",
           "missing required field \"cavern_display\": this is not a cavern display configuration; start the "
           "file with \"cavern_display\": 1 (other formats: convert them with `cavern import`)");
    if (!version->value.isNumber() || version->value.number != 1.0)
      fail(version->value.line, "/cavern_display",
           "unsupported format version " + describeValue(version->value) + "; this cavern reads \"cavern_display\": 1");
    checkFields(root, "", ROOT_FIELDS, "the top level");

    cfg.name = requiredString(root, "", "name", "give the display a name, e.g. \"name\": \"cave4\"");
    if (cfg.name.empty()) fail(root.find("name")->line, "/name", "the name is empty; give the display a name, e.g. \"cave4\"");
    if (const JsonValue* d = root.find("description")) cfg.description = stringValue(*d, "/description");

    const JsonValue* units = root.find("units");
    if (!units)
      fail(root.line, "/units",
           "missing required field \"units\": say which unit the lengths are in: one of " + std::string(config::UNIT_LIST) +
               " (e.g. \"units\": \"m\")");
    const std::string unitName = stringValue(*units, "/units");
    const auto unit = config::findLengthUnit(unitName);
    if (!unit) {
      std::string problem = "unknown unit " + jsonQuote(unitName) + "; use one of " + std::string(config::UNIT_LIST);
      if (auto alias = config::unitAlias(unitName)) problem += "; did you mean \"" + std::string(*alias) + "\"?";
      fail(units->line, "/units", problem);
    }
    mUnit = *unit;
    cfg.sourceUnits = std::string(mUnit.name);

    const JsonValue* up = root.find("up");
    if (!up)
      fail(root.line, "/up",
           "missing required field \"up\": say which room axis points up: one of y, +y, -y, z, +z, -z, x, +x, -x "
           "(e.g. \"up\": \"+y\")");
    const std::string upName = stringValue(*up, "/up");
    const auto upAxis = parseUpAxis(upName);
    if (!upAxis)
      fail(up->line, "/up", "unknown up axis " + jsonQuote(upName) + "; use one of y, +y, -y, z, +z, -z, x, +x, -x");
    cfg.up = *upAxis;
    mUp = *upAxis;

    if (const JsonValue* t = root.find("corner_tolerance_mm")) {
      const double v = numberValue(*t, "/corner_tolerance_mm", "a tolerance in millimetres");
      if (!(v > 0))
        fail(t->line, "/corner_tolerance_mm",
             "corner_tolerance_mm must be a positive number of millimetres, found " + t->text +
                 "; leave it out for the default of 1 pixel (the wall's pitch, at most 1.5625 mm)");
      mToleranceMm = v;
    }
    if (mOpts.cornerToleranceMm) {
      if (!(*mOpts.cornerToleranceMm > 0) || !std::isfinite(*mOpts.cornerToleranceMm))
        fail(0, "", "the corner tolerance option must be a positive number of millimetres, found " +
                        config::num(*mOpts.cornerToleranceMm));
      mToleranceMm = *mOpts.cornerToleranceMm;
    }

    if (const JsonValue* v = root.find("viewer")) readViewer(*v, "/viewer", cfg.viewer);

    const JsonValue* walls = root.find("walls");
    if (!walls)
      fail(root.line, "/walls", "missing required field \"walls\": give at least one wall, e.g. \"walls\": [{\"name\": "
                                "\"front\", \"resolution\": [1024, 768], \"corners\": {...}}]");
    if (!walls->isArray())
      fail(walls->line, "/walls", "expected an array of walls [...], found " + std::string(jsonTypeName(walls->type)));
    if (walls->items.empty()) fail(walls->line, "/walls", "\"walls\" is empty; give at least one wall");
    for (std::size_t i = 0; i < walls->items.size(); ++i)
      cfg.walls.push_back(readWall(walls->items[i], jsonPointer("/walls", i), cfg));
    // Optional sections, each read by its own module (outputs: presentation, tracking: filters
    // and prediction), after the walls so they can refer to them by name.
    if (const JsonValue* o = root.find("outputs")) cfg.outputs = readOutputsSection(*o, section("/outputs"));
    if (const JsonValue* t = root.find("tracking")) cfg.tracking = readTrackingSection(*t, section("/tracking"));
    if (cfg.outputs.given) resolveOutputs(cfg);  // bind "outputs" to the walls; errors name file, line, field
    if (const JsonValue* c = root.find("cluster")) {
      std::vector<std::string> names;
      for (const WallConfig& w : cfg.walls) names.push_back(w.name);
      cfg.cluster = readClusterSection(*c, section("/cluster"), names);
    }
    cfg.notes = std::move(mNotes);
    return cfg;
  }

private:
  [[noreturn]] void fail(int line, const std::string& path, const std::string& problem) const {
    throw InputError(mFile, line, path, problem);
  }

  ConfigSectionContext section(const std::string& path) const {
    return ConfigSectionContext{mFile, path, std::string(mUnit.name)};
  }

  static std::string describeValue(const JsonValue& v) {
    switch (v.type) {
      case JsonType::Number: return v.text;
      case JsonType::String: return jsonQuote(v.text);
      case JsonType::Bool: return v.boolean ? "true" : "false";
      default: return std::string(jsonTypeName(v.type));
    }
  }

  void checkFields(const JsonValue& obj, const std::string& path, const std::vector<std::string_view>& allowed,
                   const std::string& what) const {
    config::checkFields(obj, mFile, path, allowed, what);
  }

  void expectObject(const JsonValue& v, const std::string& path, const std::string& what) const {
    if (!v.isObject())
      fail(v.line, path, "expected an object {...} (" + what + "), found " + std::string(jsonTypeName(v.type)));
  }

  std::string stringValue(const JsonValue& v, const std::string& path) const {
    if (!v.isString()) fail(v.line, path, "expected a string, found " + std::string(jsonTypeName(v.type)));
    return v.text;
  }

  std::string requiredString(const JsonValue& obj, const std::string& path, std::string_view key,
                             const std::string& advice) const {
    const JsonValue* v = obj.find(key);
    if (!v) fail(obj.line, jsonPointer(path, key), "missing required field \"" + std::string(key) + "\"; " + advice);
    return stringValue(*v, jsonPointer(path, key));
  }

  double numberValue(const JsonValue& v, const std::string& path, const std::string& what) const {
    if (!v.isNumber()) fail(v.line, path, "expected a number (" + what + "), found " + std::string(jsonTypeName(v.type)));
    return v.number;
  }

  double toLength(double fileValue, int line, const std::string& path) const {
    const double m = mUnit.toMetres(fileValue);
    if (!std::isfinite(m) || std::abs(m) > MAX_LENGTH_M)
      fail(line, path, "the length " + config::num(fileValue) + " " + std::string(mUnit.name) +
                           " is beyond 1e12 m; give lengths within +-1e12 m");
    return m;
  }

  double lengthValue(const JsonValue& v, const std::string& path) const {
    const double x = numberValue(v, path, "a length in " + std::string(mUnit.name));
    return toLength(x, v.line, path);
  }

  double positiveLength(const JsonValue& v, const std::string& path, const std::string& what) const {
    const double m = lengthValue(v, path);
    if (!(m > 0))
      fail(v.line, path, what + " must be a positive length (in " + std::string(mUnit.name) + "), found " + v.text);
    return m;
  }

  const JsonValue& numberArray(const JsonValue& v, const std::string& path, std::size_t n, const std::string& what) const {
    const std::string expected = "expected an array of " + std::to_string(n) + " numbers (" + what + ")";
    if (!v.isArray()) fail(v.line, path, expected + ", found " + std::string(jsonTypeName(v.type)));
    if (v.items.size() != n)
      fail(v.line, path, expected + ", found an array of " + std::to_string(v.items.size()));
    for (std::size_t i = 0; i < n; ++i)
      if (!v.items[i].isNumber())
        fail(v.items[i].line, jsonPointer(path, i),
             expected + "; element " + std::to_string(i) + " is " + std::string(jsonTypeName(v.items[i].type)));
    return v;
  }

  Vec3d pointValue(const JsonValue& v, const std::string& path) const {
    numberArray(v, path, 3, "x, y, z in " + std::string(mUnit.name));
    Vec3d p;
    for (int i = 0; i < 3; ++i) p[i] = toLength(v.items[i].number, v.items[i].line, jsonPointer(path, i));
    return p;
  }

  Quatd orientationValue(const JsonValue& v, const std::string& path) const {
    numberArray(v, path, 4, "a quaternion w, x, y, z");
    const double w = v.items[0].number, x = v.items[1].number, y = v.items[2].number, z = v.items[3].number;
    const double n2 = w * w + x * x + y * y + z * z;
    if (!(n2 > 1e-24) || !std::isfinite(n2))
      fail(v.line, path, "the orientation [" + v.items[0].text + ", " + v.items[1].text + ", " + v.items[2].text +
                             ", " + v.items[3].text + "] is not a rotation (its norm is " + config::num(std::sqrt(n2)) +
                             "); give a unit quaternion [w, x, y, z], e.g. [1, 0, 0, 0] for no rotation");
    if (std::abs(n2 - 1.0) <= 0x1p-51) return Quatd(w, x, y, z);  // unit to rounding: kept as written
    const double n = std::sqrt(n2);
    return Quatd(w / n, x / n, y / n, z / n);
  }

  Pose poseValue(const JsonValue& v, const std::string& path, const std::string& what) const {
    expectObject(v, path, what + ": {\"position\": [x, y, z], \"orientation\": [w, x, y, z]}");
    checkFields(v, path, POSE_FIELDS, "a pose");
    Pose p;
    if (const JsonValue* pos = v.find("position")) p.position = pointValue(*pos, jsonPointer(path, "position"));
    if (const JsonValue* o = v.find("orientation")) p.orientation = orientationValue(*o, jsonPointer(path, "orientation"));
    return p;
  }

  void readViewer(const JsonValue& v, const std::string& path, ViewerConfig& viewer) {
    expectObject(v, path, "the viewer");
    checkFields(v, path, VIEWER_FIELDS, "\"viewer\"");
    if (const JsonValue* eyes = v.find("eyes")) {
      const std::string ep = jsonPointer(path, "eyes");
      expectObject(*eyes, ep, "eye positions: {\"left\": [x, y, z], \"right\": [x, y, z]}");
      checkFields(*eyes, ep, EYES_FIELDS, "\"eyes\"");
      for (std::string_view side : EYES_FIELDS)
        if (!eyes->find(side))
          fail(eyes->line, jsonPointer(ep, side), "missing required field \"" + std::string(side) +
                                                      "\"; give both eye positions in head coordinates");
      const Vec3d l = pointValue(*eyes->find("left"), jsonPointer(ep, "left"));
      const Vec3d r = pointValue(*eyes->find("right"), jsonPointer(ep, "right"));
      const double sep = glm::length(r - l);
      if (!(sep >= 1e-9))
        fail(eyes->line, ep, "the left and right eyes are at the same point (" + config::num(mUnit.fromMetres(sep)) +
                                 " " + std::string(mUnit.name) + " apart); give two distinct positions in head "
                                 "coordinates, by default left [-0.0315, 0, 0] and right [0.0315, 0, 0] m");
      if (!(r.x - l.x > 0))
        fail(eyes->line, ep, "the eyes look swapped: the left eye is not to the left of the right eye on head x "
                             "(x points to the right ear); exchange \"left\" and \"right\"");
      viewer.eyes.leftEyeInHead = l;
      viewer.eyes.rightEyeInHead = r;
    }
    if (const JsonValue* ipd = v.find("ipd"))
      viewer.eyes = viewer.eyes.withIpd(positiveLength(*ipd, jsonPointer(path, "ipd"), "ipd"));
    if (const JsonValue* p = v.find("sensor_to_head"))
      viewer.tracking.sensorFromHead = poseValue(*p, jsonPointer(path, "sensor_to_head"), "the head frame's pose in the sensor frame");
    if (const JsonValue* p = v.find("tracker_to_room"))
      viewer.tracking.roomFromTracker = poseValue(*p, jsonPointer(path, "tracker_to_room"), "the tracker frame's pose in the room");
    if (const JsonValue* n = v.find("near")) viewer.nearCap = positiveLength(*n, jsonPointer(path, "near"), "near");
    if (const JsonValue* s = v.find("stereo")) {
      if (!s->isBool()) fail(s->line, jsonPointer(path, "stereo"), "expected true or false, found " + std::string(jsonTypeName(s->type)));
      viewer.eyes.stereo = s->boolean;
    }
    if (const JsonValue* r = v.find("rate_hz")) {
      const double hz = numberValue(*r, jsonPointer(path, "rate_hz"), "the display rate in Hz");
      if (!(hz > 0)) fail(r->line, jsonPointer(path, "rate_hz"), "rate_hz must be a positive number of frames per second, found " + r->text);
      viewer.rateHz = hz;
    }
    if (const JsonValue* p = v.find("default_head"))
      viewer.defaultHead = poseValue(*p, jsonPointer(path, "default_head"), "the default head pose in the room");
  }

  WallConfig readWall(const JsonValue& v, const std::string& path, const DisplayConfig& cfg) {
    expectObject(v, path, "a wall");
    checkFields(v, path, WALL_FIELDS, "a wall");
    WallConfig w;
    w.source = SourceRef{mFile, v.line, path};
    w.name = requiredString(v, path, "name", "give each wall a unique name, e.g. \"name\": \"front\"");
    const int nameLine = v.find("name")->line;
    if (w.name.empty()) fail(nameLine, jsonPointer(path, "name"), "the wall's name is empty; give it a unique name");
    for (const WallConfig& other : cfg.walls)
      if (other.name == w.name)
        fail(nameLine, jsonPointer(path, "name"),
             "duplicate wall name " + jsonQuote(w.name) + " (also " + other.source.path + " on line " +
                 std::to_string(other.source.line) + "); give each wall its own name");

    if (const JsonValue* o = v.find("output")) {
      w.output = stringValue(*o, jsonPointer(path, "output"));
      if (!isValidOutputName(w.output))
        fail(o->line, jsonPointer(path, "output"),
             "output name " + jsonQuote(w.output) + " may hold only letters, digits, '_' and '-' (it names files); e.g. " +
                 jsonQuote(sanitizedOutputName(w.output)));
    } else {
      w.output = w.name;
      if (!isValidOutputName(w.output))
        fail(nameLine, jsonPointer(path, "name"),
             "the wall name " + jsonQuote(w.name) + " is not usable as an output name (letters, digits, '_' and '-' "
                 "only; it names files); add \"output\": " + jsonQuote(sanitizedOutputName(w.name)));
    }
    for (const WallConfig& other : cfg.walls)
      if (other.output == w.output) {
        const JsonValue* o = v.find("output");
        fail(o ? o->line : nameLine, jsonPointer(path, o ? "output" : "name"),
             "duplicate output name " + jsonQuote(w.output) + " (also wall " + jsonQuote(other.name) + ", " +
                 other.source.path + " on line " + std::to_string(other.source.line) + "); give each wall its own \"output\"");
      }

    const JsonValue* res = v.find("resolution");
    const std::string rp = jsonPointer(path, "resolution");
    if (!res) fail(v.line, rp, "missing required field \"resolution\": give the wall's pixels as [width, height], e.g. [1024, 768]");
    const std::string resExpected = "resolution must be [width, height] in pixels: two whole numbers from 1 to " +
                                    std::to_string(MAX_RESOLUTION);
    if (!res->isArray() || res->items.size() != 2)
      fail(res->line, rp, resExpected + "; found " + (res->isArray() ? "an array of " + std::to_string(res->items.size())
                                                                     : std::string(jsonTypeName(res->type))));
    int px[2];
    for (int i = 0; i < 2; ++i) {
      const JsonValue& e = res->items[i];
      if (!e.isNumber() || !(e.number >= 1) || !(e.number <= MAX_RESOLUTION) || std::floor(e.number) != e.number)
        fail(e.line, jsonPointer(rp, i), resExpected + "; found " + describeValue(e) + " as the " + (i ? "height" : "width"));
      px[i] = static_cast<int>(e.number);
    }
    w.pixelWidth = px[0];
    w.pixelHeight = px[1];

    if (const JsonValue* a = v.find("attached_to")) {
      const std::string s = stringValue(*a, jsonPointer(path, "attached_to"));
      if (s == "head") w.headAttached = true;
      else if (s != "room")
        fail(a->line, jsonPointer(path, "attached_to"),
             "attached_to must be \"room\" (fixed in the room, the default) or \"head\" (HMD-style, in head "
             "coordinates), found " + jsonQuote(s));
    }

    config::WallCheckContext ctx;
    ctx.file = mFile;
    ctx.wallName = w.name;
    ctx.unit = mUnit;
    ctx.pixelWidth = w.pixelWidth;
    ctx.pixelHeight = w.pixelHeight;
    ctx.toleranceMm = mToleranceMm;
    if (w.headAttached) {
      ctx.viewerPoint = Vec3d(0.0);
      ctx.viewerDescription = "the head origin (between the eyes; a head-attached wall is in head coordinates)";
      ctx.behindAdvice = "If the wall is placed right, it is behind the eyes: a head-attached wall must lie in "
                         "front of the head origin (the viewer looks along -z in head coordinates)";
    } else {
      ctx.viewerPoint = cfg.viewer.defaultHead.position;
      ctx.viewerDescription = "the default head (viewer.default_head) at " +
                              config::vecInUnit(ctx.viewerPoint, mUnit) + " " + std::string(mUnit.name);
      ctx.behindAdvice = "If the wall is placed right, the default head is behind it: move viewer.default_head in front of it";
    }

    const JsonMember* corners = v.findMember("corners");
    const JsonMember* center = v.findMember("center");
    if (corners && center)
      fail(center->line, jsonPointer(path, "center"),
           "give either \"corners\" or \"center\" (with \"width\" and \"height\"), not both; remove one");
    if (!corners && !center)
      fail(v.line, jsonPointer(path, "corners"),
           "missing the wall's geometry: give \"corners\" {\"lower_left\", \"lower_right\", \"upper_left\"[, "
           "\"upper_right\"]} or \"center\", \"width\" and \"height\" (and optionally \"heading\", \"pitch\", \"roll\")");

    config::WallCorners wc;
    if (corners) {
      for (std::string_view f : CENTRE_ONLY_FIELDS)
        if (const JsonMember* m = v.findMember(f))
          fail(m->line, jsonPointer(path, f),
               "\"" + std::string(f) + "\" belongs to the centre form (\"center\", \"width\", \"height\"); with "
               "\"corners\" remove it");
      const std::string cp = jsonPointer(path, "corners");
      const JsonValue& co = corners->value;
      expectObject(co, cp, "the wall's corners");
      checkFields(co, cp, CORNER_FIELDS, "\"corners\"");
      wc.wallRef = {co.line, cp};
      auto corner = [&](std::string_view key, config::ValueRef& ref) {
        const JsonValue* c = co.find(key);
        const std::string p = jsonPointer(cp, key);
        if (!c)
          fail(co.line, p, "missing required corner \"" + std::string(key) +
                               "\"; give lower_left, lower_right and upper_left (upper_right is optional and then checked)");
        ref = {c->line, p};
        return pointValue(*c, p);
      };
      wc.lowerLeft = corner("lower_left", wc.lowerLeftRef);
      wc.lowerRight = corner("lower_right", wc.lowerRightRef);
      wc.upperLeft = corner("upper_left", wc.upperLeftRef);
      if (co.find("upper_right")) wc.upperRight = corner("upper_right", wc.upperRightRef);
    } else {
      const std::string cp = jsonPointer(path, "center");
      const Vec3d c = pointValue(center->value, cp);
      const JsonValue* wv = v.find("width");
      const JsonValue* hv = v.find("height");
      if (!wv) fail(v.line, jsonPointer(path, "width"), "missing required field \"width\": the centre form needs \"width\" and \"height\" (lengths)");
      if (!hv) fail(v.line, jsonPointer(path, "height"), "missing required field \"height\": the centre form needs \"width\" and \"height\" (lengths)");
      const double width = positiveLength(*wv, jsonPointer(path, "width"), "width");
      const double height = positiveLength(*hv, jsonPointer(path, "height"), "height");
      double angles[3] = {0, 0, 0};
      const char* names[3] = {"heading", "pitch", "roll"};
      for (int i = 0; i < 3; ++i)
        if (const JsonValue* a = v.find(names[i])) angles[i] = numberValue(*a, jsonPointer(path, names[i]), "degrees");
      const config::WallBasis b = config::basisFromAngles(mUp, angles[0], angles[1], angles[2]);
      wc.lowerLeft = c - (0.5 * width) * b.right - (0.5 * height) * b.up;
      wc.lowerRight = c + (0.5 * width) * b.right - (0.5 * height) * b.up;
      wc.upperLeft = c - (0.5 * width) * b.right + (0.5 * height) * b.up;
      wc.fromCentre = true;
      wc.wallRef = {center->value.line, cp};
      wc.lowerLeftRef = wc.lowerRightRef = wc.upperLeftRef = wc.wallRef;
      // If it faces away, find the turn that faces the viewer.
      struct Alt {
        double h, p, r;
        const char* field;
      };
      const Alt alts[] = {{angles[0] + 180.0, angles[1], angles[2], "heading"},
                          {angles[0], -angles[1], angles[2], "pitch"},
                          {angles[0], angles[1] + 180.0, angles[2], "pitch"}};
      wc.facingAdvice = "turn it round to face the viewer";
      for (const Alt& a : alts) {
        const config::WallBasis ab = config::basisFromAngles(mUp, a.h, a.p, a.r);
        if (glm::dot(ab.normal, ctx.viewerPoint - c) > config::MIN_EDGE_M) {
          const double val = std::string_view(a.field) == "heading" ? std::fmod(a.h, 360.0) : a.p;
          wc.facingAdvice = "turn it round: \"" + std::string(a.field) + "\": " + config::num(val, 9) +
                            " would face the viewer";
          break;
        }
      }
    }

    config::CheckedWall checked = config::checkWallCorners(wc, ctx);
    w.screen = checked.screen;
    w.residuals = checked.residuals;
    if (!checked.note.empty()) mNotes.push_back(checked.note);
    if (const JsonValue* lens = v.find("lens")) {
      if (!w.headAttached)
        fail(lens->line, jsonPointer(path, "lens"),
             "a lens belongs to a head-attached wall (\"attached_to\": \"head\"); remove it or attach the wall to the head");
      w.lens = readLensSection(*lens, section(jsonPointer(path, "lens")));
    }
    return w;
  }

  std::string mFile;
  LoadOptions mOpts;
  LengthUnit mUnit{"m"};
  UpAxis mUp = UpAxis::PosY;
  std::optional<double> mToleranceMm;
  std::vector<std::string> mNotes;  // repairs, for DisplayConfig::notes
};

}  // namespace

DisplayConfig parseDisplayConfig(const std::string& text, const std::string& name, const LoadOptions& opts) {
  return Reader(name, opts).read(text);
}

DisplayConfig loadDisplayConfig(const std::filesystem::path& file, const LoadOptions& opts) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(name, 0, "", "is a directory, not a display configuration file; give a .json file (shipped ones are in display_configs/)");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(name, 0, "", "cannot open the display configuration (" + std::generic_category().message(errno) +
                                      "); check the path (shipped ones are in display_configs/)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(name, 0, "", "cannot read the display configuration; check the file");
  return parseDisplayConfig(ss.str(), name, opts);
}

}  // namespace cavern
