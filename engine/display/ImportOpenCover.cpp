// OpenCOVER / COVISE .xml importer: ScreenConfig <Screen> centre, size and heading / pitch / roll in millimetres.
//
// Format (COVISE config, root <COCONFIG>; COVER's coCoverConfig::getScreenConfigEntry): screens are
// <Screen name="N" comment="FRONT" width=".." height=".." originX=".." originY=".." originZ=".."
// h=".." p=".." r=".."/> inside <COVER><ScreenConfig>, under <GLOBAL> and/or one <LOCAL host="..">
// per cluster node (all of them are read; one wall per distinct screen). COVER's defaults apply to
// missing attributes (width 2000, height 1500, origin and angles 0) and are noted. COVER's frame:
// x right, y forward (the viewer looks along +y), z up, right-handed, millimetres by convention.
// A screen is the rectangle x in [-width/2, width/2], z in [-height/2, height/2] of the plane y = 0
// (its front faces -y, the viewer), rotated by COVER's MAKE_EULER_MAT (degrees)
//   R = Rz(h) * Rx(p) * Ry(r)      (heading about z, then pitch about x, then roll about y,
//                                   each right-handed; e.g. h = 90 turns the front towards +x, so
//                                   the left wall of a CAVE has h = 90 and originX < 0)
// and moved to (originX, originY, originZ). Eye separation: <Stereo separation=".."/> (mm, default
// 64); stereo: <Stereo value="ON"/> or a channel's stereoMode. Pixels: the <Channel> or <Window> of
// the same name (index) as the screen, else the only window.
#include <cmath>
#include <functional>
#include <numbers>

#include "ConfigText.h"
#include "ImportSupport.h"

namespace cavern::import {

namespace {

// sin and cos of degrees, exact at multiples of 90.
void sinCosDeg(double deg, double& s, double& c) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r == 0) { s = 0; c = 1; return; }
  if (r == 90) { s = 1; c = 0; return; }
  if (r == 180) { s = 0; c = -1; return; }
  if (r == 270) { s = -1; c = 0; return; }
  s = std::sin(r * std::numbers::pi / 180.0);
  c = std::cos(r * std::numbers::pi / 180.0);
}

// COVER's screen rotation R = Rz(h) Rx(p) Ry(r) applied to v.
Vec3d coverRotate(double h, double p, double r, const Vec3d& v) {
  double sh, ch, sp, cp, sr, cr;
  sinCosDeg(h, sh, ch);
  sinCosDeg(p, sp, cp);
  sinCosDeg(r, sr, cr);
  const Vec3d a(cr * v.x + sr * v.z, v.y, -sr * v.x + cr * v.z);   // Ry(r)
  const Vec3d b(a.x, cp * a.y - sp * a.z, sp * a.y + cp * a.z);     // Rx(p)
  return Vec3d(ch * b.x - sh * b.y, sh * b.x + ch * b.y, b.z);      // Rz(h)
}

// Every element named `name` anywhere below e, in document order.
void collect(const XmlElement& e, std::string_view name, std::vector<const XmlElement*>& out) {
  for (const XmlElement& c : e.children) {
    if (c.localName() == name) out.push_back(&c);
    collect(c, name, out);
  }
}

std::string attrOr(const XmlElement& e, std::string_view name, const std::string& fallback) {
  const XmlAttribute* a = e.attribute(name);
  return a ? a->value : fallback;
}

}  // namespace

