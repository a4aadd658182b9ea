// The clock a frame loop runs on: the host's monotonic clock, or a manual one that tests and replays advance.
#pragma once

namespace cavern {

// Seconds on one monotonic time line. waitUntil(t) returns at t or later (at once when t is
// past); the frame scheduler also calls it to "spend" a stage's modelled cost, which a real clock
// has already spent by then and a manual clock jumps over.
class FrameClock {
public:
  virtual ~FrameClock() = default;
  virtual double now() = 0;
  virtual void waitUntil(double t) = 0;
};

// std::chrono::steady_clock in seconds: the host clock live trackers time their poses on
// (cavern::hostSeconds()). waitUntil sleeps, then spins the last half millisecond.
class SteadyFrameClock final : public FrameClock {
public:
  double now() override;
  void waitUntil(double t) override;
};

// Time moves only when told: waitUntil(t) jumps to t if it is later. Never sleeps.
class ManualFrameClock final : public FrameClock {
public:
  explicit ManualFrameClock(double start = 0.0) : mNow(start) {}
  double now() override { return mNow; }
  void waitUntil(double t) override {
    if (t > mNow) mNow = t;
  }
  void advance(double seconds) {
    if (seconds > 0) mNow += seconds;
  }

private:
  double mNow;  // seconds
};

}  // namespace cavern
