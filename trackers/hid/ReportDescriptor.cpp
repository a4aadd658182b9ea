// HID report-descriptor parsing (short and long items, global stack, locals, main items) and field access.
#include "cavern/trackers/hid/ReportDescriptor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cavern::hid {
namespace {

constexpr int MAX_COLLECTION_DEPTH = 32;
constexpr int MAX_PUSH_DEPTH = 8;
constexpr std::size_t MAX_MAIN_ITEMS = 1024;
constexpr uint32_t MAX_REPORT_BITS = 4096 * 8;
constexpr std::size_t MAX_USAGES = 1024;

struct Globals {
  uint16_t usagePage = 0;
  int64_t logicalMin = 0, logicalMax = 0, physicalMin = 0, physicalMax = 0;
  bool logicalMaxSet = false, physicalMaxSet = false;
  uint32_t logicalMaxRaw = 0, physicalMaxRaw = 0;  // unsigned data, reinterpreted once the min is known
  int logicalMaxSize = 0, physicalMaxSize = 0;
  int unitExponent = 0;
  uint32_t unit = 0;
  uint32_t reportSize = 0;
  uint32_t reportCount = 0;
  uint8_t reportId = 0;
};

struct Locals {
  std::vector<uint32_t> usages;
  uint32_t usageMinimum = 0, usageMaximum = 0;
  bool haveMin = false, haveMax = false;
};

int64_t signExtend(uint32_t v, int size) {
  switch (size) {
    case 1: return int8_t(v);
    case 2: return int16_t(v);
    case 4: return int32_t(v);
    default: return 0;
  }
}

// A maximum is written as the same bit pattern whether the range is signed or not; read it as the
// kernel does: signed when the minimum is negative, unsigned otherwise (LOGICAL_MAX 0xFF = 255 after
// LOGICAL_MIN 0, as the Android head-tracker descriptor writes it).
int64_t resolveMax(uint32_t raw, int size, int64_t min) { return min < 0 ? signExtend(raw, size) : int64_t(raw); }

uint32_t extend(uint32_t data, int size, uint16_t page) {
  return size == 4 ? data : extendedUsage(page, uint16_t(data));
}

}  // namespace

uint32_t HidField::usageAt(uint32_t i) const noexcept {
  if (usageMinimum || usageMaximum) {
    const uint64_t u = uint64_t(usageMinimum) + i;
    return u > usageMaximum ? usageMaximum : uint32_t(u);
  }
  if (usages.empty()) return 0;
  return usages[std::min<std::size_t>(i, usages.size() - 1)];
}

bool HidField::hasUsage(uint32_t usage) const noexcept {
  if (std::find(usages.begin(), usages.end(), usage) != usages.end()) return true;
  return (usageMinimum || usageMaximum) && usage >= usageMinimum && usage <= usageMaximum;
}

double HidField::toPhysical(int64_t logical) const noexcept {
  if (logicalMax <= logicalMin) return std::numeric_limits<double>::quiet_NaN();
  double v = double(logical);
  if (physicalMin != 0 || physicalMax != 0)
    v = double(physicalMin) +
        (double(logical) - double(logicalMin)) * (double(physicalMax) - double(physicalMin)) /
            (double(logicalMax) - double(logicalMin));
  return v * std::pow(10.0, unitExponent);
}

int64_t HidField::fromPhysical(double value) const noexcept {
  if (logicalMax <= logicalMin || !std::isfinite(value)) return logicalMin;
  double l = value / std::pow(10.0, unitExponent);
  if (physicalMin != 0 || physicalMax != 0) {
    if (physicalMax == physicalMin) return logicalMin;
    l = double(logicalMin) + (l - double(physicalMin)) * (double(logicalMax) - double(logicalMin)) /
                                 (double(physicalMax) - double(physicalMin));
  }
  l = std::clamp(std::round(l), double(logicalMin), double(logicalMax));
  return int64_t(l);
}

const HidField* HidReportDescriptor::find(ReportKind kind, uint32_t usage) const noexcept {
  for (const auto& f : fields)
    if (f.kind == kind && f.hasUsage(usage)) return &f;
  for (const auto& f : fields)
    if (f.kind == kind && !f.isVariable() && f.collectionUsage == usage) return &f;
  return nullptr;
}

std::size_t HidReportDescriptor::reportBytes(ReportKind kind, uint8_t reportId) const noexcept {
  uint32_t bits = 0;
  bool any = false;
  for (const auto& f : fields)
    if (f.kind == kind && f.reportId == reportId) {
      any = true;
      bits = std::max(bits, f.bitOffset + f.bitSize * f.count);
    }
  if (!any) return 0;
  return (bits + 7) / 8 + (usesReportIds ? 1 : 0);
}

