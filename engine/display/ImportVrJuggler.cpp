// VR Juggler .jconf importer: display_window / surface_viewport corners, user interocular distance.
//
// Format (VR Juggler 2.x/3.x, jccl configuration 3.0): root <configuration> with <elements>,
// holding <display_window name=".."> (<size> twice: pixels; <stereo>; <active>) whose
// <surface_viewports> hold <surface_viewport> (<size> twice: fractions of the window; <view>
// Stereo / Left Eye / Right Eye or 3/1/2; <active>; <tracked>; <user>) with the corners either
// as version 1 <corners><vec3><x/><y/><z/></vec3></corners> four times in the order lower left,
// lower right, upper right, upper left, or as version 2+ <lower_left_corner> (three times: x y z),
// <lower_right_corner>, <upper_right_corner>, <upper_left_corner>. A <user> element carries
// <interocular_distance> (metres, default 0.069). VR Juggler's frame is OpenGL's: right-handed,
// y up; its lengths are metres (VR Juggler 1.x configs used feet; pass --units ft for those).
#include <cmath>

#include "ImportSupport.h"

namespace cavern::import {

namespace {

const XmlElement* elementsOf(const XmlElement& root) {
  if (const XmlElement* e = root.child("elements")) return e;
  return &root;
}

std::string attr(const XmlElement& e, std::string_view name) {
  const XmlAttribute* a = e.attribute(name);
  return a ? a->value : std::string();
}

// The numbers of all children named `name`, in order (jconf writes a vector as repeated elements).
std::vector<double> repeated(const XmlElement& e, std::string_view name, const std::string& file) {
  std::vector<double> out;
  for (const XmlElement* c : e.childrenNamed(name))
    out.push_back(parseNumber(c->trimmedText(), file, c->line, c->path, std::string(name)));
  return out;
}

Vec3d vec3Element(const XmlElement& v, const std::string& file) {
  Vec3d p;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const XmlElement* c = v.child(axes[i]);
    if (!c) throw InputError(file, v.line, v.path, "<vec3> has no <" + std::string(axes[i]) + ">; a corner needs <x>, <y> and <z>");
    p[i] = parseNumber(c->trimmedText(), file, c->line, c->path, "corner " + std::string(axes[i]));
  }
  return p;
}

}  // namespace

