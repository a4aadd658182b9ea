// Clock mapping against synthetic device clocks with known offset, drift, delay jitter, counter wrap and jumps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "cavern/trackers/ClockMapper.h"
#include "cavern/trackers/Measurement.h"

namespace cavern {
namespace {

// A device whose clock reads device = (host - offset) / (1 + drift) (so host = device (1 + drift)
// + offset), reporting every period; each report arrives after minDelay plus exponential jitter
// and, when latency > 0, says it left the device `latency` after the measurement.
struct SyntheticDevice {
  long double offset = 1234.5L, drift = 50e-6L;
  double period = 1.0 / 60.0, minDelay = 0.002, meanJitter = 0.004, latency = 0.0;
  std::mt19937_64 rng{42};
  long double hostOf(long double device) const { return device * (1 + drift) + offset; }
  long double deviceOf(long double host) const { return (host - offset) / (1 + drift); }
};

TEST(ClockMapper, MapsOffsetAndDriftUnderJitterToTheMinimumDelay) {
  SyntheticDevice dev;
  ClockMapper map;
  std::exponential_distribution<double> jitter(1.0 / dev.meanJitter);
  double worst = 0.0;
  for (int k = 0; k < 60 * 60; ++k) {  // one minute at 60 Hz
    const long double hostMeasured = 5000.0L + k * dev.period;
    const long double device = dev.deviceOf(hostMeasured);
    const long double arrival = hostMeasured + dev.minDelay + jitter(dev.rng);
    map.observe(double(device), double(arrival), TrackerMeasurement::NONE);
    if (k > 60 * 10) {  // after 10 s: the drift is fitted
      // The mapping lands on the measurement time plus the smallest transport delay (which no
      // one-way clock can tell from the offset): error against that.
      const double err = double(map.toHost(double(device)) - (hostMeasured + dev.minDelay));
      worst = std::max(worst, std::fabs(err));
    }
  }
  EXPECT_LT(worst, 0.5e-3);
  EXPECT_NEAR(map.drift(), 50e-6, 10e-6);
  EXPECT_TRUE(map.synced());
}

TEST(ClockMapper, ReportedLatencyIsTakenOut) {
  SyntheticDevice dev;
  dev.latency = 0.015;  // DTrack ts2: 15 ms from exposure to sending
  ClockMapper map;
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    const long double hostMeasured = 100.0L + k * dev.period;
    const long double device = dev.deviceOf(hostMeasured);
    const long double arrival = hostMeasured + dev.latency + dev.minDelay + 0.001 * (k % 5);
    map.observe(double(device), double(arrival), dev.latency);
    if (k > 300) worst = std::max(worst, std::fabs(double(map.toHost(double(device)) - hostMeasured - dev.minDelay)));
  }
  EXPECT_LT(worst, 0.2e-3);
  EXPECT_NEAR(map.lastDelay(), dev.latency + 0.001 * (599 % 5), 0.5e-3);
}

TEST(ClockMapper, ThirtyTwoBitMicrosecondCounterWrapsSeamlessly) {
  // The Rift's counter: microseconds modulo 2^32 (4294.967296 s). Start 3 s before the wrap.
  ClockMapperOptions o;
  o.wrapPeriod = 4294.967296;
  ClockMapper map(o);
  const uint64_t start = (uint64_t(1) << 32) - 3'000'000;
  double worst = 0.0;
  for (int k = 0; k < 1000 * 6; ++k) {  // 1 kHz for 6 s
    const uint64_t us = start + uint64_t(k) * 1000;
    const double device = double(uint32_t(us)) * 1e-6;
    const double host = 77.0 + k * 1e-3;
    map.observe(device, host + 0.001, TrackerMeasurement::NONE);
    worst = std::max(worst, std::fabs(map.toHost(device) - (host + 0.001)));
  }
  EXPECT_EQ(map.wraps(), 1u);
  EXPECT_EQ(map.resyncs(), 0u);
  EXPECT_LT(worst, 1e-6);
  // A late report from just before the wrap still maps before it.
  const double before = double(uint32_t(start + 2'999'000)) * 1e-6;
  EXPECT_NEAR(map.toHost(before), 77.0 + 2.999 + 0.001, 1e-6);
}

TEST(ClockMapper, AClockJumpRestartsTheMapping) {
  ClockMapper map;
  // 6 s of history: settled (jump detection starts once the drift fit has minDriftSpan).
  for (int k = 0; k < 600; ++k) map.observe(10.0 + k * 0.01, 500.0 + k * 0.01 + 0.002, TrackerMeasurement::NONE);
  EXPECT_NEAR(map.toHost(12.0), 502.002, 1e-9);
  // The device rebooted: its clock restarts at 0 while the host goes on.
  for (int k = 0; k < 300; ++k) map.observe(k * 0.01, 506.0 + k * 0.01 + 0.002, TrackerMeasurement::NONE);
  EXPECT_GE(map.resyncs(), 1u);
  EXPECT_NEAR(map.toHost(2.0), 508.002, 1e-9);
}

TEST(ClockMapper, SingleStalledReportsDoNotMoveTheMapping) {
  ClockMapper map;
  for (int k = 0; k < 600; ++k) {
    const double stall = (k % 97 == 0) ? 0.8 : 0.0;  // a report held up 0.8 s now and then
    map.observe(k * 0.01, 50.0 + k * 0.01 + 0.003 + stall, TrackerMeasurement::NONE);
  }
  EXPECT_EQ(map.resyncs(), 0u);
  EXPECT_NEAR(map.toHost(5.0), 55.003, 1e-9);
}

}  // namespace
}  // namespace cavern