uint32_t HidReportDescriptor::applicationUsage() const noexcept {
  for (const auto& c : collections)
    if (c.type == 1) return c.usage;
  return 0;
}

HidDescriptorParse parseHidReportDescriptor(std::span<const uint8_t> bytes) {
  HidDescriptorParse r;
  HidReportDescriptor& d = r.descriptor;
  Globals g;
  std::vector<Globals> stack;
  Locals l;
  std::vector<int> open;  // collection indices, innermost last
  // Next free bit per (kind, report id).
  uint32_t nextBit[3][256] = {};
  bool sawUnnumbered = false;

  auto fail = [&](std::size_t at, const std::string& why) {
    r.ok = false;
    r.error = "report descriptor byte " + std::to_string(at) + ": " + why;
    r.descriptor = HidReportDescriptor{};
    return r;
  };

  std::size_t i = 0;
  while (i < bytes.size()) {
    const std::size_t at = i;
    const uint8_t prefix = bytes[i++];
    if (prefix == 0xFE) {  // long item: size, tag, data (no long items are defined; skip them)
      if (i + 2 > bytes.size()) return fail(at, "truncated long item");
      const std::size_t n = bytes[i];
      i += 2;
      if (i + n > bytes.size()) return fail(at, "truncated long item data");
      i += n;
      continue;
    }
    const int size = (prefix & 3) == 3 ? 4 : (prefix & 3);
    const int type = (prefix >> 2) & 3;
    const int tag = prefix >> 4;
    if (i + std::size_t(size) > bytes.size()) return fail(at, "truncated item");
    uint32_t u = 0;
    for (int k = 0; k < size; ++k) u |= uint32_t(bytes[i + std::size_t(k)]) << (8 * k);
    i += std::size_t(size);
    const int64_t s = signExtend(u, size);

    if (type == 0) {  // main
      if (tag == 8 || tag == 9 || tag == 11) {
        if (d.fields.size() >= MAX_MAIN_ITEMS) return fail(at, "too many main items");
        const ReportKind kind = tag == 8 ? ReportKind::Input : tag == 9 ? ReportKind::Output : ReportKind::Feature;
        if (g.reportSize == 0 || g.reportSize > 32) return fail(at, "report size must be 1..32 bits");
        const uint64_t bits = uint64_t(g.reportSize) * g.reportCount;
        uint32_t& next = nextBit[int(kind)][g.reportId];
        if (next + bits > MAX_REPORT_BITS) return fail(at, "report longer than 4096 bytes");
        if (l.haveMin != l.haveMax) return fail(at, "usage minimum without maximum (or the reverse)");
        if (l.haveMin && l.usageMinimum > l.usageMaximum) return fail(at, "usage minimum above maximum");
        HidField f;
        f.kind = kind;
        f.reportId = g.reportId;
        f.bitOffset = next;
        f.bitSize = g.reportSize;
        f.count = g.reportCount;
        f.flags = u;
        f.usages = std::move(l.usages);
        if (l.haveMin) {
          f.usageMinimum = l.usageMinimum;
          f.usageMaximum = l.usageMaximum;
        }
        f.collectionUsage = open.empty() ? 0 : d.collections[std::size_t(open.back())].usage;
        f.logicalMin = g.logicalMin;
        f.logicalMax = g.logicalMaxSet ? resolveMax(g.logicalMaxRaw, g.logicalMaxSize, g.logicalMin) : 0;
        f.physicalMin = g.physicalMin;
        f.physicalMax = g.physicalMaxSet ? resolveMax(g.physicalMaxRaw, g.physicalMaxSize, g.physicalMin) : 0;
        f.unitExponent = g.unitExponent;
        f.unit = g.unit;
        next += uint32_t(bits);
        if (g.reportId == 0) sawUnnumbered = true;
        if (bits > 0) d.fields.push_back(std::move(f));
      } else if (tag == 10) {  // collection
        if (open.size() >= std::size_t(MAX_COLLECTION_DEPTH)) return fail(at, "collections nested too deep");
        if (d.collections.size() >= MAX_MAIN_ITEMS) return fail(at, "too many collections");
        HidCollection c;
        c.type = uint8_t(u);
        c.usage = l.usages.empty() ? (l.haveMin ? l.usageMinimum : 0) : l.usages.front();
        c.parent = open.empty() ? -1 : open.back();
        d.collections.push_back(c);
        open.push_back(int(d.collections.size()) - 1);
      } else if (tag == 12) {  // end collection
        if (open.empty()) return fail(at, "end collection without a collection");
        open.pop_back();
      } else {
        return fail(at, "unknown main item tag " + std::to_string(tag));
      }
      l = Locals{};  // locals apply to one main item
    } else if (type == 1) {  // global
      switch (tag) {
        case 0: g.usagePage = uint16_t(u); break;
        case 1: g.logicalMin = s; break;
        case 2: g.logicalMaxRaw = u; g.logicalMaxSize = size; g.logicalMaxSet = true; break;
        case 3: g.physicalMin = s; break;
        case 4: g.physicalMaxRaw = u; g.physicalMaxSize = size; g.physicalMaxSet = true; break;
        case 5:  // HID 1.11: a 4-bit two's-complement nibble; wider values are read as signed data
          g.unitExponent = (size <= 1 && u <= 15) ? (u >= 8 ? int(u) - 16 : int(u)) : int(std::clamp<int64_t>(s, -64, 64));
          break;
        case 6: g.unit = u; break;
        case 7: g.reportSize = u; break;
        case 8:
          if (u == 0 || u > 255) return fail(at, "report id must be 1..255");
          g.reportId = uint8_t(u);
          d.usesReportIds = true;
          break;
        case 9:
          if (u > MAX_REPORT_BITS) return fail(at, "report count too large");
          g.reportCount = u;
          break;
        case 10:
          if (stack.size() >= std::size_t(MAX_PUSH_DEPTH)) return fail(at, "push stack too deep");
          stack.push_back(g);
          break;
        case 11:
          if (stack.empty()) return fail(at, "pop without push");
          g = stack.back();
          stack.pop_back();
          break;
        default: return fail(at, "unknown global item tag " + std::to_string(tag));
      }
    } else if (type == 2) {  // local
      switch (tag) {
        case 0:
          if (l.usages.size() >= MAX_USAGES) return fail(at, "too many usages for one item");
          l.usages.push_back(extend(u, size, g.usagePage));
          break;
        case 1: l.usageMinimum = extend(u, size, g.usagePage); l.haveMin = true; break;
        case 2: l.usageMaximum = extend(u, size, g.usagePage); l.haveMax = true; break;
        default: break;  // designators, strings, delimiters: not needed for scaling
      }
    } else {
      return fail(at, "reserved item type");
    }
  }
  if (!open.empty()) return fail(bytes.size(), "collection not closed");
  if (d.usesReportIds && sawUnnumbered) return fail(bytes.size(), "main item before the first report id");
  r.ok = true;
  return r;
}

