// The COLLADA loader's XML layer: failures with the line and column of what is wrong, element
// text and attributes, references, float arrays and accessors, and the number arrays cut out of
// the text before the XML reader parses it.
#include "collada_loader.h"

#include <algorithm>
#include <cstring>
#include <sstream>

#include "collada_text.h"

namespace mcl::engine::collada_detail {

[[noreturn]] void Loader::fail(const Element* at, const std::string& message) const {
  LoadFailure failure{message, 0, 0};
  if (at) {
    failure.line = std::uint32_t(std::max(at->line(), 0));
    failure.column = columnOf(failure.line, std::string("<") + at->name());
  }
  throw failure;
}

[[noreturn]] void Loader::failInText(const Element* at, std::string_view elementText, std::size_t offset,
                                     const std::string& message) const {
  std::uint32_t line = std::uint32_t(std::max(at->line(), 0));
  line += std::uint32_t(std::count(elementText.begin(), elementText.begin() + std::ptrdiff_t(offset), '\n'));
  std::size_t tokenEnd = offset;
  while (tokenEnd < elementText.size() && !isXmlSpace(elementText[tokenEnd]) &&
         tokenEnd - offset < 40)
    ++tokenEnd;
  const std::string token(elementText.substr(offset, tokenEnd - offset));
  throw LoadFailure{message + " '" + token + "'", line, columnOf(line, token)};
}

std::uint32_t Loader::columnOf(std::uint32_t line, const std::string& needle) const {
  if (line == 0) return 0;
  std::size_t start = 0;
  for (std::uint32_t l = 1; l < line; ++l) {
    start = text_.find('\n', start);
    if (start == std::string_view::npos) return 0;
    ++start;
  }
  const std::size_t end = std::min(text_.find('\n', start), text_.size());
  const std::size_t at = text_.substr(start, end - start).find(needle);
  return at == std::string_view::npos ? 0 : std::uint32_t(at + 1);
}

// --- XML helpers --------------------------------------------------------------------------

std::string_view Loader::textOf(const Element* e) const {
  if (!bulkText_.empty()) {
    auto it = bulkText_.find(e);
    if (it != bulkText_.end()) return it->second;
  }
  const xml::Node* first = e->firstChild();
  if (first && first->isText() && !first->nextSibling()) return first->value();
  if (!first) return {};
  // Text split by comments or CDATA sections: joined, and kept alive with the loader.
  std::string joined;
  for (const xml::Node* n = first; n; n = n->nextSibling())
    if (n->isText()) joined += n->value();
  return joinedTexts_.emplace_back(std::move(joined));
}

std::size_t Loader::unsignedAttr(const Element* e, const char* name, std::size_t fallback) const {
  const char* value = attr(e, name);
  if (!value) return fallback;
  std::vector<std::uint32_t> parsed;
  std::size_t bad = 0;
  if (!parseIndexList(value, parsed, bad) || parsed.size() != 1)
    fail(e, std::string("attribute ") + name + "=\"" + value + "\" is not a non-negative whole number");
  return parsed[0];
}

const Element* Loader::resolve(const Element* from, const char* attributeName, const char* expectedTag) const {
  const char* url = attr(from, attributeName);
  if (!url || !*url) fail(from, std::string("<") + from->name() + "> has no " + attributeName + " attribute");
  return resolveUrl(from, url, expectedTag);
}

const Element* Loader::resolveUrl(const Element* from, std::string_view url, const char* expectedTag) const {
  if (url.empty() || url[0] != '#')
    fail(from, "reference '" + std::string(url) +
                   "' points outside this file; only references within the file (#id) are followed");
  return findId(from, url.substr(1), expectedTag);
}

const Element* Loader::findId(const Element* from, std::string_view id, const char* expectedTag) const {
  auto it = ids_.find(id);
  if (it == ids_.end())
    fail(from, "reference to '" + std::string(id) + "', but no element has that id");
  if (expectedTag && std::strcmp(it->second->name(), expectedTag) != 0)
    fail(from, "'" + std::string(id) + "' is a <" + it->second->name() + ">, expected a <" + expectedTag + ">");
  return it->second;
}

void Loader::indexIds(const Element* root) {
  // Iterative walk: the document depth is bounded by the XML reader, but no recursion is needed here.
  std::vector<const Element*> stack{root};
  while (!stack.empty()) {
    const Element* e = stack.back();
    stack.pop_back();
    if (const char* id = e->attribute("id")) ids_.emplace(std::string_view(id), e);
    for (const Element* c = e->firstChildElement(); c; c = c->nextSiblingElement()) stack.push_back(c);
  }
}

// --- arrays and sources -----------------------------------------------------------------

const std::vector<float>& Loader::floatArray(const Element* array) {
  auto it = floatArrays_.find(array);
  if (it != floatArrays_.end()) return it->second;
  if (std::strcmp(array->name(), "float_array") != 0)
    fail(array, std::string("expected a <float_array>, found <") + array->name() + ">");
  std::vector<float> values;
  const std::string_view body = textOf(array);
  values.reserve(body.size() / 4);
  std::size_t bad = 0;
  bool notFinite = false;
  if (!parseFloatList(body, values, bad, notFinite))
    failInText(array, body, bad, notFinite ? "NaN, infinite or too large a value (beyond ±3.4e38) in <float_array>" : "not a number in <float_array>:");
  const std::size_t declared = unsignedAttr(array, "count", values.size());
  if (declared != values.size())
    fail(array, "<float_array> count=\"" + std::to_string(declared) + "\" but it holds " +
                    std::to_string(values.size()) + " values");
  return floatArrays_.emplace(array, std::move(values)).first->second;
}

const Source& Loader::source(const Element* sourceElement, std::size_t components) {
  auto it = sources_.find(sourceElement);
  if (it == sources_.end()) it = sources_.emplace(sourceElement, readSource(sourceElement)).first;
  const Source& s = it->second;
  if (s.stride < components)
    fail(s.element, "accessor stride " + std::to_string(s.stride) + " is too small: " +
                        std::to_string(components) + " components are needed");
  return s;
}

Source Loader::readSource(const Element* sourceElement) {
  if (std::strcmp(sourceElement->name(), "source") != 0)
    fail(sourceElement, std::string("expected a <source>, found <") + sourceElement->name() + ">");
  const Element* technique = sourceElement->firstChildElement("technique_common");
  const Element* accessor = technique ? technique->firstChildElement("accessor") : nullptr;
  if (!accessor) fail(sourceElement, "<source> has no <technique_common><accessor>");
  Source s;
  s.element = accessor;
  const char* name = attr(sourceElement, "name");
  const char* id = attr(sourceElement, "id");
  s.name = name ? name : (id ? id : "");
  const Element* array = resolve(accessor, "source", nullptr);
  s.values = &floatArray(array);
  s.count = unsignedAttr(accessor, "count", 0);
  s.stride = unsignedAttr(accessor, "stride", 1);
  s.offset = unsignedAttr(accessor, "offset", 0);
  if (s.stride == 0) fail(accessor, "accessor stride is 0");
  std::size_t params = 0;
  for (const Element* p = accessor->firstChildElement("param"); p; p = p->nextSiblingElement("param")) ++params;
  const std::size_t used = std::max<std::size_t>(std::min(params, s.stride), 1);
  if (s.count > 0 && (s.offset + (s.count - 1) * s.stride + used > s.values->size() ||
                      s.count > s.values->size()))
    fail(accessor, "accessor reads past the end of its array: count " + std::to_string(s.count) + " × stride " +
                       std::to_string(s.stride) + " + offset " + std::to_string(s.offset) + " needs more than the " +
                       std::to_string(s.values->size()) + " values there");
  return s;
}

std::vector<std::string> Loader::nameArray(const Element* sourceElement) {
  const Element* array = sourceElement->firstChildElement("IDREF_array");
  if (!array) array = sourceElement->firstChildElement("Name_array");
  if (!array) fail(sourceElement, "expected an <IDREF_array> or <Name_array> in this <source>");
  std::vector<std::string> names;
  std::istringstream words{std::string(textOf(array))};
  for (std::string w; words >> w;) names.push_back(w);
  const std::size_t declared = unsignedAttr(array, "count", names.size());
  if (declared != names.size())
    fail(array, std::string("<") + array->name() + "> count=\"" + std::to_string(declared) + "\" but it holds " +
                    std::to_string(names.size()) + " names");
  return names;
}

std::vector<Input> Loader::inputsOf(const Element* parent) {
  std::vector<Input> inputs;
  for (const Element* in = parent->firstChildElement("input"); in; in = in->nextSiblingElement("input")) {
    Input input;
    const char* semantic = attr(in, "semantic");
    if (!semantic) fail(in, "<input> has no semantic");
    input.semantic = semantic;
    input.source = resolve(in, "source", nullptr);
    const std::size_t offset = unsignedAttr(in, "offset", 0);
    if (offset > 64) fail(in, "<input> offset " + std::to_string(offset) + " is implausibly large");
    input.offset = std::uint32_t(offset);
    input.set = int(std::min<std::size_t>(unsignedAttr(in, "set", 0), 1u << 20));
    inputs.push_back(std::move(input));
  }
  return inputs;
}

std::vector<float> Loader::floats(const Element* e, std::size_t expected) {
  std::vector<float> values;
  const std::string_view body = textOf(e);
  std::size_t bad = 0;
  bool notFinite = false;
  if (!parseFloatList(body, values, bad, notFinite))
    failInText(e, body, bad, notFinite ? "NaN, infinite or too large a value (beyond ±3.4e38)" : "not a number:");
  if (expected && values.size() != expected)
    fail(e, std::string("<") + e->name() + "> needs " + std::to_string(expected) + " numbers, it has " +
                std::to_string(values.size()));
  return values;
}

// The number arrays are most of a file's bytes. The XML reader would scan them and copy them;
// instead they are cut out of the text it parses (their
// newlines kept, so line numbers stay right) and read in place. Returns false, and the document
// is parsed whole, when anything unusual (markup inside an array, an unterminated construct)
// makes the cut uncertain.
bool isBulkTag(std::string_view name) {
  return name == "float_array" || name == "p" || name == "v" || name == "vcount" || name == "h";
}

bool Loader::hollowBulkText(std::string& hollowed, std::vector<std::string_view>& spans) const {
  const std::string_view t = text_;
  std::size_t i = 0, copiedUpTo = 0;
  hollowed.clear();
  hollowed.reserve(t.size() / 2);
  while ((i = t.find('<', i)) != std::string_view::npos) {
    auto skipPast = [&](std::string_view terminator) {
      const std::size_t end = t.find(terminator, i);
      if (end == std::string_view::npos) return false;
      i = end + terminator.size();
      return true;
    };
    const std::string_view rest = t.substr(i);
    if (rest.substr(0, 4) == "<!--") {
      if (!skipPast("-->")) return false;
      continue;
    }
    if (rest.substr(0, 9) == "<![CDATA[") {
      if (!skipPast("]]>")) return false;
      continue;
    }
    if (rest.substr(0, 2) == "<?") {
      if (!skipPast("?>")) return false;
      continue;
    }
    if (rest.substr(0, 2) == "<!") return false;
    if (rest.substr(0, 2) == "</") {
      i += 2;
      continue;
    }
    std::size_t nameEnd = i + 1;
    while (nameEnd < t.size() && !isXmlSpace(t[nameEnd]) && t[nameEnd] != '/' &&
           t[nameEnd] != '>')
      ++nameEnd;
    const std::string_view name = t.substr(i + 1, nameEnd - i - 1);
    std::size_t j = nameEnd;
    char quote = 0;
    for (; j < t.size(); ++j) {
      const char c = t[j];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '>') {
        break;
      }
    }
    if (j >= t.size()) return false;
    if (!isBulkTag(name)) {
      i = j + 1;
      continue;
    }
    if (t[j - 1] == '/') {  // <p/>: no content, but it keeps the count in step with the tree
      spans.push_back(std::string_view());
      i = j + 1;
      continue;
    }
    const std::size_t contentStart = j + 1;
    const std::size_t contentEnd = t.find('<', contentStart);
    const std::size_t afterName = contentEnd + 2 + name.size();
    if (contentEnd == std::string_view::npos || t.substr(contentEnd, 2) != "</" ||
        t.substr(contentEnd + 2, name.size()) != name || afterName >= t.size() ||
        !(t[afterName] == '>' || isXmlSpace(t[afterName])))
      return false;
    spans.push_back(t.substr(contentStart, contentEnd - contentStart));
    hollowed.append(t.data() + copiedUpTo, contentStart - copiedUpTo);
    // memchr from newline to newline: an array is usually one long line.
    for (const char* k = t.data() + contentStart; (k = static_cast<const char*>(std::memchr(
                                                       k, '\n', std::size_t(t.data() + contentEnd - k)))) != nullptr;
         ++k)
      hollowed.push_back('\n');
    copiedUpTo = contentEnd;
    i = contentEnd;
  }
  if (spans.empty()) {
    hollowed.clear();
    return false;
  }
  hollowed.append(t.data() + copiedUpTo, t.size() - copiedUpTo);
  return true;
}

bool Loader::mapBulkText(const std::vector<std::string_view>& spans) {
  // The tree's array elements in document order pair with the spans cut out, one for one.
  std::size_t next = 0;
  std::vector<const Element*> stack{doc_.rootElement()};
  std::vector<std::pair<const Element*, std::string_view>> pairs;
  while (!stack.empty()) {
    const Element* e = stack.back();
    stack.pop_back();
    if (isBulkTag(e->name())) {
      if (next >= spans.size()) return false;
      pairs.emplace_back(e, spans[next++]);
    }
    // Children pushed last-first so they pop in document order.
    std::vector<const Element*> children;
    for (const Element* c = e->firstChildElement(); c; c = c->nextSiblingElement()) children.push_back(c);
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
  }
  if (next != spans.size()) return false;
  bulkText_.reserve(pairs.size());
  for (const auto& [e, span] : pairs) bulkText_.emplace(e, span);
  return true;
}

}  // namespace mcl::engine::collada_detail
