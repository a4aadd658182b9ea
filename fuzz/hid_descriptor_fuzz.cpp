// Fuzz target for the HID report-descriptor parser: any bytes parse or fail cleanly; parsed fields stay in bounds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "cavern/trackers/hid/AndroidHeadTracker.h"
#include "cavern/trackers/hid/ReportDescriptor.h"

using namespace cavern::hid;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::span<const uint8_t> bytes(data, size);
  const HidDescriptorParse p = parseHidReportDescriptor(bytes);
  if (!p.ok) {
    if (p.error.empty()) std::abort();  // a failure always says why
    return 0;
  }
  const HidReportDescriptor& d = p.descriptor;
  for (const HidField& f : d.fields) {
    if (f.bitSize < 1 || f.bitSize > 32 || f.count == 0) std::abort();
    const std::size_t n = d.reportBytes(f.kind, f.reportId);
    if (n == 0 || n > 4096 + 1) std::abort();
    // Every value of every field reads from a report of the declared size, and from the input.
    std::vector<uint8_t> report(n, 0);
    if (d.usesReportIds) report[0] = f.reportId;
    for (uint32_t i = 0; i < f.count && i < 64; ++i) {
      const auto v = readField(report, f, i, d.usesReportIds);
      if (!v) std::abort();
      if (!writeField(report, f, i, f.logicalMax, d.usesReportIds)) std::abort();
      (void)readField(bytes, f, i, d.usesReportIds);
    }
    // 32-bit ranges and exponents within +-64 always scale to finite values.
    const double phys = f.toPhysical(f.logicalMax);
    if (f.logicalMax > f.logicalMin && !std::isfinite(phys)) std::abort();
    const int64_t back = f.fromPhysical(phys);
    if (f.logicalMax > f.logicalMin && (back < f.logicalMin || back > f.logicalMax)) std::abort();
  }
  const AndroidLayoutResult l = findAndroidHeadTrackerLayout(d);
  if (l.ok) {
    const std::vector<uint8_t> control = encodeAndroidControl(l.layout, true, true, 0.02);
    if (control.empty()) std::abort();
    const char* why = nullptr;
    if (const auto s = decodeAndroidInput(l.layout, bytes, &why)) {
      for (int i = 0; i < 3; ++i)
        if (!std::isfinite(s->rotationVector[i]) || !std::isfinite(s->angularVelocity[i])) std::abort();
    } else if (!why) {
      std::abort();
    }
  }
  return 0;
}
