// Fuzz target for the NatNet 3.x frame decoder: any datagram gives finite unit-quaternion rigid bodies or one rejection.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "cavern/trackers/net/NatNetDecoder.h"

#include "CheckingSink.h"

namespace {

using fuzzcheck::CheckingSink;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  CheckingSink sink;
  const int n = cavern::decodeNatNetPacket(data, size, 1.0, std::nullopt, sink);
  if (n < 0 ? (sink.rejected != 1 || sink.pushed != 0) : (sink.rejected != 0 || sink.pushed != n)) std::abort();
  return 0;
}
