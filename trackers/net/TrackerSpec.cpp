// Parses tracker SPEC strings ("dtrack:5000?body=1&bind=127.0.0.1") into TrackerSpec, naming the bad part.
#include "cavern/trackers/TrackerSpec.h"

#include <charconv>
#include <cmath>
#include <set>
#include <string_view>
#include <vector>

#include "cavern/base/Error.h"

namespace cavern {
namespace {

[[noreturn]] void fail(const std::string& text, const std::string& part, const std::string& problem) {
  throw InputError("tracker spec '" + text + "'", 0, part, problem);
}

uint16_t parsePort(const std::string& text, std::string_view s, const char* what) {
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || value > 65535)
    fail(text, std::string(what) + " '" + std::string(s) + "'",
         "not a port number; write a whole number 0..65535 (0: any free port)");
  return static_cast<uint16_t>(value);
}

uint32_t parseId(const std::string& text, const std::string& key, const std::string& s) {
  uint32_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    fail(text, key + "=" + s, "not an id; write a whole number >= 0");
  return value;
}

double parseSeconds(const std::string& text, const std::string& key, const std::string& s) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value) ||
      value <= 0.0 || value > 10.0)
    fail(text, key + "=" + s, "not a time; write seconds in (0, 10], e.g. 0.05");
  return value;
}

// A dotted IPv4 address (names are not resolved for binding: say which interface by address).
void checkAddress(const std::string& text, const std::string& key, const std::string& s) {
  int parts = 0;
  std::size_t i = 0;
  while (i <= s.size()) {
    std::size_t j = s.find('.', i);
    if (j == std::string::npos) j = s.size();
    const std::string_view p(s.data() + i, j - i);
    unsigned v = 0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (p.empty() || p.size() > 3 || ec != std::errc() || end != p.data() + p.size() || v > 255)
      fail(text, key + "=" + s, "not an IPv4 address; write four numbers 0..255 like 127.0.0.1 or 0.0.0.0");
    ++parts;
    i = j + 1;
  }
  if (parts != 4) fail(text, key + "=" + s, "not an IPv4 address; write four numbers 0..255 like 127.0.0.1");
}

}  // namespace

const char* trackerKindName(TrackerKind kind) noexcept {
  switch (kind) {
    case TrackerKind::DTrack: return "dtrack";
    case TrackerKind::OpenTrack: return "opentrack";
    case TrackerKind::Vrpn: return "vrpn";
    case TrackerKind::NatNet: return "natnet";
    case TrackerKind::Replay: return "replay";
    case TrackerKind::Hid: return "hid";
  }
  return "?";
}

std::string trackerSpecHelp() {
  return "tracker SPEC (KIND:ADDRESS[?key=value&...]):\n"
         "  dtrack:PORT[?body=ID&bind=ADDR]       ART DTrack2/3 ASCII over UDP (mm; every body unless body=)\n"
         "  opentrack:PORT[?bind=ADDR]            opentrack \"UDP over network\" (6 doubles)\n"
         "  vrpn:DEVICE@HOST[:PORT][?sensor=N]    VRPN tracker over TCP (port 3883)\n"
         "  natnet:PORT[?body=ID&bind=ADDR]       OptiTrack NatNet 3.x rigid bodies over UDP\n"
         "  replay:FILE                           a recorded cavern CSV head track\n"
         "  hid:SELECTOR                          an HID/USB head tracker\n"
         "  bind defaults to 127.0.0.1 (loopback); bind=0.0.0.0 listens on every interface.\n"
         "  multicast=GROUP (dtrack, natnet) joins a multicast group, e.g. natnet:1511?bind=0.0.0.0&multicast=239.255.42.99\n"
         "  timeout=SECONDS sets the receive wait of the driver thread (default 0.05).\n";
}

