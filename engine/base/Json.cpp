// A recursive-descent JSON reader that records where every value starts, and writer helpers.
#include "cavern/base/Json.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

#include "cavern/base/Error.h"

namespace cavern {

std::string_view jsonTypeName(JsonType t) noexcept {
  switch (t) {
    case JsonType::Null: return "null";
    case JsonType::Bool: return "a boolean";
    case JsonType::Number: return "a number";
    case JsonType::String: return "a string";
    case JsonType::Array: return "an array";
    case JsonType::Object: return "an object";
  }
  return "?";
}

const JsonMember* JsonValue::findMember(std::string_view key) const noexcept {
  if (type != JsonType::Object) return nullptr;
  for (const JsonMember& m : members)
    if (m.key == key) return &m;
  return nullptr;
}

const JsonValue* JsonValue::find(std::string_view key) const noexcept {
  const JsonMember* m = findMember(key);
  return m ? &m->value : nullptr;
}

std::string jsonPointer(std::string_view parent, std::string_view key) {
  std::string s(parent);
  s += '/';
  for (char c : key) {
    if (c == '~') s += "~0";
    else if (c == '/') s += "~1";
    else s += c;
  }
  return s;
}

std::string jsonPointer(std::string_view parent, std::size_t index) {
  return std::string(parent) + "/" + std::to_string(index);
}

std::string jsonQuote(std::string_view s) {
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          static const char* HEX = "0123456789abcdef";
          out += "\\u00";
          out += HEX[c >> 4];
          out += HEX[c & 15];
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, r.ptr);
}

namespace {

// Describes a byte for "found ..." in messages.
std::string describeByte(unsigned char c) {
  if (c == '\n') return "a line break";
  if (c == '\t') return "a tab";
  if (c < 0x20 || c == 0x7f) {
    static const char* HEX = "0123456789ABCDEF";
    return std::string("control character 0x") + HEX[c >> 4] + HEX[c & 15];
  }
  if (c >= 0x80) return "a non-ASCII character";
  return std::string("'") + static_cast<char>(c) + "'";
}

class Parser {
public:
  Parser(std::string_view text, const std::string& file) : mText(text), mFile(file) {}

  JsonValue parseDocument() {
    if (mText.size() >= 3 && static_cast<unsigned char>(mText[0]) == 0xEF &&
        static_cast<unsigned char>(mText[1]) == 0xBB && static_cast<unsigned char>(mText[2]) == 0xBF)
      mPos = 3;  // byte-order mark: not part of the text, not a column
    skipWhitespace();
    if (atEnd()) fail("the file is empty: expected a JSON value (a cavern file starts with '{')");
    JsonValue v = parseValue("", 0);
    skipWhitespace();
    if (!atEnd())
      fail("unexpected " + describe() + " after the end of the JSON value; a file holds one value");
    return v;
  }

private:
  bool atEnd() const noexcept { return mPos >= mText.size(); }
  unsigned char peek() const noexcept { return atEnd() ? 0 : static_cast<unsigned char>(mText[mPos]); }

  // Moves one byte on, keeping line and column (columns count code points, not bytes).
  void advance() noexcept {
    const auto c = static_cast<unsigned char>(mText[mPos]);
    ++mPos;
    if (c == '\n') {
      ++mLine;
      mColumn = 1;
    } else if ((c & 0xC0) != 0x80 && c != '\r') {
      ++mColumn;
    }
  }

  std::string describe() const {
    if (atEnd()) return "end of file";
    return describeByte(peek());
  }

  [[noreturn]] void fail(const std::string& problem) const { failAt(mLine, mColumn, problem); }
  [[noreturn]] void failAt(int line, int column, const std::string& problem) const {
    throw InputError(mFile, line, mPath, "column " + std::to_string(column) + ": " + problem);
  }

  void skipWhitespace() {
    while (!atEnd()) {
      const unsigned char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        advance();
      } else if (c == '/' && mPos + 1 < mText.size() && (mText[mPos + 1] == '/' || mText[mPos + 1] == '*')) {
        fail("JSON has no comments; remove the comment (put notes in a \"description\" string)");
      } else {
        return;
      }
    }
  }