RawDisplay readOpenCover(const std::string& text, const std::string& file, const ImportOptions&) {
  const XmlDocument doc = parseXml(text, file);
  const XmlElement& root = doc.root;
  if (root.localName() != "COCONFIG")
    throw InputError(file, root.line, root.path,
                     "the root element is <" + root.name + ">; an OpenCOVER / COVISE config has <COCONFIG>");
  RawDisplay raw;
  raw.unit = standardUnit("mm", "OpenCOVER's convention: millimetres", true);
  raw.up = UpAxis::PosZ;
  raw.upHow = "OpenCOVER's convention: z up, the viewer looking along +y";
  raw.headOrientation = headLookingAlong(Vec3d(0, 1, 0), Vec3d(0, 0, 1));

  std::vector<const XmlElement*> screenConfigs, windows, channels, stereos, viewerPositions;
  collect(root, "ScreenConfig", screenConfigs);
  {
    std::vector<const XmlElement*> wc, cc;
    collect(root, "WindowConfig", wc);
    collect(root, "ChannelConfig", cc);
    for (const XmlElement* w : wc)
      for (const XmlElement* x : w->childrenNamed("Window")) windows.push_back(x);
    for (const XmlElement* ch : cc)
      for (const XmlElement* x : ch->childrenNamed("Channel")) channels.push_back(x);
  }
  collect(root, "Stereo", stereos);
  collect(root, "ViewerPosition", viewerPositions);

  if (!stereos.empty()) {
    const XmlElement& st = *stereos.front();
    if (const XmlAttribute* sep = st.attribute("separation")) {
      const std::string v = trim(sep->value);
      if (lower(v).rfind("auto", 0) == 0) {
        raw.notes.push_back("<Stereo separation=\"AUTO\">: cavern's default IPD used");
      } else {
        raw.ipd = parseNumber(v, file, sep->line, st.path + "@separation", "Stereo separation");
        raw.ipdHow = "<Stereo separation>";
      }
    }
    const XmlAttribute* on = st.attribute("value") ? st.attribute("value") : st.attribute("enable");
    if (on) raw.stereo = parseBool(on->value).value_or(true);
  }
  if (!raw.ipd && !stereos.empty() && !stereos.front()->attribute("separation")) {
    raw.ipd = 64.0;
    raw.ipdHow = "COVER's default separation";
    raw.notes.push_back("<Stereo> has no separation: COVER's default 64 mm used");
  }
  if (!viewerPositions.empty()) {
    const XmlElement& vp = *viewerPositions.front();
    Vec3d p(0.0);
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
      if (const XmlAttribute* a = vp.attribute(axes[i]))
        p[i] = parseNumber(a->value, file, a->line, vp.path + "@" + axes[i], std::string("ViewerPosition ") + axes[i]);
    raw.headPosition = p;
    raw.headHow = "<ViewerPosition>";
  }
  for (const XmlElement* ch : channels)
    if (const XmlAttribute* sm = ch->attribute("stereoMode")) {
      const std::string m = lower(trim(sm->value));
      if (m == "mono" || m == "none" || m == "middle") {
        if (!raw.stereo) raw.stereo = false;
      } else {
        raw.stereo = true;  // LEFT / RIGHT (passive pairs), QUAD_BUFFER, ANAGLYPHIC, ...
      }
    }

  // Pixel size for a screen name: a Channel of that name with a pixel size, else a Window of that
  // name, else the only Window.
  auto pixelsFor = [&](const std::string& screenName, RawWall& w) {
    auto sizeOf = [&](const XmlElement* e) -> bool {
      const XmlAttribute* wa = e->attribute("width");
      const XmlAttribute* ha = e->attribute("height");
      if (!wa || !ha) return false;
      const double pw = parseNumber(wa->value, file, wa->line, e->path + "@width", "width");
      const double ph = parseNumber(ha->value, file, ha->line, e->path + "@height", "height");
      if (!(pw > 1) || !(ph > 1)) return false;  // fractions of a window, not pixels
      w.pixelWidth = static_cast<int>(std::lround(pw));
      w.pixelHeight = static_cast<int>(std::lround(ph));
      return true;
    };
    for (const XmlElement* ch : channels)
      if (attrOr(*ch, "name", "") == screenName && sizeOf(ch)) return;
    for (const XmlElement* win : windows)
      if (attrOr(*win, "name", "") == screenName && sizeOf(win)) return;
    if (windows.size() == 1) sizeOf(windows.front());
  };

  for (const XmlElement* sc : screenConfigs) {
    for (const XmlElement* s : sc->childrenNamed("Screen")) {
      if (const XmlAttribute* fr = s->attribute("frustum"))
        throw InputError(file, fr->line, s->path + "@frustum",
                         "screens given by a frustum are not imported; give width, height, originX/Y/Z and h, p, r");
      auto value = [&](const char* name, double fallback, bool noteDefault) {
        if (const XmlAttribute* a = s->attribute(name)) return parseNumber(a->value, file, a->line, s->path + "@" + name, name);
        if (noteDefault)
          raw.notes.push_back("<Screen> at " + file + ":" + std::to_string(s->line) + " has no " + name + ": COVER's default " +
                              config::num(fallback) + " used");
        return fallback;
      };
      const double width = value("width", 2000, true), height = value("height", 1500, true);
      const Vec3d origin(value("originX", 0, false), value("originY", 0, false), value("originZ", 0, false));
      const double h = value("h", 0, false), p = value("p", 0, false), r = value("r", 0, false);
      if (!(width > 0)) throw InputError(file, s->line, s->path + "@width", "width must be positive (millimetres)");
      if (!(height > 0)) throw InputError(file, s->line, s->path + "@height", "height must be positive (millimetres)");
      RawWall w;
      const std::string index = attrOr(*s, "name", "");
      w.name = attrOr(*s, "comment", "");
      if (w.name.empty()) w.name = index.empty() ? "screen" : "screen" + index;
      w.line = s->line;
      w.path = s->path;
      w.lowerLeft = origin + coverRotate(h, p, r, Vec3d(-0.5 * width, 0, -0.5 * height));
      w.lowerRight = origin + coverRotate(h, p, r, Vec3d(0.5 * width, 0, -0.5 * height));
      w.upperLeft = origin + coverRotate(h, p, r, Vec3d(-0.5 * width, 0, 0.5 * height));
      if (const XmlAttribute* render = s->attribute("render"); render && parseBool(render->value) == false) {
        raw.notes.push_back("<Screen> \"" + w.name + "\" has render=\"false\": skipped");
        continue;
      }
      pixelsFor(index, w);
      raw.walls.push_back(std::move(w));
    }
  }
  if (raw.walls.empty())
    throw InputError(file, root.line, root.path, "no <ScreenConfig><Screen> in this COCONFIG: nothing to render");
  if (screenConfigs.size() > 1)
    raw.notes.push_back("screens read from " + std::to_string(screenConfigs.size()) +
                        " ScreenConfig sections (one per host section): all are imported as one display");
  return raw;
}

}  // namespace cavern::import
