// `cavern trackers list|watch`: the HID and USB devices attached, the driver table's verdict, and live decoded output.
#include "TrackersCommand.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "Args.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/Measurement.h"
#include "cavern/trackers/hid/HidDriverTable.h"
#include "cavern/trackers/hid/HidTrackerSession.h"
#include "cavern/trackers/hid/HidTransport.h"
#include "cavern/trackers/usb/TrackerDeviceList.h"
#include "cavern/trackers/usb/UsbTransport.h"

namespace cavern::cli {

namespace {

const char* HELP =
    "usage: cavern trackers list [--all]\n"
    "       cavern trackers watch DEVICE [--seconds S]\n"
    "\n"
    "list   shows the attached HID interfaces (hidraw) and USB devices (libusb) that a cavern tracker\n"
    "       driver would take, which driver and by which path, and recognised devices cavern cannot\n"
    "       drive. --all also lists every other HID interface and USB device. With nothing attached\n"
    "       (or no USB file system) it says no tracker devices were found and exits 0.\n"
    "       Columns: ids (vendor:product, hex), driver, via (hidraw node or libusb bus-address and\n"
    "       interface), name, note.\n"
    "watch  opens DEVICE (path:/dev/hidrawN, serial:SERIAL or VVVV:PPPP[:SERIAL]) with the driver the\n"
    "       table picks and prints each decoded measurement (orientation as w x y z, angular velocity\n"
    "       in rad/s, axes and buttons) and each rejected report, for S seconds (default 5).\n"
    "\n"
    "Drivers: android-head-tracker (Android Head Tracker HID v1.0, any ids), rift-dk2-cv1 (Oculus\n"
    "DK2/CV1 IMU, orientation only), spacemouse (3Dconnexion, vendor ids 046d and 256f).\n"
    "See trackers/hid/README.md for which devices use hidraw and which use raw libusb transfers.\n";

int list(const std::vector<std::string>& rest) {
  Args a(rest, {}, {"all", "help"}, "trackers list");
  if (a.flag("help")) {
    std::fputs(HELP, stdout);
    return 0;
  }
  auto hid = hid::makeHidapiBackend();
  auto usb = usb::makeLibusbBackend();
  const usb::TrackerDeviceList found = usb::listTrackerDevices(*hid, *usb, a.flag("all"));
  std::fputs(usb::formatTrackerDeviceList(found).c_str(), stdout);
  return 0;
}

struct PrintingSink final : MeasurementSink {
  std::mutex mutex;
  double start = hostSeconds();
  uint64_t pushed = 0, rejected = 0;
  void push(const TrackerMeasurement& m) override {
    std::lock_guard lock(mutex);
    ++pushed;
    std::printf("%9.4f", m.hostTime - start);
    if (m.hasOrientation) {
      const auto& q = m.trackerFromSensor.orientation;
      std::printf("  q %+.5f %+.5f %+.5f %+.5f", q.w, q.x, q.y, q.z);
    }
    if (m.hasAngularVelocity)
      std::printf("  w %+.4f %+.4f %+.4f", m.angularVelocity.x, m.angularVelocity.y, m.angularVelocity.z);
    if (m.axisCount > 0) {
      std::printf("  axes");
      for (int i = 0; i < m.axisCount && i < 6; ++i) std::printf(" %+.3f", m.axes[i]);
      std::printf("  buttons %x", m.buttons);
    }
    if (std::isfinite(m.deviceTime)) std::printf("  device %.6f", m.deviceTime);
    std::printf("  epoch %u\n", m.discontinuity);
  }
  void reject(const char* why) override {
    std::lock_guard lock(mutex);
    ++rejected;
    std::printf("rejected: %s\n", why);
  }
};

int watch(const std::vector<std::string>& rest) {
  Args a(rest, {"seconds"}, {"help"}, "trackers watch");
  if (a.flag("help")) {
    std::fputs(HELP, stdout);
    return 0;
  }
  if (a.positional().size() != 1) throw Error("trackers watch: expected one DEVICE (see cavern trackers --help)");
  const hid::HidSelectorParse sel = hid::parseHidSelector(a.positional()[0]);
  if (!sel.ok) throw Error("trackers watch: " + sel.error);
  const double seconds = a.number("seconds", 5.0);
  auto backend = hid::makeHidapiBackend();
  // Pick the driver from the first interface the selector finds.
  const hid::HidDriverEntry* entry = nullptr;
  for (const auto& d : backend->enumerate(sel.selector.vendorId, sel.selector.productId))
    if ((sel.selector.path.empty() || d.path == sel.selector.path) && sel.selector.matches(d)) {
      entry = hid::matchHidDriver(d);
      break;
    }
  if (!entry || !entry->make) {
    std::fprintf(stderr, "trackers watch: no device matching '%s' that a driver takes (try cavern trackers list)\n",
                 a.positional()[0].c_str());
    return 1;
  }
  PrintingSink sink;
  hid::HidTrackerSession session(*backend, sel.selector, entry->make(), sink, {});
  const double end = hostSeconds() + seconds;
  while (hostSeconds() < end) {
    const bool wasOpen = session.state() == hid::HidTrackerSession::State::Running;
    session.poll(hostSeconds());
    if (!wasOpen && session.state() == hid::HidTrackerSession::State::Running)
      std::printf("opened %s with %s\n", session.device()->path.c_str(), entry->driver);
  }
  std::printf("%llu measurements, %llu rejected, %llu reconnects%s%s\n", (unsigned long long)sink.pushed,
              (unsigned long long)sink.rejected,
              (unsigned long long)(session.stats().opens > 0 ? session.stats().opens - 1 : 0),
              session.lastError().empty() ? "" : "; last error: ", session.lastError().c_str());
  return session.stats().opens > 0 ? 0 : 1;
}

}  // namespace

int trackersCommand(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(HELP, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "list") return list(rest);
  if (args[0] == "watch") return watch(rest);
  throw Error("trackers: unknown subcommand '" + args[0] + "' (expected list or watch)");
}

}  // namespace cavern::cli