namespace {

bool locate(std::size_t reportSize, const HidField& f, uint32_t index, bool ids, std::size_t& bit) {
  if (index >= f.count || f.bitSize == 0 || f.bitSize > 32) return false;
  bit = std::size_t(f.bitOffset) + std::size_t(index) * f.bitSize + (ids ? 8 : 0);
  return bit + f.bitSize <= reportSize * 8;
}

}  // namespace

std::optional<int64_t> readField(std::span<const uint8_t> report, const HidField& f, uint32_t index,
                                 bool usesReportIds) noexcept {
  std::size_t bit = 0;
  if (!locate(report.size(), f, index, usesReportIds, bit)) return std::nullopt;
  uint64_t v = 0;
  for (uint32_t k = 0; k < f.bitSize; ++k) {
    const std::size_t b = bit + k;
    v |= uint64_t((report[b / 8] >> (b % 8)) & 1u) << k;
  }
  if (f.isSigned() && f.bitSize < 64 && (v >> (f.bitSize - 1)) & 1u) v |= ~uint64_t(0) << f.bitSize;
  return int64_t(v);
}

bool writeField(std::span<uint8_t> report, const HidField& f, uint32_t index, int64_t value,
                bool usesReportIds) noexcept {
  std::size_t bit = 0;
  if (!locate(report.size(), f, index, usesReportIds, bit)) return false;
  const uint64_t v = uint64_t(value);
  for (uint32_t k = 0; k < f.bitSize; ++k) {
    const std::size_t b = bit + k;
    const uint8_t mask = uint8_t(1u << (b % 8));
    if ((v >> k) & 1u) report[b / 8] |= mask;
    else report[b / 8] &= uint8_t(~mask);
  }
  return true;
}

}  // namespace cavern::hid
