// cavern's own small JSON reader (and writer helpers) that keeps the line and column of every value.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cavern {

enum class JsonType { Null, Bool, Number, String, Array, Object };

// "null", "a boolean", "a number", "a string", "an array", "an object": for messages.
std::string_view jsonTypeName(JsonType t) noexcept;

struct JsonMember;

// One parsed JSON value with where it starts in the text. Plain data: read the field that
// matches `type`.
struct JsonValue {
  JsonType type = JsonType::Null;
  bool boolean = false;             // Bool
  double number = 0.0;              // Number, the nearest double (round to nearest even)
  std::string text;                 // String: the UTF-8 value; Number: the token as written
  std::vector<JsonValue> items;     // Array, in order
  std::vector<JsonMember> members;  // Object, in file order; keys are unique
  int line = 0;                     // 1-based line of the value's first character
  int column = 0;                   // 1-based column (in UTF-8 code points) of that character

  bool isNull() const noexcept { return type == JsonType::Null; }
  bool isBool() const noexcept { return type == JsonType::Bool; }
  bool isNumber() const noexcept { return type == JsonType::Number; }
  bool isString() const noexcept { return type == JsonType::String; }
  bool isArray() const noexcept { return type == JsonType::Array; }
  bool isObject() const noexcept { return type == JsonType::Object; }

  // The member named `key` of an object (nullptr when absent or not an object).
  const JsonMember* findMember(std::string_view key) const noexcept;
  const JsonValue* find(std::string_view key) const noexcept;
};

// One "key": value pair of an object, with where its key starts.
struct JsonMember {
  std::string key;
  JsonValue value;
  int line = 0;    // 1-based line of the key's opening quote
  int column = 0;  // 1-based column of the key's opening quote
};

// Parses one complete JSON text (RFC 8259; a leading UTF-8 byte-order mark is skipped).
// Strings: all escapes including \uXXXX and surrogate pairs, decoded to UTF-8; raw control
// characters, unpaired surrogates and invalid UTF-8 are errors. Numbers: the JSON grammar only
// (no leading '+', leading zeros, NaN or Infinity), converted locale-independently; a number
// beyond the range of a double is an error, one below it becomes a signed zero. Duplicate keys
// in one object and nesting deeper than JSON_MAX_DEPTH are errors.
// Throws InputError(fileName, line, JSON pointer of the value being read, "column N: problem").
JsonValue parseJson(std::string_view text, const std::string& fileName);

inline constexpr int JSON_MAX_DEPTH = 256;

// JSON pointers (RFC 6901): parent + "/" + key with '~' -> "~0" and '/' -> "~1"; the root is "".
std::string jsonPointer(std::string_view parent, std::string_view key);
std::string jsonPointer(std::string_view parent, std::size_t index);

// Writer helpers. jsonQuote: the string as a JSON string literal (quotes, escapes for '"', '\\'
// and control characters; other UTF-8 passes through). jsonNumber: 17 significant digits,
// locale-independent, reads back to the same double bit for bit; non-finite values become "null".
std::string jsonQuote(std::string_view s);
std::string jsonNumber(double v);

}  // namespace cavern
