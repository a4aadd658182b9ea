// cavern's XML reader (used by the ParaView, VR Juggler, OpenCOVER and MinVR importers): structure, lines, entities, errors.
#include <gtest/gtest.h>

#include <string>

#include "cavern/base/Error.h"
#include "cavern/base/Xml.h"

namespace cavern {
namespace {

// The InputError parseXml throws for `text` (line 0 and an empty message when it does not throw).
struct Thrown {
  int line = 0;
  std::string message;
};
Thrown xmlError(const std::string& text) {
  try {
    parseXml(text, "t.xml");
  } catch (const InputError& e) {
    return {e.line(), e.what()};
  }
  return {};
}

TEST(XmlReader, ElementsAttributesTextAndLines) {
  const std::string text =
      "\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"  // BOM and prolog
      "<?org-vrjuggler-jccl-settings configuration.version=\"3.0\"?>\n"
      "<!DOCTYPE cfg [ <!ELEMENT cfg ANY> ]>\n"
      "<!-- a comment <with> markup -->\n"
      "<cfg a='1' b=\"two\">\n"            // line 5
      "  <item name=\"x\"\n"                // line 6
      "        value=\"3.5\"/>\n"           // attribute on line 7
      "  <item name=\"y\">hello <![CDATA[<raw & text>]]> world</item>\n"  // line 8
      "  <ns:thing/>\n"                     // line 9
      "</cfg>\n";
  const XmlDocument doc = parseXml(text, "t.xml");
  const XmlElement& r = doc.root;
  EXPECT_EQ(r.name, "cfg");
  EXPECT_EQ(r.line, 5);
  EXPECT_EQ(r.path, "/cfg");
  ASSERT_NE(r.attribute("a"), nullptr);
  EXPECT_EQ(r.attribute("a")->value, "1");
  EXPECT_EQ(r.attribute("b")->value, "two");
  EXPECT_EQ(r.attribute("B"), nullptr);
  EXPECT_NE(r.attributeNoCase("B"), nullptr);
  ASSERT_EQ(r.children.size(), 3u);
  const XmlElement& x = r.children[0];
  EXPECT_EQ(x.line, 6);
  EXPECT_EQ(x.attribute("value")->line, 7);
  EXPECT_EQ(x.path, "/cfg/item[1]");
  const XmlElement& y = r.children[1];
  EXPECT_EQ(y.line, 8);
  EXPECT_EQ(y.path, "/cfg/item[2]");
  EXPECT_EQ(y.text, "hello <raw & text> world");
  EXPECT_EQ(r.childrenNamed("item").size(), 2u);
  EXPECT_EQ(r.children[2].name, "ns:thing");
  EXPECT_EQ(r.children[2].localName(), "thing");
  EXPECT_NE(r.child("thing"), nullptr);
  EXPECT_EQ(r.children[2].path, "/cfg/ns:thing");
}

TEST(XmlReader, EntitiesAndCharacterReferencesAreDecoded) {
  const XmlDocument doc = parseXml("<a v=\"&lt;&gt;&amp;&quot;&apos;&#65;&#x42;&#xe9;&#x20AC;\">  x &amp; y  </a>", "t.xml");
  EXPECT_EQ(doc.root.attribute("v")->value, "<>&\"'AB\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(doc.root.trimmedText(), "x & y");
}

TEST(XmlReader, MismatchedEndTagNamesBothLines) {
  const Thrown t = xmlError("<a>\n  <b>\n  </c>\n</a>\n");
  EXPECT_EQ(t.line, 3);
  EXPECT_NE(t.message.find("</c> does not match <b> opened on line 2"), std::string::npos) << t.message;
}

TEST(XmlReader, UnclosedElementNamesTheLineItOpened) {
  const Thrown t = xmlError("<a>\n  <b>\n    text\n");
  EXPECT_EQ(t.line, 2);
  EXPECT_NE(t.message.find("<b> opened on line 2 is never closed"), std::string::npos) << t.message;
}

TEST(XmlReader, MalformedInputIsRejectedWithLineAndReason) {
  struct Case {
    const char* text;
    int line;
    const char* says;
  };
  const Case cases[] = {
      {"<a x=\"1\" x=\"2\"/>", 1, "attribute x appears twice"},
      {"<a>\n&bogus;</a>", 2, "unknown entity &bogus;"},
      {"<a>\nR & D</a>", 2, "write &amp; for a literal '&'"},
      {"<a>&#0;</a>", 1, "not a valid Unicode character"},
      {"<a v=1/>", 1, "must be in quotes"},
      {"<a v=\"x<y\"/>", 1, "a '<' inside the value"},
      {"<a/>\n<b/>", 2, "a second root element <b>"},
      {"<a/>\ntrailing", 2, "text after the end of the root element"},
      {"  \n<!-- only a comment -->\n", 3, "no root element"},
      {"<a>\n<!-- never closed\n</a>", 2, "the comment '<!--' opened on line 2 is never closed"},
      {"<a><![CDATA[ x </a>", 1, "CDATA section opened on line 1 is never closed"},
      {"<a b=\"1\"c=\"2\"/>", 1, "expected whitespace"},
      {"<1a/>", 1, "expected an element name"},
      {"<a", 1, "is never closed with '>'"},
  };
  for (const Case& c : cases) {
    const Thrown t = xmlError(c.text);
    EXPECT_EQ(t.line, c.line) << c.text << " -> " << t.message;
    EXPECT_NE(t.message.find(c.says), std::string::npos) << c.text << " -> " << t.message;
    EXPECT_EQ(t.message.rfind("t.xml", 0), 0u) << t.message;  // the message starts with the file
  }
}

TEST(XmlReader, DeepNestingIsAnErrorNotACrash) {
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "<a>";
  const Thrown t = xmlError(text);
  EXPECT_NE(t.message.find("nested more than"), std::string::npos) << t.message;
}

TEST(XmlReader, AnUnreadableFileIsAnInputError) {
  try {
    readXmlFile("/nonexistent/dir/x.xml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace cavern
