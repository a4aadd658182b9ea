// Tracker SPEC strings ("dtrack:5000?body=1") parsed into a typed description, and the factory that opens one.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "cavern/trackers/LiveSource.h"
#include "cavern/trackers/Measurement.h"
#include "cavern/trackers/PoseSource.h"
#include "cavern/trackers/net/TrackerDriver.h"

namespace cavern {

// Syntax: KIND:ADDRESS[?key=value&key=value...]
//   dtrack:PORT[?body=ID&bind=ADDR]        ART DTrack2/3 ASCII over UDP (body: DTrack 6d/6df/6df2/3d id,
//                                           default: every body; bind: local address, default 127.0.0.1)
//   opentrack:PORT[?bind=ADDR]             opentrack "UDP over network" (48-byte datagrams)
//   vrpn:DEVICE@HOST[:PORT][?sensor=N]     VRPN tracker over TCP (port default 3883)
//   natnet:PORT[?body=ID&bind=ADDR&multicast=GROUP]  OptiTrack NatNet 3.x rigid bodies over UDP
//                                           (Motive's default stream: natnet:1511?bind=0.0.0.0&multicast=239.255.42.99)
//   replay:FILE                            a recorded cavern CSV head track
//   hid:SELECTOR[?...]                     HID/USB trackers (parsed here, opened by the HID drivers)
// PORT is 0..65535 (0: any free port, for tests). Keys not listed for a kind are errors, except
// for hid:, whose keys are kept in `options` for its driver. Common keys, all kinds but replay:
//   timeout=SECONDS  receive timeout of the driver thread's wait (default 0.05; bounds shutdown time)
// dtrack: and natnet: also take multicast=GROUP (an IPv4 group joined on the bind address).
enum class TrackerKind { DTrack, OpenTrack, Vrpn, NatNet, Replay, Hid };

struct TrackerSpec {
  std::string text;                       // the spec as written (for messages)
  TrackerKind kind = TrackerKind::DTrack;
  std::string host = "127.0.0.1";         // UDP kinds: address to bind; vrpn: server host
  uint16_t port = 0;                      // UDP kinds: port to bind; vrpn: server port
  std::string device;                     // vrpn: tracker name (Tracker0); replay: file; hid: selector
  std::optional<uint32_t> body;           // dtrack/natnet body id, vrpn sensor; none: every body
  double timeout = 0.05;                  // seconds, the driver thread's receive wait
  std::string multicast;                  // dtrack/natnet: IPv4 multicast group to join ("" none)
  std::map<std::string, std::string> options;  // hid: its keys as written; empty otherwise
};

const char* trackerKindName(TrackerKind kind) noexcept;  // "dtrack", "opentrack", ...

// Throws InputError(spec text, 0, the bad part, what is wrong and what would be right).
TrackerSpec parseTrackerSpec(const std::string& text);

// The syntax above as a short help text (for --help).
std::string trackerSpecHelp();

// Opens the spec's driver, decoding into `sink` on the driver's own thread (the sink must outlive
// the driver). Throws cavern::Error if the transport cannot be opened; InputError for replay: and
// hid: (which are not network drivers: use openTracker).
std::unique_ptr<TrackerDriver> openTrackerDriver(const TrackerSpec& spec, MeasurementSink& sink);

struct TrackerOpenOptions {
  // The live source's settings (calibration, filter, prediction, staleness, clock). openTracker
  // overrides `live.body` with the spec's body/sensor when it names one (else body 0 is followed)
  // and fills `live.name` from the spec when it is left at "live".
  LiveSourceOptions live;
};

// A pose source for the spec: replay: gives a ReplaySource (t = seconds from the track's start);
// the network kinds give a LiveSource fed by their driver (which it owns and stops first when
// destroyed), sampled at host times (hostSeconds()).
// Throws like openTrackerDriver (and InputError for an unreadable replay file).
std::unique_ptr<PoseSource> openTracker(const TrackerSpec& spec, const TrackerOpenOptions& options = {});

}  // namespace cavern
