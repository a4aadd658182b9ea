// openTracker / openTrackerDriver: builds the driver and the pose source a TrackerSpec names.
#include <string_view>

#include "UdpTrackerDriver.h"
#include "VrpnDriver.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/ReplaySource.h"
#include "cavern/trackers/TrackerSpec.h"
#include "cavern/trackers/hid/HidTrackerSource.h"
#include "cavern/trackers/net/LiveTracker.h"
#include "cavern/trackers/net/DTrackDecoder.h"
#include "cavern/trackers/net/NatNetDecoder.h"
#include "cavern/trackers/net/OpenTrackDecoder.h"

namespace cavern {
namespace {

std::string udpName(const TrackerSpec& spec, const char* kind) {
  std::string s = std::string(kind) + " udp %PORT%";
  if (spec.body) s += " body " + std::to_string(*spec.body);
  return s;
}

}  // namespace

std::unique_ptr<TrackerDriver> openTrackerDriver(const TrackerSpec& spec, MeasurementSink& sink) {
  switch (spec.kind) {
    case TrackerKind::Replay:
    case TrackerKind::Hid:
      throw InputError("tracker spec '" + spec.text + "'", 0, trackerKindName(spec.kind),
                       "not a network driver; open it with openTracker");
    case TrackerKind::DTrack: {
      const std::optional<uint32_t> body = spec.body;
      return std::make_unique<net::UdpTrackerDriver>(
          udpName(spec, "dtrack"), spec.host, spec.port, spec.timeout, DTRACK_MAX_PACKET,
          [body](const uint8_t* p, std::size_t n, double t, MeasurementSink& s) {
            (void)decodeDTrackPacket(std::string_view(reinterpret_cast<const char*>(p), n), t, body, s);
          },
          sink, spec.multicast);
    }
    case TrackerKind::OpenTrack:
      return std::make_unique<net::UdpTrackerDriver>(
          udpName(spec, "opentrack"), spec.host, spec.port, spec.timeout, 4096,
          [](const uint8_t* p, std::size_t n, double t, MeasurementSink& s) { (void)decodeOpenTrackDatagram(p, n, t, s); },
          sink);
    case TrackerKind::NatNet: {
      const std::optional<uint32_t> body = spec.body;
      return std::make_unique<net::UdpTrackerDriver>(
          udpName(spec, "natnet"), spec.host, spec.port, spec.timeout, NATNET_MAX_PACKET,
          [body](const uint8_t* p, std::size_t n, double t, MeasurementSink& s) {
            (void)decodeNatNetPacket(p, n, t, body, s);
          },
          sink, spec.multicast);
    }
    case TrackerKind::Vrpn:
      return std::make_unique<net::VrpnDriver>(spec.device, spec.host, spec.port, spec.body, spec.timeout, sink);
    default: break;
  }
  throw Error(std::string("tracker spec '") + spec.text + "': the " + trackerKindName(spec.kind) +
              " driver is not built yet");
}

std::unique_ptr<PoseSource> openTracker(const TrackerSpec& spec, const TrackerOpenOptions& options) {
  if (spec.kind == TrackerKind::Replay) return std::make_unique<ReplaySource>(loadHeadTrack(spec.device));
  // hid: the HID/USB drivers (trackers/hid) feeding a LiveSource on their own thread.
  if (spec.kind == TrackerKind::Hid) {
    LiveSourceOptions live = options.live;
    if (spec.body) live.body = *spec.body;
    if (live.name == "live") live.name = spec.text;
    return hid::openHidTracker(spec.device, spec.options, std::move(live));
  }
  LiveSourceOptions live = options.live;
  if (spec.body) live.body = *spec.body;
  if (live.name == "live") live.name = spec.text;
  auto source = std::make_unique<LiveSource>(std::move(live));
  auto driver = openTrackerDriver(spec, *source);
  return std::make_unique<LiveTracker>(std::move(source), std::move(driver));
}

}  // namespace cavern
