// The HID tracker session: open, start, read, dispatch, and the unplug / re-enumerate / reopen cycle.
#include "cavern/trackers/hid/HidTrackerSession.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace cavern::hid {

HidTrackerSession::HidTrackerSession(HidBackend& backend, HidSelector selector,
                                     std::unique_ptr<HidTrackerDriver> driver, MeasurementSink& sink, Options options)
    : mDriver(std::move(driver)), mSink(sink), mOptions(options),
      mSelector(std::make_shared<HidSelector>(std::move(selector))) {
  HidBackend* b = &backend;
  std::shared_ptr<HidSelector> sel = mSelector;
  mOpener = [b, sel]() -> std::unique_ptr<HidDevice> {
    auto dev = openHidDevice(*b, *sel);
    // Reconnects find the same device again, whatever node it re-enumerates under.
    if (dev) *sel = HidSelector::sameDevice(dev->info());
    return dev;
  };
}

HidTrackerSession::HidTrackerSession(Opener opener, std::unique_ptr<HidTrackerDriver> driver, MeasurementSink& sink,
                                     Options options)
    : mOpener(std::move(opener)), mDriver(std::move(driver)), mSink(sink), mOptions(options) {}

HidTrackerSession::~HidTrackerSession() { close(); }

void HidTrackerSession::tryOpen(double now) {
  if (now < mNextAttempt) return;
  mNextAttempt = now + mOptions.reconnectIntervalSeconds;
  std::unique_ptr<HidDevice> dev = mOpener ? mOpener() : nullptr;
  if (!dev) {
    ++mStats.failedOpens;
    mLastError = "device not found";
    return;
  }
  std::string why;
  if (!mDriver->start(*dev, now, why)) {
    ++mStats.failedOpens;
    mLastError = mDriver->name() + ": " + why;
    return;  // closed here; retried after the interval (the device may still be booting)
  }
  mInfo = dev->info();
  mDevice = std::move(dev);
  mBuffer.assign(std::max<std::size_t>(mDriver->maxReportBytes(), 1), 0);
  mState = State::Running;
  ++mStats.opens;
}

void HidTrackerSession::drop() {
  mDevice.reset();
  mState = State::Waiting;
}

bool HidTrackerSession::poll(double now) {
  if (mState == State::Closed) return false;
  if (!mDevice) {
    tryOpen(now);
    if (!mDevice) return false;
  }
  const HidIo io = mDevice->read(mBuffer, mOptions.readTimeoutMs);
  bool handled = false;
  switch (io.status) {
    case HidStatus::Ok:
      if (io.bytes > 0) {
        ++mStats.reports;
        mDriver->onReport(std::span<const uint8_t>(mBuffer.data(), std::min(io.bytes, mBuffer.size())), now, mSink);
        handled = true;
      }
      break;
    case HidStatus::Timeout: ++mStats.timeouts; break;
    case HidStatus::DeviceGone:
    case HidStatus::Error:
      ++mStats.disconnects;
      mLastError = "device gone: " + mDevice->lastError();
      drop();
      // Re-enumerate at once on the next poll: a replugged device usually reappears within a second.
      mNextAttempt = now;
      return false;
  }
  if (mDevice) mDriver->tick(*mDevice, now);
  return handled;
}

void HidTrackerSession::close() {
  if (mState == State::Closed) return;
  if (mDevice) mDriver->stop(*mDevice);
  mDevice.reset();
  mState = State::Closed;
}

void HidTrackerSession::run(std::stop_token stop) {
  while (!stop.stop_requested()) {
    const bool open = mDevice != nullptr;
    poll(hostSeconds());
    if (!open && !mDevice) {
      // Nothing to block on while waiting for the device: sleep one read timeout.
      std::this_thread::sleep_for(std::chrono::milliseconds(std::max(1, mOptions.readTimeoutMs)));
    }
  }
  close();
}

}  // namespace cavern::hid
