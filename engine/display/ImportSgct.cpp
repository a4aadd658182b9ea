// SGCT .json importer: ProjectionPlane (corners) and PlanarProjection (field of view and orientation) viewports.
//
// Format (SGCT 3+ JSON): "nodes" [ { "windows" [ { "name", "size" {x, y} (pixels), "stereo"
// ("none" default, "active", "anaglyph_red_cyan", "side_by_side", ...), "viewports" [ { "pos",
// "size" (fractions of the window), "eye" (mono / left / right), "tracked", "projection" } ] } ] } ],
// "users" [ { "eyeseparation" (default 0.06), "pos" {x, y, z}, "orientation" } ].
// ProjectionPlane gives "lowerleft", "upperleft", "upperright" ({x, y, z}); the lower-right corner
// is lowerleft + upperright - upperleft. PlanarProjection gives "fov" as "left", "right", "up",
// "down" (degrees, each positive away from the view axis) or "hfov" / "vfov" (symmetric),
// "distance" (default 10), "orientation" and "offset" {x, y, z}; as SGCT does, the plane is
//   lowerleft = q * (-d tan(left), -d tan(down), -d) + offset, upperleft and upperright likewise,
// with q from "orientation": a quaternion {x, y, z, w}, or {yaw, pitch, roll} in degrees as
//   q = Ry(-yaw) Rx(pitch) Rz(-roll)
// (positive yaw pans to the right, positive pitch tilts up, positive roll turns clockwise).
// SGCT's frame is OpenGL's: right-handed, y up, -z forward. Lengths: metres by SGCT's convention
// ("distance" and "offset" are documented in metres); the file does not say, so it is noted.
#include <cmath>
#include <numbers>

#include "ImportSupport.h"
#include "cavern/base/Json.h"

