// Private helpers for the track readers: line splitting, field splitting, locale-independent numbers.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "cavern/base/Error.h"

namespace cavern::trackers_detail {

inline bool isSpace(char c) noexcept { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
  return s;
}

// Walks a text line by line ('\n', a trailing '\r' dropped), counting lines from 1; skips a UTF-8 BOM.
class LineReader {
public:
  explicit LineReader(std::string_view text) noexcept : mText(text) {
    if (mText.substr(0, 3) == "\xEF\xBB\xBF") mText.remove_prefix(3);
  }
  // False at the end of the text; otherwise sets `line` and `number` (1-based).
  bool next(std::string_view& line, int& number) noexcept {
    if (mPos >= mText.size()) return false;
    std::size_t end = mText.find('\n', mPos);
    if (end == std::string_view::npos) end = mText.size();
    line = mText.substr(mPos, end - mPos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    mPos = end + 1;
    number = ++mLine;
    return true;
  }

private:
  std::string_view mText;
  std::size_t mPos = 0;
  int mLine = 0;
};

// Splits on one separator character, keeping empty fields ("a,,b" -> 3 fields), each trimmed.
inline void splitOn(std::string_view s, char sep, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t p = s.find(sep, start);
    if (p == std::string_view::npos) {
      out.push_back(trim(s.substr(start)));
      return;
    }
    out.push_back(trim(s.substr(start, p - start)));
    start = p + 1;
  }
}

// Splits on runs of blanks (spaces, tabs).
inline void splitOnBlanks(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isSpace(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !isSpace(s[i])) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
}

enum class NumberStatus { OK, NOT_A_NUMBER, OUT_OF_RANGE };

// Parses the whole field as a decimal number (an optional leading '+' allowed; "nan" and "inf"
// are numbers here, to be rejected as non-finite by the caller). Independent of the C locale.
inline NumberStatus parseNumber(std::string_view s, double& value) noexcept {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return NumberStatus::NOT_A_NUMBER;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::general);
  if (r.ptr != s.data() + s.size()) return NumberStatus::NOT_A_NUMBER;
  if (r.ec == std::errc::result_out_of_range) return NumberStatus::OUT_OF_RANGE;
  if (r.ec != std::errc()) return NumberStatus::NOT_A_NUMBER;
  return NumberStatus::OK;
}

// The shortest text that reads back as `v` exactly (std::to_chars), for messages.
inline std::string numberText(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Quotes a field for a message, shortened when long and with control characters escaped.
inline std::string quoted(std::string_view s) {
  std::string out = "'";
  const std::size_t limit = 40;
  for (std::size_t i = 0; i < s.size() && i < limit; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x20 || c == 0x7F) {
      static const char* HEX = "0123456789abcdef";
      out += "\\x";
      out += HEX[c >> 4];
      out += HEX[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (s.size() > limit) out += "...";
  out += "'";
  return out;
}

// Keeps at most `limit` warnings, then one line saying that later ones are only counted.
inline void addWarning(std::vector<std::string>& warnings, std::size_t limit, std::string message) {
  if (warnings.size() < limit) {
    warnings.push_back(std::move(message));
  } else if (warnings.size() == limit) {
    warnings.push_back("further rejected rows are counted but not listed");
  }
}

// Parses a data row's fields (named by `columns`) into `values`, all three the same length. Returns
// the index of the first field that is not a number, for the caller to report, or values.size() when
// every field is one; then `rejectWhy` names the first field out of the range of double or not
// finite (the row is to be skipped), and is empty when there is none.
inline std::size_t parseRowNumbers(std::span<const std::string_view> fields, std::span<const std::string_view> columns,
                                   std::span<double> values, std::string& rejectWhy) {
  rejectWhy.clear();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const NumberStatus st = parseNumber(fields[i], values[i]);
    if (st == NumberStatus::NOT_A_NUMBER) return i;
    if (rejectWhy.empty()) {
      if (st == NumberStatus::OUT_OF_RANGE)
        rejectWhy = "column " + std::string(columns[i]) + ": " + quoted(fields[i]) + " is out of the range of double";
      else if (!std::isfinite(values[i]))
        rejectWhy = "column " + std::string(columns[i]) + ": non-finite value " + quoted(fields[i]);
    }
  }
  return values.size();
}

// Throws an InputError at `file`:`line`, field `column`, unless `time` (seconds) is after
// `prevTime`, the time of the sample on line `prevLine`.
inline void requireLaterTime(const std::string& file, int line, std::string_view column, double time, double prevTime,
                             int prevLine) {
  if (!(time > prevTime))
    throw InputError(file, line, std::string(column),
                     "time " + numberText(time) + " is not after the previous sample's time " + numberText(prevTime) +
                         " (line " + std::to_string(prevLine) + "); times must increase strictly");
}

}  // namespace cavern::trackers_detail