  JsonValue parseValue(const std::string& path, int depth) {
    const std::string savedPath = mPath;
    mPath = path;
    if (depth > JSON_MAX_DEPTH)
      fail("nested deeper than " + std::to_string(JSON_MAX_DEPTH) + " levels of arrays and objects");
    JsonValue v;
    v.line = mLine;
    v.column = mColumn;
    const unsigned char c = peek();
    if (c == '{') {
      parseObject(v, path, depth);
    } else if (c == '[') {
      parseArray(v, path, depth);
    } else if (c == '"') {
      v.type = JsonType::String;
      v.text = parseString();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      parseNumber(v);
    } else if (matchWord("true")) {
      v.type = JsonType::Bool;
      v.boolean = true;
    } else if (matchWord("false")) {
      v.type = JsonType::Bool;
      v.boolean = false;
    } else if (matchWord("null")) {
      v.type = JsonType::Null;
    } else if (atEnd()) {
      fail("unexpected end of file: expected a value");
    } else if (c == '\'') {
      fail("strings are written in double quotes (\"...\") in JSON, not single quotes");
    } else if (c == '+' || c == '.') {
      fail("expected a value; JSON numbers start with a digit or '-' (write 0.5, not .5 or +0.5)");
    } else if (matchWordPrefix("NaN") || matchWordPrefix("Infinity")) {
      fail("JSON has no NaN or Infinity; give a finite number");
    } else {
      fail("expected a value (an object, array, string, number, true, false or null), found " + describe());
    }
    mPath = savedPath;
    return v;
  }

  bool matchWordPrefix(std::string_view w) const noexcept { return mText.substr(mPos, w.size()) == w; }

  bool matchWord(std::string_view w) {
    if (!matchWordPrefix(w)) return false;
    const std::size_t end = mPos + w.size();
    if (end < mText.size()) {
      const char n = mText[end];
      if ((n >= 'a' && n <= 'z') || (n >= 'A' && n <= 'Z') || (n >= '0' && n <= '9') || n == '_') return false;
    }
    for (std::size_t i = 0; i < w.size(); ++i) advance();
    return true;
  }

