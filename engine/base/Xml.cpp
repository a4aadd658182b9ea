// The XML reader: a recursive-descent parser that keeps 1-based lines and reports errors as InputError.
#include "cavern/base/Xml.h"

#include <cctype>
#include <fstream>
#include <map>
#include <sstream>

#include "cavern/base/Error.h"

namespace cavern {

namespace {

// Nesting deeper than this is rejected instead of risking the stack (configs nest < 20).
constexpr int MAX_DEPTH = 512;

bool isNameStart(unsigned char c) { return std::isalpha(c) || c == '_' || c == ':' || c >= 0x80; }
bool isNameChar(unsigned char c) { return isNameStart(c) || std::isdigit(c) || c == '-' || c == '.'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

void appendUtf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

class Parser {
public:
  Parser(const std::string& text, std::string file) : mText(text), mFile(std::move(file)) {}

  XmlDocument parse() {
    XmlDocument doc;
    doc.file = mFile;
    if (mText.compare(0, 3, "\xEF\xBB\xBF") == 0) mPos = 3;
    bool haveRoot = false;
    while (true) {
      skipSpace();
      if (atEnd()) break;
      if (lookingAt("<?")) {
        skipProcessingInstruction();
      } else if (lookingAt("<!--")) {
        skipComment();
      } else if (lookingAt("<!DOCTYPE")) {
        if (haveRoot) fail(mLine, "", "a <!DOCTYPE> after the root element; it must come before it");
        skipDoctype();
      } else if (peek() == '<') {
        if (haveRoot)
          fail(mLine, "", "a second root element <" + peekName() + ">; an XML document has exactly one root "
                          "element (wrap both in one, or remove the extra one)");
        parseElement(doc.root, 0);
        haveRoot = true;
      } else {
        fail(mLine, haveRoot ? "/" + doc.root.name : "",
             haveRoot ? "text after the end of the root element </" + doc.root.name + ">"
                      : "text before the root element; an XML file starts with '<'");
      }
    }
    if (!haveRoot) fail(mLine, "", "no root element: the file is empty or holds only comments");
    assignPaths(doc.root, "/" + doc.root.name);
    return doc;
  }

private:
  [[noreturn]] void fail(int line, const std::string& path, const std::string& problem) const {
    throw InputError(mFile, line, path, problem);
  }

  bool atEnd() const { return mPos >= mText.size(); }
  char peek(size_t ahead = 0) const { return mPos + ahead < mText.size() ? mText[mPos + ahead] : '\0'; }
  bool lookingAt(std::string_view s) const { return mText.compare(mPos, s.size(), s) == 0; }
  void advance(size_t n = 1) {
    for (size_t i = 0; i < n && mPos < mText.size(); ++i, ++mPos)
      if (mText[mPos] == '\n') ++mLine;
  }
  void skipSpace() {
    while (!atEnd() && isSpace(peek())) advance();
  }

  std::string peekName() const {
    size_t p = mPos + 1;
    std::string n;
    while (p < mText.size() && isNameChar(static_cast<unsigned char>(mText[p]))) n += mText[p++];
    return n;
  }

  // Skips to just after `terminator`, or fails naming what was left open where.
  void skipPast(std::string_view terminator, int openLine, const std::string& what) {
    const size_t at = mText.find(terminator, mPos);
    if (at == std::string::npos)
      fail(openLine, "", what + " opened on line " + std::to_string(openLine) + " is never closed with '" +
                             std::string(terminator) + "'");
    advance(at + terminator.size() - mPos);
  }

  void skipProcessingInstruction() { skipPast("?>", mLine, "the processing instruction '<?'"); }
  void skipComment() {
    const int line = mLine;
    advance(4);
    skipPast("-->", line, "the comment '<!--'");
  }
  void skipDoctype() {
    const int line = mLine;
    int bracket = 0;
    while (!atEnd()) {
      const char c = peek();
      if (c == '[') ++bracket;
      if (c == ']') --bracket;
      if (c == '>' && bracket <= 0) {
        advance();
        return;
      }
      advance();
    }
    fail(line, "", "the <!DOCTYPE declaration opened on line " + std::to_string(line) + " is never closed with '>'");
  }

  std::string readName(const std::string& path, const char* what) {
    if (atEnd() || !isNameStart(static_cast<unsigned char>(peek()))) {
      std::string got = atEnd() ? "the end of the file" : std::string("'") + peek() + "'";
      fail(mLine, path, std::string("expected ") + what + ", found " + got);
    }
    std::string n;
    while (!atEnd() && isNameChar(static_cast<unsigned char>(peek()))) {
      n += peek();
      advance();
    }
    return n;
  }

  // Decodes one "&...;" at mPos into out.
  void readReference(std::string& out, const std::string& path) {
    const int line = mLine;
    const size_t semi = mText.find(';', mPos);
    if (semi == std::string::npos || semi - mPos > 12)
      fail(line, path, "a '&' that does not start an entity reference; write &amp; for a literal '&'");
    const std::string ref = mText.substr(mPos + 1, semi - mPos - 1);
    advance(semi + 1 - mPos);
    if (ref == "lt") out += '<';
    else if (ref == "gt") out += '>';
    else if (ref == "amp") out += '&';
    else if (ref == "quot") out += '"';
    else if (ref == "apos") out += '\'';
    else if (ref.size() >= 2 && ref[0] == '#') {
      const bool hex = ref[1] == 'x' || ref[1] == 'X';
      const std::string digits = ref.substr(hex ? 2 : 1);
      bool ok = !digits.empty();
      for (char c : digits) ok = ok && (hex ? std::isxdigit(static_cast<unsigned char>(c)) : std::isdigit(static_cast<unsigned char>(c)));
      unsigned long cp = ok ? std::stoul(digits, nullptr, hex ? 16 : 10) : 0;
      if (!ok || cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        fail(line, path, "the character reference &" + ref + "; is not a valid Unicode character");
      appendUtf8(out, cp);
    } else {
      fail(line, path, "unknown entity &" + ref + ";; XML defines only &lt; &gt; &amp; &quot; &apos; "
                       "(and &#N; / &#xH;); write &amp; for a literal '&'");
    }
  }

  void parseElement(XmlElement& e, int depth) {
    if (depth > MAX_DEPTH) fail(mLine, "", "elements nested more than " + std::to_string(MAX_DEPTH) + " deep");
    e.line = mLine;
    advance();  // '<'
    e.name = readName("", "an element name after '<'");
    const std::string here = "<" + e.name + ">";
    // Attributes.
    while (true) {
      const bool hadSpace = !atEnd() && isSpace(peek());
      skipSpace();
      if (atEnd()) fail(e.line, here, "the start tag " + here + " is never closed with '>'");
      if (lookingAt("/>")) {
        advance(2);
        return;
      }
      if (peek() == '>') {
        advance();
        break;
      }
      if (!hadSpace) fail(mLine, here, std::string("expected whitespace, '>' or '/>' in the start tag, found '") + peek() + "'");
      XmlAttribute a;
      a.line = mLine;
      a.name = readName(here, "an attribute name");
      skipSpace();
      if (peek() != '=') fail(mLine, here, "attribute " + a.name + " has no '=' and value (write " + a.name + "=\"...\")");
      advance();
      skipSpace();
      const char quote = peek();
      if (quote != '"' && quote != '\'') fail(mLine, here, "the value of attribute " + a.name + " must be in quotes");
      advance();
      while (true) {
        if (atEnd()) fail(a.line, here, "the value of attribute " + a.name + " is never closed with " + std::string(1, quote));
        const char c = peek();
        if (c == quote) {
          advance();
          break;
        }
        if (c == '<') fail(mLine, here, "a '<' inside the value of attribute " + a.name + "; write &lt;");
        if (c == '&') {
          readReference(a.value, here);
        } else {
          a.value += c;
          advance();
        }
      }
      for (const XmlAttribute& other : e.attributes)
        if (other.name == a.name)
          fail(a.line, here, "attribute " + a.name + " appears twice (first on line " + std::to_string(other.line) + ")");
      e.attributes.push_back(std::move(a));
    }
    // Content.
    while (true) {
      if (atEnd())
        fail(e.line, here, "element " + here + " opened on line " + std::to_string(e.line) + " is never closed (no </" + e.name + ">)");
      if (lookingAt("</")) {
        const int line = mLine;
        advance(2);
        const std::string closing = readName(here, "an element name after '</'");
        if (closing != e.name)
          fail(line, here, "the end tag </" + closing + "> does not match " + here + " opened on line " + std::to_string(e.line));
        skipSpace();
        if (peek() != '>') fail(mLine, here, "the end tag </" + closing + "> is not closed with '>'");
        advance();
        return;
      }
      if (lookingAt("<!--")) {
        skipComment();
      } else if (lookingAt("<![CDATA[")) {
        const int line = mLine;
        advance(9);
        const size_t at = mText.find("]]>", mPos);
        if (at == std::string::npos) fail(line, here, "the CDATA section opened on line " + std::to_string(line) + " is never closed with ']]>'");
        e.text += mText.substr(mPos, at - mPos);
        advance(at + 3 - mPos);
      } else if (lookingAt("<?")) {
        skipProcessingInstruction();
      } else if (lookingAt("<!")) {
        fail(mLine, here, "unexpected '<!' inside " + here + " (only comments and CDATA may start with '<!')");
      } else if (peek() == '<') {
        e.children.emplace_back();
        parseElement(e.children.back(), depth + 1);
      } else if (peek() == '&') {
        readReference(e.text, here);
      } else {
        e.text += peek();
        advance();
      }
    }
  }

  static void assignPaths(XmlElement& e, const std::string& path) {
    e.path = path;
    std::map<std::string, int> total, seen;
    for (const XmlElement& c : e.children) ++total[c.name];
    for (XmlElement& c : e.children) {
      const int k = ++seen[c.name];
      assignPaths(c, path + "/" + c.name + (total[c.name] > 1 ? "[" + std::to_string(k) + "]" : ""));
    }
  }

  const std::string& mText;
  std::string mFile;
  size_t mPos = 0;
  int mLine = 1;
};

bool equalNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

}  // namespace

std::string_view XmlElement::localName() const noexcept {
  const size_t colon = name.find(':');
  return colon == std::string::npos ? std::string_view(name) : std::string_view(name).substr(colon + 1);
}

const XmlAttribute* XmlElement::attribute(std::string_view attrName) const noexcept {
  for (const XmlAttribute& a : attributes)
    if (a.name == attrName) return &a;
  return nullptr;
}

const XmlAttribute* XmlElement::attributeNoCase(std::string_view attrName) const noexcept {
  for (const XmlAttribute& a : attributes)
    if (equalNoCase(a.name, attrName)) return &a;
  return nullptr;
}

const XmlElement* XmlElement::child(std::string_view childName) const noexcept {
  for (const XmlElement& c : children)
    if (c.localName() == childName) return &c;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::childrenNamed(std::string_view childName) const {
  std::vector<const XmlElement*> out;
  for (const XmlElement& c : children)
    if (c.localName() == childName) out.push_back(&c);
  return out;
}

std::string XmlElement::trimmedText() const {
  size_t b = 0, e = text.size();
  while (b < e && isSpace(text[b])) ++b;
  while (e > b && isSpace(text[e - 1])) --e;
  return text.substr(b, e - b);
}

XmlDocument parseXml(const std::string& text, const std::string& fileName) {
  return Parser(text, fileName).parse();
}

XmlDocument readXmlFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the file for reading (check the path and permissions)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseXml(ss.str(), file.string());
}

}  // namespace cavern
