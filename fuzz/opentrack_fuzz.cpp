// Fuzz target for the opentrack UDP decoder: a datagram gives one finite unit-quaternion pose or one rejection.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/net/OpenTrackDecoder.h"

#include "CheckingSink.h"

namespace {

using fuzzcheck::CheckingSink;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  CheckingSink sink;
  const bool ok = cavern::decodeOpenTrackDatagram(data, size, 1.0, sink);
  if (ok ? (sink.pushed != 1 || sink.rejected != 0) : (sink.pushed != 0 || sink.rejected != 1)) std::abort();
  if (ok && size != cavern::OPENTRACK_PACKET_SIZE) std::abort();
  return 0;
}
