// Reads the display config's "tracking" section (filter, prediction, staleness, tracker axes and calibration points).
#include "cavern/display/TrackingConfig.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>

#include "ConfigText.h"
#include "SectionReader.h"
#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern {
namespace {

const std::vector<std::string_view> SECTION_FIELDS = {
    "body", "unit_scale", "axes", "calibration_points", "filter", "prediction", "stale_after_ms", "jump_distance",
    "head_position_if_absent", "clock", "device_clock_wrap_s"};
const std::vector<std::string_view> FILTER_FIELDS = {"enabled", "orientation", "position"};
const std::vector<std::string_view> ONE_EURO_FIELDS = {"min_cutoff_hz", "beta", "derivative_cutoff_hz"};
const std::vector<std::string_view> PREDICTION_FIELDS = {
    "model", "extra_horizon_ms", "max_horizon_ms", "angular_velocity_cutoff_hz", "linear_velocity_cutoff_hz",
    "acceleration_cutoff_hz", "use_gyro", "compensate_filter_lag", "max_lag_compensation_ms"};
const std::vector<std::string_view> POINT_FIELDS = {"tracker", "room"};
const std::vector<std::string_view> MODEL_NAMES = {"none", "constant_velocity", "constant_acceleration"};
const std::vector<std::string_view> CLOCK_NAMES = {"auto", "host", "device"};
const std::vector<std::string_view> AXES_NAMES = {"identity", "y-up", "z-up", "left-y-up", "left-z-up"};

constexpr double MAX_LENGTH_M = 1e12;  // as the rest of the display config

struct Axes {
  std::array<int, 3> from, sign;
};

// "identity" | "z-up" | "left-y-up" | "left-z-up" | "x,z,-y": signed permutations only.
std::optional<Axes> parseAxes(std::string_view spec) {
  std::string s;
  for (char c : spec)
    if (c != ' ' && c != '\t') s += char(std::tolower(static_cast<unsigned char>(c)));
  if (s == "identity" || s == "y-up") return Axes{{0, 1, 2}, {1, 1, 1}};
  if (s == "z-up") return Axes{{0, 2, 1}, {1, 1, -1}};
  if (s == "left-y-up") return Axes{{0, 1, 2}, {1, 1, -1}};
  if (s == "left-z-up") return Axes{{1, 2, 0}, {1, 1, -1}};
  Axes a{};
  std::size_t pos = 0;
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    int sg = 1;
    if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) sg = s[pos++] == '-' ? -1 : 1;
    if (pos >= s.size() || s[pos] < 'x' || s[pos] > 'z') return std::nullopt;
    const int axis = s[pos++] - 'x';
    if (seen[axis]) return std::nullopt;
    seen[axis] = true;
    a.from[i] = axis;
    a.sign[i] = sg;
    if (i < 2 && (pos >= s.size() || s[pos++] != ',')) return std::nullopt;
  }
  if (pos != s.size()) return std::nullopt;
  return a;
}

class TrackingReader : config::SectionReader {
public:
  explicit TrackingReader(const ConfigSectionContext& where) : SectionReader(where) {
    const auto unit = config::findLengthUnit(where.units);
    mUnit = unit ? *unit : *config::findLengthUnit("m");
  }

  TrackingConfig read(const JsonValue& section) {
    expectObject(section, mWhere.path, "the tracking section, e.g. {\"prediction\": {\"model\": \"constant_velocity\"}}");
    checkFields(section, mWhere.path, SECTION_FIELDS, "\"tracking\"");
    TrackingConfig c;
    c.given = true;
    if (const JsonValue* v = section.find("body"))
      c.body = uint32_t(wholeNumber(*v, at("body"), 0, 4294967295.0, "the body / sensor id to follow"));
    if (const JsonValue* v = section.find("unit_scale"))
      c.unitScale = number(*v, at("unit_scale"), Range::Positive, "the factor applied to tracker positions, e.g. 0.001");
    if (const JsonValue* v = section.find("axes")) readAxes(*v, c);
    if (const JsonValue* v = section.find("calibration_points")) readPoints(*v, c);
    if (const JsonValue* v = section.find("filter")) readFilter(*v, c);
    if (const JsonValue* v = section.find("prediction")) readPrediction(*v, c);
    if (const JsonValue* v = section.find("stale_after_ms"))
      c.staleAfterS = 1e-3 * number(*v, at("stale_after_ms"), Range::Positive, "milliseconds, e.g. 100");
    if (const JsonValue* v = section.find("jump_distance"))
      c.jumpDistance = length(*v, at("jump_distance"), true, "the position step that re-anchors the filter");
    if (const JsonValue* v = section.find("head_position_if_absent"))
      c.headPositionIfAbsent = point(*v, at("head_position_if_absent"), "the head's room position for orientation-only trackers");
    if (const JsonValue* v = section.find("clock"))
      c.clock = TrackingConfig::Clock(choice(*v, at("clock"), CLOCK_NAMES, "measurement clocks"));
    if (const JsonValue* v = section.find("device_clock_wrap_s"))
      c.deviceClockWrapS = number(*v, at("device_clock_wrap_s"), Range::NonNegative,
                                  "seconds, 0 for a clock that never wraps, 4294.967296 for a 32-bit microsecond counter");
    return c;
  }

private:
  enum class Range { Any, Positive, NonNegative };
  config::LengthUnit mUnit;

