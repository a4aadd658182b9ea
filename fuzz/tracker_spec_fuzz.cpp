// Fuzz target for the tracker SPEC parser: any string is a well-formed TrackerSpec or an InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cavern/base/Error.h"
#include "cavern/trackers/TrackerSpec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const cavern::TrackerSpec s = cavern::parseTrackerSpec(text);
    if (s.text != text) std::abort();
    if (!(s.timeout > 0.0 && s.timeout <= 10.0)) std::abort();
    switch (s.kind) {
      case cavern::TrackerKind::Replay:
      case cavern::TrackerKind::Hid:
        if (s.device.empty()) std::abort();
        break;
      case cavern::TrackerKind::Vrpn:
        if (s.device.empty() || s.host.empty()) std::abort();
        break;
      default:
        if (s.host.empty()) std::abort();
        break;
    }
    if (s.kind != cavern::TrackerKind::Hid && !s.options.empty()) std::abort();
    // The parse is a function of the text: a second parse agrees.
    const cavern::TrackerSpec t = cavern::parseTrackerSpec(text);
    if (t.port != s.port || t.host != s.host || t.device != s.device || t.body != s.body) std::abort();
  } catch (const cavern::InputError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
