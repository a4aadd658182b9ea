// Android Head Tracker HID protocol v1.0: descriptor layout, sensor description, control report, input decoding.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cavern/math/Types.h"
#include "cavern/trackers/hid/HidTrackerDriver.h"
#include "cavern/trackers/hid/ReportDescriptor.h"

namespace cavern::hid {

namespace android_usage {  // HID Sensors page (0x20) usages the protocol uses
constexpr uint16_t PAGE = 0x20;
constexpr uint16_t OTHER_CUSTOM = 0xE1;          // the top-level application collection
constexpr uint32_t SENSOR_DESCRIPTION = extendedUsage(PAGE, 0x0308);
constexpr uint32_t PERSISTENT_UNIQUE_ID = extendedUsage(PAGE, 0x0302);
constexpr uint32_t REPORTING_STATE = extendedUsage(PAGE, 0x0316);
constexpr uint32_t REPORTING_NO_EVENTS = extendedUsage(PAGE, 0x0840);
constexpr uint32_t REPORTING_ALL_EVENTS = extendedUsage(PAGE, 0x0841);
constexpr uint32_t POWER_STATE = extendedUsage(PAGE, 0x0319);
constexpr uint32_t POWER_D4_OFF = extendedUsage(PAGE, 0x0855);
constexpr uint32_t POWER_D0_FULL = extendedUsage(PAGE, 0x0851);
constexpr uint32_t REPORT_INTERVAL = extendedUsage(PAGE, 0x030E);
constexpr uint32_t ROTATION_VECTOR = extendedUsage(PAGE, 0x0544);   // Custom Value 1
constexpr uint32_t ANGULAR_VELOCITY = extendedUsage(PAGE, 0x0545);  // Custom Value 2
constexpr uint32_t DISCONTINUITY = extendedUsage(PAGE, 0x0546);     // Custom Value 3
}  // namespace android_usage

// Where the protocol's fields sit, found in the device's own report descriptor.
struct AndroidHeadTrackerLayout {
  bool usesReportIds = false;
  HidField description;      // Feature: Sensor Description, 8-bit ASCII
  bool hasUniqueId = false;  // the Persistent Unique ID is optional
  HidField uniqueId;         // Feature: 16 bytes
  HidField reportingState;   // Feature, array over {No Events, All Events}
  HidField powerState;       // Feature, array over {D4 Power Off, D0 Full Power}
  HidField reportInterval;   // Feature, variable; physical range in seconds after the unit exponent
  HidField rotationVector;   // Input, 3 values, rad
  HidField angularVelocity;  // Input, 3 values, rad/s
  HidField discontinuity;    // Input, 1 value
};

struct AndroidLayoutResult {
  bool ok = false;
  AndroidHeadTrackerLayout layout;
  std::string error;
};
// Checks the descriptor is a head tracker (Sensors page, Other: Custom) and finds every field.
AndroidLayoutResult findAndroidHeadTrackerLayout(const HidReportDescriptor& descriptor);

// The Sensor Description string: "#AndroidHeadTracker#1.0", or "#AndroidHeadTracker#2.0#x" (x in 1..3).
struct AndroidSensorDescription {
  bool ok = false;
  int major = 0, minor = 0;
  int transport = 0;  // v2.0 only: 1 ACL, 2 ISO, 3 both
  std::string text;
};
AndroidSensorDescription parseAndroidSensorDescription(std::span<const uint8_t> ascii);
// Reads the description out of a feature report (id first when the layout uses report ids).
AndroidSensorDescription readAndroidSensorDescription(const AndroidHeadTrackerLayout& layout,
                                                      std::span<const uint8_t> featureReport);

// The Persistent Unique ID: all zeros for a standalone tracker; 8 zero bytes, "BT" and a 6-byte
// Bluetooth MAC for a tracker tied to an audio device; a UUID when the MSB of octet 8 is set.
struct AndroidUniqueId {
  enum class Kind { Absent, Standalone, Bluetooth, Uuid, Other } kind = Kind::Absent;
  std::array<uint8_t, 16> bytes{};
  std::array<uint8_t, 6> bluetoothAddress{};  // Kind::Bluetooth only, as sent
};
AndroidUniqueId parseAndroidUniqueId(std::span<const uint8_t> sixteenBytes);
// Reads it out of the same feature report as the description (Absent when the layout has none).
AndroidUniqueId readAndroidUniqueId(const AndroidHeadTrackerLayout& layout, std::span<const uint8_t> featureReport);

// The control feature report (id + payload): reporting state, power state, interval in seconds
// (converted through the descriptor's physical range and unit exponent, clamped to it).
std::vector<uint8_t> encodeAndroidControl(const AndroidHeadTrackerLayout& layout, bool reporting, bool fullPower,
                                          double intervalSeconds);

struct AndroidInputSample {
  Vec3d rotationVector{0.0};   // axis * angle from the reference frame to the head frame, rad
  Vec3d angularVelocity{0.0};  // rad/s in the head frame
  uint32_t discontinuity = 0;  // the device's reference-frame counter
};
// Decodes one input report; empty with `why` set when the report is unusable.
std::optional<AndroidInputSample> decodeAndroidInput(const AndroidHeadTrackerLayout& layout,
                                                     std::span<const uint8_t> report, const char** why) noexcept;

// The driver. Head frame: X left ear -> right ear, Y back of head -> nose, Z neck -> top of head;
// trackerFromSensor.orientation rotates head axes into the (arbitrary, slowly drifting) reference
// frame. Measurement::discontinuity counts reference-frame jumps: it changes whenever the device's
// counter changes and on every (re)start, so a filter re-anchors after a reconnect too.
class AndroidHeadTrackerDriver final : public HidTrackerDriver {
public:
  explicit AndroidHeadTrackerDriver(double intervalSeconds = 0.02) : mInterval(intervalSeconds) {}
  std::string name() const override { return "android-head-tracker"; }
  bool start(HidDevice& device, double now, std::string& error) override;
  void onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) override;
  void stop(HidDevice& device) override;
  const AndroidHeadTrackerLayout& layout() const noexcept { return mLayout; }
  const AndroidSensorDescription& description() const noexcept { return mDescription; }
  const AndroidUniqueId& uniqueId() const noexcept { return mUniqueId; }

private:
  double mInterval;  // requested report interval, seconds
  AndroidHeadTrackerLayout mLayout;
  AndroidSensorDescription mDescription;
  AndroidUniqueId mUniqueId;
  bool mStarted = false;
  bool mHaveCounter = false;
  uint32_t mLastCounter = 0;
  uint32_t mEpoch = 0;  // Measurement::discontinuity
};

}  // namespace cavern::hid

namespace cavern::hid {
// The report descriptor of the protocol's reference layout (source.android.com "Head tracker HID
// protocol", Appendix 1, as headset firmware ships it): 170 bytes. Tests, fuzz targets and scripted
// demo devices use it; the driver always parses the device's own descriptor.
std::span<const uint8_t> androidHeadTrackerReferenceDescriptor() noexcept;
}  // namespace cavern::hid
