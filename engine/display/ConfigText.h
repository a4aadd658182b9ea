// Private helpers for display-config messages: units, number formatting, nearest-name suggestions.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cavern/math/Types.h"

namespace cavern {
struct JsonValue;
}

namespace cavern::config {

// A length unit a config may declare. Lengths are converted to metres once, at load.
struct LengthUnit {
  std::string_view name;  // "m", "cm", "mm", "in", "ft"
  double toMetres(double v) const noexcept;    // cm, mm: division by 100, 1000 (correctly rounded);
  double fromMetres(double m) const noexcept;  // in, ft: multiplication by 0.0254, 0.3048 (exact definitions)
};

std::optional<LengthUnit> findLengthUnit(std::string_view name) noexcept;
inline constexpr std::string_view UNIT_LIST = "m, cm, mm, in, ft";
// For a unit spelled out ("meters", "inch", "MM"): the unit meant, for "did you mean".
std::optional<std::string_view> unitAlias(std::string_view s) noexcept;

// A number for a message: `significant` digits, shortest form, no "-0", locale-independent.
std::string num(double v, int significant = 6);
// [x, y, z] in the given unit (from metres), 9 significant digits.
std::string vecInUnit(const Vec3d& metres, const LengthUnit& unit);

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
int editDistance(std::string_view a, std::string_view b);
// The nearest of `names` to `s` when close enough to be a likely typo (case-insensitive).
std::optional<std::string> nearestName(std::string_view s, const std::vector<std::string_view>& names);
// "a, b, c" with each name quoted.
std::string quotedList(const std::vector<std::string_view>& names);

// Throws InputError(file, line, path/key, "unknown field ...; did you mean ...? the fields of
// <what> are ...") for the first member of `obj` whose key is not in `allowed`.
void checkFields(const JsonValue& obj, const std::string& file, const std::string& path,
                 const std::vector<std::string_view>& allowed, const std::string& what);

}  // namespace cavern::config