  double number(const JsonValue& v, const std::string& path, Range r, const std::string& what) const {
    if (!v.isNumber()) fail(v.line, path, "expected a number (" + what + "), found " + typeOf(v));
    const double x = v.number;
    if (r == Range::Positive && !(x > 0))
      fail(v.line, path, "expected a number > 0 (" + what + "), found " + v.text);
    if (r == Range::NonNegative && !(x >= 0))
      fail(v.line, path, "expected a number >= 0 (" + what + "), found " + v.text);
    if (!std::isfinite(x) || std::fabs(x) > 1e12) fail(v.line, path, "the number " + v.text + " is too large (" + what + ")");
    return x;
  }

  double wholeNumber(const JsonValue& v, const std::string& path, double lo, double hi, const std::string& what) const {
    if (!v.isNumber() || v.number != std::floor(v.number) || v.number < lo || v.number > hi)
      fail(v.line, path,
           "expected a whole number " + config::num(lo, 12) + ".." + config::num(hi, 12) + " (" + what + "), found " +
               (v.isNumber() ? v.text : typeOf(v)));
    return v.number;
  }

  bool boolean(const JsonValue& v, const std::string& path) const {
    if (!v.isBool()) fail(v.line, path, "expected true or false, found " + typeOf(v));
    return v.boolean;
  }

  double length(const JsonValue& v, const std::string& path, bool positive, const std::string& what) const {
    const std::string unitWhat = what + ", in " + std::string(mUnit.name);
    const double x = number(v, path, positive ? Range::Positive : Range::Any, unitWhat);
    const double m = mUnit.toMetres(x);
    if (!(std::fabs(m) <= MAX_LENGTH_M)) fail(v.line, path, "the length " + v.text + " is too large (" + unitWhat + ")");
    return m;
  }

  std::array<double, 3> point(const JsonValue& v, const std::string& path, const std::string& what) const {
    if (!v.isArray() || v.items.size() != 3)
      fail(v.line, path,
           "expected [x, y, z] in " + std::string(mUnit.name) + " (" + what + "), found " +
               (v.isArray() ? "an array of " + std::to_string(v.items.size()) : typeOf(v)));
    std::array<double, 3> p{};
    for (std::size_t i = 0; i < 3; ++i) p[i] = length(v.items[i], jsonPointer(path, i), false, what);
    return p;
  }

  int choice(const JsonValue& v, const std::string& path, const std::vector<std::string_view>& names,
             const std::string& what) const {
    if (!v.isString()) fail(v.line, path, "expected a string, one of " + config::quotedList(names) + ", found " + typeOf(v));
    for (std::size_t i = 0; i < names.size(); ++i)
      if (v.text == names[i]) return int(i);
    std::string problem = "unknown value " + jsonQuote(v.text) + ";";
    if (auto near = config::nearestName(v.text, names)) problem += " did you mean \"" + *near + "\"?";
    problem += " the " + what + " are " + config::quotedList(names);
    fail(v.line, path, problem);
  }

  void readAxes(const JsonValue& v, TrackingConfig& c) const {
    if (!v.isString())
      fail(v.line, at("axes"), "expected a string such as \"z-up\" or \"x,z,-y\", found " + typeOf(v));
    const std::optional<Axes> a = parseAxes(v.text);
    if (!a)
      fail(v.line, at("axes"),
           "unknown axes " + jsonQuote(v.text) + "; expected one of " + config::quotedList(AXES_NAMES) +
               " or three distinct signed axis names such as \"x,z,-y\" (target x, y, z from these source axes)");
    c.axisFrom = a->from;
    c.axisSign = a->sign;
    c.axesName = v.text;
  }