RawDisplay readVrJuggler(const std::string& text, const std::string& file, const ImportOptions&) {
  const XmlDocument doc = parseXml(text, file);
  const XmlElement& root = doc.root;
  if (root.localName() != "configuration")
    throw InputError(file, root.line, root.path, "the root element is <" + root.name +
                                                     ">; a VR Juggler .jconf file has <configuration>");
  RawDisplay raw;
  raw.unit = standardUnit("m", "VR Juggler 2 and 3 configurations are in metres", false);
  raw.up = UpAxis::PosY;
  raw.upHow = "VR Juggler's convention, OpenGL's y up";
  const XmlElement& elements = *elementsOf(root);
  for (const XmlElement* inc : root.childrenNamed("include"))
    raw.notes.push_back("<include> " + inc->trimmedText() + " (" + file + ":" + std::to_string(inc->line) +
                        ") not followed: import the included file separately if it holds displays");

  // Users: name -> interocular distance.
  std::string firstUser;
  for (const XmlElement* u : elements.childrenNamed("user")) {
    if (const XmlElement* iod = u->child("interocular_distance")) {
      if (!raw.ipd) {
        raw.ipd = parseNumber(iod->trimmedText(), file, iod->line, iod->path, "interocular_distance");
        raw.ipdHow = "<user name=\"" + attr(*u, "name") + "\"> interocular_distance";
        firstUser = attr(*u, "name");
      } else {
        raw.notes.push_back("more than one <user>: the eye separation of \"" + firstUser + "\" is used");
      }
    }
  }
  if (!raw.ipd && !elements.childrenNamed("user").empty()) {
    raw.ipd = 0.069;
    raw.ipdHow = "VR Juggler's default interocular_distance";
    raw.notes.push_back("<user> has no <interocular_distance>: VR Juggler's default 0.069 m used");
  }

  bool sawStereo = false, sawLeft = false, sawRight = false, anyView = false;
  for (const XmlElement* win : elements.childrenNamed("display_window")) {
    const std::string winName = attr(*win, "name");
    if (const XmlElement* act = win->child("active"); act && parseBool(act->trimmedText()) == false) {
      raw.notes.push_back("display_window \"" + winName + "\" is not active: skipped");
      continue;
    }
    const std::vector<double> winSize = repeated(*win, "size", file);
    const XmlElement* svs = win->child("surface_viewports");
    if (!svs) {
      if (win->child("simulator_viewports"))
        raw.notes.push_back("display_window \"" + winName + "\" holds only simulator viewports: skipped");
      continue;
    }
    int k = 0;
    for (const XmlElement* sv : svs->childrenNamed("surface_viewport")) {
      ++k;
      const std::string svName = attr(*sv, "name");
      if (const XmlElement* act = sv->child("active"); act && parseBool(act->trimmedText()) == false) {
        raw.notes.push_back("surface_viewport \"" + svName + "\" is not active: skipped");
        continue;
      }
      RawWall w;
      w.name = !winName.empty() ? winName : (!svName.empty() ? svName : "surface" + std::to_string(k));
      if (svs->childrenNamed("surface_viewport").size() > 1) w.name += "_" + std::to_string(k);
      w.line = sv->line;
      w.path = sv->path;
      // Corners: version 2+ (repeated scalar elements) or version 1 (<corners><vec3>).
      const char* v2[] = {"lower_left_corner", "lower_right_corner", "upper_right_corner", "upper_left_corner"};
      Vec3d c[4];
      if (sv->child("lower_left_corner")) {
        for (int i = 0; i < 4; ++i) {
          const std::vector<double> v = repeated(*sv, v2[i], file);
          if (v.size() != 3)
            throw InputError(file, sv->line, sv->path,
                             "surface_viewport \"" + svName + "\" has " + std::to_string(v.size()) + " <" + v2[i] +
                                 "> values; it needs three (x, y, z), each in its own <" + v2[i] + "> element");
          c[i] = Vec3d(v[0], v[1], v[2]);
        }
      } else {
        const std::vector<const XmlElement*> cs = sv->childrenNamed("corners");
        if (cs.size() != 4)
          throw InputError(file, sv->line, sv->path,
                           "surface_viewport \"" + svName + "\" has " + std::to_string(cs.size()) +
                               " <corners>; it needs four (lower left, lower right, upper right, upper left), "
                               "or lower_left_corner ... upper_left_corner");
        for (int i = 0; i < 4; ++i) {
          const XmlElement* v = cs[i]->child("vec3");
          if (!v) throw InputError(file, cs[i]->line, cs[i]->path, "<corners> holds no <vec3>");
          c[i] = vec3Element(*v, file);
        }
      }
      w.lowerLeft = c[0];
      w.lowerRight = c[1];
      w.upperRight = c[2];
      w.upperLeft = c[3];
      // Pixels: the window's size times the viewport's fraction of it.
      const std::vector<double> frac = repeated(*sv, "size", file);
      if (winSize.size() == 2 && winSize[0] >= 1 && winSize[1] >= 1) {
        const double fx = frac.size() == 2 ? frac[0] : 1.0, fy = frac.size() == 2 ? frac[1] : 1.0;
        w.pixelWidth = std::max(1, static_cast<int>(std::lround(winSize[0] * fx)));
        w.pixelHeight = std::max(1, static_cast<int>(std::lround(winSize[1] * fy)));
      }
      if (const XmlElement* view = sv->child("view")) {
        anyView = true;
        const std::string v = lower(view->trimmedText());
        if (v == "stereo" || v == "3") sawStereo = true;
        else if (v == "left eye" || v == "1") sawLeft = true;
        else if (v == "right eye" || v == "2") sawRight = true;
        else
          throw InputError(file, view->line, view->path, "<view> '" + view->trimmedText() +
                                                             "' is not Stereo, Left Eye or Right Eye (3, 1, 2)");
      }
      if (const XmlElement* tr = sv->child("tracked"); tr && parseBool(tr->trimmedText()) == true) {
        w.headAttached = true;
        const XmlElement* proxy = sv->child("tracker_proxy");
        raw.notes.push_back("surface_viewport \"" + svName + "\" is tracked (by " +
                            (proxy ? proxy->trimmedText() : std::string("its tracker proxy")) +
                            "): its corners are taken in the head frame (an HMD-style screen)");
      }
      raw.walls.push_back(std::move(w));
    }
  }
  if (raw.walls.empty())
    throw InputError(file, elements.line, elements.path,
                     "no active display_window with a surface_viewport: nothing to render (a simulator-only "
                     "configuration has no walls)");
  // A "Stereo" view renders both eyes; so does a passive pair (one viewport per eye).
  if (anyView) raw.stereo = sawStereo || (sawLeft && sawRight);
  return raw;
}

}  // namespace cavern::import
