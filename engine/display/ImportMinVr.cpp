// MinVR .minvr importer: TopLeft / TopRight / BottomLeft / BottomRight corner points of each display.
//
// Format (MinVR 2 XML, root <MinVR>): values are child elements whose text is the value
// (type="floatarray": comma-separated). A name not found in an element is looked up in its
// ancestors (MinVR's scoped data index), so shared settings sit in a parent. A wall is an element
// that itself holds any of the four corners (VROffAxisProjectionNode reads TopLeft, BottomLeft,
// TopRight, BottomRight); its Width / Height (pixels), EyeSeparation, StereoFormat and
// LookAtMatrix (the default head's view matrix, row-major) come from its scope. MinVR's frame is
// OpenGL's: right-handed, y up. No unit is declared: when TrackerUnitsToRoomUnitsScale converts
// the (metre) tracker data to room units, the room unit follows from it (3.28084: feet); else
// metres are assumed. Either way it is noted.
#include <cmath>
#include <functional>

#include "ImportSupport.h"

namespace cavern::import {

namespace {

struct Scope {
  std::vector<const XmlElement*> chain;  // root ... element

  // The nearest element named `name` in the element or its ancestors.
  const XmlElement* find(std::string_view name) const {
    for (auto it = chain.rbegin(); it != chain.rend(); ++it)
      if (const XmlElement* c = (*it)->child(name)) return c;
    return nullptr;
  }
};

void walk(const XmlElement& e, Scope& scope, std::vector<Scope>& walls) {
  scope.chain.push_back(&e);
  if (e.child("TopLeft") || e.child("TopRight") || e.child("BottomLeft") || e.child("BottomRight")) walls.push_back(scope);
  for (const XmlElement& c : e.children) walk(c, scope, walls);
  scope.chain.pop_back();
}

}  // namespace

RawDisplay readMinVr(const std::string& text, const std::string& file, const ImportOptions&) {
  const XmlDocument doc = parseXml(text, file);
  const XmlElement& root = doc.root;
  if (root.localName() != "MinVR")
    throw InputError(file, root.line, root.path, "the root element is <" + root.name + ">; a MinVR config has <MinVR>");
  RawDisplay raw;
  raw.up = UpAxis::PosY;
  raw.upHow = "MinVR's OpenGL frame, y up";
  raw.unit = standardUnit("m", "MinVR declares no unit; metres assumed", true);

  // Units from the tracker-to-room scale, when there is one.
  {
    std::vector<const XmlElement*> all;
    std::function<void(const XmlElement&)> find = [&](const XmlElement& e) {
      for (const XmlElement& c : e.children) {
        if (c.localName() == "TrackerUnitsToRoomUnitsScale") all.push_back(&c);
        find(c);
      }
    };
    find(root);
    if (!all.empty()) {
      const XmlElement& t = *all.front();
      const double k = parseNumber(t.trimmedText(), file, t.line, t.path, "TrackerUnitsToRoomUnitsScale");
      struct Known {
        double perMetre;
        const char* unit;
      };
      const Known known[] = {{1.0, "m"}, {100.0, "cm"}, {1000.0, "mm"}, {1.0 / 0.0254, "in"}, {1.0 / 0.3048, "ft"}};
      bool matched = false;
      for (const Known& kn : known)
        if (std::abs(k - kn.perMetre) <= 1e-4 * kn.perMetre) {
          raw.unit = standardUnit(kn.unit, "inferred from TrackerUnitsToRoomUnitsScale " + t.trimmedText() +
                                               " (the tracker's metres in room units)", true);
          matched = true;
        }
      if (!matched)
        raw.notes.push_back("TrackerUnitsToRoomUnitsScale " + t.trimmedText() + " is not a known unit per metre; metres assumed");
    }
  }

  std::vector<Scope> walls;
  Scope scope;
  walk(root, scope, walls);
  if (walls.empty())
    throw InputError(file, root.line, root.path,
                     "no element holds TopLeft / TopRight / BottomLeft / BottomRight corners: nothing to render");
  bool sawStereo = false, sawMono = false;
  for (const Scope& ws : walls) {
    const XmlElement& e = *ws.chain.back();
    auto corner = [&](const char* name) -> std::optional<Vec3d> {
      const XmlElement* c = ws.find(name);
      if (!c) return std::nullopt;
      return parseVec3(c->trimmedText(), file, c->line, c->path, name);
    };
    const std::optional<Vec3d> tl = corner("TopLeft"), bl = corner("BottomLeft"), br = corner("BottomRight"),
                               tr = corner("TopRight");
    for (auto [v, n] : {std::pair{&bl, "BottomLeft"}, std::pair{&br, "BottomRight"}, std::pair{&tl, "TopLeft"}})
      if (!*v)
        throw InputError(file, e.line, e.path, "<" + e.name + "> has no " + n + " (in it or its parents); a display needs "
                                               "BottomLeft, BottomRight and TopLeft (TopRight is checked when given)");
    RawWall w;
    w.name = e.name;
    w.line = e.line;
    w.path = e.path;
    w.lowerLeft = *bl;
    w.lowerRight = *br;
    w.upperLeft = *tl;
    w.upperRight = tr;
    const XmlElement* wd = ws.find("Width");
    const XmlElement* ht = ws.find("Height");
    if (wd && ht) {
      w.pixelWidth = parsePositiveInt(wd->trimmedText(), file, wd->line, wd->path, "Width");
      w.pixelHeight = parsePositiveInt(ht->trimmedText(), file, ht->line, ht->path, "Height");
    }
    if (const XmlElement* es = ws.find("EyeSeparation"); es && !raw.ipd) {
      raw.ipd = parseNumber(es->trimmedText(), file, es->line, es->path, "EyeSeparation");
      raw.ipdHow = "<EyeSeparation>";
    }
    if (const XmlElement* sf = ws.find("StereoFormat")) {
      const std::string f = lower(sf->trimmedText());
      (f == "mono" ? sawMono : sawStereo) = true;
    } else {
      sawMono = true;  // MinVR renders mono without a stereo node
    }
    if (const XmlElement* la = ws.find("LookAtMatrix"); la && !raw.headPosition) {
      const std::vector<double> m = parseNumberList(la->trimmedText(), file, la->line, la->path, "LookAtMatrix");
      if (m.size() != 16)
        throw InputError(file, la->line, la->path, "LookAtMatrix has " + std::to_string(m.size()) + " numbers; it needs 16 (row-major 4x4)");
      // Row-major view matrix [R | t]: the head (camera) is at -R^T t.
      const Mat3d r(Vec3d(m[0], m[4], m[8]), Vec3d(m[1], m[5], m[9]), Vec3d(m[2], m[6], m[10]));  // columns
      const Vec3d t(m[3], m[7], m[11]);
      raw.headPosition = -(glm::transpose(r) * t);
      raw.headHow = "the inverse of <LookAtMatrix>";
      raw.headOrientation = glm::normalize(glm::quat_cast(glm::transpose(r)));
    }
    raw.walls.push_back(std::move(w));
  }
  if (sawStereo) raw.stereo = true;
  else if (sawMono) raw.stereo = false;
  return raw;
}

}  // namespace cavern::import
