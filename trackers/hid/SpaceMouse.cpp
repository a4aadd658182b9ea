// SpaceMouse report decoding (translation, rotation, combined, buttons) and its measurement output.
#include "cavern/trackers/hid/SpaceMouse.h"

#include <algorithm>

namespace cavern::hid {
namespace {

int16_t le16s(const uint8_t* p) { return int16_t(uint16_t(p[0] | (p[1] << 8))); }

void read3(std::span<const uint8_t> r, std::size_t at, std::array<int16_t, 3>& out) {
  for (std::size_t i = 0; i < 3; ++i) out[i] = le16s(&r[at + 2 * i]);
}

}  // namespace

SpaceMouseDecoder::Result SpaceMouseDecoder::feed(std::span<const uint8_t> r, const char** why) noexcept {
  auto reject = [&](const char* w) {
    if (why) *why = w;
    return Result::Rejected;
  };
  if (r.empty()) return reject("spacemouse: empty report");
  switch (r[0]) {
    case 1:
      if (r.size() < 7) return reject("spacemouse: short translation report");
      read3(r, 1, mState.translation);
      if (r.size() >= 13) read3(r, 7, mState.rotation);  // combined format
      return Result::Updated;
    case 2:
      if (r.size() < 7) return reject("spacemouse: short rotation report");
      read3(r, 1, mState.rotation);
      return Result::Updated;
    case 3: {
      if (r.size() < 2) return reject("spacemouse: short button report");
      uint32_t b = 0;
      for (std::size_t i = 1; i < std::min<std::size_t>(r.size(), 5); ++i) b |= uint32_t(r[i]) << (8 * (i - 1));
      mState.buttons = b;
      return Result::Updated;
    }
    default: return Result::Ignored;  // battery (0x17), LED and vendor reports
  }
}

void SpaceMouseDriver::onReport(std::span<const uint8_t> report, double arrivalTime, MeasurementSink& sink) {
  const char* why = "spacemouse: bad report";
  const auto result = mDecoder.feed(report, &why);
  if (result == SpaceMouseDecoder::Result::Rejected) {
    sink.reject(why);
    return;
  }
  if (result == SpaceMouseDecoder::Result::Ignored) return;
  const SpaceMouseState& s = mDecoder.state();
  TrackerMeasurement m;
  m.hostTime = arrivalTime;
  m.arrivalTime = arrivalTime;
  m.buttons = s.buttons;
  m.axisCount = 6;
  for (int i = 0; i < 3; ++i) {
    m.axes[i] = float(std::clamp(s.translation[std::size_t(i)] / mFullScale, -1.0, 1.0));
    m.axes[3 + i] = float(std::clamp(s.rotation[std::size_t(i)] / mFullScale, -1.0, 1.0));
  }
  sink.push(m);
}

}  // namespace cavern::hid
