// Reads the display config's "outputs" section into its typed struct and binds it to the walls.
#include "cavern/display/OutputConfig.h"

#include <algorithm>
#include <cmath>

#include "ConfigText.h"
#include "SectionReader.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {

namespace {

constexpr int MAX_PIXELS = 16384;

const std::vector<std::string_view> SECTION_FIELDS = {"packing", "fallback", "vsync", "first_eye", "windows"};
const std::vector<std::string_view> WINDOW_FIELDS = {"name", "walls", "fullscreen", "monitor", "position",
                                                     "size", "flip_x", "flip_y", "rotation", "packing",
                                                     "fallback", "first_eye", "swap_eyes", "vsync"};
const std::vector<std::string_view> VIEWPORT_FIELDS = {"wall", "viewport"};
const std::vector<std::string_view> EYE_NAMES = {"left", "right"};

bool isValidName(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// Defaults a window inherits from the section.
struct SectionDefaults {
  StereoPacking packing = StereoPacking::Mono;
  StereoPacking fallback = StereoPacking::SideBySideHalf;
  bool vsync = true;
  Eye firstEye = Eye::Left;
};

class OutputsReader : config::SectionReader {
public:
  explicit OutputsReader(const ConfigSectionContext& where) : SectionReader(where) {}

  OutputsConfig read(const JsonValue& section) {
    expectObject(section, mWhere.path, "the outputs section: {\"windows\": [...]}");
    checkFields(section, mWhere.path, SECTION_FIELDS, "\"outputs\"");
    SectionDefaults d;
    if (const JsonValue* v = section.find("packing")) d.packing = packingValue(*v, at("packing"), false);
    if (const JsonValue* v = section.find("fallback")) d.fallback = packingValue(*v, at("fallback"), true);
    if (const JsonValue* v = section.find("vsync")) d.vsync = boolValue(*v, at("vsync"));
    if (const JsonValue* v = section.find("first_eye")) d.firstEye = eyeValue(*v, at("first_eye"));

    const JsonValue* windows = section.find("windows");
    if (!windows)
      fail(section.line, at("windows"),
           "missing required field \"windows\": give at least one window, e.g. \"windows\": [{\"name\": \"front\", "
           "\"walls\": [\"front\"]}]");
    if (!windows->isArray())
      fail(windows->line, at("windows"), "expected an array of windows [...], found " + typeOf(*windows));
    if (windows->items.empty()) fail(windows->line, at("windows"), "\"windows\" is empty; give at least one window");

    OutputsConfig c;
    c.given = true;
    for (std::size_t i = 0; i < windows->items.size(); ++i) {
      WindowOutput w = readWindow(windows->items[i], jsonPointer(at("windows"), i), d);
      for (const WindowOutput& other : c.windows)
        if (other.name == w.name)
          fail(windows->items[i].line, jsonPointer(jsonPointer(at("windows"), i), "name"),
               "a second window named " + jsonQuote(w.name) + " (the first is at line " +
                   std::to_string(other.line) + "); window names must be unique");
      c.windows.push_back(std::move(w));
    }
    return c;
  }

private:

  bool boolValue(const JsonValue& v, const std::string& path) const {
    if (!v.isBool()) fail(v.line, path, "expected true or false, found " + typeOf(v));
    return v.boolean;
  }

  std::string stringValue(const JsonValue& v, const std::string& path) const {
    if (!v.isString()) fail(v.line, path, "expected a string, found " + typeOf(v));
    return v.text;
  }

  int intValue(const JsonValue& v, const std::string& path, int lo, int hi, const std::string& what) const {
    if (!v.isNumber() || v.number != std::floor(v.number) || v.number < lo || v.number > hi)
      fail(v.line, path,
           "expected a whole number " + std::to_string(lo) + ".." + std::to_string(hi) + " (" + what + "), found " +
               (v.isNumber() ? v.text : typeOf(v)));
    return static_cast<int>(v.number);
  }

  std::vector<int> intArray(const JsonValue& v, const std::string& path, std::size_t n, int lo, int hi,
                            const std::string& what) const {
    if (!v.isArray() || v.items.size() != n)
      fail(v.line, path,
           "expected an array of " + std::to_string(n) + " whole numbers (" + what + "), found " +
               (v.isArray() ? "an array of " + std::to_string(v.items.size()) : typeOf(v)));
    std::vector<int> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(intValue(v.items[i], jsonPointer(path, i), lo, hi, what));
    return out;
  }

  StereoPacking packingValue(const JsonValue& v, const std::string& path, bool isFallback) const {
    const std::string name = stringValue(v, path);
    const std::optional<StereoPacking> p = findPacking(name);
    if (!p) {
      std::string problem = "unknown stereo packing " + jsonQuote(name) + ";";
      if (auto near = config::nearestName(name, packingNames())) problem += " did you mean \"" + *near + "\"?";
      problem += " the packings are " + config::quotedList(packingNames());
      fail(v.line, path, problem);
    }
    if (isFallback && *p == StereoPacking::QuadBuffer)
      fail(v.line, path,
           "quad_buffer cannot be a fallback (it is the packing that needs one); give a packing every driver "
           "shows, e.g. \"side_by_side_half\"");
    return *p;
  }

  Eye eyeValue(const JsonValue& v, const std::string& path) const {
    const std::string name = stringValue(v, path);
    if (name == "left") return Eye::Left;
    if (name == "right") return Eye::Right;
    std::string problem = "unknown eye " + jsonQuote(name) + ";";
    if (auto near = config::nearestName(name, EYE_NAMES)) problem += " did you mean \"" + *near + "\"?";
    fail(v.line, path, problem + " give \"left\" or \"right\"");
  }

  OutputViewport readViewport(const JsonValue& v, const std::string& path) const {
    OutputViewport vp;
    vp.line = v.line;
    if (v.isString()) {
      vp.wall = v.text;
      return vp;
    }
    if (!v.isObject())
      fail(v.line, path,
           "expected a wall name or {\"wall\": \"front\", \"viewport\": [x, y, width, height]}, found " + typeOf(v));
    checkFields(v, path, VIEWPORT_FIELDS, "a window's wall");
    const JsonValue* wall = v.find("wall");
    if (!wall) fail(v.line, jsonPointer(path, "wall"), "missing required field \"wall\": the name of the wall shown here");
    vp.wall = stringValue(*wall, jsonPointer(path, "wall"));
    if (const JsonValue* r = v.find("viewport")) {
      const std::string rp = jsonPointer(path, "viewport");
      const std::vector<int> xywh = intArray(*r, rp, 4, 0, MAX_PIXELS, "x, y, width, height in canvas pixels");
      if (xywh[2] < 1 || xywh[3] < 1)
        fail(r->line, rp, "the viewport's width and height must be at least 1 pixel, found " +
                              std::to_string(xywh[2]) + " x " + std::to_string(xywh[3]));
      vp.x = xywh[0];
      vp.y = xywh[1];
      vp.width = xywh[2];
      vp.height = xywh[3];
      vp.viewportGiven = true;
    }
    return vp;
  }

  WindowOutput readWindow(const JsonValue& v, const std::string& path, const SectionDefaults& d) const {
    expectObject(v, path, "a window: {\"name\": \"front\", \"walls\": [\"front\"]}");
    checkFields(v, path, WINDOW_FIELDS, "a window");
    WindowOutput w;
    w.line = v.line;
    w.path = path;
    w.packing = d.packing;
    w.fallback = d.fallback;
    w.vsync = d.vsync;
    w.firstEye = d.firstEye;

    const JsonValue* name = v.find("name");
    if (!name) fail(v.line, jsonPointer(path, "name"), "missing required field \"name\": the window's name, e.g. \"front\"");
    w.name = stringValue(*name, jsonPointer(path, "name"));
    if (!isValidName(w.name))
      fail(name->line, jsonPointer(path, "name"),
           "the window name " + jsonQuote(w.name) + " must be letters, digits, _ and - (it names image files)");

    const JsonValue* walls = v.find("walls");
    const std::string wp = jsonPointer(path, "walls");
    if (!walls) fail(v.line, wp, "missing required field \"walls\": the walls this window shows, e.g. [\"front\"]");
    if (!walls->isArray()) fail(walls->line, wp, "expected an array of walls [...], found " + typeOf(*walls));
    if (walls->items.empty()) fail(walls->line, wp, "\"walls\" is empty; give at least one wall");
    for (std::size_t i = 0; i < walls->items.size(); ++i)
      w.walls.push_back(readViewport(walls->items[i], jsonPointer(wp, i)));
    const bool anyGiven = std::any_of(w.walls.begin(), w.walls.end(), [](const OutputViewport& p) { return p.viewportGiven; });
    const bool allGiven = std::all_of(w.walls.begin(), w.walls.end(), [](const OutputViewport& p) { return p.viewportGiven; });
    if (anyGiven && !allGiven) {
      std::size_t i = 0;
      while (w.walls[i].viewportGiven) ++i;
      fail(w.walls[i].line, jsonPointer(wp, i),
           "this wall has no viewport while others in the window do; give every wall a \"viewport\" or none "
           "(then they are laid out left to right)");
    }

    if (const JsonValue* f = v.find("fullscreen")) w.fullscreen = boolValue(*f, jsonPointer(path, "fullscreen"));
    if (const JsonValue* m = v.find("monitor")) {
      w.monitor = stringValue(*m, jsonPointer(path, "monitor"));
      if (w.monitor.empty()) fail(m->line, jsonPointer(path, "monitor"), "the monitor name is empty; leave it out for the primary monitor");
      if (!w.fullscreen)
        fail(m->line, jsonPointer(path, "monitor"),
             "\"monitor\" places a fullscreen window; add \"fullscreen\": true, or give a windowed output its "
             "\"position\" on the virtual screen instead");
    }
    if (const JsonValue* p = v.find("position")) {
      if (w.fullscreen)
        fail(p->line, jsonPointer(path, "position"),
             "a fullscreen window covers its monitor; \"position\" is for windowed outputs (name the monitor instead)");
      const std::vector<int> xy = intArray(*p, jsonPointer(path, "position"), 2, -MAX_PIXELS * 4, MAX_PIXELS * 4,
                                           "x, y of the window's top-left on the virtual screen, pixels");
      w.position = std::pair<int, int>{xy[0], xy[1]};
    }
    if (const JsonValue* s = v.find("size")) {
      const std::vector<int> wh = intArray(*s, jsonPointer(path, "size"), 2, 1, MAX_PIXELS, "width, height in pixels");
      w.width = wh[0];
      w.height = wh[1];
      w.sizeGiven = true;
    }
    if (const JsonValue* f = v.find("flip_x")) w.flipX = boolValue(*f, jsonPointer(path, "flip_x"));
    if (const JsonValue* f = v.find("flip_y")) w.flipY = boolValue(*f, jsonPointer(path, "flip_y"));
    if (const JsonValue* r = v.find("rotation")) {
      const std::string rp = jsonPointer(path, "rotation");
      if (!r->isNumber() || !(r->number == 0 || r->number == 90 || r->number == 180 || r->number == 270))
        fail(r->line, rp,
             "rotation must be 0, 90, 180 or 270 (degrees clockwise), found " + (r->isNumber() ? r->text : typeOf(*r)));
      w.rotationDeg = static_cast<int>(r->number);
    }
    if (const JsonValue* p = v.find("packing")) w.packing = packingValue(*p, jsonPointer(path, "packing"), false);
    if (const JsonValue* p = v.find("fallback")) w.fallback = packingValue(*p, jsonPointer(path, "fallback"), true);
    if (const JsonValue* e = v.find("first_eye")) w.firstEye = eyeValue(*e, jsonPointer(path, "first_eye"));
    if (const JsonValue* s = v.find("swap_eyes")) w.swapEyes = boolValue(*s, jsonPointer(path, "swap_eyes"));
    if (const JsonValue* s = v.find("vsync")) w.vsync = boolValue(*s, jsonPointer(path, "vsync"));
    return w;
  }
};

std::string rect(int x, int y, int w, int h) {
  return "[" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(w) + ", " + std::to_string(h) + "]";
}

}  // namespace

const std::vector<std::string_view>& packingNames() {
  static const std::vector<std::string_view> names = {
      "mono", "left", "right", "side_by_side", "side_by_side_half", "top_bottom", "top_bottom_half",
      "row_interleaved", "column_interleaved", "checkerboard", "anaglyph_red_cyan", "anaglyph_dubois",
      "frame_sequential", "quad_buffer"};
  return names;
}

std::string_view packingName(StereoPacking p) noexcept {
  const auto i = static_cast<std::size_t>(p);
  return i < packingNames().size() ? packingNames()[i] : std::string_view("unknown");
}

std::optional<StereoPacking> findPacking(std::string_view name) noexcept {
  const auto& names = packingNames();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<StereoPacking>(i);
  return std::nullopt;
}

std::pair<int, int> packedSize(StereoPacking p, int wallWidth, int wallHeight) noexcept {
  if (p == StereoPacking::SideBySide) return {2 * wallWidth, wallHeight};
  if (p == StereoPacking::TopBottom) return {wallWidth, 2 * wallHeight};
  return {wallWidth, wallHeight};
}

OutputsConfig readOutputsSection(const JsonValue& section, const ConfigSectionContext& where) {
  return OutputsReader(where).read(section);
}

OutputsConfig resolvedOutputs(const DisplayConfig& cfg) {
  OutputsConfig out = cfg.outputs;
  if (out.resolved) return out;
  if (!out.given) {
    int x = 0;
    for (const WallConfig& wall : cfg.walls) {
      WindowOutput w;
      w.name = wall.output.empty() ? wall.name : wall.output;
      OutputViewport vp;
      vp.wall = wall.name;
      w.walls.push_back(vp);
      w.position = std::pair<int, int>{x, 0};
      x += wall.pixelWidth;
      out.windows.push_back(std::move(w));
    }
  }
  std::vector<std::string_view> wallNames;
  for (const WallConfig& wall : cfg.walls) wallNames.push_back(wall.name);

  for (WindowOutput& w : out.windows) {
    int nextX = 0;
    for (std::size_t i = 0; i < w.walls.size(); ++i) {
      OutputViewport& vp = w.walls[i];
      const std::string vpPath = jsonPointer(jsonPointer(w.path, "walls"), i);
      const auto found = std::find(wallNames.begin(), wallNames.end(), vp.wall);
      if (found == wallNames.end()) {
        std::string problem = "unknown wall " + jsonQuote(vp.wall) + ";";
        if (auto near = config::nearestName(vp.wall, wallNames)) problem += " did you mean \"" + *near + "\"?";
        problem += " the walls are " + config::quotedList(wallNames);
        throw InputError(cfg.file, vp.line, vpPath, problem);
      }
      vp.wallIndex = static_cast<int>(found - wallNames.begin());
      if (!vp.viewportGiven) {
        const WallConfig& wall = cfg.walls[vp.wallIndex];
        const auto [pw, ph] = packedSize(w.packing, wall.pixelWidth, wall.pixelHeight);
        vp.x = nextX;
        vp.y = 0;
        vp.width = pw;
        vp.height = ph;
        nextX += pw;
      }
    }
    if (!w.sizeGiven) {
      int cw = 0, ch = 0;
      for (const OutputViewport& vp : w.walls) {
        cw = std::max(cw, vp.x + vp.width);
        ch = std::max(ch, vp.y + vp.height);
      }
      if (cw > MAX_PIXELS || ch > MAX_PIXELS)
        throw InputError(cfg.file, w.line, w.path,
                         "the window's walls need a canvas of " + std::to_string(cw) + " x " + std::to_string(ch) +
                             " pixels, beyond 16384; split them over more windows or give viewports");
      w.width = w.rotationDeg % 180 == 0 ? cw : ch;
      w.height = w.rotationDeg % 180 == 0 ? ch : cw;
    }
    const int cw = w.canvasWidth(), ch = w.canvasHeight();
    for (std::size_t i = 0; i < w.walls.size(); ++i) {
      const OutputViewport& a = w.walls[i];
      const std::string vpPath = jsonPointer(jsonPointer(w.path, "walls"), i);
      if (a.x + a.width > cw || a.y + a.height > ch)
        throw InputError(cfg.file, a.line, vpPath,
                         "the viewport " + rect(a.x, a.y, a.width, a.height) + " of wall " + jsonQuote(a.wall) +
                             " reaches beyond the window's canvas of " + std::to_string(cw) + " x " +
                             std::to_string(ch) + " pixels" +
                             (w.rotationDeg % 180 ? " (its size turned by the rotation)" : "") +
                             "; make the window's \"size\" larger or the viewport smaller");
      for (std::size_t j = 0; j < i; ++j) {
        const OutputViewport& b = w.walls[j];
        const bool overlap = a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
        if (overlap)
          throw InputError(cfg.file, a.line, vpPath,
                           "the viewport " + rect(a.x, a.y, a.width, a.height) + " of wall " + jsonQuote(a.wall) +
                               " overlaps the viewport " + rect(b.x, b.y, b.width, b.height) + " of wall " +
                               jsonQuote(b.wall) + " (line " + std::to_string(b.line) +
                               "); viewports of one window must not overlap");
      }
    }
  }
  out.resolved = true;
  return out;
}

void resolveOutputs(DisplayConfig& cfg) { cfg.outputs = resolvedOutputs(cfg); }

}  // namespace cavern