namespace cavern::import {

namespace {

struct Ctx {
  const std::string& file;
};

[[noreturn]] void fail(const Ctx& c, const JsonValue& v, const std::string& path, const std::string& problem) {
  throw InputError(c.file, v.line, path, problem);
}

const JsonValue* member(const JsonValue& obj, std::string_view key) { return obj.isObject() ? obj.find(key) : nullptr; }

double numberAt(const Ctx& c, const JsonValue& v, const std::string& path, const std::string& what) {
  if (!v.isNumber()) fail(c, v, path, what + " must be a number, not " + std::string(jsonTypeName(v.type)));
  if (!std::isfinite(v.number)) fail(c, v, path, what + " is not finite");
  return v.number;
}

double requireNumber(const Ctx& c, const JsonValue& obj, std::string_view key, const std::string& path, const std::string& what) {
  const JsonValue* v = member(obj, key);
  if (!v) fail(c, obj, path, what + ": \"" + std::string(key) + "\" is missing");
  return numberAt(c, *v, jsonPointer(path, key), what + " \"" + std::string(key) + "\"");
}

Vec3d vec3At(const Ctx& c, const JsonValue& v, const std::string& path, const std::string& what) {
  if (!v.isObject()) fail(c, v, path, what + " must be an object {\"x\": .., \"y\": .., \"z\": ..}");
  return Vec3d(requireNumber(c, v, "x", path, what), requireNumber(c, v, "y", path, what),
               requireNumber(c, v, "z", path, what));
}

const JsonValue& requireMember(const Ctx& c, const JsonValue& obj, std::string_view key, const std::string& path,
                               const std::string& what) {
  const JsonValue* v = member(obj, key);
  if (!v) fail(c, obj, path, what + " has no \"" + std::string(key) + "\"");
  return *v;
}

// tan of an angle in degrees.
double tanDeg(double deg) { return std::tan(deg * (std::numbers::pi / 180.0)); }

Quatd orientationAt(const Ctx& c, const JsonValue& o, const std::string& path) {
  if (!o.isObject()) fail(c, o, path, "orientation must be an object: {\"yaw\", \"pitch\", \"roll\"} or {\"x\", \"y\", \"z\", \"w\"}");
  const bool quat = member(o, "w") || member(o, "x") || member(o, "y") || member(o, "z");
  const bool euler = member(o, "yaw") || member(o, "pitch") || member(o, "roll");
  if (quat && euler)
    fail(c, o, path, "orientation mixes a quaternion (x, y, z, w) with Euler angles (yaw, pitch, roll); SGCT takes one or the other");
  if (quat) {
    const Quatd q(requireNumber(c, o, "w", path, "orientation quaternion"), requireNumber(c, o, "x", path, "orientation quaternion"),
                  requireNumber(c, o, "y", path, "orientation quaternion"), requireNumber(c, o, "z", path, "orientation quaternion"));
    const double n = glm::length(q);
    if (!(n > 1e-12)) fail(c, o, path, "the orientation quaternion is zero; the identity is {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 1}");
    return q / n;
  }
  const double yaw = requireNumber(c, o, "yaw", path, "orientation");
  const double pitch = requireNumber(c, o, "pitch", path, "orientation");
  const double roll = requireNumber(c, o, "roll", path, "orientation");
  return glm::normalize(rotationDeg(Vec3d(0, 1, 0), -yaw) * rotationDeg(Vec3d(1, 0, 0), pitch) *
                        rotationDeg(Vec3d(0, 0, 1), -roll));
}

}  // namespace

RawDisplay readSgct(const std::string& text, const std::string& file, const ImportOptions&) {
  const Ctx c{file};
  const JsonValue root = parseJson(text, file);
  if (!root.isObject()) fail(c, root, "", "an SGCT configuration is a JSON object with \"nodes\"");
  if (member(root, "cavern_display"))
    fail(c, root, "", "this is a cavern display configuration (it has \"cavern_display\"), not SGCT: use it directly");
  RawDisplay raw;
  raw.unit = standardUnit("m", "SGCT's convention: its distance and offset are metres", true);
  raw.up = UpAxis::PosY;
  raw.upHow = "SGCT's OpenGL frame, y up";

  // Users: the first one is the viewer.
  if (const JsonValue* users = member(root, "users")) {
    if (!users->isArray()) fail(c, *users, "/users", "\"users\" must be an array");
    if (!users->items.empty()) {
      const JsonValue& u = users->items.front();
      const std::string up = "/users/0";
      if (const JsonValue* es = member(u, "eyeseparation")) {
        raw.ipd = numberAt(c, *es, up + "/eyeseparation", "eyeseparation");
        raw.ipdHow = "users[0].eyeseparation";
      } else {
        raw.ipd = 0.06;
        raw.ipdHow = "SGCT's default eyeseparation";
        raw.notes.push_back("users[0] has no eyeseparation: SGCT's default 0.06 used");
      }
      if (const JsonValue* pos = member(u, "pos")) {
        raw.headPosition = vec3At(c, *pos, up + "/pos", "users[0].pos");
        raw.headHow = "users[0].pos";
      }
      if (const JsonValue* o = member(u, "orientation")) raw.headOrientation = orientationAt(c, *o, up + "/orientation");
      if (users->items.size() > 1) raw.notes.push_back("more than one user: users[0] is the viewer");
    }
  }
  if (!raw.headPosition) {
    raw.headPosition = Vec3d(0.0);
    raw.headHow = "SGCT's default user position, the origin";
  }

  const JsonValue& nodes = requireMember(c, root, "nodes", "", "an SGCT configuration");
  if (!nodes.isArray()) fail(c, nodes, "/nodes", "\"nodes\" must be an array");
  bool anyStereo = false, sawLeft = false, sawRight = false;
  for (size_t n = 0; n < nodes.items.size(); ++n) {
    const JsonValue& node = nodes.items[n];
    const std::string np = jsonPointer("/nodes", n);
    const JsonValue* windows = member(node, "windows");
    if (!windows) continue;
    if (!windows->isArray()) fail(c, *windows, np + "/windows", "\"windows\" must be an array");
    for (size_t w = 0; w < windows->items.size(); ++w) {
      const JsonValue& win = windows->items[w];
      const std::string wp = jsonPointer(np + "/windows", w);
      std::string winName = "node" + std::to_string(n) + "_window" + std::to_string(w);
      if (const JsonValue* nm = member(win, "name"); nm && nm->isString() && !nm->text.empty()) winName = nm->text;
      std::optional<Vec2d> winSize;
      if (const JsonValue* sz = member(win, "size")) {
        winSize = Vec2d(requireNumber(c, *sz, "x", wp + "/size", "window size"), requireNumber(c, *sz, "y", wp + "/size", "window size"));
        if (!(winSize->x >= 1) || !(winSize->y >= 1)) fail(c, *sz, wp + "/size", "the window size must be at least 1 x 1 pixels");
      }
      if (const JsonValue* st = member(win, "stereo")) {
        if (!st->isString()) fail(c, *st, wp + "/stereo", "\"stereo\" must be a string such as \"none\" or \"active\"");
        if (st->text != "none" && st->text != "no_stereo") anyStereo = true;
      }
      const JsonValue* vps = member(win, "viewports");
      if (!vps) continue;
      if (!vps->isArray()) fail(c, *vps, wp + "/viewports", "\"viewports\" must be an array");
      for (size_t v = 0; v < vps->items.size(); ++v) {
        const JsonValue& vp = vps->items[v];
        const std::string vpp = jsonPointer(wp + "/viewports", v);
        const JsonValue* proj = member(vp, "projection");
        if (!proj) {
          raw.notes.push_back("viewport " + vpp + " (" + file + ":" + std::to_string(vp.line) + ") has no projection: skipped");
          continue;
        }
        const std::string pp = vpp + "/projection";
        const JsonValue& type = requireMember(c, *proj, "type", pp, "the projection");
        if (!type.isString()) fail(c, type, pp + "/type", "the projection \"type\" must be a string");
        RawWall wall;
        wall.name = vps->items.size() > 1 ? winName + "_" + std::to_string(v) : winName;
        wall.line = vp.line;
        wall.path = vpp;
        if (type.text == "ProjectionPlane") {
          const Vec3d ll = vec3At(c, requireMember(c, *proj, "lowerleft", pp, "ProjectionPlane"), pp + "/lowerleft", "lowerleft");
          const Vec3d ul = vec3At(c, requireMember(c, *proj, "upperleft", pp, "ProjectionPlane"), pp + "/upperleft", "upperleft");
          const Vec3d ur = vec3At(c, requireMember(c, *proj, "upperright", pp, "ProjectionPlane"), pp + "/upperright", "upperright");
          wall.lowerLeft = ll;
          wall.upperLeft = ul;
          wall.lowerRight = ll + (ur - ul);
        } else if (type.text == "PlanarProjection") {
          const JsonValue& fov = requireMember(c, *proj, "fov", pp, "PlanarProjection");
          const std::string fp = pp + "/fov";
          double left, right, up, down;
          if (member(fov, "hfov") || member(fov, "vfov")) {
            left = right = 0.5 * requireNumber(c, fov, "hfov", fp, "fov");
            up = down = 0.5 * requireNumber(c, fov, "vfov", fp, "fov");
          } else {
            left = requireNumber(c, fov, "left", fp, "fov");
            right = requireNumber(c, fov, "right", fp, "fov");
            up = requireNumber(c, fov, "up", fp, "fov");
            down = requireNumber(c, fov, "down", fp, "fov");
          }
          for (double a : {left, right, up, down})
            if (!(std::abs(a) < 89.999)) fail(c, fov, fp, "a field-of-view angle must be between -90 and 90 degrees from the view axis");
          if (!(left + right > 0) || !(up + down > 0))
            fail(c, fov, fp, "the field of view is empty: left + right and up + down must be positive");
          double d = 10.0;
          if (const JsonValue* dist = member(*proj, "distance")) d = numberAt(c, *dist, pp + "/distance", "distance");
          else if (const JsonValue* fd = member(fov, "distance")) d = numberAt(c, *fd, fp + "/distance", "distance");
          else raw.notes.push_back("viewport " + vpp + ": PlanarProjection without \"distance\": SGCT's default 10 used");
          if (!(d > 0)) fail(c, *proj, pp, "distance must be positive");
          Quatd q(1, 0, 0, 0);
          if (const JsonValue* o = member(*proj, "orientation")) q = orientationAt(c, *o, pp + "/orientation");
          Vec3d offset(0.0);
          if (const JsonValue* off = member(*proj, "offset")) offset = vec3At(c, *off, pp + "/offset", "offset");
          const double xl = -d * tanDeg(left), xr = d * tanDeg(right), yb = -d * tanDeg(down), yt = d * tanDeg(up);
          wall.lowerLeft = q * Vec3d(xl, yb, -d) + offset;
          wall.upperLeft = q * Vec3d(xl, yt, -d) + offset;
          wall.lowerRight = q * Vec3d(xr, yb, -d) + offset;
        } else {
          raw.notes.push_back("viewport " + vpp + " (" + file + ":" + std::to_string(vp.line) + ") uses " + type.text +
                              ", which is not a planar screen: skipped");
          continue;
        }
        // Pixels: the window's size times the viewport's fraction.
        if (winSize) {
          Vec2d frac(1.0);
          if (const JsonValue* sz = member(vp, "size"))
            frac = Vec2d(requireNumber(c, *sz, "x", vpp + "/size", "viewport size"), requireNumber(c, *sz, "y", vpp + "/size", "viewport size"));
          wall.pixelWidth = std::max(1, static_cast<int>(std::lround(winSize->x * frac.x)));
          wall.pixelHeight = std::max(1, static_cast<int>(std::lround(winSize->y * frac.y)));
        }
        if (const JsonValue* eye = member(vp, "eye"); eye && eye->isString()) {
          if (eye->text == "left") sawLeft = true;
          if (eye->text == "right") sawRight = true;
        }
        if (const JsonValue* tr = member(vp, "tracked"); tr && tr->isBool() && tr->boolean) {
          wall.headAttached = true;
          raw.notes.push_back("viewport " + vpp + " is tracked: its plane is taken in the head frame (it moves with the head)");
        }
        raw.walls.push_back(std::move(wall));
      }
    }
  }
  raw.stereo = anyStereo || (sawLeft && sawRight);
  if (raw.walls.empty())
    fail(c, nodes, "/nodes", "no window has a ProjectionPlane or PlanarProjection viewport: nothing to render");
  return raw;
}

}  // namespace cavern::import
