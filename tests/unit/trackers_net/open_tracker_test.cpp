// Tests of openTracker: a DTrack loopback stream through the LiveSource, and replay: specs.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "cavern/base/Error.h"
#include "cavern/trackers/TrackerSpec.h"
#include "cavern/trackers/net/LiveTracker.h"
#include "cavern/trackers/net/UdpSocket.h"

namespace cavern {
namespace {

TEST(OpenTracker, DTrackStreamBecomesALivePoseOfTheChosenBody) {
  TrackerOpenOptions o;
  o.live.filter.enabled = false;
  o.live.prediction.model = PredictionModel::None;
  o.live.clock = MeasurementClock::Host;
  auto source = openTracker(parseTrackerSpec("dtrack:0?body=2"), o);
  auto* live = dynamic_cast<LiveTracker*>(source.get());
  ASSERT_NE(live, nullptr);
  const UdpSocket out = UdpSocket::sender();
  const std::string p = "fr 1\n6d 2 [0 1.0][9 9 9][1 0 0 0 1 0 0 0 1][2 1.0][100 1700 -300][1 0 0 0 1 0 0 0 1]\n";
  PoseSample s;
  // Poll until the datagram has been through the driver thread (bounded; not a timing assertion).
  for (int i = 0; i < 500 && !s.valid; ++i) {
    ASSERT_TRUE(out.sendTo("127.0.0.1", live->driver().localPort(), p.data(), p.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    s = source->sample(hostSeconds());
  }
  ASSERT_TRUE(s.valid);
  EXPECT_NEAR(s.pose.position.x, 0.1, 1e-12);
  EXPECT_NEAR(s.pose.position.y, 1.7, 1e-12);
  EXPECT_NEAR(s.pose.position.z, -0.3, 1e-12);
  EXPECT_EQ(live->live().liveStats().otherBodies, 0u);  // the driver already selects body 2
  EXPECT_NE(source->describe().find("dtrack udp"), std::string::npos);
}

TEST(OpenTracker, ReplaySpecGivesAReplaySourceAndMissingFilesFail) {
  EXPECT_THROW(openTracker(parseTrackerSpec("replay:/nonexistent/track.csv")), InputError);
  auto r = openTracker(parseTrackerSpec(std::string("replay:") + CAVERN_SOURCE_DIR + "/trackers/data/default_track.csv"));
  EXPECT_TRUE(r->sample(0.0).valid);
  // hid: goes to the HID drivers: a selector that names no device form is refused there.
  EXPECT_THROW(openTracker(parseTrackerSpec("hid:not-a-selector")), Error);
}

}  // namespace
}  // namespace cavern