  void parseObject(JsonValue& v, const std::string& path, int depth) {
    v.type = JsonType::Object;
    advance();  // '{'
    skipWhitespace();
    if (peek() == '}') {
      advance();
      return;
    }
    for (;;) {
      skipWhitespace();
      if (peek() != '"') {
        if (peek() == '}') fail("expected a member name after ','; JSON allows no trailing comma");
        fail("expected a member name in double quotes, found " + describe());
      }
      JsonMember m;
      m.line = mLine;
      m.column = mColumn;
      m.key = parseString();
      for (const JsonMember& other : v.members) {
        if (other.key == m.key) {
          mPath = jsonPointer(path, m.key);
          failAt(m.line, m.column, "duplicate key " + jsonQuote(m.key) + " (first given on line " +
                                       std::to_string(other.line) + "); give each key once");
        }
      }
      skipWhitespace();
      if (peek() != ':') fail("expected ':' after member name " + jsonQuote(m.key) + ", found " + describe());
      advance();
      skipWhitespace();
      m.value = parseValue(jsonPointer(path, m.key), depth + 1);
      v.members.push_back(std::move(m));
      skipWhitespace();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == '}') {
        advance();
        return;
      }
      if (atEnd()) fail("unexpected end of file: expected ',' or '}' after object member (an object is not closed)");
      fail("expected ',' or '}' after object member, found " + describe());
    }
  }

  void parseArray(JsonValue& v, const std::string& path, int depth) {
    v.type = JsonType::Array;
    advance();  // '['
    skipWhitespace();
    if (peek() == ']') {
      advance();
      return;
    }
    for (;;) {
      skipWhitespace();
      if (peek() == ']') fail("expected a value after ','; JSON allows no trailing comma");
      v.items.push_back(parseValue(jsonPointer(path, v.items.size()), depth + 1));
      skipWhitespace();
      if (peek() == ',') {
        advance();
        continue;
      }
      if (peek() == ']') {
        advance();
        return;
      }
      if (atEnd()) fail("unexpected end of file: expected ',' or ']' after array element (an array is not closed)");
      fail("expected ',' or ']' after array element, found " + describe());
    }
  }

  unsigned readHex4() {
    unsigned u = 0;
    for (int i = 0; i < 4; ++i) {
      const unsigned char c = peek();
      unsigned d;
      if (c >= '0' && c <= '9') d = c - '0';
      else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
      else fail("\\u must be followed by 4 hexadecimal digits, found " + describe());
      u = u * 16 + d;
      advance();
    }
    return u;
  }

  static void appendUtf8(std::string& s, unsigned cp) {
    if (cp < 0x80) {
      s += static_cast<char>(cp);
    } else if (cp < 0x800) {
      s += static_cast<char>(0xC0 | (cp >> 6));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      s += static_cast<char>(0xE0 | (cp >> 12));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      s += static_cast<char>(0xF0 | (cp >> 18));
      s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  // Copies one raw UTF-8 sequence starting at a byte >= 0x80, checking it is well formed
  // (shortest form, no surrogates, at most U+10FFFF).
  void copyUtf8Sequence(std::string& out) {
    const unsigned char c = peek();
    int n;
    unsigned cp;
    if (c >= 0xC2 && c <= 0xDF) { n = 1; cp = c & 0x1F; }
    else if (c >= 0xE0 && c <= 0xEF) { n = 2; cp = c & 0x0F; }
    else if (c >= 0xF0 && c <= 0xF4) { n = 3; cp = c & 0x07; }
    else fail("invalid UTF-8 in a string (byte 0x" + hexByte(c) + "); save the file as UTF-8");
    if (mPos + n >= mText.size())
      fail("invalid UTF-8 in a string (truncated sequence); save the file as UTF-8");
    for (int i = 1; i <= n; ++i) {
      const auto b = static_cast<unsigned char>(mText[mPos + i]);
      if ((b & 0xC0) != 0x80) fail("invalid UTF-8 in a string (bad continuation byte); save the file as UTF-8");
      cp = (cp << 6) | (b & 0x3F);
    }
    const unsigned minimum = n == 1 ? 0x80 : n == 2 ? 0x800 : 0x10000;
    if (cp < minimum || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
      fail("invalid UTF-8 in a string (overlong, surrogate or out-of-range sequence); save the file as UTF-8");
    for (int i = 0; i <= n; ++i) {
      out += mText[mPos];
      advance();
    }
  }

  static std::string hexByte(unsigned char c) {
    static const char* HEX = "0123456789ABCDEF";
    return std::string{HEX[c >> 4], HEX[c & 15]};
  }

  std::string parseString() {
    const int startLine = mLine, startColumn = mColumn;
    advance();  // opening quote
    std::string out;
    for (;;) {
      if (atEnd())
        failAt(startLine, startColumn, "unterminated string: no closing '\"' before the end of the file");
      const unsigned char c = peek();
      if (c == '"') {
        advance();
        return out;
      }
      if (c == '\\') {
        advance();
        const unsigned char e = peek();
        if (atEnd()) fail("unterminated string: no closing '\"' before the end of the file");
        switch (e) {
          case '"': out += '"'; advance(); break;
          case '\\': out += '\\'; advance(); break;
          case '/': out += '/'; advance(); break;
          case 'b': out += '\b'; advance(); break;
          case 'f': out += '\f'; advance(); break;
          case 'n': out += '\n'; advance(); break;
          case 'r': out += '\r'; advance(); break;
          case 't': out += '\t'; advance(); break;
          case 'u': {
            const int escLine = mLine, escColumn = mColumn - 1;
            advance();
            unsigned cp = readHex4();
            if (cp >= 0xDC00 && cp <= 0xDFFF)
              failAt(escLine, escColumn, "unpaired low surrogate \\u" + hex4(cp) +
                                             "; a low surrogate must follow a high one (\\uD800-\\uDBFF)");
            if (cp >= 0xD800 && cp <= 0xDBFF) {
              if (!(peek() == '\\' && mPos + 1 < mText.size() && mText[mPos + 1] == 'u'))
                failAt(escLine, escColumn, "unpaired high surrogate \\u" + hex4(cp) +
                                               "; it must be followed by a low surrogate \\uDC00-\\uDFFF");
              advance();
              advance();
              const unsigned lo = readHex4();
              if (!(lo >= 0xDC00 && lo <= 0xDFFF))
                failAt(escLine, escColumn, "high surrogate \\u" + hex4(cp) + " followed by \\u" + hex4(lo) +
                                               ", not by a low surrogate \\uDC00-\\uDFFF");
              cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
            }
            appendUtf8(out, cp);
            break;
          }
          default:
            fail("unknown escape '\\" + std::string(1, static_cast<char>(e)) +
                 "' in a string; JSON has \\\" \\\\ \\/ \\b \\f \\n \\r \\t and \\uXXXX");
        }
        continue;
      }
      if (c < 0x20) fail(describeByte(c) + " inside a string; write it as an escape (\\n, \\t, \\u00XX)");
      if (c >= 0x80) {
        copyUtf8Sequence(out);
        continue;
      }
      out += static_cast<char>(c);
      advance();
    }
  }

  static std::string hex4(unsigned u) {
    static const char* HEX = "0123456789ABCDEF";
    return std::string{HEX[(u >> 12) & 15], HEX[(u >> 8) & 15], HEX[(u >> 4) & 15], HEX[u & 15]};
  }

  void parseNumber(JsonValue& v) {
    const int startLine = mLine, startColumn = mColumn;
    const std::size_t start = mPos;
    auto isDigit = [this] { return peek() >= '0' && peek() <= '9'; };
    auto bad = [&](const std::string& why) {
      std::size_t end = mPos;
      while (end < mText.size() && std::string_view("+-.eE0123456789abcdefxABCDEFX").find(mText[end]) != std::string_view::npos)
        ++end;
      failAt(startLine, startColumn, "invalid number \"" + std::string(mText.substr(start, end - start)) + "\": " + why);
    };
    if (peek() == '-') advance();
    if (!isDigit()) bad("a digit must follow '-'");
    int intDigits = 0, leadingZeros = 0;
    bool seenNonZero = false;
    if (peek() == '0') {
      advance();
      if (isDigit()) bad("JSON numbers have no leading zeros");
      if (peek() == 'x' || peek() == 'X') bad("JSON has no hexadecimal numbers");
    } else {
      while (isDigit()) {
        seenNonZero = true;
        ++intDigits;
        advance();
      }
    }
    if (peek() == '.') {
      advance();
      if (!isDigit()) bad("a digit must follow the decimal point");
      while (isDigit()) {
        if (!seenNonZero) {
          if (peek() == '0') ++leadingZeros;
          else seenNonZero = true;
        }
        advance();
      }
    }
    long long exponent = 0;
    if (peek() == 'e' || peek() == 'E') {
      advance();
      bool negative = false;
      if (peek() == '+' || peek() == '-') {
        negative = peek() == '-';
        advance();
      }
      if (!isDigit()) bad("a digit must follow the exponent 'e'");
      while (isDigit()) {
        if (exponent < 100000000) exponent = exponent * 10 + (peek() - '0');
        advance();
      }
      if (negative) exponent = -exponent;
    }
    v.type = JsonType::Number;
    v.text = std::string(mText.substr(start, mPos - start));
    const char* first = v.text.data();
    const char* last = first + v.text.size();
    double value = 0.0;
    // from_chars is locale-independent and correctly rounded; it does not accept a leading '+'.
    const auto r = std::from_chars(first, last, value, std::chars_format::general);
    if (r.ec == std::errc::result_out_of_range) {
      // Overflow or underflow: decide by the decimal order of magnitude of the token.
      const long long order = intDigits > 0 ? intDigits - 1 + exponent : -(leadingZeros + 1) + exponent;
      if (seenNonZero && order > 0)
        failAt(startLine, startColumn, "the number " + v.text + " is beyond the range of a double (about 1.8e308)");
      value = v.text[0] == '-' ? -0.0 : 0.0;  // below the smallest subnormal: a signed zero
    } else if (r.ec != std::errc() || r.ptr != last) {
      bad("not a number");
    }
    v.number = value;
  }

  std::string_view mText;
  const std::string& mFile;
  std::size_t mPos = 0;
  int mLine = 1;
  int mColumn = 1;
  std::string mPath;  // JSON pointer of the value being read, for messages
};

}  // namespace

JsonValue parseJson(std::string_view text, const std::string& fileName) {
  Parser p(text, fileName);
  return p.parseDocument();
}

}  // namespace cavern
