// A small XML reader for configuration files: elements, attributes and text with 1-based source lines.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cavern {

// One attribute as written (entities decoded), with the line its name starts on.
struct XmlAttribute {
  std::string name;   // qualified name as written (prefix:local)
  std::string value;  // entities and character references decoded
  int line = 0;       // 1-based
};

// One element. Character data directly inside it (entities decoded, CDATA verbatim) is
// concatenated into `text`; comments and processing instructions are dropped.
struct XmlElement {
  std::string name;                    // qualified name as written
  std::vector<XmlAttribute> attributes;  // in file order
  std::vector<XmlElement> children;    // in file order
  std::string text;                    // character data directly inside, untrimmed
  int line = 0;                        // 1-based line of the start tag's '<'
  std::string path;                    // e.g. "/COCONFIG/LOCAL[2]/COVER": for messages

  // The name after any "prefix:".
  std::string_view localName() const noexcept;
  // The attribute with this exact name, or null.
  const XmlAttribute* attribute(std::string_view attrName) const noexcept;
  // The attribute with this name compared case-insensitively, or null.
  const XmlAttribute* attributeNoCase(std::string_view attrName) const noexcept;
  // The first child whose local name is `childName`, or null.
  const XmlElement* child(std::string_view childName) const noexcept;
  // All children whose local name is `childName`, in file order.
  std::vector<const XmlElement*> childrenNamed(std::string_view childName) const;
  // `text` without leading and trailing whitespace.
  std::string trimmedText() const;
};

struct XmlDocument {
  std::string file;  // name used in messages
  XmlElement root;
};

// Parses a whole document (optional BOM, prolog, doctype, comments, processing instructions,
// CDATA, the five named entities and numeric character references). Throws InputError
// (file, 1-based line, element path, problem) on any malformed input.
XmlDocument parseXml(const std::string& text, const std::string& fileName);

// Reads and parses a file; an unreadable file is an InputError too.
XmlDocument readXmlFile(const std::filesystem::path& file);

}  // namespace cavern
