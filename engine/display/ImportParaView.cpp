// ParaView .pvx importer: <Machine> elements with LowerLeft / LowerRight / UpperRight corners.
//
// Format (ParaView's vtkDisplayConfiguration::LoadPVX): root <pvx>, optionally one or more
// <Process Type="..."> (deprecated; the one of Type "server" is used, else the last), holding
// <EyeSeparation Value=".."/> (default 0.065) and <Machine Name=".." Geometry="WxH+X+Y"
// LowerLeft="x y z" LowerRight="x y z" UpperRight="x y z" StereoType=".." ViewerId=".."/>.
// Older ParaView documentation gives UpperLeft instead of UpperRight; both are read (when both are
// given UpperRight is checked against the rectangle). Axes: VTK's, right-handed, y up by
// convention (nothing in the file says so). No unit: metres assumed (the eye-separation default
// 0.065 is metres), noted.
#include <algorithm>
#include <cstdio>

#include "ImportSupport.h"

namespace cavern::import {

namespace {

// "WxH+X+Y" (ParaView's Geometry): the pixel width and height.
bool parseGeometry(const std::string& g, int& w, int& h) {
  int x = 0, y = 0;
  char c1 = 0, c2 = 0, c3 = 0;
  if (std::sscanf(g.c_str(), "%d%c%d%c%d%c%d", &w, &c1, &h, &c2, &x, &c3, &y) != 7) return false;
  return (c1 == 'x' || c1 == 'X') && (c2 == '+' || c2 == '-') && (c3 == '+' || c3 == '-') && w > 0 && h > 0;
}

const XmlAttribute* corner(const XmlElement& m, std::string_view name) {
  if (const XmlAttribute* a = m.attribute(name)) return a;
  return m.attributeNoCase(name);
}

}  // namespace

RawDisplay readParaView(const std::string& text, const std::string& file, const ImportOptions&) {
  const XmlDocument doc = parseXml(text, file);
  const XmlElement& root = doc.root;
  if (root.localName() != "pvx")
    throw InputError(file, root.line, root.path, "the root element is <" + root.name +
                                                     ">; a ParaView display file has <pvx> (is this a .pvx file?)");
  RawDisplay raw;
  raw.unit = standardUnit("m", "ParaView's convention: its eye-separation default 0.065 is metres", true);
  raw.up = UpAxis::PosY;
  raw.upHow = "VTK's convention, y up; a .pvx file does not say";

  // The Process layer is optional; as ParaView does, take the "server" one, else the last.
  const XmlElement* process = &root;
  for (const XmlElement* p : root.childrenNamed("Process")) {
    process = p;
    const XmlAttribute* type = p->attribute("Type");
    if (type && type->value == "server") break;
  }

  if (const XmlElement* es = process->child("EyeSeparation")) {
    const XmlAttribute& v = requireAttribute(*es, "Value", file, "write <EyeSeparation Value=\"0.065\"/>");
    raw.ipd = parseNumber(v.value, file, v.line, es->path, "EyeSeparation Value");
    raw.ipdHow = "<EyeSeparation Value>";
  } else {
    raw.ipd = 0.065;
    raw.ipdHow = "ParaView's default";
    raw.notes.push_back("no <EyeSeparation>: ParaView's default 0.065 used");
  }
  if (const XmlElement* oa = process->child("UseOffAxisProjection")) {
    const XmlAttribute* v = oa->attribute("Value");
    if (v && parseBool(v->value) == false)
      raw.notes.push_back("<UseOffAxisProjection Value=\"0\"> ignored: cavern always renders the off-axis "
                          "(head-tracked) projection of the corners");
  }

  bool anyStereoType = false;
  int viewers = 0;
  int index = 0;
  for (const XmlElement* m : process->childrenNamed("Machine")) {
    ++index;
    const XmlAttribute* nameAttr = m->attribute("Name") ? m->attribute("Name") : m->attribute("name");
    const std::string name = nameAttr && !nameAttr->value.empty() ? nameAttr->value : "machine" + std::to_string(index);
    const XmlAttribute* ll = corner(*m, "LowerLeft");
    const XmlAttribute* lr = corner(*m, "LowerRight");
    const XmlAttribute* ur = corner(*m, "UpperRight");
    const XmlAttribute* ul = corner(*m, "UpperLeft");
    if (!ll && !lr && !ur && !ul) {
      raw.notes.push_back("<Machine Name=\"" + name + "\"> (" + file + ":" + std::to_string(m->line) +
                          ") has no corners (not an immersive display): skipped");
      continue;
    }
    auto need = [&](const XmlAttribute* a, const char* attr) -> const XmlAttribute& {
      if (!a)
        throw InputError(file, m->line, m->path, "<Machine Name=\"" + name + "\"> has no " + attr +
                                                     " attribute; a CAVE display needs LowerLeft, LowerRight and "
                                                     "UpperRight, each \"x y z\"");
      return *a;
    };
    const XmlAttribute& llA = need(ll, "LowerLeft");
    const XmlAttribute& lrA = need(lr, "LowerRight");
    if (!ur && !ul) need(nullptr, "UpperRight");
    RawWall w;
    w.name = name;
    w.line = m->line;
    w.path = m->path;
    w.lowerLeft = parseVec3(llA.value, file, llA.line, m->path + "@LowerLeft", "LowerLeft");
    w.lowerRight = parseVec3(lrA.value, file, lrA.line, m->path + "@LowerRight", "LowerRight");
    if (ur) {
      const Vec3d urV = parseVec3(ur->value, file, ur->line, m->path + "@UpperRight", "UpperRight");
      if (ul) {
        w.upperLeft = parseVec3(ul->value, file, ul->line, m->path + "@UpperLeft", "UpperLeft");
        w.upperRight = urV;
      } else {
        w.upperLeft = w.lowerLeft + (urV - w.lowerRight);
      }
    } else {
      w.upperLeft = parseVec3(ul->value, file, ul->line, m->path + "@UpperLeft", "UpperLeft");
    }
    if (const XmlAttribute* g = m->attribute("Geometry"); g && !g->value.empty()) {
      int pw = 0, ph = 0;
      if (!parseGeometry(g->value, pw, ph))
        throw InputError(file, g->line, m->path + "@Geometry",
                         "Geometry '" + g->value + "' is not <width>x<height>+<X>+<Y> (e.g. 1024x768+0+0)");
      w.pixelWidth = pw;
      w.pixelHeight = ph;
    }
    // Any stereo type is stereo: "Left" / "Right" machines are the two eyes of a passive pair.
    if (const XmlAttribute* st = m->attribute("StereoType"); st && !st->value.empty()) anyStereoType = true;
    if (const XmlAttribute* vid = m->attribute("ViewerId")) {
      const int v = static_cast<int>(parseNumber(vid->value, file, vid->line, m->path + "@ViewerId", "ViewerId"));
      viewers = std::max(viewers, v + 1);
    }
    raw.walls.push_back(std::move(w));
  }
  if (raw.walls.empty())
    throw InputError(file, process->line, process->path,
                     "no <Machine> with LowerLeft, LowerRight and UpperRight corners: nothing to render");
  if (viewers > 1)
    raw.notes.push_back("the file configures " + std::to_string(viewers) +
                        " independent viewers (ViewerId); cavern renders all walls for one viewer");
  if (anyStereoType) {
    raw.stereo = true;
  } else {
    raw.stereo = true;
    raw.stereoHow = "no StereoType in the file (ParaView turns stereo on with --stereo): stereo on";
  }
  return raw;
}

}  // namespace cavern::import