  void readPoints(const JsonValue& v, TrackingConfig& c) const {
    const std::string path = at("calibration_points");
    if (!v.isArray())
      fail(v.line, path, "expected an array of point pairs [{\"tracker\": [x,y,z], \"room\": [x,y,z]}, ...], found " + typeOf(v));
    if (v.items.size() < 3)
      fail(v.line, path,
           "needs at least 3 point pairs to fix the tracker-to-room transform, found " + std::to_string(v.items.size()));
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const JsonValue& p = v.items[i];
      const std::string pp = jsonPointer(path, i);
      expectObject(p, pp, "a point pair {\"tracker\": [x,y,z], \"room\": [x,y,z]}");
      checkFields(p, pp, POINT_FIELDS, "a calibration point pair");
      const JsonValue* t = p.find("tracker");
      const JsonValue* r = p.find("room");
      if (!t || !r)
        fail(p.line, jsonPointer(pp, t ? "room" : "tracker"),
             std::string("missing required field \"") + (t ? "room" : "tracker") + "\" of the point pair");
      c.calibrationPoints.push_back({point(*t, jsonPointer(pp, "tracker"), "the point as the tracker measured it"),
                                     point(*r, jsonPointer(pp, "room"), "the point's known room position")});
    }
    c.calibrationPointsLine = v.line;
    // Three or more points that all lie on one line leave a rotation free: say so here, where the
    // line is known (the solver in trackers/calibration reports the same).
    const auto& pts = c.calibrationPoints;
    const auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    };
    double best = 0, longest = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const auto d = sub(pts[i].tracker, pts[0].tracker);
      longest = std::max(longest, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
      for (std::size_t j = i + 1; j < pts.size(); ++j) {
        const auto e = sub(pts[j].tracker, pts[0].tracker);
        const double cx = d[1] * e[2] - d[2] * e[1], cy = d[2] * e[0] - d[0] * e[2], cz = d[0] * e[1] - d[1] * e[0];
        best = std::max(best, std::sqrt(cx * cx + cy * cy + cz * cz));
      }
    }
    if (!(longest > 0) || !(best > 1e-6 * longest * longest))
      fail(v.line, path,
           "the tracker points lie on one line (or coincide): a rotation about that line is undetermined; give three "
           "or more points that span a plane");
  }

  TrackingConfig::OneEuro readOneEuro(const JsonValue& v, const std::string& path, TrackingConfig::OneEuro d,
                                      const std::string& betaUnit) const {
    expectObject(v, path, "One Euro parameters {\"min_cutoff_hz\": 1, \"beta\": 20, \"derivative_cutoff_hz\": 4}");
    checkFields(v, path, ONE_EURO_FIELDS, "a One Euro filter");
    if (const JsonValue* x = v.find("min_cutoff_hz"))
      d.minCutoffHz = number(*x, jsonPointer(path, "min_cutoff_hz"), Range::Positive, "Hz, the cutoff at rest");
    if (const JsonValue* x = v.find("beta"))
      d.beta = number(*x, jsonPointer(path, "beta"), Range::NonNegative, "Hz per " + betaUnit + ", the speed coefficient");
    if (const JsonValue* x = v.find("derivative_cutoff_hz"))
      d.derivativeCutoffHz = number(*x, jsonPointer(path, "derivative_cutoff_hz"), Range::Positive, "Hz");
    return d;
  }

  void readFilter(const JsonValue& v, TrackingConfig& c) const {
    const std::string path = at("filter");
    expectObject(v, path, "the filter, e.g. {\"enabled\": true}");
    checkFields(v, path, FILTER_FIELDS, "\"filter\"");
    if (const JsonValue* x = v.find("enabled")) c.filterEnabled = boolean(*x, jsonPointer(path, "enabled"));
    if (const JsonValue* x = v.find("orientation"))
      c.orientationFilter = readOneEuro(*x, jsonPointer(path, "orientation"), c.orientationFilter, "rad/s");
    if (const JsonValue* x = v.find("position"))
      c.positionFilter = readOneEuro(*x, jsonPointer(path, "position"), c.positionFilter, "m/s");
  }

  void readPrediction(const JsonValue& v, TrackingConfig& c) const {
    const std::string path = at("prediction");
    expectObject(v, path, "the prediction, e.g. {\"model\": \"constant_velocity\"}");
    checkFields(v, path, PREDICTION_FIELDS, "\"prediction\"");
    auto p = [&](std::string_view k) { return jsonPointer(path, k); };
    if (const JsonValue* x = v.find("model")) c.model = TrackingConfig::Model(choice(*x, p("model"), MODEL_NAMES, "prediction models"));
    if (const JsonValue* x = v.find("extra_horizon_ms"))
      c.extraHorizonS = 1e-3 * number(*x, p("extra_horizon_ms"), Range::NonNegative, "milliseconds");
    if (const JsonValue* x = v.find("max_horizon_ms"))
      c.maxHorizonS = 1e-3 * number(*x, p("max_horizon_ms"), Range::Positive, "milliseconds");
    if (const JsonValue* x = v.find("angular_velocity_cutoff_hz"))
      c.angularVelocityCutoffHz = number(*x, p("angular_velocity_cutoff_hz"), Range::Positive, "Hz");
    if (const JsonValue* x = v.find("linear_velocity_cutoff_hz"))
      c.linearVelocityCutoffHz = number(*x, p("linear_velocity_cutoff_hz"), Range::Positive, "Hz");
    if (const JsonValue* x = v.find("acceleration_cutoff_hz"))
      c.accelerationCutoffHz = number(*x, p("acceleration_cutoff_hz"), Range::Positive, "Hz");
    if (const JsonValue* x = v.find("use_gyro")) c.useGyro = boolean(*x, p("use_gyro"));
    if (const JsonValue* x = v.find("compensate_filter_lag")) c.compensateFilterLag = boolean(*x, p("compensate_filter_lag"));
    if (const JsonValue* x = v.find("max_lag_compensation_ms"))
      c.maxLagCompensationS = 1e-3 * number(*x, p("max_lag_compensation_ms"), Range::NonNegative, "milliseconds");
  }
};

}  // namespace

TrackingConfig readTrackingSection(const JsonValue& section, const ConfigSectionContext& where) {
  return TrackingReader(where).read(section);
}

}  // namespace cavern
