// Reads a wall's "lens" section (radial model, coefficients, centre, chromatic scale, eye) into its typed struct.
#include "cavern/display/LensConfig.h"

#include <cmath>
#include <vector>

#include "ConfigText.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern {

namespace {

const std::vector<std::string_view> LENS_FIELDS = {"model", "coefficients", "warp_scale", "center", "chromatic", "eye"};
const std::vector<std::string_view> MODEL_NAMES = {"openhmd_poly"};
constexpr double MAX_LENGTH_M = 1e12;  // as the rest of the display config
constexpr double MIN_CHROMATIC = 0.5;
constexpr double MAX_CHROMATIC = 2.0;

class LensReader {
public:
  explicit LensReader(const ConfigSectionContext& where) : mWhere(where) {
    const auto unit = config::findLengthUnit(where.units);
    mUnit = unit ? *unit : config::LengthUnit{"m"};
  }

  LensConfig read(const JsonValue& v) {
    if (!v.isObject())
      fail(v.line, mWhere.path, "expected an object {\"model\": \"openhmd_poly\", \"coefficients\": [a, b, c, d], "
                                "\"warp_scale\": ..., \"center\": [x, y], \"eye\": \"left\"}, found " +
                                    std::string(jsonTypeName(v.type)));
    for (const JsonMember& m : v.members) {
      bool known = false;
      for (std::string_view f : LENS_FIELDS) known = known || m.key == f;
      if (known) continue;
      std::string problem = "unknown field " + jsonQuote(m.key) + ";";
      if (auto near = config::nearestName(m.key, LENS_FIELDS)) problem += " did you mean \"" + *near + "\"?";
      fail(m.line, field(m.key), problem + " the fields of \"lens\" are " + config::quotedList(LENS_FIELDS));
    }
    LensConfig c;
    c.given = true;
    c.line = v.line;
    c.path = mWhere.path;

    const JsonValue& model = required(v, "model", "the radial model, \"model\": \"openhmd_poly\"");
    if (!model.isString()) fail(model.line, field("model"), "expected a string (the model's name), found " + typeOf(model));
    if (model.text != "openhmd_poly") {
      std::string problem = "unknown lens model " + jsonQuote(model.text) + ";";
      if (auto near = config::nearestName(model.text, MODEL_NAMES)) problem += " did you mean \"" + *near + "\"?";
      fail(model.line, field("model"), problem + " the models are " + config::quotedList(MODEL_NAMES));
    }
    c.model = LensModel::OpenHmdPoly;

    const JsonValue& k = required(v, "coefficients", "four numbers [a, b, c, d] of f(r) = r (a r^3 + b r^2 + c r + d)");
    numbers(k, field("coefficients"), 4, "a, b, c, d of f(r) = r (a r^3 + b r^2 + c r + d)");
    for (int i = 0; i < 4; ++i) c.coefficients[i] = k.items[i].number;
    if (!(c.coefficients[3] > 0))
      fail(k.items[3].line, jsonPointer(field("coefficients"), 3),
           "d = " + k.items[3].text + " must be > 0: it is the model's slope at the lens centre, and with d <= 0 "
           "the lookup has no range where it can be inverted; OpenHMD's headsets have d between 0.5 and 1 (DK2: 0.795)");

    const JsonValue& ws = required(v, "warp_scale", "the normalisation radius (a length), e.g. 0.03175 m for the DK2");
    c.warpScale = length(ws, field("warp_scale"));
    if (!(c.warpScale > 0))
      fail(ws.line, field("warp_scale"), "warp_scale must be a positive length (in " + std::string(mUnit.name) +
                                             "), found " + ws.text + "; it is the panel distance from the lens centre at r = 1");

    const JsonValue& ce = required(v, "center", "the lens centre [x, y] on the panel from its lower-left corner");
    numbers(ce, field("center"), 2, "x along the wall's right edge, y along its up edge, from the lower-left corner, in " +
                                        std::string(mUnit.name));
    c.centre = Vec2d(length(ce.items[0], jsonPointer(field("center"), 0)), length(ce.items[1], jsonPointer(field("center"), 1)));

    if (const JsonValue* ch = v.find("chromatic")) {
      numbers(*ch, field("chromatic"), 3, "the red, green and blue scale of the lookup radius");
      for (int i = 0; i < 3; ++i) {
        const JsonValue& e = ch->items[i];
        if (!(e.number >= MIN_CHROMATIC && e.number <= MAX_CHROMATIC))
          fail(e.line, jsonPointer(field("chromatic"), i),
               "the " + std::string(i == 0 ? "red" : i == 1 ? "green" : "blue") + " scale " + e.text +
                   " is outside [0.5, 2]; chromatic scales are close to 1 (DK2: [0.985, 1.000, 1.015])");
        c.chromatic[i] = e.number;
      }
    }

    const JsonValue& eye = required(v, "eye", "the eye that looks through the lens, \"left\" or \"right\"");
    if (!eye.isString() || (eye.text != "left" && eye.text != "right"))
      fail(eye.line, field("eye"), "eye must be \"left\" or \"right\" (the eye that looks through this lens), found " +
                                       (eye.isString() ? jsonQuote(eye.text) : typeOf(eye)));
    c.eye = eye.text == "left" ? Eye::Left : Eye::Right;
    return c;
  }

private:
  [[noreturn]] void fail(int line, const std::string& path, const std::string& problem) const {
    throw InputError(mWhere.file, line, path, problem);
  }
  std::string field(std::string_view key) const { return jsonPointer(mWhere.path, key); }
  static std::string typeOf(const JsonValue& v) { return std::string(jsonTypeName(v.type)); }

  const JsonValue& required(const JsonValue& obj, std::string_view key, const std::string& what) const {
    const JsonValue* v = obj.find(key);
    if (!v) fail(obj.line, field(key), "missing required field \"" + std::string(key) + "\": " + what);
    return *v;
  }

  void numbers(const JsonValue& v, const std::string& path, std::size_t n, const std::string& what) const {
    const std::string expected = "expected an array of " + std::to_string(n) + " numbers (" + what + ")";
    if (!v.isArray()) fail(v.line, path, expected + ", found " + typeOf(v));
    if (v.items.size() != n) fail(v.line, path, expected + ", found an array of " + std::to_string(v.items.size()));
    for (std::size_t i = 0; i < n; ++i)
      if (!v.items[i].isNumber())
        fail(v.items[i].line, jsonPointer(path, i), expected + "; element " + std::to_string(i) + " is " + typeOf(v.items[i]));
  }

  double length(const JsonValue& v, const std::string& path) const {
    if (!v.isNumber()) fail(v.line, path, "expected a number (a length in " + std::string(mUnit.name) + "), found " + typeOf(v));
    const double m = mUnit.toMetres(v.number);
    if (!std::isfinite(m) || std::abs(m) > MAX_LENGTH_M)
      fail(v.line, path, "the length " + v.text + " " + std::string(mUnit.name) + " is beyond 1e12 m; give lengths within +-1e12 m");
    return m;
  }

  const ConfigSectionContext& mWhere;
  config::LengthUnit mUnit{"m"};
};

}  // namespace

std::string_view lensModelName(LensModel m) noexcept {
  switch (m) {
    case LensModel::OpenHmdPoly: return "openhmd_poly";
  }
  return "openhmd_poly";
}

LensConfig readLensSection(const JsonValue& section, const ConfigSectionContext& where) {
  return LensReader(where).read(section);
}

}  // namespace cavern
