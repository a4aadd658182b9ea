// Tests the display config's "tracking" section: defaults, every field, lengths in the file's unit,
// and every error naming file, line and field.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/display/DisplayConfig.h"

namespace cavern {
namespace {

// One wall, the file's unit, then `tracking` (its text starts on line 5).
std::string withTracking(const std::string& tracking, const std::string& units = "m") {
  const double s = units == "mm" ? 1000 : 1;
  return R"({"cavern_display": 1, "name": "t", "units": ")" + units + R"(", "up": "+y",
  "walls": [{"name": "front", "resolution": [200, 100], "center": [0, 0, )" + std::to_string(-s) +
         R"(], "width": )" + std::to_string(2 * s) + R"(, "height": )" + std::to_string(s) + R"(}],
  "tracking":
)" + tracking + "}";
}

int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle, text.find("\"tracking\":"));
  EXPECT_NE(at, std::string::npos) << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

TrackingConfig load(const std::string& tracking, const std::string& units = "m") {
  return parseDisplayConfig(withTracking(tracking, units), "site/track.json").tracking;
}

void expectError(const std::string& tracking, const std::string& needle, const std::string& path,
                 std::initializer_list<std::string> words) {
  const std::string text = withTracking(tracking);
  try {
    parseDisplayConfig(text, "site/track.json");
    ADD_FAILURE() << "no error for:\n" << tracking;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "site/track.json");
    EXPECT_EQ(e.line(), lineOf(text, needle)) << e.what();
    EXPECT_EQ(e.path(), path) << e.what();
    for (const std::string& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << w << " in " << e.what();
  }
}

TEST(TrackingConfig, AbsentOrEmptyGivesTheDefaults) {
  const DisplayConfig none = parseDisplayConfig(R"({"cavern_display": 1, "name": "t", "units": "m", "up": "+y",
    "walls": [{"name": "front", "resolution": [2, 1], "center": [0, 0, -1], "width": 2, "height": 1}]})", "a.json");
  EXPECT_FALSE(none.tracking.given);
  const TrackingConfig c = load("{}");
  EXPECT_TRUE(c.given);
  EXPECT_EQ(c.body, 0u);
  EXPECT_EQ(c.unitScale, 1.0);
  EXPECT_EQ(c.axisFrom, (std::array<int, 3>{0, 1, 2}));
  EXPECT_TRUE(c.filterEnabled);
  EXPECT_EQ(c.orientationFilter.minCutoffHz, 1.0);
  EXPECT_EQ(c.orientationFilter.beta, 20.0);
  EXPECT_EQ(c.positionFilter.beta, 200.0);
  EXPECT_EQ(c.model, TrackingConfig::Model::ConstantVelocity);
  EXPECT_EQ(c.staleAfterS, 0.1);
  EXPECT_EQ(c.clock, TrackingConfig::Clock::Auto);
  EXPECT_TRUE(c.calibrationPoints.empty());
}

TEST(TrackingConfig, EveryFieldIsRead) {
  const TrackingConfig c = load(R"({"body": 3, "unit_scale": 0.001, "axes": "z-up",
    "filter": {"enabled": false, "orientation": {"min_cutoff_hz": 2, "beta": 10, "derivative_cutoff_hz": 3},
               "position": {"min_cutoff_hz": 0.5, "beta": 100}},
    "prediction": {"model": "constant_acceleration", "extra_horizon_ms": 12, "max_horizon_ms": 80,
                   "angular_velocity_cutoff_hz": 30, "linear_velocity_cutoff_hz": 15, "acceleration_cutoff_hz": 4,
                   "use_gyro": false, "compensate_filter_lag": false, "max_lag_compensation_ms": 20},
    "stale_after_ms": 250, "jump_distance": 0.3, "head_position_if_absent": [0.1, 1.6, 0.2],
    "clock": "device", "device_clock_wrap_s": 4294.967296,
    "calibration_points": [{"tracker": [0, 0, 0], "room": [1, 0, 0]}, {"tracker": [1, 0, 0], "room": [1, 0, -1]},
                           {"tracker": [0, 1, 0], "room": [1, 1, 0]}]})");
  EXPECT_EQ(c.body, 3u);
  EXPECT_EQ(c.unitScale, 0.001);
  EXPECT_EQ(c.axisFrom, (std::array<int, 3>{0, 2, 1}));
  EXPECT_EQ(c.axisSign, (std::array<int, 3>{1, 1, -1}));
  EXPECT_EQ(c.axesName, "z-up");
  EXPECT_FALSE(c.filterEnabled);
  EXPECT_EQ(c.orientationFilter.minCutoffHz, 2.0);
  EXPECT_EQ(c.orientationFilter.beta, 10.0);
  EXPECT_EQ(c.orientationFilter.derivativeCutoffHz, 3.0);
  EXPECT_EQ(c.positionFilter.minCutoffHz, 0.5);
  EXPECT_EQ(c.positionFilter.beta, 100.0);
  EXPECT_EQ(c.positionFilter.derivativeCutoffHz, 4.0);  // default kept
  EXPECT_EQ(c.model, TrackingConfig::Model::ConstantAcceleration);
  EXPECT_DOUBLE_EQ(c.extraHorizonS, 0.012);
  EXPECT_DOUBLE_EQ(c.maxHorizonS, 0.08);
  EXPECT_EQ(c.angularVelocityCutoffHz, 30.0);
  EXPECT_EQ(c.linearVelocityCutoffHz, 15.0);
  EXPECT_EQ(c.accelerationCutoffHz, 4.0);
  EXPECT_FALSE(c.useGyro);
  EXPECT_FALSE(c.compensateFilterLag);
  EXPECT_DOUBLE_EQ(c.maxLagCompensationS, 0.02);
  EXPECT_DOUBLE_EQ(c.staleAfterS, 0.25);
  EXPECT_EQ(c.jumpDistance, 0.3);
  EXPECT_EQ(c.headPositionIfAbsent, (std::array<double, 3>{0.1, 1.6, 0.2}));
  EXPECT_EQ(c.clock, TrackingConfig::Clock::Device);
  EXPECT_EQ(c.deviceClockWrapS, 4294.967296);
  ASSERT_EQ(c.calibrationPoints.size(), 3u);
  EXPECT_EQ(c.calibrationPoints[1].room, (std::array<double, 3>{1, 0, -1}));
}

