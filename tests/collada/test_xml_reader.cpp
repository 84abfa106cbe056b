// The XML reader under the COLLADA loader: what it accepts, what it keeps, and how each kind
// of malformed document is reported (kind, line, detail).
#include <catch2/catch.hpp>
#include <string>

#include "xml_document.h"

using mcl::engine::xml::Document;
using mcl::engine::xml::Element;
using mcl::engine::xml::XmlError;

namespace {

const Element* parsed(Document& doc, const std::string& text) {
  INFO(text);
  REQUIRE(doc.parse(text.data(), text.size()));
  return doc.rootElement();
}

struct Failure {
  XmlError error;
  int line;
  std::string detail;
};

Failure failure(const std::string& text) {
  Document doc;
  INFO(text);
  REQUIRE_FALSE(doc.parse(text.data(), text.size()));
  CHECK(doc.rootElement() == nullptr);
  return {doc.error(), doc.errorLine(), doc.errorDetail()};
}

std::string textOf(const Element* e) {
  std::string joined;
  for (auto* n = e->firstChild(); n; n = n->nextSibling())
    if (n->isText()) joined += n->value();
  return joined;
}

}  // namespace

TEST_CASE("xml reader: elements, attributes, lines and the tree", "[xml]") {
  Document doc;
  const Element* root = parsed(doc,
                               "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
                               "<!-- made by hand -->\n"
                               "<COLLADA version='1.4.1' xmlns=\"http://www.collada.org/2005/11/COLLADASchema\">\n"
                               "  <asset><unit meter=\"0.01\"/>\n"
                               "    <up_axis>Z_UP</up_axis></asset>\n"
                               "  <library_geometries/>\n"
                               "</COLLADA>\n");
  REQUIRE(root);
  CHECK(std::string(root->name()) == "COLLADA");
  CHECK(root->line() == 3);
  CHECK(std::string(root->attribute("version")) == "1.4.1");
  CHECK(root->attribute("missing") == nullptr);
  const Element* asset = root->firstChildElement();
  REQUIRE(asset);
  CHECK(std::string(asset->name()) == "asset");
  CHECK(asset->parent() == root);
  CHECK(root->parent() == nullptr);
  CHECK(std::string(asset->firstChildElement("unit")->attribute("meter")) == "0.01");
  const Element* up = asset->firstChildElement("up_axis");
  REQUIRE(up);
  CHECK(up->line() == 5);
  CHECK(textOf(up) == "Z_UP");
  CHECK(asset->nextSiblingElement("library_geometries") == root->firstChildElement("library_geometries"));
  CHECK(asset->nextSiblingElement("nothing") == nullptr);
  // Whitespace between elements is not text.
  CHECK(root->firstChild() == asset);
}

TEST_CASE("xml reader: entities, character references, CDATA and line ends", "[xml]") {
  Document doc;
  const Element* root =
      parsed(doc, "\xEF\xBB\xBF<a t=\"x &amp; y&#x20;&lt;&#65;&gt;\" u='&quot;&apos;'>1 &lt; 2\r\n"
                  "<![CDATA[<not markup> & raw]]><!-- gone -->tail&#233;</a>");
  REQUIRE(root);
  CHECK(std::string(root->attribute("t")) == "x & y <A>");
  CHECK(std::string(root->attribute("u")) == "\"'");
  CHECK(textOf(root) == "1 < 2\n<not markup> & rawtail\xC3\xA9");
}

TEST_CASE("xml reader: every malformed document is refused with its kind and line", "[xml]") {
  CHECK(failure("").error == XmlError::EmptyDocument);
  CHECK(failure("  <!-- only a comment -->\n").error == XmlError::EmptyDocument);

  Failure f = failure("<a>\n<b>\n</c>\n</a>");
  CHECK(f.error == XmlError::MismatchedElement);
  CHECK(f.line == 3);
  CHECK(f.detail == "</c> closes <b> (line 2)");

  f = failure("<a>\n  <b>\n");
  CHECK(f.error == XmlError::MismatchedElement);
  CHECK(f.detail == "<b> (line 2) is never closed");

  CHECK(failure("<a></a></a>").error == XmlError::MismatchedElement);
  CHECK(failure("<a><b</a>").error == XmlError::MalformedElement);
  CHECK(failure("<a>< b/></a>").error == XmlError::MalformedElement);
  CHECK(failure("<a/><b/>").detail == "a second root element <b>");

  f = failure("<a x=\"1\" x=\"2\"/>");
  CHECK(f.error == XmlError::MalformedAttribute);
  CHECK(f.detail == "in <a>: attribute 'x' is given twice");
  CHECK(failure("<a x=1/>").detail == "in <a>: the value of 'x' is not quoted");
  CHECK(failure("<a x/>").detail == "in <a>: attribute 'x' has no '=' and value");
  CHECK(failure("<a x=\"<\"/>").error == XmlError::MalformedAttribute);
  CHECK(failure("<a x=\"unclosed/>").error == XmlError::MalformedAttribute);
  CHECK(failure("<a x=\"&bogus;\"/>").detail == "unknown entity '&bogus;' in an attribute value");

  CHECK(failure("<a>&#0;</a>").error == XmlError::MalformedText);
  CHECK(failure("<a>fish & chips</a>").error == XmlError::MalformedText);
  CHECK(failure("<a>]]></a>").error == XmlError::MalformedText);
  CHECK(failure("text<a/>").detail == "text outside the root element");
  CHECK(failure("<a><![CDATA[never closed</a>").error == XmlError::MalformedCdata);
  CHECK(failure("<a><!-- never closed</a>").error == XmlError::MalformedComment);
  CHECK(failure("<?xml version=\"1.0\"").error == XmlError::MalformedDeclaration);
  CHECK(failure("<!DOCTYPE a [<!ENTITY e \"x\">]><a>&e;</a>").error == XmlError::MalformedMarkup);

  std::string deep;
  for (int i = 0; i < Document::kMaxDepth + 1; ++i) deep += "<n>";
  f = failure(deep);
  CHECK(f.error == XmlError::DepthExceeded);
}

TEST_CASE("xml reader: a document exactly at the depth limit is read; parsing again starts afresh", "[xml]") {
  std::string deep;
  for (int i = 0; i < Document::kMaxDepth; ++i) deep += "<n>";
  for (int i = 0; i < Document::kMaxDepth; ++i) deep += "</n>";
  Document doc;
  REQUIRE(doc.parse(deep.data(), deep.size()));
  int depth = 0;
  for (const Element* e = doc.rootElement(); e; e = e->firstChildElement()) ++depth;
  CHECK(depth == Document::kMaxDepth);

  CHECK_FALSE(doc.parse("<a>", 3));
  CHECK(doc.rootElement() == nullptr);
  REQUIRE(doc.parse("<b/>", 4));
  CHECK(doc.error() == XmlError::None);
  CHECK(std::string(doc.rootElement()->name()) == "b");
}
