// Tests of the tracker SPEC parser: every kind, defaults, options, and errors that name the bad part.
#include <gtest/gtest.h>

#include "cavern/base/Error.h"
#include "cavern/trackers/TrackerSpec.h"

namespace cavern {
namespace {

std::string errorOf(const std::string& text) {
  try {
    (void)parseTrackerSpec(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrackerSpec, DTrackWithBodyAndBind) {
  const TrackerSpec s = parseTrackerSpec("dtrack:5000?body=1&bind=127.0.0.1");
  EXPECT_EQ(s.kind, TrackerKind::DTrack);
  EXPECT_EQ(s.port, 5000);
  ASSERT_TRUE(s.body.has_value());
  EXPECT_EQ(*s.body, 1u);
  EXPECT_EQ(s.host, "127.0.0.1");
}

TEST(TrackerSpec, DefaultsBindToLoopbackAndEveryBody) {
  const TrackerSpec s = parseTrackerSpec("opentrack:4242");
  EXPECT_EQ(s.kind, TrackerKind::OpenTrack);
  EXPECT_EQ(s.port, 4242);
  EXPECT_EQ(s.host, "127.0.0.1");
  EXPECT_FALSE(s.body.has_value());
  EXPECT_DOUBLE_EQ(s.timeout, 0.05);
  EXPECT_EQ(parseTrackerSpec("dtrack:0?bind=0.0.0.0").host, "0.0.0.0");
}

TEST(TrackerSpec, VrpnDeviceHostPort) {
  TrackerSpec s = parseTrackerSpec("vrpn:Tracker0@127.0.0.1:3884?sensor=2");
  EXPECT_EQ(s.kind, TrackerKind::Vrpn);
  EXPECT_EQ(s.device, "Tracker0");
  EXPECT_EQ(s.host, "127.0.0.1");
  EXPECT_EQ(s.port, 3884);
  EXPECT_EQ(s.body.value_or(99), 2u);
  s = parseTrackerSpec("vrpn:Head@tracker-host");
  EXPECT_EQ(s.host, "tracker-host");
  EXPECT_EQ(s.port, 3883);
}

TEST(TrackerSpec, ReplayKeepsTheWholeFileName) {
  const TrackerSpec s = parseTrackerSpec("replay:/tmp/a?b.csv");
  EXPECT_EQ(s.kind, TrackerKind::Replay);
  EXPECT_EQ(s.device, "/tmp/a?b.csv");
}

TEST(TrackerSpec, HidKeepsItsOptions) {
  const TrackerSpec s = parseTrackerSpec("hid:any?interval=10");
  EXPECT_EQ(s.kind, TrackerKind::Hid);
  EXPECT_EQ(s.device, "any");
  EXPECT_EQ(s.options.at("interval"), "10");
}

TEST(TrackerSpec, ErrorsNameTheBadPart) {
  EXPECT_NE(errorOf("dtrack").find("KIND:"), std::string::npos);
  EXPECT_NE(errorOf("foo:1").find("kind 'foo'"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:70000").find("port '70000'"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:50x0").find("port '50x0'"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?body=one").find("body=one"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?bind=localhost").find("bind=localhost"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?bind=1.2.3").find("bind=1.2.3"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?colour=red").find("option 'colour'"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?body=1&body=2").find("given twice"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?body").find("option 'body'"), std::string::npos);
  EXPECT_NE(errorOf("opentrack:4242?body=1").find("option 'body'"), std::string::npos);
  EXPECT_NE(errorOf("vrpn:127.0.0.1").find("DEVICE@"), std::string::npos);
  EXPECT_NE(errorOf("vrpn:Tracker0@").find("host"), std::string::npos);
  EXPECT_NE(errorOf("vrpn:Tracker0@h:99999").find("port '99999'"), std::string::npos);
  EXPECT_NE(errorOf("replay:").find("file"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?timeout=0").find("timeout=0"), std::string::npos);
  EXPECT_NE(errorOf("dtrack:5000?timeout=nan").find("timeout=nan"), std::string::npos);
}

TEST(TrackerSpec, KindNames) {
  EXPECT_STREQ(trackerKindName(TrackerKind::DTrack), "dtrack");
  EXPECT_STREQ(trackerKindName(TrackerKind::Vrpn), "vrpn");
  EXPECT_NE(trackerSpecHelp().find("dtrack:PORT"), std::string::npos);
}

}  // namespace
}  // namespace cavern