TEST(TrackingConfig, SignedAxisListsAndNames) {
  EXPECT_EQ(load(R"({"axes": "left-y-up"})").axisSign, (std::array<int, 3>{1, 1, -1}));
  const TrackingConfig u = load(R"({"axes": "left-z-up"})");
  EXPECT_EQ(u.axisFrom, (std::array<int, 3>{1, 2, 0}));
  EXPECT_EQ(u.axisSign, (std::array<int, 3>{1, 1, -1}));
  const TrackingConfig l = load(R"({"axes": "-y, x, Z"})");
  EXPECT_EQ(l.axisFrom, (std::array<int, 3>{1, 0, 2}));
  EXPECT_EQ(l.axisSign, (std::array<int, 3>{-1, 1, 1}));
}

TEST(TrackingConfig, LengthsAreInTheFilesUnitTimesAndSpeedsAreNot) {
  const TrackingConfig c = load(R"({"jump_distance": 250, "head_position_if_absent": [0, 1650, 300],
    "stale_after_ms": 50, "filter": {"position": {"beta": 150}},
    "calibration_points": [{"tracker": [0, 0, 0], "room": [0, 0, 0]}, {"tracker": [1000, 0, 0], "room": [1000, 0, 0]},
                           {"tracker": [0, 1000, 0], "room": [0, 1000, 0]}]})",
                                "mm");
  EXPECT_EQ(c.jumpDistance, 0.25);
  EXPECT_EQ(c.headPositionIfAbsent, (std::array<double, 3>{0.0, 1.65, 0.3}));
  EXPECT_EQ(c.calibrationPoints[1].tracker[0], 1.0);
  EXPECT_DOUBLE_EQ(c.staleAfterS, 0.05);
  EXPECT_EQ(c.positionFilter.beta, 150.0);  // Hz per m/s, whatever the unit
}

TEST(TrackingConfig, BadValuesNameFileLineAndField) {
  expectError(R"([])", "[]", "/tracking", {"expected an object"});
  expectError(R"({
    "bdy": 1})", "\"bdy\"", "/tracking/bdy", {"unknown field", "did you mean \"body\""});
  expectError(R"({
    "body": -1})", "-1", "/tracking/body", {"whole number"});
  expectError(R"({
    "body": 1.5})", "1.5", "/tracking/body", {"whole number"});
  expectError(R"({
    "unit_scale": 0})", "0}", "/tracking/unit_scale", {"> 0"});
  expectError(R"({
    "axes": "x,x,y"})", "\"x,x,y\"", "/tracking/axes", {"unknown axes", "z-up"});
  expectError(R"({
    "axes": 3})", "3}", "/tracking/axes", {"expected a string"});
  expectError(R"({"filter": {
    "orientation": {"beta": -1}}})", "-1", "/tracking/filter/orientation/beta", {">= 0", "rad/s"});
  expectError(R"({"filter": {
    "position": {"min_cutoff_hz": 0}}})", "0}", "/tracking/filter/position/min_cutoff_hz", {"> 0"});
  expectError(R"({"filter": {
    "enabled": 1}})", "1}", "/tracking/filter/enabled", {"true or false"});
  expectError(R"({"filter": {
    "orientaton": {}}})", "\"orientaton\"", "/tracking/filter/orientaton", {"did you mean \"orientation\""});
  expectError(R"({"prediction": {
    "model": "constant_velocty"}})", "\"constant_velocty\"", "/tracking/prediction/model",
              {"did you mean \"constant_velocity\"", "constant_acceleration"});
  expectError(R"({"prediction": {
    "max_horizon_ms": -5}})", "-5", "/tracking/prediction/max_horizon_ms", {"> 0"});
  expectError(R"({
    "stale_after_ms": "100"})", "\"100\"", "/tracking/stale_after_ms", {"expected a number", "a string"});
  expectError(R"({
    "head_position_if_absent": [0, 1.7]})", "[0, 1.7]", "/tracking/head_position_if_absent", {"[x, y, z]", "in m"});
  expectError(R"({
    "clock": "gps"})", "\"gps\"", "/tracking/clock", {"\"auto\"", "\"host\"", "\"device\""});
  expectError(R"({
    "calibration_points": [{"tracker": [0, 0, 0], "room": [0, 0, 0]}]})", "[{", "/tracking/calibration_points",
              {"at least 3"});
  expectError(R"({"calibration_points": [{"tracker": [0, 0, 0], "room": [0, 0, 0]},
    {"room": [1, 0, 0]}, {"tracker": [0, 1, 0], "room": [0, 1, 0]}]})", "{\"room\"", "/tracking/calibration_points/1/tracker",
              {"missing required field \"tracker\""});
  expectError(R"({
    "calibration_points": [{"tracker": [0, 0, 0], "room": [0, 0, 0]}, {"tracker": [1, 1, 1], "room": [1, 0, 0]},
                           {"tracker": [2, 2, 2], "room": [0, 1, 0]}]})", "[{", "/tracking/calibration_points",
              {"one line"});
}

}  // namespace
}  // namespace cavern
