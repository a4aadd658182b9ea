// A HID report-descriptor parser: items, usage pages, report ids, sizes and counts, logical/physical ranges, units.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace cavern::hid {

enum class ReportKind : uint8_t { Input, Output, Feature };

// An extended usage: page in the high 16 bits, usage id in the low 16 (HID 1.11 section 6.2.2.8).
constexpr uint32_t extendedUsage(uint16_t page, uint16_t id) noexcept { return (uint32_t(page) << 16) | id; }

// One Input, Output or Feature main item: `count` values of `bitSize` bits each.
struct HidField {
  ReportKind kind = ReportKind::Input;
  uint8_t reportId = 0;      // 0 when the descriptor declares no report ids
  uint32_t bitOffset = 0;    // of the first value, from the start of the payload (after the id byte)
  uint32_t bitSize = 0;      // Report Size, 1..32
  uint32_t count = 0;        // Report Count
  uint32_t flags = 0;        // main item data: bit 0 constant, bit 1 variable (else array), bit 2 relative
  std::vector<uint32_t> usages;  // extended usages declared for the item, in order
  uint32_t usageMinimum = 0, usageMaximum = 0;  // an extended usage range (both 0 when none)
  uint32_t collectionUsage = 0;  // extended usage of the innermost enclosing collection (0: none)
  int64_t logicalMin = 0, logicalMax = 0;
  int64_t physicalMin = 0, physicalMax = 0;  // both 0: physical = logical (HID 1.11 6.2.2.7)
  int unitExponent = 0;      // power of ten applied to physical values
  uint32_t unit = 0;         // HID unit code (0x1001 = seconds, SI linear)

  bool isConstant() const noexcept { return flags & 1u; }
  bool isVariable() const noexcept { return flags & 2u; }
  bool isSigned() const noexcept { return logicalMin < 0; }
  // Variable fields: the usage of value i (the last declared usage repeats; ranges count up).
  uint32_t usageAt(uint32_t i) const noexcept;
  bool hasUsage(uint32_t usage) const noexcept;
  // Logical -> physical value times 10^unitExponent (the field's units: rad, rad/s, s). NaN when the
  // logical range is empty.
  double toPhysical(int64_t logical) const noexcept;
  // The inverse, rounded to the nearest logical value and clamped to the logical range.
  int64_t fromPhysical(double value) const noexcept;
};

struct HidCollection {
  uint8_t type = 0;        // 0 physical, 1 application, 2 logical, ...
  uint32_t usage = 0;      // extended usage
  int parent = -1;         // index into collections, -1 at top level
};

struct HidReportDescriptor {
  std::vector<HidField> fields;
  std::vector<HidCollection> collections;
  bool usesReportIds = false;

  // The first field of `kind` that carries `usage`, either as one of its usages (variable fields)
  // or as its enclosing collection's usage (array fields, e.g. a selector's property usage).
  const HidField* find(ReportKind kind, uint32_t usage) const noexcept;
  // Bytes of a report of this kind and id as hid_read/hid_get_feature_report see it (with the id
  // byte when the descriptor uses ids); 0 if no field has that kind and id.
  std::size_t reportBytes(ReportKind kind, uint8_t reportId) const noexcept;
  // The first application collection's usage (page and id), 0 when none.
  uint32_t applicationUsage() const noexcept;
};

struct HidDescriptorParse {
  bool ok = false;
  HidReportDescriptor descriptor;
  std::string error;        // what was wrong and at which byte offset
};

// Limits (a descriptor beyond them is rejected, never walked into unbounded memory):
// 32 nested collections, push depth 8, 1024 main items, 4096-byte reports, 1024 usages per item.
HidDescriptorParse parseHidReportDescriptor(std::span<const uint8_t> bytes);

// Value `index` of `field` from `report` (starting with the id byte when usesReportIds), sign-extended
// when the field is signed; empty when the report is too short or index >= count.
std::optional<int64_t> readField(std::span<const uint8_t> report, const HidField& field, uint32_t index,
                                 bool usesReportIds) noexcept;
// Writes value `index` of `field` into `report` (truncated to bitSize bits); false when out of range.
bool writeField(std::span<uint8_t> report, const HidField& field, uint32_t index, int64_t value,
                bool usesReportIds) noexcept;

}  // namespace cavern::hid
