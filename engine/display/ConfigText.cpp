// Units, message number formatting and typo suggestions for the display-config reader.
#include "ConfigText.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "cavern/base/Error.h"
#include "cavern/base/Json.h"

namespace cavern::config {

double LengthUnit::toMetres(double v) const noexcept {
  if (name == "cm") return v / 100.0;
  if (name == "mm") return v / 1000.0;
  if (name == "in") return v * 0.0254;
  if (name == "ft") return v * 0.3048;
  return v;
}

double LengthUnit::fromMetres(double m) const noexcept {
  if (name == "cm") return m * 100.0;
  if (name == "mm") return m * 1000.0;
  if (name == "in") return m / 0.0254;
  if (name == "ft") return m / 0.3048;
  return m;
}

std::optional<LengthUnit> findLengthUnit(std::string_view name) noexcept {
  for (std::string_view u : {"m", "cm", "mm", "in", "ft"})
    if (name == u) return LengthUnit{u};
  return std::nullopt;
}

static std::string lower(std::string_view s) {
  std::string t;
  for (char c : s) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t;
}

std::optional<std::string_view> unitAlias(std::string_view s) noexcept {
  const std::string t = lower(s);
  struct Alias {
    std::string_view spelled, unit;
  };
  static constexpr Alias ALIASES[] = {
      {"m", "m"}, {"meter", "m"}, {"meters", "m"}, {"metre", "m"}, {"metres", "m"},
      {"cm", "cm"}, {"centimeter", "cm"}, {"centimeters", "cm"}, {"centimetre", "cm"}, {"centimetres", "cm"},
      {"mm", "mm"}, {"millimeter", "mm"}, {"millimeters", "mm"}, {"millimetre", "mm"}, {"millimetres", "mm"},
      {"in", "in"}, {"inch", "in"}, {"inches", "in"}, {"\"", "in"},
      {"ft", "ft"}, {"foot", "ft"}, {"feet", "ft"}, {"'", "ft"}};
  for (const Alias& a : ALIASES)
    if (t == a.spelled) return a.unit;
  return std::nullopt;
}

std::string num(double v, int significant) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, significant);
  return std::string(buf, r.ptr);
}

std::string vecInUnit(const Vec3d& metres, const LengthUnit& unit) {
  return "[" + num(unit.fromMetres(metres.x), 9) + ", " + num(unit.fromMetres(metres.y), 9) + ", " +
         num(unit.fromMetres(metres.z), 9) + "]";
}

int editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::optional<std::string> nearestName(std::string_view s, const std::vector<std::string_view>& names) {
  const std::string t = lower(s);
  int best = 1 << 30;
  std::string_view bestName;
  for (std::string_view n : names) {
    const int d = editDistance(t, lower(n));
    if (d < best) {
      best = d;
      bestName = n;
    }
  }
  // A typo: at most 2 edits, or a third of the longer name for long names.
  const int limit = std::max<int>(2, static_cast<int>(std::max(t.size(), bestName.size()) / 3));
  if (bestName.empty() || best > limit || best >= static_cast<int>(std::max(t.size(), bestName.size())))
    return std::nullopt;
  return std::string(bestName);
}

std::string quotedList(const std::vector<std::string_view>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) s += ", ";
    s += "\"";
    s += names[i];
    s += "\"";
  }
  return s;
}

void checkFields(const JsonValue& obj, const std::string& file, const std::string& path,
                 const std::vector<std::string_view>& allowed, const std::string& what) {
  for (const JsonMember& m : obj.members) {
    if (std::find(allowed.begin(), allowed.end(), m.key) != allowed.end()) continue;
    std::string problem = "unknown field " + jsonQuote(m.key) + ";";
    if (auto near = nearestName(m.key, allowed)) problem += " did you mean \"" + *near + "\"?";
    problem += " the fields of " + what + " are " + quotedList(allowed);
    throw InputError(file, m.line, jsonPointer(path, m.key), problem);
  }
}

}  // namespace cavern::config
