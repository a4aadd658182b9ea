// hid: tracker specs opened as a LiveSource plus a HID session (or the USB hotplug monitor) on a jthread.
#include "cavern/trackers/hid/HidTrackerSource.h"

#include <chrono>
#include <cstdlib>
#include <stop_token>
#include <thread>

#include "cavern/base/Error.h"
#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/HidDriverTable.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/RiftDriver.h"
#include "cavern/trackers/hid/SpaceMouse.h"
#include "cavern/trackers/usb/HotplugMonitor.h"
#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::hid {
namespace {

// Members in destruction order matter: the thread stops first, then what it used.
class HidTrackerSource final : public PoseSource {
public:
  HidTrackerSource(LiveSourceOptions live, std::shared_ptr<HidBackend> backend, std::string description)
      : mLive(std::make_unique<LiveSource>(std::move(live))), mBackend(std::move(backend)),
        mDescription(std::move(description)) {}
  ~HidTrackerSource() override {
    mThread.request_stop();
    if (mThread.joinable()) mThread.join();
  }
  PoseSample sample(double time) override { return mLive->sample(time); }
  PoseSourceStats stats() const override { return mLive->stats(); }
  std::string describe() const override { return mDescription; }

  LiveSource& live() { return *mLive; }
  std::unique_ptr<LiveSource> mLive;
  std::shared_ptr<HidBackend> mBackend;
  std::unique_ptr<usb::UsbBackend> mUsb;
  std::unique_ptr<HidTrackerSession> mSession;
  std::unique_ptr<usb::HotplugMonitor> mMonitor;
  std::string mDescription;
  std::jthread mThread;
};

std::unique_ptr<HidTrackerDriver> makeDriver(const std::string& name, double intervalSeconds) {
  if (name == "android-head-tracker") return std::make_unique<AndroidHeadTrackerDriver>(intervalSeconds);
  if (name == "rift-dk2-cv1") return std::make_unique<RiftDriver>();
  if (name == "spacemouse") return std::make_unique<SpaceMouseDriver>();
  return nullptr;
}

}  // namespace

std::unique_ptr<PoseSource> openHidTracker(const std::string& selectorText,
                                           const std::map<std::string, std::string>& options, LiveSourceOptions live,
                                           std::shared_ptr<HidBackend> backend) {
  double interval = 0.020;
  std::string forced;
  for (const auto& [key, value] : options) {
    if (key == "interval") {
      char* end = nullptr;
      const double ms = std::strtod(value.c_str(), &end);
      if (!end || *end || !(ms > 0.0) || ms > 1000.0)
        throw Error("hid:" + selectorText + ": interval=" + value + " is not a report interval in ms (e.g. interval=20)");
      interval = ms * 1e-3;
    } else if (key == "driver") {
      if (!makeDriver(value, interval))
        throw Error("hid:" + selectorText + ": driver=" + value +
                    " is not a HID driver (android-head-tracker, rift-dk2-cv1, spacemouse)");
      forced = value;
    } else {
      throw Error("hid:" + selectorText + ": unknown key '" + key + "' (interval=MS, driver=NAME)");
    }
  }
  if (!backend) backend = makeHidapiBackend();
  if (live.name == "live") live.name = "hid:" + selectorText;

  if (selectorText == "any") {
    auto src = std::make_unique<HidTrackerSource>(std::move(live), backend, "hid:any (hotplug)");
    src->mUsb = usb::makeLibusbBackend();
    usb::HotplugMonitor::Options mo;
    mo.drivers = {"android-head-tracker", "rift-dk2-cv1"};  // head trackers only: no navigation devices
    src->mMonitor = std::make_unique<usb::HotplugMonitor>(*src->mUsb, *src->mBackend, src->live(), mo);
    usb::HotplugMonitor* monitor = src->mMonitor.get();
    src->mThread = std::jthread([monitor](std::stop_token st) {
      monitor->start(hostSeconds());
      while (!st.stop_requested()) {
        monitor->poll(hostSeconds(), 10);
        if (monitor->trackers().empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    return src;
  }

  std::string text = selectorText;
  if (!text.empty() && text[0] == '/') text = "path:" + text;
  const HidSelectorParse sel = parseHidSelector(text);
  if (!sel.ok) throw Error("hid:" + selectorText + ": " + sel.error + ", or any");
  std::string driverName = forced;
  std::string found;
  for (const HidDeviceInfo& d : backend->enumerate(sel.selector.vendorId, sel.selector.productId)) {
    if (!sel.selector.path.empty() ? d.path != sel.selector.path : !sel.selector.matches(d)) continue;
    if (driverName.empty()) {
      const HidDriverEntry* e = matchHidDriver(d);
      if (!e || !e->make) continue;
      driverName = e->driver;
    }
    found = d.path;
    break;
  }
  if (found.empty())
    throw Error("hid:" + selectorText + ": no attached HID device matches that a driver takes (run cavern trackers list)");
  auto src = std::make_unique<HidTrackerSource>(std::move(live), backend, "hid:" + selectorText + " (" + driverName +
                                                                              ", " + found + ")");
  src->mSession = std::make_unique<HidTrackerSession>(*src->mBackend, sel.selector, makeDriver(driverName, interval),
                                                      src->live(), HidTrackerSession::Options{});
  HidTrackerSession* session = src->mSession.get();
  src->mThread = std::jthread([session](std::stop_token st) { session->run(st); });
  return src;
}

}  // namespace cavern::hid
