// Tests of the VRPN client: the documented Pos_Quat payload, stream framing, and a scripted loopback server.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>

#include "CollectingSink.h"
#include "cavern/trackers/TrackerSpec.h"
#include "cavern/trackers/net/TcpSocket.h"
#include "cavern/trackers/net/VrpnProtocol.h"

namespace cavern {
namespace {

// trackers.md section 5: sensor 0, pos (0.1, 1.7, -0.3), identity quaternion (x y z w).
const char* EXAMPLE_HEX =
    "00000000" "00000000" "3fb999999999999a" "3ffb333333333333" "bfd3333333333333"
    "0000000000000000" "0000000000000000" "0000000000000000" "3ff0000000000000";

std::string fromHex(const char* hex) {
  std::string out;
  for (std::size_t i = 0; hex[i] && hex[i + 1]; i += 2) out.push_back(static_cast<char>(std::stoi(std::string(hex + i, 2), nullptr, 16)));
  return out;
}

// The test's own big-endian writer (independent of the library's encoder).
void be32(std::string& s, uint32_t v) {
  for (int i = 3; i >= 0; --i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
std::string message(int32_t type, int32_t sender, uint32_t sec, uint32_t usec, const std::string& payload) {
  std::string s;
  be32(s, static_cast<uint32_t>(24 + payload.size()));
  be32(s, sec);
  be32(s, usec);
  be32(s, static_cast<uint32_t>(sender));
  be32(s, static_cast<uint32_t>(type));
  be32(s, 0);
  s += payload;
  while (s.size() % 8) s.push_back('\0');
  return s;
}
std::string description(int32_t type, int32_t id, const std::string& name) {
  std::string p;
  be32(p, static_cast<uint32_t>(name.size() + 1));
  p += name;
  p.push_back('\0');
  return message(type, id, 0, 0, p);
}
std::string serverCookie() {
  std::string c = "vrpn: ver. 07.35  0";
  c.resize(24, '\0');
  return c;
}
// The server's side of the connection set-up: sender 3 is "Tracker0", sender 0 another device;
// type 5 is Pos_Quat, type 2 velocity (ignored by the client).
std::string serverHello() {
  return serverCookie() + description(-1, 0, "Other") + description(-1, 3, "Tracker0") +
         description(-2, 2, "vrpn_Tracker Velocity") + description(-2, 5, "vrpn_Tracker Pos_Quat");
}

TEST(Vrpn, DocumentedPayloadDecodes) {
  int32_t sensor = -1;
  double pos[3], q[4];
  ASSERT_TRUE(decodeVrpnPosQuat(fromHex(EXAMPLE_HEX), sensor, pos, q));
  EXPECT_EQ(sensor, 0);
  EXPECT_DOUBLE_EQ(pos[0], 0.1);
  EXPECT_DOUBLE_EQ(pos[1], 1.7);
  EXPECT_DOUBLE_EQ(pos[2], -0.3);
  EXPECT_EQ(q[3], 1.0);
  EXPECT_EQ(q[0], 0.0);
  // And the library's encoder writes exactly those bytes.
  const double p0[3] = {0.1, 1.7, -0.3}, q0[4] = {0, 0, 0, 1};
  EXPECT_EQ(encodeVrpnPosQuat(0, p0, q0), fromHex(EXAMPLE_HEX));
  EXPECT_FALSE(decodeVrpnPosQuat(fromHex(EXAMPLE_HEX).substr(0, 63), sensor, pos, q));
}

TEST(Vrpn, StreamDecoderFramesMessagesSplitAnywhere) {
  const std::string stream = serverHello() + message(5, 0, 1, 0, fromHex(EXAMPLE_HEX)) +  // "Other": ignored
                             message(2, 3, 1, 0, std::string(80, '\0')) +                   // velocity: ignored
                             message(5, 3, 1700000000, 500000, fromHex(EXAMPLE_HEX));
  for (std::size_t cut = 0; cut <= stream.size(); cut += 7) {
    VrpnStreamDecoder d("Tracker0", std::nullopt);
    test::CollectingSink sink;
    const auto* b = reinterpret_cast<const uint8_t*>(stream.data());
    ASSERT_TRUE(d.feed(b, cut, 1.0, sink));
    ASSERT_TRUE(d.feed(b + cut, stream.size() - cut, 2.0, sink));
    ASSERT_EQ(sink.measurements().size(), 1u) << cut;
    const TrackerMeasurement m = sink.measurements()[0];
    EXPECT_EQ(m.body, 0u);
    EXPECT_DOUBLE_EQ(m.trackerFromSensor.position.y, 1.7);
    EXPECT_DOUBLE_EQ(m.deviceTime, 1700000000.5);
    EXPECT_TRUE(sink.rejects().empty());
  }
}

TEST(Vrpn, BrokenStreamsAreRejectedOnce) {
  const auto run = [](const std::string& bytes) {
    VrpnStreamDecoder d("Tracker0", std::nullopt);
    test::CollectingSink sink;
    const bool ok = d.feed(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), 0.0, sink);
    EXPECT_FALSE(d.feed(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), 0.0, sink) && !ok);
    return std::make_pair(ok, sink.rejects());
  };
  std::string badCookie = "vrpn: ver. 06.00  0";
  badCookie.resize(24, '\0');
  auto r = run(badCookie);
  EXPECT_FALSE(r.first);
  EXPECT_EQ(r.second.size(), 1u);
  std::string shortLength = serverCookie();
  be32(shortLength, 8);  // length below the header size
  shortLength.append(20, '\0');
  EXPECT_FALSE(run(shortLength).first);
  std::string hugeLength = serverCookie();
  be32(hugeLength, 0x7fffffff);
  hugeLength.append(20, '\0');
  EXPECT_FALSE(run(hugeLength).first);
  std::string badDescription = serverCookie();
  std::string p;
  be32(p, 500);  // name longer than the payload
  p += "Tracker0";
  badDescription += message(-1, 3, 0, 0, p);
  EXPECT_FALSE(run(badDescription).first);
}

TEST(Vrpn, BadTrackerPayloadsAreRejectedAndSkipped) {
  std::string hugePayload = fromHex(EXAMPLE_HEX);
  std::memset(&hugePayload[8], 0x7f, 2);  // x = 0x7f7f9999...: finite but about 1e306 m
  std::string zeroQuat = fromHex(EXAMPLE_HEX);
  std::memset(&zeroQuat[56], 0, 8);
  std::string nanQuat = fromHex(EXAMPLE_HEX);
  std::memset(&nanQuat[32], 0xff, 8);
  const std::string stream = serverHello() + message(5, 3, 0, 0, hugePayload) + message(5, 3, 0, 0, zeroQuat) +
                             message(5, 3, 0, 0, nanQuat) + message(5, 3, 0, 0, fromHex(EXAMPLE_HEX).substr(0, 40)) +
                             message(5, 3, 0, 2000000, fromHex(EXAMPLE_HEX)) + message(5, 3, 9, 0, fromHex(EXAMPLE_HEX));
  VrpnStreamDecoder d("Tracker0", std::nullopt);
  test::CollectingSink sink;
  ASSERT_TRUE(d.feed(reinterpret_cast<const uint8_t*>(stream.data()), stream.size(), 0.0, sink));
  EXPECT_EQ(sink.rejects().size(), 5u);
  ASSERT_EQ(sink.measurements().size(), 1u);
  EXPECT_EQ(sink.measurements()[0].deviceTime, 9.0);
}

// A scripted VRPN server on 127.0.0.1: checks the client's handshake, sends descriptions and
// reports; the second connection (after it sends a broken stream) proves the client reconnects.
TEST(Vrpn, ClientHandshakeAndReportsAgainstAScriptedLoopbackServer) {
  TcpListener server = TcpListener::listen("127.0.0.1", 0);
  const uint16_t port = server.localPort();
  std::atomic<bool> clientCookieOk{false}, clientDescribedItself{false};
  std::atomic<int> connections{0};
  std::thread peer([&] {
    for (int round = 0; round < 2; ++round) {
      TcpStream c = server.accept(5.0);
      if (!c.open()) return;
      ++connections;
      // Read the client's hello: cookie + at least its sender description.
      std::string got;
      char buf[4096];
      while (got.size() < 24 + 32) {
        const TcpStream::Read r = c.read(buf, sizeof buf, 5.0);
        if (r.status != TcpStream::ReadStatus::Data) return;
        got.append(buf, r.size);
      }
      if (round == 0) {
        clientCookieOk = got.substr(0, 19) == "vrpn: ver. 07.35  0";
        clientDescribedItself = got.find(std::string("Tracker0\0", 9)) != std::string::npos &&
                                got.find("vrpn_Tracker Pos_Quat") != std::string::npos;
        const double p1[2] = {0.5, 2.0};
        std::string s = serverHello() + message(5, 3, 100, 250000, fromHex(EXAMPLE_HEX));
        // Sensor 1 at (0.5, 2.0, 0), quaternion (x y z w) = (0, 0.6, 0, 0.8): written by hand.
        std::string p = fromHex("00000001" "00000001");
        const double v[7] = {p1[0], p1[1], 0.0, 0.0, 0.6, 0.0, 0.8};
        for (double d : v) {
          uint64_t bits;
          std::memcpy(&bits, &d, 8);
          be32(p, static_cast<uint32_t>(bits >> 32));
          be32(p, static_cast<uint32_t>(bits));
        }
        s += message(5, 3, 100, 500000, p);
        std::string broken;
        be32(broken, 3);  // impossible length: the client must drop the connection and reconnect
        broken.append(20, '\0');
        s += broken;
        c.writeAll(s.data(), s.size());
      } else {
        const std::string s = serverHello() + message(5, 3, 101, 0, fromHex(EXAMPLE_HEX));
        c.writeAll(s.data(), s.size());
        // Keep the connection open until the client has read it.
        char b[256];
        (void)c.read(b, sizeof b, 2.0);
      }
    }
  });
  test::CollectingSink sink;
  {
    auto driver = openTrackerDriver(parseTrackerSpec("vrpn:Tracker0@127.0.0.1:" + std::to_string(port)), sink);
    ASSERT_TRUE(sink.waitFor(4));  // 2 reports, 1 broken-stream reject, 1 report after reconnecting
    const TrackerDriverStats st = driver->stats();
    EXPECT_GE(st.connections, 2u);
    EXPECT_NE(driver->describe().find("vrpn Tracker0@127.0.0.1"), std::string::npos);
  }
  peer.join();
  EXPECT_TRUE(clientCookieOk);
  EXPECT_TRUE(clientDescribedItself);
  EXPECT_EQ(connections.load(), 2);
  const auto ms = sink.measurements();
  ASSERT_EQ(ms.size(), 3u);
  EXPECT_EQ(ms[0].body, 0u);
  EXPECT_DOUBLE_EQ(ms[0].trackerFromSensor.position.x, 0.1);
  EXPECT_DOUBLE_EQ(ms[0].deviceTime, 100.25);
  EXPECT_EQ(ms[1].body, 1u);
  EXPECT_DOUBLE_EQ(ms[1].trackerFromSensor.position.y, 2.0);
  // (0, 0.6, 0, 0.8) is a turn of 2 acos(0.8) = 73.74 degrees about +y: x goes to (cos, 0, -sin).
  const double a = 2.0 * std::acos(0.8);
  const Vec3d x = ms[1].trackerFromSensor.orientation * Vec3d(1, 0, 0);
  EXPECT_NEAR(x.x, std::cos(a), 1e-12);
  EXPECT_NEAR(x.z, -std::sin(a), 1e-12);
  EXPECT_DOUBLE_EQ(ms[1].deviceTime, 100.5);
  EXPECT_DOUBLE_EQ(ms[2].deviceTime, 101.0);
  ASSERT_EQ(sink.rejects().size(), 1u);
  EXPECT_EQ(sink.rejects()[0], "vrpn: impossible message length");
}

TEST(Vrpn, SensorSelection) {
  const std::string stream = serverHello() + message(5, 3, 0, 0, fromHex(EXAMPLE_HEX));
  VrpnStreamDecoder d("Tracker0", 1u);
  test::CollectingSink sink;
  ASSERT_TRUE(d.feed(reinterpret_cast<const uint8_t*>(stream.data()), stream.size(), 0.0, sink));
  EXPECT_TRUE(sink.measurements().empty());
  EXPECT_TRUE(sink.rejects().empty());
}

}  // namespace
}  // namespace cavern
