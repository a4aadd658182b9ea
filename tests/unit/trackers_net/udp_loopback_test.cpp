// Loopback tests of the UDP drivers: real sockets on 127.0.0.1 carrying recorded datagrams, truncations and garbage.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "CollectingSink.h"
#include "cavern/base/Error.h"
#include "cavern/trackers/TrackerSpec.h"
#include "cavern/trackers/net/UdpSocket.h"

namespace cavern {
namespace {

const std::string DTRACK_EXAMPLE =
    "fr 21753\r\nts 39596.024831\r\n6dcal 1\r\n"
    "6d 1 [0 1.000][326.848 -187.216 1152.596][0.996 0.000 -0.087 0.000 1.000 0.000 0.087 0.000 0.996]\r\n";

void send(const UdpSocket& out, uint16_t port, const std::string& bytes) {
  ASSERT_TRUE(out.sendTo("127.0.0.1", port, bytes.data(), bytes.size()));
}

TEST(UdpLoopback, DTrackDriverDecodesRecordedDatagramsAndCountsBadOnes) {
  test::CollectingSink sink;
  auto driver = openTrackerDriver(parseTrackerSpec("dtrack:0?body=0"), sink);
  const uint16_t port = driver->localPort();
  ASSERT_NE(port, 0);
  const UdpSocket out = UdpSocket::sender();
  send(out, port, DTRACK_EXAMPLE);
  send(out, port, DTRACK_EXAMPLE.substr(0, DTRACK_EXAMPLE.size() - 20));  // truncated inside the 6d line
  send(out, port, std::string("\x00\xff garbage", 10));
  send(out, port, "fr 21754\nts 39596.034831\n6d 1 [1 1.0][0 0 0][1 0 0 0 1 0 0 0 1]\n");  // body 1: not followed
  send(out, port, DTRACK_EXAMPLE);
  ASSERT_TRUE(sink.waitFor(4));
  // Loopback keeps order and loses nothing this small; the counters say what happened.
  const auto ms = sink.measurements();
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_NEAR(ms[0].trackerFromSensor.position.x, 0.326848, 1e-12);
  EXPECT_NEAR(ms[1].deviceTime, 39596.024831, 1e-9);
  EXPECT_GE(ms[0].arrivalTime, 0.0);
  EXPECT_EQ(sink.rejects().size(), 2u);
  const TrackerDriverStats st = driver->stats();
  EXPECT_EQ(st.packetsReceived, 5u);
  EXPECT_EQ(st.packetsRejected, 2u);
  EXPECT_EQ(st.measurements, 2u);
  EXPECT_NE(driver->describe().find("dtrack udp 127.0.0.1"), std::string::npos);
}

TEST(UdpLoopback, OversizedDatagramIsRejectedNotTruncatedIntoAPose) {
  test::CollectingSink sink;
  auto driver = openTrackerDriver(parseTrackerSpec("opentrack:0"), sink);
  const UdpSocket out = UdpSocket::sender();
  send(out, driver->localPort(), std::string(5000, 'x'));  // bigger than the opentrack driver's buffer
  const uint8_t ok[48] = {0, 0, 0, 0, 0, 0, 0xf8, 0x3f};  // x = 1.5 cm, the rest 0
  ASSERT_TRUE(out.sendTo("127.0.0.1", driver->localPort(), ok, sizeof ok));
  ASSERT_TRUE(sink.waitFor(2));
  ASSERT_EQ(sink.rejects().size(), 1u);
  EXPECT_EQ(sink.rejects()[0], "udp: datagram larger than the protocol allows");
  ASSERT_EQ(sink.measurements().size(), 1u);
  EXPECT_DOUBLE_EQ(sink.measurements()[0].trackerFromSensor.position.x, 0.015);
}

TEST(UdpLoopback, BindingATakenPortFailsWithTheAddressInTheMessage) {
  test::CollectingSink sink;
  const UdpSocket taken = UdpSocket::bind("127.0.0.1", 0);
  // Two receivers on one port would split the stream: the second bind must fail.
  try {
    auto d = openTrackerDriver(parseTrackerSpec("dtrack:" + std::to_string(taken.localPort())), sink);
    FAIL() << "second bind succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(taken.localPort())), std::string::npos);
  }
}

TEST(UdpLoopback, ReplayAndHidAreNotNetworkDrivers) {
  test::CollectingSink sink;
  EXPECT_THROW(openTrackerDriver(parseTrackerSpec("replay:x.csv"), sink), InputError);
  EXPECT_THROW(openTrackerDriver(parseTrackerSpec("hid:any"), sink), InputError);
}

}  // namespace
}  // namespace cavern
