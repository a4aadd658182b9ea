// A scripted HID backend for tests and demos: devices that deliver given reports, vanish, and come back.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cavern/trackers/hid/HidTransport.h"

namespace cavern::hid {

// One step of a scripted device's input stream.
struct ScriptedEvent {
  enum Kind { Report, Timeout, Gone } kind = Report;
  std::vector<uint8_t> bytes;  // Report: the input report as hid_read returns it
  static ScriptedEvent report(std::vector<uint8_t> b) { return {Report, std::move(b)}; }
  static ScriptedEvent timeout() { return {Timeout, {}}; }
  static ScriptedEvent gone() { return {Gone, {}}; }
};

struct ScriptedDevice {
  HidDeviceInfo info;
  std::vector<uint8_t> descriptor;                        // what reportDescriptor() returns
  std::map<uint8_t, std::vector<uint8_t>> featureReports; // id -> id + payload, for getFeatureReport
  std::deque<ScriptedEvent> events;                       // read() pops one per call; empty: Timeout
  // After a Gone event: the device re-enumerates (under path + "#<n>") once this many enumerate()
  // calls have seen it missing, then plays `eventsAfterReplug`. -1: it stays away.
  int replugAfterEnumerations = -1;
  std::deque<ScriptedEvent> eventsAfterReplug;
};

// Single-threaded. Devices share state with the backend, so a test can inspect what was sent.
class ScriptedHidBackend final : public HidBackend {
public:
  // Adds a device; returns its index for the accessors below.
  int plug(ScriptedDevice device);
  void unplug(int index);  // the device vanishes now (reads on an open handle return DeviceGone)

  std::vector<HidDeviceInfo> enumerate(uint16_t vendorId = 0, uint16_t productId = 0) override;
  std::unique_ptr<HidDevice> openPath(const std::string& path) override;
  std::string lastError() const override { return mError; }

  // Feature reports written to device `index` (each: id + payload), oldest first.
  const std::vector<std::vector<uint8_t>>& sentFeatureReports(int index) const;
  int openCount(int index) const;     // successful openPath calls
  int openHandles(int index) const;   // handles currently open (closed ones excluded)
  bool present(int index) const;
  std::string currentPath(int index) const;

  struct State;  // shared with open handles

private:
  std::vector<std::shared_ptr<State>> mDevices;
  std::string mError;
};

}  // namespace cavern::hid
