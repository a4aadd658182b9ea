// The scripted HID backend: plays each device's script of reports, timeouts, unplug and re-enumeration.
#include "cavern/trackers/hid/ScriptedHid.h"

#include <algorithm>
#include <cstring>

namespace cavern::hid {

struct ScriptedHidBackend::State {
  ScriptedDevice spec;
  std::string basePath;
  bool present = true;
  uint64_t generation = 0;  // bumps on every unplug: handles of an older generation are gone
  int missingEnumerations = 0;
  int replugs = 0;
  int opens = 0;
  int handles = 0;
  std::vector<std::vector<uint8_t>> sent;

  void vanish() {
    present = false;
    ++generation;
    missingEnumerations = 0;
  }
};

namespace {

class ScriptedHandle final : public HidDevice {
public:
  explicit ScriptedHandle(std::shared_ptr<ScriptedHidBackend::State> s)
      : mState(std::move(s)), mGeneration(mState->generation), mInfo(mState->spec.info) {
    ++mState->handles;
  }
  ~ScriptedHandle() override { --mState->handles; }
  const HidDeviceInfo& info() const override { return mInfo; }

  HidIo read(std::span<uint8_t> buf, int) override {
    if (gone()) return fail(HidStatus::DeviceGone, "device disconnected");
    auto& q = mState->spec.events;
    if (q.empty()) return {HidStatus::Timeout, 0};
    ScriptedEvent e = std::move(q.front());
    q.pop_front();
    if (e.kind == ScriptedEvent::Timeout) return {HidStatus::Timeout, 0};
    if (e.kind == ScriptedEvent::Gone) {
      mState->vanish();
      return fail(HidStatus::DeviceGone, "device disconnected");
    }
    const std::size_t n = std::min(buf.size(), e.bytes.size());  // hid_read truncates to the buffer
    if (n) std::memcpy(buf.data(), e.bytes.data(), n);
    return {HidStatus::Ok, n};
  }
  HidIo getFeatureReport(std::span<uint8_t> buf) override {
    if (gone()) return fail(HidStatus::DeviceGone, "device disconnected");
    if (buf.empty()) return fail(HidStatus::Error, "empty buffer");
    const auto it = mState->spec.featureReports.find(buf[0]);
    if (it == mState->spec.featureReports.end()) return fail(HidStatus::Error, "no such feature report");
    const std::size_t n = std::min(buf.size(), it->second.size());
    if (n) std::memcpy(buf.data(), it->second.data(), n);
    return {HidStatus::Ok, n};
  }
  HidIo sendFeatureReport(std::span<const uint8_t> report) override {
    if (gone()) return fail(HidStatus::DeviceGone, "device disconnected");
    if (report.empty()) return fail(HidStatus::Error, "empty report");
    mState->sent.emplace_back(report.begin(), report.end());
    return {HidStatus::Ok, report.size()};
  }
  std::vector<uint8_t> reportDescriptor() override { return gone() ? std::vector<uint8_t>{} : mState->spec.descriptor; }
  std::string lastError() const override { return mError; }

private:
  bool gone() const { return !mState->present || mState->generation != mGeneration; }
  HidIo fail(HidStatus s, const char* why) {
    mError = why;
    return {s, 0};
  }
  std::shared_ptr<ScriptedHidBackend::State> mState;
  uint64_t mGeneration;
  HidDeviceInfo mInfo;
  std::string mError;
};

}  // namespace

int ScriptedHidBackend::plug(ScriptedDevice device) {
  auto s = std::make_shared<State>();
  s->basePath = device.info.path;
  s->spec = std::move(device);
  mDevices.push_back(std::move(s));
  return int(mDevices.size()) - 1;
}

void ScriptedHidBackend::unplug(int index) { mDevices.at(std::size_t(index))->vanish(); }

std::vector<HidDeviceInfo> ScriptedHidBackend::enumerate(uint16_t vendorId, uint16_t productId) {
  std::vector<HidDeviceInfo> out;
  for (auto& s : mDevices) {
    if (!s->present && s->spec.replugAfterEnumerations >= 0 &&
        ++s->missingEnumerations > s->spec.replugAfterEnumerations) {
      // Re-enumerated: a new node, the follow-up script, and it may vanish again only by script.
      s->present = true;
      ++s->replugs;
      s->spec.info.path = s->basePath + "#" + std::to_string(s->replugs);
      s->spec.events = std::move(s->spec.eventsAfterReplug);
      s->spec.eventsAfterReplug.clear();
      s->spec.replugAfterEnumerations = -1;
    }
    if (!s->present) continue;
    const auto& i = s->spec.info;
    if ((vendorId == 0 || i.vendorId == vendorId) && (productId == 0 || i.productId == productId)) out.push_back(i);
  }
  return out;
}

std::unique_ptr<HidDevice> ScriptedHidBackend::openPath(const std::string& path) {
  for (auto& s : mDevices)
    if (s->present && s->spec.info.path == path) {
      ++s->opens;
      return std::make_unique<ScriptedHandle>(s);
    }
  mError = "no device at " + path;
  return nullptr;
}

const std::vector<std::vector<uint8_t>>& ScriptedHidBackend::sentFeatureReports(int index) const {
  return mDevices.at(std::size_t(index))->sent;
}
int ScriptedHidBackend::openCount(int index) const { return mDevices.at(std::size_t(index))->opens; }
int ScriptedHidBackend::openHandles(int index) const { return mDevices.at(std::size_t(index))->handles; }
bool ScriptedHidBackend::present(int index) const { return mDevices.at(std::size_t(index))->present; }
std::string ScriptedHidBackend::currentPath(int index) const { return mDevices.at(std::size_t(index))->spec.info.path; }

}  // namespace cavern::hid