TrackerSpec parseTrackerSpec(const std::string& text) {
  TrackerSpec spec;
  spec.text = text;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0)
    fail(text, "kind", "missing 'KIND:'; write e.g. dtrack:5000, opentrack:4242, vrpn:Tracker0@host, replay:FILE");
  const std::string kind = text.substr(0, colon);
  std::string rest = text.substr(colon + 1);
  if (kind == "dtrack") spec.kind = TrackerKind::DTrack;
  else if (kind == "opentrack") spec.kind = TrackerKind::OpenTrack;
  else if (kind == "vrpn") spec.kind = TrackerKind::Vrpn;
  else if (kind == "natnet") spec.kind = TrackerKind::NatNet;
  else if (kind == "replay") spec.kind = TrackerKind::Replay;
  else if (kind == "hid") spec.kind = TrackerKind::Hid;
  else fail(text, "kind '" + kind + "'", "unknown tracker kind; use dtrack, opentrack, vrpn, natnet, replay or hid");

  if (spec.kind == TrackerKind::Replay) {  // the rest is a file name, '?' and all
    if (rest.empty()) fail(text, "file", "missing; write replay:path/to/track.csv");
    spec.device = rest;
    return spec;
  }

  std::string query;
  if (const std::size_t q = rest.find('?'); q != std::string::npos) {
    query = rest.substr(q + 1);
    rest = rest.substr(0, q);
  }
  std::vector<std::pair<std::string, std::string>> keys;
  std::set<std::string> seen;
  for (std::size_t i = 0; !query.empty() && i <= query.size();) {
    std::size_t j = query.find('&', i);
    if (j == std::string::npos) j = query.size();
    const std::string item = query.substr(i, j - i);
    const std::size_t eq = item.find('=');
    if (item.empty() || eq == std::string::npos || eq == 0)
      fail(text, "option '" + item + "'", "not key=value; separate options with '&', e.g. ?body=1&bind=127.0.0.1");
    const std::string key = item.substr(0, eq);
    if (!seen.insert(key).second) fail(text, "option '" + key + "'", "given twice; give it once");
    keys.emplace_back(key, item.substr(eq + 1));
    i = j + 1;
  }

  switch (spec.kind) {
    case TrackerKind::DTrack:
    case TrackerKind::OpenTrack:
    case TrackerKind::NatNet:
      spec.port = parsePort(text, rest, "port");
      break;
    case TrackerKind::Vrpn: {
      const std::size_t at = rest.find('@');
      if (at == std::string::npos || at == 0)
        fail(text, "device", "missing 'DEVICE@'; write vrpn:Tracker0@127.0.0.1[:3883]");
      spec.device = rest.substr(0, at);
      std::string hostPort = rest.substr(at + 1);
      spec.port = 3883;
      if (const std::size_t c = hostPort.rfind(':'); c != std::string::npos) {
        spec.port = parsePort(text, std::string_view(hostPort).substr(c + 1), "port");
        hostPort = hostPort.substr(0, c);
      }
      if (hostPort.empty()) fail(text, "host", "missing after '@'; write vrpn:Tracker0@127.0.0.1");
      if (hostPort.find_first_of(" /?&@") != std::string::npos)
        fail(text, "host '" + hostPort + "'", "not a host name or address");
      spec.host = hostPort;
      break;
    }
    case TrackerKind::Hid:
      if (rest.empty()) fail(text, "selector", "missing; write hid:VID:PID, hid:PATH or hid:any (see cavern trackers list)");
      spec.device = rest;
      break;
    case TrackerKind::Replay: break;
  }

  for (const auto& [key, value] : keys) {
    if (spec.kind == TrackerKind::Hid) {
      spec.options[key] = value;
      continue;
    }
    if (key == "timeout") {
      spec.timeout = parseSeconds(text, key, value);
    } else if (key == "multicast" && (spec.kind == TrackerKind::DTrack || spec.kind == TrackerKind::NatNet)) {
      checkAddress(text, key, value);
      spec.multicast = value;
    } else if (key == "bind" && spec.kind != TrackerKind::Vrpn) {
      checkAddress(text, key, value);
      spec.host = value;
    } else if ((key == "body" && (spec.kind == TrackerKind::DTrack || spec.kind == TrackerKind::NatNet)) ||
               (key == "sensor" && spec.kind == TrackerKind::Vrpn)) {
      spec.body = parseId(text, key, value);
    } else {
      const char* allowed = spec.kind == TrackerKind::Vrpn        ? "sensor, timeout"
                            : spec.kind == TrackerKind::OpenTrack ? "bind, timeout"
                                                                  : "body, bind, multicast, timeout";
      fail(text, "option '" + key + "'", std::string("unknown for ") + kind + "; use " + allowed);
    }
  }
  return spec;
}

}  // namespace cavern
