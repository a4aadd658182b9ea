// Vrui .cfg importer: the screen sections of one root section, with Vrui's inchScale / meterScale units.
//
// Format (Vrui's Misc::ConfigurationFile and VRScreen): "section NAME" ... "endsection" blocks of
// "tag value" lines, '#' comments, '\' continuation. "section Vrui" holds one root section per
// environment (usually named after the host). A root section lists screenNames (sections below it)
// and may give inchScale (length of an inch in the file's unit, default 1.0: inches) or meterScale
// (length of a metre; wins when > 0), upDirection (default (0, 0, 1)), forwardDirection (default
// (0, 1, 0)), viewerNames and windows (sections with screenName). A screen is origin (its
// lower-left corner), horizontalAxis and width, verticalAxis and height (Vrui orthogonalizes the
// vertical axis against the horizontal one, as done here), optionally rotated by rotateAngle
// degrees about rotateAxis through rotateCenter. Vrui's frame is right-handed.
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "ConfigText.h"
#include "ImportSupport.h"

namespace cavern::import {

namespace {

struct CfgTag {
  std::string name, value;
  int line = 0;
};

struct CfgSection {
  std::string name;
  int line = 0;
  std::string path;
  std::vector<CfgTag> tags;
  std::vector<CfgSection> children;

  const CfgTag* tag(std::string_view n) const {
    const CfgTag* found = nullptr;
    for (const CfgTag& t : tags)
      if (t.name == n) found = &t;  // a later tag overrides, as Vrui merges
    return found;
  }
  const CfgSection* section(std::string_view n) const {
    for (const CfgSection& c : children)
      if (c.name == n) return &c;
    return nullptr;
  }
};

std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

// Strips a '#' comment outside double quotes.
std::string stripComment(const std::string& line) {
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    if (line[i] == '#' && !quoted) return line.substr(0, i);
  }
  return line;
}

CfgSection parseCfg(const std::string& text, const std::string& file) {
  CfgSection top;
  top.name = "";
  top.path = "";
  std::vector<CfgSection*> stack{&top};
  std::istringstream in(text);
  std::string physical;
  int lineNo = 0;
  while (std::getline(in, physical)) {
    ++lineNo;
    const int start = lineNo;
    std::string logical = stripComment(physical);
    // Continuation: a line ending in a backslash joins the next.
    while (true) {
      std::string t = logical;
      while (!t.empty() && (t.back() == ' ' || t.back() == '\t' || t.back() == '\r')) t.pop_back();
      if (t.empty() || t.back() != '\\') {
        logical = t;
        break;
      }
      t.pop_back();
      std::string next;
      if (!std::getline(in, next)) {
        logical = t;
        break;
      }
      ++lineNo;
      logical = t + " " + stripComment(next);
    }
    const std::string l = trim(logical);
    if (l.empty()) continue;
    size_t sp = 0;
    while (sp < l.size() && !std::isspace(static_cast<unsigned char>(l[sp]))) ++sp;
    const std::string word = l.substr(0, sp);
    const std::string rest = trim(l.substr(sp));
    if (word == "section") {
      if (rest.empty()) throw InputError(file, start, stack.back()->path, "'section' without a name");
      CfgSection s;
      s.name = unquote(rest);
      s.line = start;
      s.path = stack.back()->path + "/" + s.name;
      stack.back()->children.push_back(std::move(s));
      stack.push_back(&stack.back()->children.back());
    } else if (word == "endsection") {
      if (stack.size() == 1)
        throw InputError(file, start, "", "'endsection' without a matching 'section'");
      stack.pop_back();
    } else {
      stack.back()->tags.push_back(CfgTag{word, rest, start});
    }
  }
  if (stack.size() > 1)
    throw InputError(file, stack.back()->line, stack.back()->path,
                     "section " + stack.back()->name + " opened on line " + std::to_string(stack.back()->line) +
                         " is never closed with 'endsection'");
  return top;
}

// "(a, b, c)" -> its numbers.
std::vector<double> tuple(const CfgTag& t, const std::string& file, const std::string& path) {
  const std::string v = trim(t.value);
  if (v.size() < 2 || v.front() != '(' || v.back() != ')')
    throw InputError(file, t.line, path + "/" + t.name, t.name + " '" + v + "' is not a parenthesized tuple like (1.0, 0.0, 0.0)");
  return parseNumberList(v.substr(1, v.size() - 2), file, t.line, path + "/" + t.name, t.name);
}

Vec3d vec3(const CfgTag& t, const std::string& file, const std::string& path) {
  const std::vector<double> v = tuple(t, file, path);
  if (v.size() != 3)
    throw InputError(file, t.line, path + "/" + t.name, t.name + " has " + std::to_string(v.size()) +
                                                              " components; it needs three, like (1.0, 0.0, 0.0)");
  return Vec3d(v[0], v[1], v[2]);
}

double number(const CfgTag& t, const std::string& file, const std::string& path) {
  return parseNumber(t.value, file, t.line, path + "/" + t.name, t.name);
}

// "(A, B, "C D")" -> names.
std::vector<std::string> nameList(const CfgTag& t) {
  std::string v = trim(t.value);
  if (v.size() >= 2 && v.front() == '(' && v.back() == ')') v = v.substr(1, v.size() - 2);
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : v) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) {
      if (!trim(cur).empty()) out.push_back(unquote(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!trim(cur).empty()) out.push_back(unquote(cur));
  return out;
}

const CfgTag& require(const CfgSection& s, std::string_view tag, const std::string& file, const std::string& what) {
  if (const CfgTag* t = s.tag(tag)) return *t;
  throw InputError(file, s.line, s.path, "section " + s.name + " has no " + std::string(tag) + "; " + what);
}

// Right-handed rotation of v about the unit axis a by deg degrees (exact at multiples of 90).
Vec3d rotateDeg(const Vec3d& a, double deg, const Vec3d& v) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  double s, c;
  if (r == 0) { s = 0; c = 1; }
  else if (r == 90) { s = 1; c = 0; }
  else if (r == 180) { s = 0; c = -1; }
  else if (r == 270) { s = -1; c = 0; }
  else {
    s = std::sin(r * std::numbers::pi / 180.0);
    c = std::cos(r * std::numbers::pi / 180.0);
  }
  return c * v + s * glm::cross(a, v) + ((1.0 - c) * glm::dot(a, v)) * a;
}

}  // namespace

