// Tests of the NatNet 3.x frame decoder on hand-built frames (the PacketClient 3.1 layout), truncations and garbage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "CollectingSink.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/TrackerSpec.h"
#include "cavern/trackers/net/NatNetDecoder.h"
#include "cavern/trackers/net/UdpSocket.h"

namespace cavern {
namespace {

// The test's own little-endian writer.
struct Bytes {
  std::vector<uint8_t> b;
  void i32(uint32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(static_cast<uint8_t>(v >> (8 * k)));
  }
  void i16(uint16_t v) {
    b.push_back(static_cast<uint8_t>(v));
    b.push_back(static_cast<uint8_t>(v >> 8));
  }
  void f32(float f) {
    uint32_t v;
    std::memcpy(&v, &f, 4);
    i32(v);
  }
  void str(const char* s) { b.insert(b.end(), s, s + std::strlen(s) + 1); }
};

struct Body {
  uint32_t id;
  float p[3], q[4];  // q: x y z w
  bool tracked;
};

std::vector<uint8_t> frame(const std::vector<Body>& bodies) {
  Bytes d;
  d.i32(1234);             // frame number
  d.i32(1);                // one marker set
  d.str("Head");
  d.i32(2);                // two markers
  for (int i = 0; i < 6; ++i) d.f32(0.5f * i);
  d.i32(1);                // one legacy unlabelled marker
  for (int i = 0; i < 3; ++i) d.f32(9.0f);
  d.i32(static_cast<uint32_t>(bodies.size()));
  for (const Body& r : bodies) {
    d.i32(r.id);
    for (float v : r.p) d.f32(v);
    for (float v : r.q) d.f32(v);
    d.f32(0.0005f);        // mean marker error
    d.i16(r.tracked ? 1 : 0);
  }
  d.i32(0);                // skeletons (not read)
  Bytes out;
  out.i16(7);
  out.i16(static_cast<uint16_t>(d.b.size()));
  out.b.insert(out.b.end(), d.b.begin(), d.b.end());
  return out.b;
}

TEST(NatNetDecoder, RigidBodiesOfAFrame) {
  const auto f = frame({{3, {0.1f, 1.7f, -0.3f}, {0, 0.6f, 0, 0.8f}, true}, {4, {1, 1, 1}, {0, 0, 0, 1}, false},
                        {5, {0, 2, 0}, {0, 0, 0, 1}, true}});
  test::CollectingSink sink;
  ASSERT_EQ(decodeNatNetPacket(f.data(), f.size(), 3.0, std::nullopt, sink), 2);
  const auto ms = sink.measurements();
  EXPECT_EQ(ms[0].body, 3u);
  EXPECT_NEAR(ms[0].trackerFromSensor.position.y, 1.7, 1e-6);
  const Vec3d x = ms[0].trackerFromSensor.orientation * Vec3d(1, 0, 0);  // 73.74 degrees about +y
  EXPECT_NEAR(x.x, std::cos(2 * std::acos(0.8)), 1e-6);
  EXPECT_NEAR(x.z, -std::sin(2 * std::acos(0.8)), 1e-6);
  EXPECT_EQ(ms[1].body, 5u);  // body 4 was not tracked
  EXPECT_EQ(ms[0].hostTime, 3.0);
  test::CollectingSink one;
  EXPECT_EQ(decodeNatNetPacket(f.data(), f.size(), 3.0, 5u, one), 1);
}

TEST(NatNetDecoder, TruncationsAndGarbageAreRejectedOtherMessagesIgnored) {
  const auto f = frame({{3, {0.1f, 1.7f, -0.3f}, {0, 0, 0, 1}, true}});
  // Cut anywhere before the end of the rigid bodies (the header's byte count then lies).
  for (std::size_t n = 0; n + 4 < f.size(); ++n) {
    test::CollectingSink sink;
    EXPECT_EQ(decodeNatNetPacket(f.data(), n, 0.0, std::nullopt, sink), -1) << n;
    EXPECT_TRUE(sink.measurements().empty());
  }
  // A byte count that is honest about a short frame: rejected too.
  std::vector<uint8_t> shortFrame(f.begin(), f.begin() + 40);
  shortFrame[2] = 36;
  shortFrame[3] = 0;
  test::CollectingSink s1;
  EXPECT_EQ(decodeNatNetPacket(shortFrame.data(), shortFrame.size(), 0.0, std::nullopt, s1), -1);
  const auto nanFrame = frame({{3, {NAN, 0, 0}, {0, 0, 0, 1}, true}});
  const auto zeroQuat = frame({{3, {0, 0, 0}, {0, 0, 0, 0}, true}});
  test::CollectingSink s2, s3, s4;
  EXPECT_EQ(decodeNatNetPacket(nanFrame.data(), nanFrame.size(), 0.0, std::nullopt, s2), -1);
  EXPECT_EQ(decodeNatNetPacket(zeroQuat.data(), zeroQuat.size(), 0.0, std::nullopt, s3), -1);
  const uint8_t serverInfo[8] = {1, 0, 4, 0, 'M', 'o', 't', 0};
  EXPECT_EQ(decodeNatNetPacket(serverInfo, sizeof serverInfo, 0.0, std::nullopt, s4), 0);
  EXPECT_TRUE(s4.rejects().empty());
  // A count far beyond the datagram.
  std::vector<uint8_t> huge = f;
  huge[8] = 0xff;
  huge[9] = 0xff;
  test::CollectingSink s5;
  EXPECT_EQ(decodeNatNetPacket(huge.data(), huge.size(), 0.0, std::nullopt, s5), -1);
}

TEST(NatNetDecoder, LoopbackDriverAndMulticastSpec) {
  const TrackerSpec s = parseTrackerSpec("natnet:1511?bind=0.0.0.0&multicast=239.255.42.99&body=3");
  EXPECT_EQ(s.multicast, "239.255.42.99");
  EXPECT_EQ(s.body.value_or(0), 3u);
  EXPECT_THROW(parseTrackerSpec("opentrack:1?multicast=239.1.1.1"), InputError);
  test::CollectingSink sink;
  auto driver = openTrackerDriver(parseTrackerSpec("natnet:0?body=3"), sink);
  const auto f = frame({{3, {0.1f, 1.7f, -0.3f}, {0, 0, 0, 1}, true}});
  const UdpSocket out = UdpSocket::sender();
  ASSERT_TRUE(out.sendTo("127.0.0.1", driver->localPort(), f.data(), f.size()));
  ASSERT_TRUE(sink.waitFor(1));
  ASSERT_EQ(sink.measurements().size(), 1u);
  EXPECT_NEAR(sink.measurements()[0].trackerFromSensor.position.z, -0.3, 1e-6);
}

}  // namespace
}  // namespace cavern
