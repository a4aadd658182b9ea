// 3Dconnexion SpaceMouse / SpaceNavigator: separate and combined axis reports, buttons, as a 6-DoF input.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "cavern/trackers/hid/HidTrackerDriver.h"

namespace cavern::hid {

constexpr uint16_t SPACEMOUSE_VID_LOGITECH = 0x046d;  // older models, sold under Logitech
constexpr uint16_t SPACEMOUSE_VID_3DCONNEXION = 0x256f;

// The device's last state, as raw counts (nominally about +-350).
struct SpaceMouseState {
  std::array<int16_t, 3> translation{};  // x, y, z in the device's HID axes
  std::array<int16_t, 3> rotation{};     // rx, ry, rz
  uint32_t buttons = 0;                  // bit i = button i
};

// Report 1 with 7 bytes: translation (3 x int16 LE); report 1 with 13 bytes or more: translation
// then rotation (the combined format of the wireless models and the receiver); report 2: rotation;
// report 3: button bitmask (LE, up to 4 bytes). Others (0x17 battery, LEDs) are ignored. The format
// is told by length, not by product id, since sources disagree on which model sends which.
class SpaceMouseDecoder {
public:
  enum class Result { Updated, Ignored, Rejected };
  Result feed(std::span<const uint8_t> report, const char** why) noexcept;
  const SpaceMouseState& state() const noexcept { return mState; }

private:
  SpaceMouseState mState;
};

// The driver: every axis or button report yields a measurement with axisCount 6, axes = (tx, ty,
// tz, rx, ry, rz) / fullScale clamped to [-1, 1], and the buttons; no pose (hasPosition and
// hasOrientation false). SixDofNavigation turns them into scene motion.
class SpaceMouseDriver final : public HidTrackerDriver {
public:
  explicit SpaceMouseDriver(double fullScale = 350.0) : mFullScale(fullScale > 0 ? fullScale : 350.0) {}
  std::string name() const override { return "spacemouse"; }
  bool start(HidDevice&, double, std::string&) override { return true; }
  void onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) override;
  const SpaceMouseState& state() const noexcept { return mDecoder.state(); }

private:
  double mFullScale;
  SpaceMouseDecoder mDecoder;
};

}  // namespace cavern::hid