RawDisplay readVrui(const std::string& text, const std::string& file, const ImportOptions& opts) {
  const CfgSection top = parseCfg(text, file);
  const CfgSection* vrui = top.section("Vrui");
  if (!vrui)
    throw InputError(file, 1, "", "no 'section Vrui': a Vrui configuration file wraps its root sections in "
                                  "'section Vrui' ... 'endsection'");
  // Choose the root section.
  const CfgSection* root = nullptr;
  std::string candidates;
  std::vector<const CfgSection*> withScreens;
  for (const CfgSection& c : vrui->children) {
    candidates += (candidates.empty() ? "" : ", ") + c.name;
    if (c.tag("screenNames")) withScreens.push_back(&c);
  }
  if (opts.section) {
    root = vrui->section(*opts.section);
    if (!root)
      throw InputError(file, vrui->line, vrui->path, "no root section \"" + *opts.section +
                                                         "\" in section Vrui; the root sections are: " + candidates);
  } else if (withScreens.size() == 1) {
    root = withScreens.front();
  } else if (withScreens.empty()) {
    throw InputError(file, vrui->line, vrui->path,
                     "no root section in section Vrui lists screenNames; nothing to render (root sections: " +
                         (candidates.empty() ? std::string("none") : candidates) + ")");
  } else {
    std::string names;
    for (const CfgSection* s : withScreens) names += (names.empty() ? "" : ", ") + s->name;
    throw InputError(file, vrui->line, vrui->path,
                     "section Vrui holds several environments with screens (" + names +
                         "); Vrui picks one by host name: choose one with --section NAME");
  }

  RawDisplay raw;
  raw.name = root->name;
  const std::string& rp = root->path;
  // Units: meterScale (> 0) wins, else inchScale (Vrui's default 1.0: inches).
  if (const CfgTag* ms = root->tag("meterScale"); ms && number(*ms, file, rp) > 0) {
    const double m = number(*ms, file, rp);
    raw.unit = unitFromScale(1.0 / m, "declared by meterScale " + trim(ms->value), false);
  } else if (const CfgTag* is = root->tag("inchScale")) {
    const double i = number(*is, file, rp);
    if (!(i > 0)) throw InputError(file, is->line, rp + "/inchScale", "inchScale must be positive (the length of an inch in the file's unit)");
    raw.unit = unitFromScale(0.0254 / i, "declared by inchScale " + trim(is->value), false);
  } else {
    raw.unit = standardUnit("in", "Vrui's default inchScale 1.0: the file's unit is the inch", true);
  }
  // Axes.
  Vec3d up(0, 0, 1), forward(0, 1, 0);
  if (const CfgTag* t = root->tag("upDirection")) up = vec3(*t, file, rp);
  if (const CfgTag* t = root->tag("forwardDirection")) forward = vec3(*t, file, rp);
  if (!(glm::length(up) > 0) || !(glm::length(forward) > 0) || glm::length(glm::cross(up, forward)) < 1e-9 * glm::length(up) * glm::length(forward))
    throw InputError(file, root->line, rp, "upDirection and forwardDirection must be non-zero and not parallel");
  bool exact = true;
  raw.up = nearestUpAxis(up, exact);
  raw.upHow = root->tag("upDirection") ? "upDirection " + trim(root->tag("upDirection")->value)
                                       : std::string("Vrui's default upDirection (0, 0, 1)");
  if (!exact) raw.upHow += ", not along an axis: the nearest axis is recorded, the corners are kept as given";

  // Viewer: the first of viewerNames.
  if (const CfgTag* vn = root->tag("viewerNames")) {
    const std::vector<std::string> names = nameList(*vn);
    if (!names.empty()) {
      const CfgSection* v = root->section(names.front());
      if (!v)
        throw InputError(file, vn->line, rp + "/viewerNames",
                         "viewerNames lists \"" + names.front() + "\" but there is no section " + names.front() +
                             " in " + root->name);
      const CfgTag* le = v->tag("leftEyePosition");
      const CfgTag* re = v->tag("rightEyePosition");
      if (le && re) {
        raw.ipd = glm::length(vec3(*re, file, v->path) - vec3(*le, file, v->path));
        raw.ipdHow = "section " + v->name + ": rightEyePosition - leftEyePosition";
      }
      if (const CfgTag* hdt = v->tag("headDeviceTransformation")) {
        const std::string s = trim(hdt->value);
        if (s.rfind("translate", 0) == 0) {
          const size_t open = s.find('('), close = s.find(')');
          if (open == std::string::npos || close == std::string::npos || close < open)
            throw InputError(file, hdt->line, v->path + "/headDeviceTransformation",
                             "headDeviceTransformation '" + s + "' is not 'translate (x, y, z)'");
          raw.headPosition = parseVec3(s.substr(open + 1, close - open - 1), file, hdt->line,
                                       v->path + "/headDeviceTransformation", "headDeviceTransformation");
          raw.headHow = "section " + v->name + " headDeviceTransformation";
          if (trim(s.substr(close + 1)).size() > 0)
            raw.notes.push_back("headDeviceTransformation of " + v->name + ": only its translation is used for the "
                                "default head position");
        }
      }
      Vec3d view = forward;
      if (const CfgTag* vd = v->tag("viewDirection")) view = vec3(*vd, file, v->path);
      if (glm::length(glm::cross(view, up)) > 1e-9 * glm::length(view) * glm::length(up))
        raw.headOrientation = headLookingAlong(view, up);
    }
  }

  // Windows: screen name -> pixel size and stereo.
  struct WindowInfo {
    std::optional<int> w, h;
    std::optional<bool> stereo;
  };
  std::map<std::string, WindowInfo> windows;
  bool sawStereo = false, sawMono = false;
  for (const CfgSection& s : root->children) {
    const CfgTag* sn = s.tag("screenName");
    const CfgTag* lsn = s.tag("leftScreenName");
    const CfgTag* rsn = s.tag("rightScreenName");
    if (!sn && !lsn && !rsn) continue;
    WindowInfo info;
    if (const CfgTag* wp = s.tag("windowPos")) {
      const std::vector<double> v = parseNumberList(
          [&] {
            std::string t = wp->value;
            for (char& c : t)
              if (c == '(' || c == ')') c = ' ';
            return t;
          }(),
          file, wp->line, s.path + "/windowPos", "windowPos");
      if (v.size() != 4 || !(v[2] >= 1) || !(v[3] >= 1))
        throw InputError(file, wp->line, s.path + "/windowPos",
                         "windowPos '" + trim(wp->value) + "' is not (x, y), (width, height) with a positive size");
      info.w = static_cast<int>(v[2]);
      info.h = static_cast<int>(v[3]);
    }
    if (const CfgTag* wt = s.tag("windowType")) {
      const std::string t = trim(wt->value);
      const bool mono = t == "Mono" || t == "LeftEye" || t == "RightEye";
      info.stereo = !mono;
      (mono ? sawMono : sawStereo) = true;
    }
    for (const CfgTag* t : {sn, lsn, rsn})
      if (t) windows[unquote(t->value)] = info;
  }

  // Screens.
  const CfgTag& sns = require(*root, "screenNames", file, "list the screens as screenNames (A, B, ...)");
  for (const std::string& name : nameList(sns)) {
    const CfgSection* s = root->section(name);
    if (!s)
      throw InputError(file, sns.line, rp + "/screenNames",
                       "screenNames lists \"" + name + "\" but there is no section " + name + " in " + root->name);
    const std::string& sp = s->path;
    if (const CfgTag* dm = s->tag("deviceMounted"); dm && parseBool(dm->value) == true) {
      raw.notes.push_back("screen " + name + " (" + file + ":" + std::to_string(s->line) +
                          ") is mounted on a tracked device: not imported (its corners are in the device's frame)");
      continue;
    }
    const Vec3d origin = vec3(require(*s, "origin", file, "give the screen's lower-left corner as origin (x, y, z)"), file, sp);
    Vec3d h = vec3(require(*s, "horizontalAxis", file, "give horizontalAxis (x, y, z)"), file, sp);
    Vec3d v = vec3(require(*s, "verticalAxis", file, "give verticalAxis (x, y, z)"), file, sp);
    const CfgTag& wt = require(*s, "width", file, "give the screen's width");
    const CfgTag& ht = require(*s, "height", file, "give the screen's height");
    const double width = number(wt, file, sp), height = number(ht, file, sp);
    if (!(width > 0)) throw InputError(file, wt.line, sp + "/width", "width must be positive");
    if (!(height > 0)) throw InputError(file, ht.line, sp + "/height", "height must be positive");
    const double hl = glm::length(h), vl = glm::length(v);
    if (!(hl > 0)) throw InputError(file, s->tag("horizontalAxis")->line, sp + "/horizontalAxis", "horizontalAxis is zero");
    if (!(vl > 0)) throw InputError(file, s->tag("verticalAxis")->line, sp + "/verticalAxis", "verticalAxis is zero");
    h /= hl;
    v /= vl;
    const double skew = glm::dot(h, v);
    if (std::abs(skew) >= 1.0 - 1e-9)
      throw InputError(file, s->tag("verticalAxis")->line, sp + "/verticalAxis",
                       "verticalAxis is parallel to horizontalAxis: the screen spans no plane");
    if (std::abs(skew) > 1e-12) {
      v = glm::normalize(v - skew * h);  // Vrui's Rotation::fromBaseVectors
      raw.notes.push_back("screen " + name + ": verticalAxis is not perpendicular to horizontalAxis (cosine " +
                          config::num(skew) + "); orthogonalized against it, as Vrui does");
    }
    RawWall w;
    w.name = name;
    if (const CfgTag* nt = s->tag("name")) w.name = unquote(nt->value);
    w.line = s->line;
    w.path = sp;
    w.lowerLeft = origin;
    w.lowerRight = origin + width * h;
    w.upperLeft = origin + height * v;
    if (const CfgTag* ra = s->tag("rotateAngle")) {
      const double angle = number(*ra, file, sp);
      if (angle != 0) {
        Vec3d axis(1, 0, 0), centre(0.0);
        if (const CfgTag* t = s->tag("rotateAxis")) axis = vec3(*t, file, sp);
        if (const CfgTag* t = s->tag("rotateCenter")) centre = vec3(*t, file, sp);
        if (!(glm::length(axis) > 0)) throw InputError(file, ra->line, sp + "/rotateAxis", "rotateAxis is zero");
        axis = glm::normalize(axis);
        for (Vec3d* p : {&w.lowerLeft, &w.lowerRight, &w.upperLeft}) *p = centre + rotateDeg(axis, angle, *p - centre);
      }
    }
    if (const CfgTag* oa = s->tag("offAxis"); oa && parseBool(oa->value) == true)
      raw.notes.push_back("screen " + name + " has an off-axis homography (offAxis true): not applied; the corners "
                          "are the rectangle origin, horizontalAxis, verticalAxis, width, height");
    if (auto it = windows.find(name); it != windows.end() && it->second.w) {
      w.pixelWidth = it->second.w;
      w.pixelHeight = it->second.h;
    } else if (it != windows.end()) {
      raw.notes.push_back("screen " + name + ": its window has no windowPos (fullscreen: the pixel size is the "
                          "monitor's, not in the file)");
    }
    raw.walls.push_back(std::move(w));
  }
  if (sawStereo) raw.stereo = true;
  else if (sawMono) raw.stereo = false;
  return raw;
}

}  // namespace cavern::import
