// Android Head Tracker HID protocol v1.0: the layout from the report descriptor, enabling reports, decoding them.
#include "cavern/trackers/hid/AndroidHeadTracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cavern/math/Quaternion.h"

namespace cavern::hid {
namespace au = android_usage;

namespace {

bool takeField(const HidReportDescriptor& d, ReportKind kind, uint32_t usage, HidField& out, uint32_t minCount,
               uint32_t maxBits, std::string& error, const char* what) {
  const HidField* f = d.find(kind, usage);
  if (!f) {
    error = std::string("not an Android head tracker: no ") + what + " field in the report descriptor";
    return false;
  }
  if (f->count < minCount || f->bitSize > maxBits) {
    error = std::string("Android head tracker: ") + what + " field has an unexpected size";
    return false;
  }
  out = *f;
  return true;
}

// Index of `usage` in an array field's usage list, as a logical value; -1 when absent.
int64_t arrayValue(const HidField& f, uint32_t usage) {
  if (f.usageMinimum || f.usageMaximum) {
    if (usage < f.usageMinimum || usage > f.usageMaximum) return -1;
    return f.logicalMin + int64_t(usage - f.usageMinimum);
  }
  for (std::size_t i = 0; i < f.usages.size(); ++i)
    if (f.usages[i] == usage) return f.logicalMin + int64_t(i);
  return -1;
}

}  // namespace

AndroidLayoutResult findAndroidHeadTrackerLayout(const HidReportDescriptor& d) {
  AndroidLayoutResult r;
  if (d.applicationUsage() != extendedUsage(au::PAGE, au::OTHER_CUSTOM)) {
    r.error = "not an Android head tracker: the application collection is not Sensors / Other: Custom";
    return r;
  }
  auto& L = r.layout;
  L.usesReportIds = d.usesReportIds;
  if (!takeField(d, ReportKind::Feature, au::SENSOR_DESCRIPTION, L.description, 23, 8, r.error, "sensor description") ||
      !takeField(d, ReportKind::Feature, au::REPORTING_STATE, L.reportingState, 1, 8, r.error, "reporting state") ||
      !takeField(d, ReportKind::Feature, au::POWER_STATE, L.powerState, 1, 8, r.error, "power state") ||
      !takeField(d, ReportKind::Feature, au::REPORT_INTERVAL, L.reportInterval, 1, 32, r.error, "report interval") ||
      !takeField(d, ReportKind::Input, au::ROTATION_VECTOR, L.rotationVector, 3, 32, r.error, "rotation vector") ||
      !takeField(d, ReportKind::Input, au::ANGULAR_VELOCITY, L.angularVelocity, 3, 32, r.error, "angular velocity") ||
      !takeField(d, ReportKind::Input, au::DISCONTINUITY, L.discontinuity, 1, 32, r.error, "discontinuity counter"))
    return r;
  if (const HidField* id = d.find(ReportKind::Feature, au::PERSISTENT_UNIQUE_ID);
      id && id->bitSize == 8 && id->count == 16) {
    L.hasUniqueId = true;
    L.uniqueId = *id;
  }
  if (L.description.bitSize != 8) {
    r.error = "Android head tracker: the sensor description is not 8-bit characters";
    return r;
  }
  if (L.reportingState.reportId != L.powerState.reportId || L.powerState.reportId != L.reportInterval.reportId) {
    r.error = "Android head tracker: reporting state, power state and interval are not in one feature report";
    return r;
  }
  if (L.rotationVector.reportId != L.angularVelocity.reportId || L.angularVelocity.reportId != L.discontinuity.reportId) {
    r.error = "Android head tracker: rotation, angular velocity and counter are not in one input report";
    return r;
  }
  if (arrayValue(L.reportingState, au::REPORTING_ALL_EVENTS) < 0 || arrayValue(L.powerState, au::POWER_D0_FULL) < 0) {
    r.error = "Android head tracker: reporting or power state lacks the All Events / Full Power selector";
    return r;
  }
  if (!(L.reportInterval.logicalMax > L.reportInterval.logicalMin)) {
    r.error = "Android head tracker: the report interval has an empty logical range";
    return r;
  }
  r.ok = true;
  return r;
}

AndroidSensorDescription parseAndroidSensorDescription(std::span<const uint8_t> ascii) {
  AndroidSensorDescription d;
  for (uint8_t c : ascii) {
    if (c == 0) break;  // the spec has no terminator; tolerate padding
    d.text.push_back(c >= 0x20 && c < 0x7f ? char(c) : '?');
  }
  const std::string v1 = "#AndroidHeadTracker#1.0";
  const std::string v2 = "#AndroidHeadTracker#2.0#";
  if (d.text == v1) {
    d.ok = true;
    d.major = 1;
  } else if (d.text.size() == v2.size() + 1 && d.text.compare(0, v2.size(), v2) == 0 && d.text.back() >= '1' &&
             d.text.back() <= '3') {
    d.ok = true;
    d.major = 2;
    d.transport = d.text.back() - '0';
  }
  return d;
}

AndroidSensorDescription readAndroidSensorDescription(const AndroidHeadTrackerLayout& L,
                                                      std::span<const uint8_t> featureReport) {
  if (L.usesReportIds && (featureReport.empty() || featureReport[0] != L.description.reportId)) return {};
  std::vector<uint8_t> chars;
  for (uint32_t i = 0; i < L.description.count; ++i) {
    const auto v = readField(featureReport, L.description, i, L.usesReportIds);
    if (!v) return {};
    chars.push_back(uint8_t(*v));
  }
  return parseAndroidSensorDescription(chars);
}

AndroidUniqueId parseAndroidUniqueId(std::span<const uint8_t> b) {
  AndroidUniqueId u;
  if (b.size() != 16) return u;
  std::copy(b.begin(), b.end(), u.bytes.begin());
  const bool firstEightZero = std::all_of(b.begin(), b.begin() + 8, [](uint8_t c) { return c == 0; });
  if (std::all_of(b.begin(), b.end(), [](uint8_t c) { return c == 0; })) {
    u.kind = AndroidUniqueId::Kind::Standalone;
  } else if (firstEightZero && b[8] == 'B' && b[9] == 'T') {
    u.kind = AndroidUniqueId::Kind::Bluetooth;
    std::copy(b.begin() + 10, b.end(), u.bluetoothAddress.begin());
  } else if (b[8] & 0x80) {
    u.kind = AndroidUniqueId::Kind::Uuid;
  } else {
    u.kind = AndroidUniqueId::Kind::Other;
  }
  return u;
}

AndroidUniqueId readAndroidUniqueId(const AndroidHeadTrackerLayout& L, std::span<const uint8_t> featureReport) {
  if (!L.hasUniqueId) return {};
  if (L.usesReportIds && (featureReport.empty() || featureReport[0] != L.uniqueId.reportId)) return {};
  std::array<uint8_t, 16> b{};
  for (uint32_t i = 0; i < 16; ++i) {
    const auto v = readField(featureReport, L.uniqueId, i, L.usesReportIds);
    if (!v) return {};
    b[i] = uint8_t(*v);
  }
  return parseAndroidUniqueId(b);
}

std::vector<uint8_t> encodeAndroidControl(const AndroidHeadTrackerLayout& L, bool reporting, bool fullPower,
                                          double intervalSeconds) {
  // All three share one report (checked by findAndroidHeadTrackerLayout); size it from the fields.
  uint32_t bits = 0;
  for (const HidField* f : {&L.reportingState, &L.powerState, &L.reportInterval})
    bits = std::max(bits, f->bitOffset + f->bitSize * f->count);
  std::vector<uint8_t> report((bits + 7) / 8 + (L.usesReportIds ? 1 : 0), 0);
  if (L.usesReportIds) report[0] = L.reportingState.reportId;
  const auto rep = arrayValue(L.reportingState, reporting ? au::REPORTING_ALL_EVENTS : au::REPORTING_NO_EVENTS);
  const auto pow = arrayValue(L.powerState, fullPower ? au::POWER_D0_FULL : au::POWER_D4_OFF);
  writeField(report, L.reportingState, 0, rep < 0 ? L.reportingState.logicalMin : rep, L.usesReportIds);
  writeField(report, L.powerState, 0, pow < 0 ? L.powerState.logicalMin : pow, L.usesReportIds);
  writeField(report, L.reportInterval, 0, L.reportInterval.fromPhysical(intervalSeconds), L.usesReportIds);
  return report;
}

std::optional<AndroidInputSample> decodeAndroidInput(const AndroidHeadTrackerLayout& L,
                                                     std::span<const uint8_t> report, const char** why) noexcept {
  auto fail = [&](const char* w) -> std::optional<AndroidInputSample> {
    if (why) *why = w;
    return std::nullopt;
  };
  if (L.usesReportIds && (report.empty() || report[0] != L.rotationVector.reportId))
    return fail("android: not the head-tracker input report");
  AndroidInputSample s;
  for (uint32_t i = 0; i < 3; ++i) {
    const auto r = readField(report, L.rotationVector, i, L.usesReportIds);
    const auto w = readField(report, L.angularVelocity, i, L.usesReportIds);
    if (!r || !w) return fail("android: short input report");
    // HID: a value outside the logical range is "no data" (e.g. -32768 against -32767..32767).
    if (*r < L.rotationVector.logicalMin || *r > L.rotationVector.logicalMax || *w < L.angularVelocity.logicalMin ||
        *w > L.angularVelocity.logicalMax)
      return fail("android: value outside the logical range");
    s.rotationVector[int(i)] = L.rotationVector.toPhysical(*r);
    s.angularVelocity[int(i)] = L.angularVelocity.toPhysical(*w);
  }
  const auto c = readField(report, L.discontinuity, 0, L.usesReportIds);
  if (!c) return fail("android: short input report");
  s.discontinuity = uint32_t(*c);
  if (!std::isfinite(s.rotationVector.x) || !std::isfinite(s.rotationVector.y) || !std::isfinite(s.rotationVector.z) ||
      !std::isfinite(s.angularVelocity.x) || !std::isfinite(s.angularVelocity.y) || !std::isfinite(s.angularVelocity.z))
    return fail("android: descriptor gives no finite scale");
  // The spec bounds the angle by pi; allow the descriptor's rounding of the physical limits.
  if (glm::length(s.rotationVector) > std::numbers::pi * 1.001) return fail("android: rotation angle above pi");
  return s;
}

bool AndroidHeadTrackerDriver::start(HidDevice& device, double, std::string& error) {
  mStarted = false;
  const std::vector<uint8_t> raw = device.reportDescriptor();
  if (raw.empty()) {
    error = "cannot read the report descriptor of " + device.info().path;
    return false;
  }
  const HidDescriptorParse parsed = parseHidReportDescriptor(raw);
  if (!parsed.ok) {
    error = parsed.error;
    return false;
  }
  const AndroidLayoutResult layout = findAndroidHeadTrackerLayout(parsed.descriptor);
  if (!layout.ok) {
    error = layout.error;
    return false;
  }
  mLayout = layout.layout;
  const std::size_t featureBytes =
      std::max<std::size_t>(1, parsed.descriptor.reportBytes(ReportKind::Feature, mLayout.description.reportId));
  std::vector<uint8_t> feature(featureBytes, 0);
  feature[0] = mLayout.description.reportId;
  const HidIo got = device.getFeatureReport(feature);
  if (!got.ok()) {
    error = "cannot read the sensor description feature report: " + device.lastError();
    return false;
  }
  const auto featureRead = std::span<const uint8_t>(feature).first(std::min(got.bytes, feature.size()));
  mDescription = readAndroidSensorDescription(mLayout, featureRead);
  mUniqueId = readAndroidUniqueId(mLayout, featureRead);
  if (!mDescription.ok) {
    error = "not an Android head tracker: sensor description '" + mDescription.text + "'";
    return false;
  }
  const std::vector<uint8_t> control = encodeAndroidControl(mLayout, true, true, mInterval);
  if (!device.sendFeatureReport(control).ok()) {
    error = "cannot enable reporting: " + device.lastError();
    return false;
  }
  mStarted = true;
  mHaveCounter = false;
  ++mEpoch;  // a (re)start re-anchors: the reference frame after a reconnect is a new one
  return true;
}

void AndroidHeadTrackerDriver::onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) {
  if (!mStarted) {
    sink.reject("android: report before start");
    return;
  }
  const char* why = "android: bad report";
  const auto s = decodeAndroidInput(mLayout, report, &why);
  if (!s) {
    sink.reject(why);
    return;
  }
  if (mHaveCounter && s->discontinuity != mLastCounter) ++mEpoch;
  mHaveCounter = true;
  mLastCounter = s->discontinuity;

  TrackerMeasurement m;
  m.hostTime = arrivalTime;  // the protocol carries no device time stamp
  m.arrivalTime = arrivalTime;
  m.hasOrientation = true;
  const double angle = glm::length(s->rotationVector);
  m.trackerFromSensor.orientation =
      angle > 0.0 ? quatFromAxisAngle(s->rotationVector / angle, angle) : Quatd(1.0, 0.0, 0.0, 0.0);
  m.hasAngularVelocity = true;
  m.angularVelocity = s->angularVelocity;
  m.discontinuity = mEpoch;
  sink.push(m);
}

void AndroidHeadTrackerDriver::stop(HidDevice& device) {
  if (!mStarted) return;
  (void)device.sendFeatureReport(encodeAndroidControl(mLayout, false, false, mInterval));
  mStarted = false;
}

}  // namespace cavern::hid
