// The COLLADA part loader. One pass over the XML tree builds an id index; geometry, sources and
// controllers are then parsed on demand as the visual scene (or, without one, the libraries)
// reaches them. Every failure is a LoadFailure thrown at the element that is wrong and turned
// into a LoadError at the top; nothing else escapes.
#include "mcl/engine/collada.h"

#include "xml_document.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "collada_text.h"
#include "describe_internal.h"
#include "part_building.h"

namespace mcl::engine {

std::string LoadError::location() const {
  std::string out = path;
  if (line > 0) {
    out += ':' + std::to_string(line);
    if (column > 0) out += ':' + std::to_string(column);
  }
  return out;
}

std::string LoadError::format() const { return location() + ": " + message; }

namespace {

using xml::Element;
using namespace collada_detail;
using namespace describe_detail;

struct LoadFailure {
  std::string message;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

constexpr float kWhiteLuminance = 0.5f;
// Marks a corner whose primitive has no value for a colour set or normal.
constexpr float kAbsent = -1e30f;
constexpr std::uint32_t kNoColor = UINT32_MAX;

// A triangulated <mesh>: positions per COLLADA position index, and per triangle corner the
// position index and the corner's attributes.
struct Source;
struct Mesh {
  struct ColorSet {
    std::string name;
    // Per corner: its colour's item in `sources`, counted through them one after another
    // (kNoColor where a primitive lacked the set); 4 bytes a corner, the colours stay in the
    // sources. Primitives may give one set different sources.
    std::vector<std::uint32_t> perCorner;
    std::vector<const Source*> sources;
    std::vector<std::uint32_t> firstItem;  // parallel to sources: the number of source item 0
    std::uint32_t items = 0;
    // The colour of an item (RGBA, alpha 1 when the source has three components).
    glm::vec4 colorOf(std::uint32_t item) const;
  };
  const Element* element = nullptr;
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> cornerPosition;
  std::vector<glm::vec3> cornerNormal;  // always filled (computed where the file has none)
  std::vector<glm::vec2> cornerTexcoord;  // empty when no primitive has TEXCOORD
  std::vector<ColorSet> colorSets;
};

struct DeformedKey {
  std::string name;
  MorphMethod method = MorphMethod::Normalized;
  float fileWeight = 0;
  std::vector<glm::vec3> deltas;  // per position index of the mesh
};

// A mesh after its controllers: positions possibly skinned, plus the shape keys on it.
struct Deformed {
  const Mesh* mesh = nullptr;
  std::vector<glm::vec3> positions;
  std::vector<glm::mat3> normalTransforms;  // per position, empty unless skinned
  std::vector<DeformedKey> keys;
};

struct Source {
  const std::vector<float>* values = nullptr;
  std::size_t count = 0, stride = 1, offset = 0;
  const Element* element = nullptr;
  std::string name;  // the source's name attribute, else its id
  float at(std::size_t item, std::size_t component) const { return (*values)[offset + item * stride + component]; }
};

glm::vec4 Mesh::ColorSet::colorOf(std::uint32_t item) const {
  std::size_t s = sources.size() - 1;
  while (firstItem[s] > item) --s;
  const Source& source = *sources[s];
  const std::size_t i = item - firstItem[s];
  return {source.at(i, 0), source.at(i, 1), source.at(i, 2), source.stride >= 4 ? source.at(i, 3) : 1.0f};
}

struct Input {
  std::string semantic;
  const Element* source = nullptr;
  std::uint32_t offset = 0;
  int set = 0;
};

// A string buffer per thread and purpose that the next load reuses: fresh memory per file cost a
// page fault per 4 KiB of text, a good part of loading a small part. Not reentrant (one load at a
// time per thread, which is how the loader runs); a buffer grown past 16 MiB is released.
template <class Purpose>
class ReusedBuffer {
 public:
  ReusedBuffer() : text_(storage()) { text_.clear(); }
  ~ReusedBuffer() {
    if (text_.capacity() > kKeptBytes) std::string().swap(text_);
  }
  ReusedBuffer(const ReusedBuffer&) = delete;
  ReusedBuffer& operator=(const ReusedBuffer&) = delete;
  std::string& text() { return text_; }

 private:
  static constexpr std::size_t kKeptBytes = 16u << 20;
  static std::string& storage() {
    thread_local std::string text;
    return text;
  }
  std::string& text_;
};
struct FileBytes;      // the file as read
struct HollowedText;   // the document without its number arrays, for the XML reader

// XML's whitespace; std::isspace is a library call per character on hot paths.
inline bool isXmlSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

bool isWhite(const glm::vec4& c) {
  return c.x != kAbsent && 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z >= kWhiteLuminance;
}

class Loader {
 public:
  // `describeOnly`: describe() will be asked, part() not; render vertices are not welded then.
  Loader(std::string_view text, const std::string& path, const LoadLimits& limits, bool describeOnly = false)
      : text_(text), path_(path), limits_(limits), describeOnly_(describeOnly) {}

  // Parses and validates the whole document; every LoadFailure is thrown from here.
  void run();
  // After run(): the part, or only what the front end needs of it (the same as describePart of
  // the part, without building its per-vertex arrays and shape-key normals).
  std::shared_ptr<Part> part();
  ModelInfo describe() const;

 private:
  // --- errors -----------------------------------------------------------------------------
  [[noreturn]] void fail(const Element* at, const std::string& message) const {
    LoadFailure failure{message, 0, 0};
    if (at) {
      failure.line = std::uint32_t(std::max(at->line(), 0));
      failure.column = columnOf(failure.line, std::string("<") + at->name());
    }
    throw failure;
  }
  // For a bad token inside an element's text: the line and column of the token itself.
  [[noreturn]] void failInText(const Element* at, std::string_view elementText, std::size_t offset,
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
  std::uint32_t columnOf(std::uint32_t line, const std::string& needle) const {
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
  std::string_view textOf(const Element* e) const {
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
  bool hollowBulkText(std::string& hollowed, std::vector<std::string_view>& spans) const;
  bool mapBulkText(const std::vector<std::string_view>& spans);
  static const char* attr(const Element* e, const char* name) { return e->attribute(name); }
  std::size_t unsignedAttr(const Element* e, const char* name, std::size_t fallback) const {
    const char* value = attr(e, name);
    if (!value) return fallback;
    std::vector<std::uint32_t> parsed;
    std::size_t bad = 0;
    if (!parseIndexList(value, parsed, bad) || parsed.size() != 1)
      fail(e, std::string("attribute ") + name + "=\"" + value + "\" is not a non-negative whole number");
    return parsed[0];
  }
  // Resolves a "#id" reference; a reference into another file is refused.
  const Element* resolve(const Element* from, const char* attributeName, const char* expectedTag) const {
    const char* url = attr(from, attributeName);
    if (!url || !*url) fail(from, std::string("<") + from->name() + "> has no " + attributeName + " attribute");
    return resolveUrl(from, url, expectedTag);
  }
  const Element* resolveUrl(const Element* from, std::string_view url, const char* expectedTag) const {
    if (url.empty() || url[0] != '#')
      fail(from, "reference '" + std::string(url) +
                     "' points outside this file; only references within the file (#id) are followed");
    return findId(from, url.substr(1), expectedTag);
  }
  const Element* findId(const Element* from, std::string_view id, const char* expectedTag) const {
    auto it = ids_.find(id);
    if (it == ids_.end())
      fail(from, "reference to '" + std::string(id) + "', but no element has that id");
    if (expectedTag && std::strcmp(it->second->name(), expectedTag) != 0)
      fail(from, "'" + std::string(id) + "' is a <" + it->second->name() + ">, expected a <" + expectedTag + ">");
    return it->second;
  }
  void indexIds(const Element* root) {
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
  const std::vector<float>& floatArray(const Element* array) {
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

  const Source& source(const Element* sourceElement, std::size_t components) {
    auto it = sources_.find(sourceElement);
    if (it == sources_.end()) it = sources_.emplace(sourceElement, readSource(sourceElement)).first;
    const Source& s = it->second;
    if (s.stride < components)
      fail(s.element, "accessor stride " + std::to_string(s.stride) + " is too small: " +
                          std::to_string(components) + " components are needed");
    return s;
  }

  Source readSource(const Element* sourceElement) {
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

  std::vector<std::string> nameArray(const Element* sourceElement) {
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

  std::vector<Input> inputsOf(const Element* parent) {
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

  // --- meshes -----------------------------------------------------------------------------
  const Mesh& mesh(const Element* geometry);
  void readPrimitive(const Element* primitive, const Element* verticesElement, Mesh& mesh);
  static void triangulate(const std::vector<glm::vec3>& points, std::vector<std::uint32_t>& out);

  // --- controllers and scene ----------------------------------------------------------------
  Deformed deformed(const Element* from, const char* url, int depth);
  void applyMorph(const Element* morph, Deformed& base);
  void applySkin(const Element* skin, Deformed& base);
  glm::mat4 localTransform(const Element* node);
  void computeNodeWorlds(const Element* node, const glm::mat4& parent, int depth);
  void walkNode(const Element* node, const glm::mat4& parent, int depth);
  // instance_node can reuse a node many times at every level: bound the whole walk, not just its depth.
  void countNodeVisit(const Element* node) {
    if (++nodeVisits_ > limits_.maxNodeVisits)
      fail(node, "the scene reaches more than " + std::to_string(limits_.maxNodeVisits) +
                     " nodes through instance_node; is a library node instanced exponentially often?");
  }
  std::size_t nodeVisits_ = 0;
  std::size_t shapeKeyValues_ = 0;
  void addInstance(const Deformed& d, const glm::mat4& nodeWorld);
  std::vector<float> floats(const Element* e, std::size_t expected);
  void finish(Part& part);

  std::string_view text_;
  std::string path_;
  LoadLimits limits_;
  xml::Document doc_;
  std::unordered_map<std::string_view, const Element*> ids_;
  std::unordered_map<const Element*, std::vector<float>> floatArrays_;
  std::unordered_map<const Element*, Source> sources_;
  std::unordered_map<const Element*, Mesh> meshes_;
  std::unordered_map<const Element*, glm::mat4> nodeWorlds_;
  std::vector<const Element*> sceneNodes_;  // the keys of nodeWorlds_ in the order the scene reaches them
  // Contents of the number-array elements, read straight from the file text (see hollowBulkText).
  std::unordered_map<const Element*, std::string_view> bulkText_;
  mutable std::deque<std::string> joinedTexts_;
  std::unordered_set<const Element*> controllersUsedInScene_;
  glm::mat4 toYUpMetres_{1.0f};

  // The part being assembled.
  struct VertexKey {
    std::uint32_t position;
    glm::vec3 normal;
    glm::vec4 color;
    glm::vec2 texcoord;
    bool operator==(const VertexKey& o) const {
      return position == o.position && normal == o.normal && color == o.color && texcoord == o.texcoord;
    }
  };
  struct KeySegment {
    std::uint32_t firstPosition;
    std::vector<glm::vec3> deltas;
  };
  struct PartKey {
    std::string name;
    float fileWeight = 0;
    std::vector<KeySegment> segments;
  };
  std::vector<glm::vec3> globalPositions_;
  // Render vertices, deduplicated per position: the corners of one position are few, so a
  // chain per position beats hashing every corner.
  std::vector<VertexKey> vertices_;
  std::vector<std::uint32_t> firstVertexOfPosition_;  // UINT32_MAX: none yet
  std::vector<std::uint32_t> nextVertexOfPosition_;   // parallel to vertices_
  std::vector<std::uint32_t> indices_;
  bool anyTexcoord_ = false;
  const bool describeOnly_;
  std::vector<bool> positionUsed_;  // describeOnly_: positions that some triangle corner uses
  std::size_t triangles_ = 0;       // describeOnly_: triangles seen
  std::vector<PartKey> keys_;
  std::optional<MorphMethod> morphMethod_;
  std::map<std::string, std::set<std::uint32_t>> anchorPositions_;  // name → white position indices
  std::vector<std::string> anchorOrder_;
  std::vector<StaticAnchor> staticAnchors_;
};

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

const Mesh& Loader::mesh(const Element* geometry) {
  auto found = meshes_.find(geometry);
  if (found != meshes_.end()) return found->second;
  Mesh m;
  m.element = geometry;
  const Element* meshElement = geometry->firstChildElement("mesh");
  if (meshElement) {
    const Element* vertices = meshElement->firstChildElement("vertices");
    if (!vertices) fail(meshElement, "<mesh> has no <vertices>");
    const Element* positionSource = nullptr;
    for (const Input& in : inputsOf(vertices))
      if (in.semantic == "POSITION") positionSource = in.source;
    if (!positionSource) fail(vertices, "<vertices> has no POSITION input");
    // Two-component positions (flat outlines) lie in the z = 0 plane.
    const Source& p = source(positionSource, 2);
    m.positions.resize(p.count);
    for (std::size_t i = 0; i < p.count; ++i)
      m.positions[i] = {p.at(i, 0), p.at(i, 1), p.stride >= 3 ? p.at(i, 2) : 0.0f};
    for (const Element* prim = meshElement->firstChildElement(); prim; prim = prim->nextSiblingElement())
      readPrimitive(prim, vertices, m);
  }
  // Normals the file left out: area-weighted per position, so shared positions stay smooth.
  bool missingNormal = false;
  for (const auto& n : m.cornerNormal) missingNormal |= n.x == kAbsent;
  if (missingNormal) {
    std::vector<glm::vec3> smooth(m.positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < m.cornerPosition.size(); t += 3) {
      const std::uint32_t a = m.cornerPosition[t], b = m.cornerPosition[t + 1], c = m.cornerPosition[t + 2];
      const glm::vec3 faceNormal = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
      smooth[a] += faceNormal;
      smooth[b] += faceNormal;
      smooth[c] += faceNormal;
    }
    for (std::size_t i = 0; i < m.cornerNormal.size(); ++i) {
      if (m.cornerNormal[i].x != kAbsent) continue;
      const glm::vec3 n = smooth[m.cornerPosition[i]];
      const float length = glm::length(n);
      m.cornerNormal[i] = length > 1e-20f ? n / length : glm::vec3(0, 1, 0);
    }
  }
  return meshes_.emplace(geometry, std::move(m)).first->second;
}

void Loader::readPrimitive(const Element* prim, const Element* verticesElement, Mesh& m) {
  const std::string kind = prim->name();
  const bool polygons = kind == "polygons", polylist = kind == "polylist", triangles = kind == "triangles";
  const bool fans = kind == "trifans", strips = kind == "tristrips";
  if (!polygons && !polylist && !triangles && !fans && !strips) return;  // lines, linestrips, vertices, source, extra

  // Channels: where each attribute of a corner comes from.
  struct Channel {
    const Source* source = nullptr;
    std::uint32_t offset = 0;
    bool perPosition = false;  // declared in <vertices>: indexed by the position index
  };
  Channel normal, texcoord;
  struct ColorChannel {
    Channel channel;
    std::size_t set;          // index into m.colorSets
    std::uint32_t firstItem;  // of the channel's source in the set
  };
  std::vector<ColorChannel> colors;
  std::uint32_t vertexOffset = 0, maxOffset = 0;
  bool haveVertex = false;
  int texcoordSet = 1 << 30;

  auto addAttribute = [&](const Input& in, std::uint32_t offset, bool perPosition) {
    if (in.semantic == "NORMAL" && !normal.source) {
      normal = {&source(in.source, 3), offset, perPosition};
    } else if (in.semantic == "TEXCOORD" && in.set < texcoordSet) {
      texcoordSet = in.set;
      texcoord = {&source(in.source, 2), offset, perPosition};
    } else if (in.semantic == "COLOR") {
      const Source& s = source(in.source, 3);
      std::size_t index = 0;
      while (index < m.colorSets.size() && m.colorSets[index].name != s.name) ++index;
      if (index == m.colorSets.size()) {
        m.colorSets.emplace_back();
        m.colorSets.back().name = s.name;
        m.colorSets.back().perCorner.assign(m.cornerPosition.size(), kNoColor);
      }
      for (const auto& c : colors)
        if (c.set == index) return;  // the same set twice on one primitive: the first wins
      Mesh::ColorSet& set = m.colorSets[index];
      auto known = std::find(set.sources.begin(), set.sources.end(), &s);
      if (known == set.sources.end()) {
        if (s.count >= kNoColor - set.items) fail(s.element, "the colour set '" + s.name + "' has too many colours");
        set.sources.push_back(&s);
        set.firstItem.push_back(set.items);
        set.items += std::uint32_t(s.count);
        known = set.sources.end() - 1;
      }
      colors.push_back({{&s, offset, perPosition}, index, set.firstItem[std::size_t(known - set.sources.begin())]});
    }
  };
  for (const Input& in : inputsOf(prim)) {
    maxOffset = std::max(maxOffset, in.offset);
    if (in.semantic == "VERTEX") {
      if (in.source != verticesElement) fail(prim, "the VERTEX input must name this mesh's <vertices>");
      vertexOffset = in.offset;
      haveVertex = true;
    } else {
      addAttribute(in, in.offset, false);
    }
  }
  if (!haveVertex) fail(prim, "<" + kind + "> has no VERTEX input");
  for (const Input& in : inputsOf(verticesElement))
    if (in.semantic != "POSITION") addAttribute(in, vertexOffset, true);
  const std::uint32_t stride = maxOffset + 1;

  std::vector<std::uint32_t> indices;
  const Element* currentP = prim;
  auto readIndices = [&](const Element* p) {
    currentP = p;
    indices.clear();
    const std::string_view body = textOf(p);
    std::size_t bad = 0;
    if (!parseIndexList(body, indices, bad)) failInText(p, body, bad, "not a non-negative index in <p>:");
    if (indices.size() % stride != 0)
      fail(p, "<p> holds " + std::to_string(indices.size()) + " indices, not a multiple of the " +
                  std::to_string(stride) + " inputs per corner");
  };

  // Validates one corner's indices and appends its attributes.
  auto emitCorner = [&](const std::uint32_t* corner) {
    const std::uint32_t position = corner[vertexOffset];
    if (position >= m.positions.size())
      fail(currentP, "index " + std::to_string(position) + " is out of range: the mesh has " +
                         std::to_string(m.positions.size()) + " positions");
    auto itemOf = [&](const Channel& c) {
      const std::uint32_t item = c.perPosition ? position : corner[c.offset];
      if (item >= c.source->count)
        fail(currentP, "index " + std::to_string(item) + " is out of range for source '" + c.source->name +
                           "' (" + std::to_string(c.source->count) + " entries)");
      return item;
    };
    m.cornerPosition.push_back(position);
    if (normal.source) {
      const std::uint32_t i = itemOf(normal);
      m.cornerNormal.push_back({normal.source->at(i, 0), normal.source->at(i, 1), normal.source->at(i, 2)});
    } else {
      m.cornerNormal.push_back(glm::vec3(kAbsent));
    }
    if (texcoord.source) {
      if (m.cornerTexcoord.size() + 1 < m.cornerPosition.size()) m.cornerTexcoord.resize(m.cornerPosition.size() - 1);
      const std::uint32_t i = itemOf(texcoord);
      m.cornerTexcoord.push_back({texcoord.source->at(i, 0), texcoord.source->at(i, 1)});
    } else if (!m.cornerTexcoord.empty()) {
      m.cornerTexcoord.push_back(glm::vec2(0.0f));
    }
    if (colors.size() == m.colorSets.size()) {  // the usual case: this primitive has every set
      for (const auto& c : colors) m.colorSets[c.set].perCorner.push_back(c.firstItem + itemOf(c.channel));
    } else {
      for (auto& set : m.colorSets) set.perCorner.push_back(kNoColor);
      for (const auto& c : colors) m.colorSets[c.set].perCorner.back() = c.firstItem + itemOf(c.channel);
    }
  };
  // Room for `more` corners in every per-corner array, growing geometrically: pushing corner by
  // corner into the colour sets' arrays was a good part of loading a part.
  auto reserveCorners = [&](std::size_t more) {
    const std::size_t wanted = m.cornerPosition.size() + more;
    if (wanted <= m.cornerPosition.capacity()) return;
    const std::size_t capacity = std::max(wanted, 2 * m.cornerPosition.capacity());
    m.cornerPosition.reserve(capacity);
    m.cornerNormal.reserve(capacity);
    if (texcoord.source || !m.cornerTexcoord.empty()) m.cornerTexcoord.reserve(capacity);
    for (auto& set : m.colorSets) set.perCorner.reserve(capacity);
  };
  auto checkTriangleBudget = [&](std::size_t more) {
    if (m.cornerPosition.size() / 3 + more > limits_.maxTriangles)
      fail(prim, "more than " + std::to_string(limits_.maxTriangles) + " triangles");
  };
  std::vector<glm::vec3> polygonPoints;
  std::vector<std::uint32_t> polygonTriangles;
  // One face of `corners` corners starting at `first` (a corner index into `indices`).
  auto emitPolygon = [&](std::size_t first, std::size_t corners) {
    if (corners < 3) return;  // degenerate faces carry no area
    if (corners > limits_.maxPolygonCorners)
      fail(currentP, "a polygon with " + std::to_string(corners) + " corners exceeds the limit of " +
                         std::to_string(limits_.maxPolygonCorners));
    checkTriangleBudget(corners - 2);
    if (corners == 3) {
      for (std::size_t k = 0; k < 3; ++k) emitCorner(&indices[(first + k) * stride]);
      return;
    }
    polygonPoints.clear();
    for (std::size_t k = 0; k < corners; ++k) {
      const std::uint32_t position = indices[(first + k) * stride + vertexOffset];
      if (position >= m.positions.size())
        fail(currentP, "index " + std::to_string(position) + " is out of range: the mesh has " +
                           std::to_string(m.positions.size()) + " positions");
      polygonPoints.push_back(m.positions[position]);
    }
    triangulate(polygonPoints, polygonTriangles);
    for (std::uint32_t k : polygonTriangles) emitCorner(&indices[(first + k) * stride]);
  };

  const std::size_t declaredCount = unsignedAttr(prim, "count", 0);
  if (triangles) {
    std::vector<std::uint32_t> all;
    for (const Element* p = prim->firstChildElement("p"); p; p = p->nextSiblingElement("p")) {
      readIndices(p);
      all.insert(all.end(), indices.begin(), indices.end());
    }
    indices.swap(all);
    if (indices.size() % (3 * stride) != 0)
      fail(currentP, "<triangles> <p> holds " + std::to_string(indices.size() / stride) +
                         " corners, not a multiple of 3");
    const std::size_t triangleCount = indices.size() / (3 * stride);
    if (attr(prim, "count") && declaredCount != triangleCount)
      fail(prim, "<triangles> count=\"" + std::to_string(declaredCount) + "\" but <p> holds " +
                     std::to_string(triangleCount) + " triangles");
    checkTriangleBudget(triangleCount);
    reserveCorners(triangleCount * 3);
    for (std::size_t c = 0; c < triangleCount * 3; ++c) emitCorner(&indices[c * stride]);
  } else if (polylist) {
    const Element* vcountElement = prim->firstChildElement("vcount");
    const Element* p = prim->firstChildElement("p");
    if (!p) {
      if (declaredCount == 0) return;
      fail(prim, "<polylist> has no <p>");
    }
    std::vector<std::uint32_t> vcount;
    if (vcountElement) {
      const std::string_view body = textOf(vcountElement);
      std::size_t bad = 0;
      if (!parseIndexList(body, vcount, bad)) failInText(vcountElement, body, bad, "not a corner count in <vcount>:");
    }
    if (vcount.size() != declaredCount)
      fail(vcountElement ? vcountElement : prim, "<polylist> count=\"" + std::to_string(declaredCount) +
                                                     "\" but <vcount> lists " + std::to_string(vcount.size()) + " faces");
    readIndices(p);
    std::size_t totalCorners = 0;
    for (std::uint32_t n : vcount) totalCorners += n;
    if (totalCorners * stride != indices.size())
      fail(p, "<vcount> adds up to " + std::to_string(totalCorners) + " corners but <p> holds " +
                  std::to_string(indices.size() / stride));
    std::size_t triangleCorners = 0;
    for (std::uint32_t n : vcount) triangleCorners += n >= 3 ? 3 * (std::size_t(n) - 2) : 0;
    if (triangleCorners / 3 <= limits_.maxTriangles) reserveCorners(triangleCorners);
    std::size_t first = 0;
    for (std::uint32_t n : vcount) {
      emitPolygon(first, n);
      first += n;
    }
  } else {
    // <polygons>, <trifans>, <tristrips>: one <p> per face (or fan, or strip); <ph> wraps a
    // face with holes, of which the outer boundary is kept.
    std::size_t faces = 0;
    for (const Element* child = prim->firstChildElement(); child; child = child->nextSiblingElement()) {
      const Element* p = nullptr;
      if (std::strcmp(child->name(), "p") == 0) p = child;
      else if (std::strcmp(child->name(), "ph") == 0) p = child->firstChildElement("p");
      if (!p) continue;
      ++faces;
      readIndices(p);
      const std::size_t corners = indices.size() / stride;
      if (polygons) {
        emitPolygon(0, corners);
      } else if (corners >= 3) {
        checkTriangleBudget(corners - 2);
        for (std::size_t k = 0; k + 2 < corners; ++k) {
          std::size_t a = fans ? 0 : k, b = k + 1, c = k + 2;
          if (strips && (k % 2 == 1)) std::swap(b, c);  // strips alternate their winding
          emitCorner(&indices[a * stride]);
          emitCorner(&indices[b * stride]);
          emitCorner(&indices[c * stride]);
        }
      }
    }
    if (attr(prim, "count") && declaredCount != faces)
      fail(prim, "<" + kind + "> count=\"" + std::to_string(declaredCount) + "\" but it holds " +
                     std::to_string(faces) + " faces");
  }
  if (!m.cornerTexcoord.empty() && m.cornerTexcoord.size() < m.cornerPosition.size())
    m.cornerTexcoord.resize(m.cornerPosition.size(), glm::vec2(0.0f));
}

// Ear clipping in the polygon's own plane, so concave faces triangulate without folding over.
// Falls back to a fan when the outline is degenerate or self-intersecting.
void Loader::triangulate(const std::vector<glm::vec3>& points, std::vector<std::uint32_t>& out) {
  out.clear();
  const std::size_t n = points.size();
  auto fan = [&](std::vector<std::uint32_t>& remaining) {
    for (std::size_t k = 1; k + 1 < remaining.size(); ++k) {
      out.push_back(remaining[0]);
      out.push_back(remaining[k]);
      out.push_back(remaining[k + 1]);
    }
  };
  std::vector<std::uint32_t> remaining(n);
  for (std::size_t i = 0; i < n; ++i) remaining[i] = std::uint32_t(i);
  // Newell's normal: robust for non-planar and concave outlines.
  glm::dvec3 normal(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 a(points[i]), b(points[(i + 1) % n]);
    normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const double length = glm::length(normal);
  if (length < 1e-30) {  // no plane: nothing to clip against
    fan(remaining);
    return;
  }
  normal /= length;
  // Project onto the plane: u, v span it, and (u, v, normal) is right-handed, so the outline
  // runs counter-clockwise in (u, v).
  const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, normal));
  const glm::dvec3 v = glm::cross(normal, u);
  std::vector<glm::dvec2> flat(n);
  for (std::size_t i = 0; i < n; ++i) flat[i] = {glm::dot(glm::dvec3(points[i]), u), glm::dot(glm::dvec3(points[i]), v)};
  auto cross2 = [](const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  // Convex outlines (most faces, and large caps) need no clipping: a fan is exact.
  bool convex = true;
  for (std::size_t k = 0; k < n && convex; ++k)
    convex = cross2(flat[k], flat[(k + 1) % n], flat[(k + 2) % n]) >= 0;
  // Clipping is cubic in the worst case: very large concave faces (absurd in a part) get a fan,
  // so no file can make the loader spin.
  if (convex || n > 128) {
    fan(remaining);
    return;
  }
  std::size_t guard = 0;
  std::size_t i = 0;
  while (remaining.size() > 3) {
    const std::size_t count = remaining.size();
    const std::uint32_t prev = remaining[(i + count - 1) % count], cur = remaining[i % count],
                        next = remaining[(i + 1) % count];
    bool ear = cross2(flat[prev], flat[cur], flat[next]) > 0;
    for (std::size_t k = 0; ear && k < count; ++k) {
      const std::uint32_t other = remaining[k];
      if (other == prev || other == cur || other == next) continue;
      if (cross2(flat[prev], flat[cur], flat[other]) >= 0 && cross2(flat[cur], flat[next], flat[other]) >= 0 &&
          cross2(flat[next], flat[prev], flat[other]) >= 0)
        ear = false;
    }
    if (ear) {
      out.push_back(prev);
      out.push_back(cur);
      out.push_back(next);
      remaining.erase(remaining.begin() + std::ptrdiff_t(i % count));
      guard = 0;
      if (i >= remaining.size()) i = 0;
    } else {
      i = (i + 1) % count;
      if (++guard > count) {  // no ear left: degenerate or self-intersecting outline
        fan(remaining);
        return;
      }
    }
  }
  out.push_back(remaining[0]);
  out.push_back(remaining[1]);
  out.push_back(remaining[2]);
}

// --- controllers ------------------------------------------------------------------------------

Deformed Loader::deformed(const Element* from, const char* url, int depth) {
  if (depth > 32) fail(from, "controllers are nested more than 32 deep (a cycle?)");
  const Element* target = resolveUrl(from, url ? url : "", nullptr);
  const std::string tag = target->name();
  if (tag == "geometry") {
    Deformed d;
    d.mesh = &mesh(target);
    d.positions = d.mesh->positions;
    return d;
  }
  if (tag != "controller") fail(from, "'" + std::string(url) + "' is a <" + tag + ">, expected a geometry or controller");
  if (const Element* morph = target->firstChildElement("morph")) {
    Deformed d = deformed(morph, attr(morph, "source"), depth + 1);
    applyMorph(morph, d);
    return d;
  }
  if (const Element* skin = target->firstChildElement("skin")) {
    Deformed d = deformed(skin, attr(skin, "source"), depth + 1);
    applySkin(skin, d);
    return d;
  }
  fail(target, "<controller> has neither <morph> nor <skin>");
}

void Loader::applyMorph(const Element* morph, Deformed& base) {
  MorphMethod method = MorphMethod::Normalized;
  if (const char* m = attr(morph, "method")) {
    if (std::strcmp(m, "RELATIVE") == 0) method = MorphMethod::Relative;
    else if (std::strcmp(m, "NORMALIZED") != 0)
      fail(morph, std::string("unknown morph method \"") + m + "\" (NORMALIZED or RELATIVE)");
  }
  const Element* targets = morph->firstChildElement("targets");
  if (!targets) fail(morph, "<morph> has no <targets>");
  std::vector<std::string> targetIds;
  std::vector<float> weights;
  const Element* weightsAt = targets;
  for (const Input& in : inputsOf(targets)) {
    if (in.semantic == "MORPH_TARGET") targetIds = nameArray(in.source);
    if (in.semantic == "MORPH_WEIGHT") {
      const Source& s = source(in.source, 1);
      weightsAt = s.element;
      for (std::size_t i = 0; i < s.count; ++i) weights.push_back(s.at(i, 0));
    }
  }
  if (weights.size() != targetIds.size())
    fail(weightsAt, "<morph> has " + std::to_string(targetIds.size()) + " targets but " +
                        std::to_string(weights.size()) + " weights");
  shapeKeyValues_ += targetIds.size() * base.positions.size();
  if (shapeKeyValues_ > limits_.maxShapeKeyValues)
    fail(morph, "the shape keys would hold more than " + std::to_string(limits_.maxShapeKeyValues) +
                    " positions in all (targets × positions)");
  for (std::size_t t = 0; t < targetIds.size(); ++t) {
    const Element* geometry = findId(targets, targetIds[t], "geometry");
    const Mesh& target = mesh(geometry);
    if (target.positions.size() < base.positions.size())
      fail(geometry, "morph target '" + targetIds[t] + "' has " + std::to_string(target.positions.size()) +
                         " positions, fewer than the " + std::to_string(base.positions.size()) + " of its base");
    DeformedKey key;
    const char* name = attr(geometry, "name");
    key.name = name && *name ? name : targetIds[t];
    key.method = method;
    key.fileWeight = weights[t];
    key.deltas.resize(base.positions.size());
    // Extra positions in the target have no counterpart in the base and are ignored.
    for (std::size_t i = 0; i < base.positions.size(); ++i)
      key.deltas[i] = method == MorphMethod::Relative ? target.positions[i] : target.positions[i] - base.positions[i];
    base.keys.push_back(std::move(key));
  }
}

// Linear blend skinning at the pose the scene gives the joints. The result stays in the space
// of the node that instances the controller (the conformance suite bakes it that way).
void Loader::applySkin(const Element* skin, Deformed& base) {
  glm::mat4 bindShape(1.0f);
  if (const Element* bsm = skin->firstChildElement("bind_shape_matrix"))
    bindShape = glm::transpose(glm::make_mat4(floats(bsm, 16).data()));
  const Element* joints = skin->firstChildElement("joints");
  const Element* weightsElement = skin->firstChildElement("vertex_weights");
  if (!joints || !weightsElement) fail(skin, "<skin> needs <joints> and <vertex_weights>");
  std::vector<std::string> jointNames;
  std::vector<glm::mat4> inverseBind;
  bool namesAreSids = false;
  for (const Input& in : inputsOf(joints)) {
    if (in.semantic == "JOINT") {
      jointNames = nameArray(in.source);
      namesAreSids = in.source->firstChildElement("Name_array") != nullptr;
    } else if (in.semantic == "INV_BIND_MATRIX") {
      const Source& s = source(in.source, 16);
      for (std::size_t i = 0; i < s.count; ++i) {
        float m[16];
        for (int k = 0; k < 16; ++k) m[k] = s.at(i, std::size_t(k));
        inverseBind.push_back(glm::transpose(glm::make_mat4(m)));
      }
    }
  }
  if (inverseBind.size() != jointNames.size())
    fail(joints, "<joints> names " + std::to_string(jointNames.size()) + " joints but has " +
                     std::to_string(inverseBind.size()) + " inverse bind matrices");
  // Joint poses: ids, or sids searched in the whole scene.
  std::vector<glm::mat4> skinning(jointNames.size());
  for (std::size_t j = 0; j < jointNames.size(); ++j) {
    const Element* node = nullptr;
    if (!namesAreSids) {
      auto it = ids_.find(jointNames[j]);
      if (it != ids_.end()) node = it->second;
    }
    if (!node)
      // In scene order: with several skeletons using the same sids, every load picks the same one.
      for (const Element* candidate : sceneNodes_) {
        const char* sid = candidate->attribute("sid");
        if (sid && jointNames[j] == sid) {
          node = candidate;
          break;
        }
      }
    if (!node || std::strcmp(node->name(), "node") != 0)
      fail(joints, "joint '" + jointNames[j] + "' is not a node of this file");
    auto world = nodeWorlds_.find(node);
    glm::mat4 jointWorld(1.0f);
    if (world != nodeWorlds_.end()) {
      jointWorld = world->second;
    } else {
      // A joint outside the scene (a skeleton in library_nodes): its own chain of parents.
      for (const Element* n = node; n && std::strcmp(n->name(), "node") == 0; n = n->parent())
        jointWorld = localTransform(n) * jointWorld;
    }
    skinning[j] = jointWorld * inverseBind[j] * bindShape;
  }
  std::size_t jointInput = 0, weightInput = 0, stride = 1;
  const Source* weightSource = nullptr;
  bool haveJoint = false;
  for (const Input& in : inputsOf(weightsElement)) {
    stride = std::max<std::size_t>(stride, in.offset + 1);
    if (in.semantic == "JOINT") jointInput = in.offset, haveJoint = true;
    if (in.semantic == "WEIGHT") weightInput = in.offset, weightSource = &source(in.source, 1);
  }
  if (!haveJoint || !weightSource) fail(weightsElement, "<vertex_weights> needs JOINT and WEIGHT inputs");
  const std::size_t count = unsignedAttr(weightsElement, "count", 0);
  if (count != base.positions.size())
    fail(weightsElement, "<vertex_weights> count=\"" + std::to_string(count) + "\" but the skinned mesh has " +
                             std::to_string(base.positions.size()) + " positions");
  std::vector<std::uint32_t> vcount, v;
  std::size_t bad = 0;
  const Element* vcountElement = weightsElement->firstChildElement("vcount");
  const Element* vElement = weightsElement->firstChildElement("v");
  if (!vcountElement || !vElement) fail(weightsElement, "<vertex_weights> needs <vcount> and <v>");
  if (!parseIndexList(textOf(vcountElement), vcount, bad)) failInText(vcountElement, textOf(vcountElement), bad, "bad count:");
  // JOINT index -1 means the bind shape itself; read <v> as signed for that one value.
  std::vector<long long> pairs;
  {
    const std::string_view body = textOf(vElement);
    const char* p = body.data();
    const char* const end = p + body.size();
    while (p < end) {
      if (isXmlSpace(*p)) {
        ++p;
        continue;
      }
      long long value = 0;
      const auto [next, ec] = std::from_chars(p, end, value);
      if (ec != std::errc() || (next < end && !isXmlSpace(*next)))
        failInText(vElement, body, std::size_t(p - body.data()), "not a whole number in <v>:");
      pairs.push_back(value);
      p = next;
    }
  }
  if (vcount.size() != count) fail(vcountElement, "<vcount> has " + std::to_string(vcount.size()) + " entries, expected " + std::to_string(count));
  std::size_t cursor = 0;
  base.normalTransforms.resize(base.positions.size());
  for (std::size_t i = 0; i < count; ++i) {
    glm::mat4 blended(0.0f);
    float total = 0;
    for (std::uint32_t k = 0; k < vcount[i]; ++k, cursor += stride) {
      if (cursor + stride > pairs.size()) fail(vElement, "<v> ends before <vcount> says it should");
      const long long joint = pairs[cursor + jointInput], weightIndex = pairs[cursor + weightInput];
      if (weightIndex < 0 || std::size_t(weightIndex) >= weightSource->count)
        fail(vElement, "weight index " + std::to_string(weightIndex) + " is out of range");
      if (joint >= static_cast<long long>(skinning.size()) || joint < -1)
        fail(vElement, "joint index " + std::to_string(joint) + " is out of range");
      const float w = weightSource->at(std::size_t(weightIndex), 0);
      blended += w * (joint < 0 ? bindShape : skinning[std::size_t(joint)]);
      total += w;
    }
    if (total <= 0) blended = bindShape;
    const glm::mat3 linear(blended);
    base.positions[i] = glm::vec3(blended * glm::vec4(base.positions[i], 1.0f));
    for (auto& key : base.keys) key.deltas[i] = linear * key.deltas[i];
    base.normalTransforms[i] = glm::inverseTranspose(linear);
  }
}

// --- scene ------------------------------------------------------------------------------------

glm::mat4 Loader::localTransform(const Element* node) {
  glm::mat4 m(1.0f);
  for (const Element* t = node->firstChildElement(); t; t = t->nextSiblingElement()) {
    const std::string_view name = t->name();
    if (name == "matrix") {
      m *= glm::transpose(glm::make_mat4(floats(t, 16).data()));
    } else if (name == "translate") {
      const auto v = floats(t, 3);
      m = glm::translate(m, glm::vec3(v[0], v[1], v[2]));
    } else if (name == "scale") {
      const auto v = floats(t, 3);
      m = glm::scale(m, glm::vec3(v[0], v[1], v[2]));
    } else if (name == "rotate") {
      const auto v = floats(t, 4);
      const glm::vec3 axis(v[0], v[1], v[2]);
      if (glm::length(axis) < 1e-12f) {
        if (v[3] != 0) fail(t, "<rotate> has a zero axis");
        continue;
      }
      m = glm::rotate(m, glm::radians(v[3]), glm::normalize(axis));
    } else if (name == "lookat") {
      const auto v = floats(t, 9);
      const glm::vec3 eye(v[0], v[1], v[2]), interest(v[3], v[4], v[5]), up(v[6], v[7], v[8]);
      if (glm::length(glm::cross(interest - eye, up)) < 1e-12f)
        fail(t, "<lookat> is degenerate: the eye is at the point of interest or up is parallel to the view");
      m *= glm::inverse(glm::lookAt(eye, interest, up));
    }
  }
  return m;
}

void Loader::computeNodeWorlds(const Element* node, const glm::mat4& parent, int depth) {
  if (depth > limits_.maxNodeDepth) fail(node, "nodes are nested more than " + std::to_string(limits_.maxNodeDepth) + " deep");
  countNodeVisit(node);
  const glm::mat4 world = parent * localTransform(node);
  if (nodeWorlds_.insert_or_assign(node, world).second) sceneNodes_.push_back(node);
  for (const Element* child = node->firstChildElement("node"); child; child = child->nextSiblingElement("node"))
    computeNodeWorlds(child, world, depth + 1);
  for (const Element* in = node->firstChildElement("instance_node"); in; in = in->nextSiblingElement("instance_node"))
    computeNodeWorlds(resolve(in, "url", "node"), world, depth + 1);
  for (const Element* ic = node->firstChildElement("instance_controller"); ic;
       ic = ic->nextSiblingElement("instance_controller")) {
    const char* url = attr(ic, "url");
    if (!url || url[0] != '#') continue;  // reported when the scene is walked
    // Every controller in the chain counts as used by the scene.
    auto it = ids_.find(std::string_view(url + 1));
    for (int guard = 0; it != ids_.end() && guard < 32; ++guard) {
      const Element* controller = it->second;
      if (std::strcmp(controller->name(), "controller") != 0) break;
      controllersUsedInScene_.insert(controller);
      const Element* deformer = controller->firstChildElement("morph");
      if (!deformer) deformer = controller->firstChildElement("skin");
      const char* source = deformer ? attr(deformer, "source") : nullptr;
      if (!source || source[0] != '#') break;
      it = ids_.find(std::string_view(source + 1));
    }
  }
}

void Loader::walkNode(const Element* node, const glm::mat4& parent, int depth) {
  if (depth > limits_.maxNodeDepth)
    fail(node, "nodes are nested more than " + std::to_string(limits_.maxNodeDepth) + " deep (an instance_node cycle?)");
  countNodeVisit(node);
  const glm::mat4 world = parent * localTransform(node);
  bool instancesSomething = false;
  for (const Element* child = node->firstChildElement(); child; child = child->nextSiblingElement()) {
    const std::string_view name = child->name();
    if (name.substr(0, 9) == "instance_") instancesSomething = true;
    if (name == "instance_geometry") {
      const Element* geometry = resolve(child, "url", "geometry");
      Deformed d;
      d.mesh = &mesh(geometry);
      d.positions = d.mesh->positions;
      // Shape keys of a morph the scene never instances (Blender's exporter writes this).
      for (const Element* lib = doc_.rootElement()->firstChildElement("library_controllers"); lib;
           lib = lib->nextSiblingElement("library_controllers"))
        for (const Element* c = lib->firstChildElement("controller"); c; c = c->nextSiblingElement("controller")) {
          const Element* morph = c->firstChildElement("morph");
          if (!morph || controllersUsedInScene_.count(c)) continue;
          const char* source = attr(morph, "source");
          if (source && std::string_view(source) == attr(child, "url")) applyMorph(morph, d);
        }
      addInstance(d, world);
    } else if (name == "instance_controller") {
      addInstance(deformed(child, attr(child, "url"), 0), world);
    } else if (name == "instance_node") {
      walkNode(resolve(child, "url", "node"), world, depth + 1);
    } else if (name == "node") {
      walkNode(child, world, depth + 1);
    }
  }
  const char* nodeName = attr(node, "name");
  const char* type = attr(node, "type");
  if (!instancesSomething && nodeName && *nodeName && !(type && std::strcmp(type, "JOINT") == 0))
    staticAnchors_.push_back({nodeName, glm::vec3(toYUpMetres_ * world * glm::vec4(0, 0, 0, 1))});
}

void Loader::addInstance(const Deformed& d, const glm::mat4& nodeWorld) {
  const Mesh& m = *d.mesh;
  const glm::mat4 world = toYUpMetres_ * nodeWorld;
  const glm::mat3 linear(world);
  const glm::mat3 normalMatrix = glm::inverseTranspose(linear);
  const bool mirrored = glm::determinant(linear) < 0;
  const auto first = std::uint32_t(globalPositions_.size());
  if (globalPositions_.size() + d.positions.size() > limits_.maxPositions)
    fail(m.element, "the part would have more than " + std::to_string(limits_.maxPositions) + " positions");
  for (const auto& p : d.positions) globalPositions_.push_back(glm::vec3(world * glm::vec4(p, 1.0f)));

  for (const DeformedKey& key : d.keys) {
    auto it = std::find_if(keys_.begin(), keys_.end(), [&](const PartKey& k) { return k.name == key.name; });
    if (it == keys_.end()) {
      keys_.push_back({key.name, key.fileWeight, {}});
      it = keys_.end() - 1;
    }
    if (!morphMethod_) morphMethod_ = key.method;
    KeySegment segment{first, {}};
    segment.deltas.reserve(key.deltas.size());
    for (const auto& delta : key.deltas) segment.deltas.push_back(linear * delta);
    it->segments.push_back(std::move(segment));
  }

  // The paint layer: the set named "paint", else "Col", else the first; the others are anchors.
  std::size_t paint = m.colorSets.size();
  for (const char* preferred : {"paint", "Col"})
    for (std::size_t s = 0; s < m.colorSets.size() && paint == m.colorSets.size(); ++s)
      if (m.colorSets[s].name == preferred) paint = s;
  if (paint == m.colorSets.size() && !m.colorSets.empty()) paint = 0;
  for (std::size_t s = 0; s < m.colorSets.size(); ++s) {
    if (s == paint) continue;
    const auto& set = m.colorSets[s];
    auto [it, inserted] = anchorPositions_.try_emplace(set.name);
    if (inserted) anchorOrder_.push_back(set.name);
    // Whiteness per colour item, then per corner: a set has far fewer colours than corners.
    std::vector<bool> whiteItem(set.items);
    for (std::uint32_t item = 0; item < set.items; ++item) whiteItem[item] = isWhite(set.colorOf(item));
    for (std::size_t c = 0; c < set.perCorner.size(); ++c)
      if (set.perCorner[c] != kNoColor && whiteItem[set.perCorner[c]]) it->second.insert(first + m.cornerPosition[c]);
  }

  if (describeOnly_) {
    // A description counts positions and triangles; welding corners into render vertices (by
    // normal, colour and texture coordinate) only matters for the part itself.
    positionUsed_.resize(globalPositions_.size(), false);
    for (std::size_t t = 0; t + 2 < m.cornerPosition.size(); t += 3) {
      for (std::size_t c = t; c < t + 3; ++c) positionUsed_[first + m.cornerPosition[c]] = true;
      ++triangles_;
    }
    if (triangles_ > limits_.maxTriangles)
      fail(m.element, "the part has more than " + std::to_string(limits_.maxTriangles) + " triangles");
    return;
  }
  if (!m.cornerTexcoord.empty()) anyTexcoord_ = true;
  firstVertexOfPosition_.resize(globalPositions_.size(), UINT32_MAX);
  vertices_.reserve(vertices_.size() + d.positions.size());
  for (std::size_t t = 0; t + 2 < m.cornerPosition.size(); t += 3) {
    const std::size_t order[3] = {t, mirrored ? t + 2 : t + 1, mirrored ? t + 1 : t + 2};
    for (std::size_t c : order) {
      const std::uint32_t position = m.cornerPosition[c];
      glm::vec3 n = m.cornerNormal[c];
      if (!d.normalTransforms.empty()) n = d.normalTransforms[position] * n;
      n = normalMatrix * n;
      const float length = glm::length(n);
      n = length > 1e-20f ? n / length : glm::vec3(0, 1, 0);
      VertexKey key{first + position, n, glm::vec4(1.0f), glm::vec2(0.0f)};
      if (paint < m.colorSets.size() && m.colorSets[paint].perCorner[c] != kNoColor) {
        const glm::vec4 color = m.colorSets[paint].colorOf(m.colorSets[paint].perCorner[c]);
        if (color.x != kAbsent) key.color = glm::clamp(color, 0.0f, 1.0f);
      }
      if (!m.cornerTexcoord.empty()) key.texcoord = m.cornerTexcoord[c];
      std::uint32_t id = firstVertexOfPosition_[key.position];
      while (id != UINT32_MAX && !(vertices_[id] == key)) id = nextVertexOfPosition_[id];
      if (id == UINT32_MAX) {
        id = std::uint32_t(vertices_.size());
        vertices_.push_back(key);
        nextVertexOfPosition_.push_back(firstVertexOfPosition_[key.position]);
        firstVertexOfPosition_[key.position] = id;
      }
      indices_.push_back(id);
    }
  }
  if (indices_.size() / 3 > limits_.maxTriangles)
    fail(m.element, "the part has more than " + std::to_string(limits_.maxTriangles) + " triangles");
}

void Loader::finish(Part& part) {
  part.path = path_;
  const std::size_t n = vertices_.size();
  part.positions.resize(n);
  part.normals.resize(n);
  part.colors.resize(n);
  part.positionIndex.resize(n);
  if (anyTexcoord_) part.texcoords.resize(n);
  std::vector<std::uint32_t> firstVertexOfPosition(globalPositions_.size(), UINT32_MAX);
  for (std::size_t v = 0; v < n; ++v) {
    const VertexKey& k = vertices_[v];
    part.positions[v] = globalPositions_[k.position];
    part.normals[v] = k.normal;
    part.colors[v] = k.color;
    part.positionIndex[v] = k.position;
    if (anyTexcoord_) part.texcoords[v] = k.texcoord;
    if (firstVertexOfPosition[k.position] == UINT32_MAX) firstVertexOfPosition[k.position] = std::uint32_t(v);
  }
  part.indices = std::move(indices_);
  part.morphMethod = morphMethod_.value_or(MorphMethod::Normalized);
  std::vector<glm::vec3> perPosition;
  for (const PartKey& key : keys_) {
    perPosition.assign(globalPositions_.size(), glm::vec3(0.0f));
    for (const KeySegment& segment : key.segments)
      std::copy(segment.deltas.begin(), segment.deltas.end(), perPosition.begin() + segment.firstPosition);
    ShapeKey shapeKey;
    shapeKey.name = key.name;
    shapeKey.fileWeight = key.fileWeight;
    shapeKey.positionDeltas.resize(n);
    for (std::size_t v = 0; v < n; ++v) shapeKey.positionDeltas[v] = perPosition[part.positionIndex[v]];
    part.shapeKeys.push_back(std::move(shapeKey));
  }
  addNormalDeltas(part);
  for (const std::string& name : anchorOrder_) {
    ColorAnchor anchor;
    anchor.name = name;
    for (std::uint32_t position : anchorPositions_[name])
      if (firstVertexOfPosition[position] != UINT32_MAX) anchor.vertices.push_back(firstVertexOfPosition[position]);
    part.colorAnchors.push_back(std::move(anchor));
  }
  part.staticAnchors = std::move(staticAnchors_);
  if (n > 0) {
    part.boundsMin = part.boundsMax = part.positions[0];
    for (const auto& p : part.positions) {
      part.boundsMin = glm::min(part.boundsMin, p);
      part.boundsMax = glm::max(part.boundsMax, p);
    }
  }
}

// The number arrays are most of a file's bytes. The XML reader would scan them and copy them;
// instead they are cut out of the text it parses (their
// newlines kept, so line numbers stay right) and read in place. Returns false, and the document
// is parsed whole, when anything unusual (markup inside an array, an unterminated construct)
// makes the cut uncertain.
namespace {
bool isBulkTag(std::string_view name) {
  return name == "float_array" || name == "p" || name == "v" || name == "vcount" || name == "h";
}
}  // namespace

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

std::string describeXmlError(const xml::Document& doc) {
  std::string what;
  switch (doc.error()) {
    case xml::XmlError::EmptyDocument: return "the file is empty (no XML element)";
    case xml::XmlError::MismatchedElement: what = "an end tag does not match its start tag"; break;
    case xml::XmlError::MalformedElement: what = "an element is not closed or is malformed"; break;
    case xml::XmlError::MalformedAttribute: what = "an attribute is malformed"; break;
    case xml::XmlError::MalformedText: what = "text is malformed"; break;
    case xml::XmlError::MalformedCdata: what = "a CDATA section is malformed"; break;
    case xml::XmlError::MalformedComment: what = "a comment is not closed"; break;
    case xml::XmlError::MalformedDeclaration: what = "an XML declaration is malformed"; break;
    case xml::XmlError::MalformedMarkup: what = "a <! or <? construct is malformed"; break;
    case xml::XmlError::DepthExceeded: what = "elements are nested too deeply"; break;
    case xml::XmlError::None: what = "the XML is malformed"; break;
  }
  if (!doc.errorDetail().empty()) what += " (" + doc.errorDetail() + ")";
  return "malformed XML: " + what;
}

void Loader::run() {
  // A document type declaration could declare entities; none is ever expanded or fetched.
  if (const auto doctype = text_.find("<!DOCTYPE"); doctype != std::string_view::npos) {
    const auto line = std::uint32_t(1 + std::count(text_.begin(), text_.begin() + std::ptrdiff_t(doctype), '\n'));
    throw LoadFailure{"document type declarations (<!DOCTYPE>) are not allowed in COLLADA parts", line,
                      columnOf(line, "<!DOCTYPE")};
  }
  ReusedBuffer<HollowedText> hollowedBuffer;  // the XML reader parses a copy: needed only until then
  std::string& hollowed = hollowedBuffer.text();
  std::vector<std::string_view> bulkSpans;
  bool hollow = hollowBulkText(hollowed, bulkSpans);
  if (hollow) hollow = doc_.parse(hollowed.data(), hollowed.size()) && mapBulkText(bulkSpans);
  if (!hollow) {  // the whole text, so errors and odd documents are judged as written
    bulkText_.clear();
    doc_.parse(text_.data(), text_.size());
  }
  if (doc_.error() != xml::XmlError::None) {
    const auto line = std::uint32_t(std::max(doc_.errorLine(), 0));
    throw LoadFailure{describeXmlError(doc_), line, 0};
  }
  const Element* root = doc_.rootElement();
  if (!root) throw LoadFailure{"the file has no XML element", 0, 0};
  if (std::strcmp(root->name(), "COLLADA") != 0)
    fail(root, std::string("not a COLLADA document: the root element is <") + root->name() + ">, expected <COLLADA>");
  indexIds(root);

  // Units and up axis → Y-up metres, +Z front (Blender's −Y front maps to +Z).
  float metres = 1.0f;
  glm::mat4 axes(1.0f);
  if (const Element* asset = root->firstChildElement("asset")) {
    if (const Element* unit = asset->firstChildElement("unit")) {
      if (const char* meter = attr(unit, "meter")) {
          std::vector<float> value;
        std::size_t bad = 0;
        bool notFinite = false;
        if (!parseFloatList(meter, value, bad, notFinite) || value.size() != 1 || !(value[0] > 0))
          fail(unit, std::string("<unit meter=\"") + meter + "\"> is not a positive number");
        metres = value[0];
      }
    }
    if (const Element* up = asset->firstChildElement("up_axis")) {
      std::string axis(textOf(up));
      axis.erase(0, axis.find_first_not_of(" \t\r\n"));
      axis.erase(axis.find_last_not_of(" \t\r\n") + 1);
      if (axis == "Z_UP") axes = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 1));
      else if (axis == "X_UP") axes = glm::mat4(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
      else if (axis != "Y_UP") fail(up, "<up_axis> must be X_UP, Y_UP or Z_UP, not '" + axis + "'");
    }
  }
  toYUpMetres_ = glm::scale(axes, glm::vec3(metres));

  // The scene: the one <scene> instances, else the first visual scene.
  const Element* visualScene = nullptr;
  if (const Element* scene = root->firstChildElement("scene"))
    if (const Element* ivs = scene->firstChildElement("instance_visual_scene"))
      visualScene = resolve(ivs, "url", "visual_scene");
  if (!visualScene)
    if (const Element* lib = root->firstChildElement("library_visual_scenes"))
      visualScene = lib->firstChildElement("visual_scene");

  if (visualScene) {
    for (const Element* node = visualScene->firstChildElement("node"); node; node = node->nextSiblingElement("node"))
      computeNodeWorlds(node, glm::mat4(1.0f), 0);
    for (const Element* node = visualScene->firstChildElement("node"); node; node = node->nextSiblingElement("node"))
      walkNode(node, glm::mat4(1.0f), 0);
  } else {
    // No scene: every geometry that is not a morph target or a controller's source, with its
    // morphs; skins need a scene for their joints and are skipped.
    std::unordered_set<std::string_view> notStandalone;
    for (const Element* lib = root->firstChildElement("library_controllers"); lib;
         lib = lib->nextSiblingElement("library_controllers"))
      for (const Element* c = lib->firstChildElement("controller"); c; c = c->nextSiblingElement("controller"))
        for (const Element* deformer = c->firstChildElement(); deformer; deformer = deformer->nextSiblingElement()) {
          if (const char* source = attr(deformer, "source"); source && source[0] == '#') notStandalone.insert(source + 1);
          if (const Element* targets = deformer->firstChildElement("targets"))
            for (const Input& in : inputsOf(targets))
              if (in.semantic == "MORPH_TARGET")
                for (const std::string& id : nameArray(in.source)) notStandalone.insert(findId(in.source, id, nullptr)->attribute("id"));
        }
    for (const Element* lib = root->firstChildElement("library_geometries"); lib;
         lib = lib->nextSiblingElement("library_geometries"))
      for (const Element* g = lib->firstChildElement("geometry"); g; g = g->nextSiblingElement("geometry")) {
        const char* id = attr(g, "id");
        if (id && notStandalone.count(id)) continue;
        Deformed d;
        d.mesh = &mesh(g);
        d.positions = d.mesh->positions;
        addInstance(d, glm::mat4(1.0f));
      }
    for (const Element* lib = root->firstChildElement("library_controllers"); lib;
         lib = lib->nextSiblingElement("library_controllers"))
      for (const Element* c = lib->firstChildElement("controller"); c; c = c->nextSiblingElement("controller")) {
        const char* id = attr(c, "id");
        if (!c->firstChildElement("morph") || (id && notStandalone.count(id))) continue;
        const std::string url = std::string("#") + (id ? id : "");
        addInstance(deformed(c, url.c_str(), 0), glm::mat4(1.0f));
      }
  }
}

std::shared_ptr<Part> Loader::part() {
  auto part = std::make_shared<Part>();
  finish(*part);
  return part;
}

ModelInfo Loader::describe() const {
  ModelInfo info;
  info.status = ModelInfo::Status::Ok;
  info.path = path_;
  // What finish() would make of the loader's state, per COLLADA position instead of per render
  // vertex: the positions some triangle uses are those with a render vertex.
  std::vector<bool> hasVertex = positionUsed_;
  hasVertex.resize(globalPositions_.size(), false);
  std::vector<std::vector<glm::vec3>> deltas;  // per key, per position
  for (const PartKey& key : keys_) {
    info.shapeKeys.push_back(key.name);
    auto& perPosition = deltas.emplace_back(globalPositions_.size(), glm::vec3(0.0f));
    for (const KeySegment& segment : key.segments)
      std::copy(segment.deltas.begin(), segment.deltas.end(), perPosition.begin() + segment.firstPosition);
  }
  for (const std::string& name : anchorOrder_) {
    AnchorInfo anchor;
    anchor.name = name;
    std::vector<glm::vec3> points;
    std::vector<std::uint32_t> positions;
    for (std::uint32_t position : anchorPositions_.at(name))
      if (hasVertex[position]) {
        positions.push_back(position);
        points.push_back(globalPositions_[position]);
      }
    // Part::anchorPosition: an empty node of the same name wins, else the mean of the vertices.
    const auto sameName = std::find_if(staticAnchors_.begin(), staticAnchors_.end(),
                                       [&](const StaticAnchor& a) { return a.name == name; });
    anchor.position = toArray(sameName != staticAnchors_.end() ? sameName->position : meanOfPoints(points));
    for (std::size_t k = 0; k < keys_.size(); ++k)
      if (std::any_of(positions.begin(), positions.end(),
                      [&](std::uint32_t position) { return movesRegion(deltas[k][position]); }))
        anchor.keysMovingRegion.push_back(keys_[k].name);
    info.anchors.push_back(std::move(anchor));
  }
  for (const StaticAnchor& a : staticAnchors_) {
    AnchorInfo anchor;
    anchor.name = a.name;
    anchor.fromColorSet = false;
    anchor.position = toArray(a.position);
    info.anchors.push_back(std::move(anchor));
  }
  info.triangleCount = triangles_;
  bool any = false;
  glm::vec3 lo(0.0f), hi(0.0f);
  for (std::size_t position = 0; position < hasVertex.size(); ++position) {
    if (!hasVertex[position]) continue;
    ++info.vertexCount;
    lo = any ? glm::min(lo, globalPositions_[position]) : globalPositions_[position];
    hi = any ? glm::max(hi, globalPositions_[position]) : globalPositions_[position];
    any = true;
  }
  if (any) {
    info.boundsMin = toArray(lo);
    info.boundsMax = toArray(hi);
  }
  return info;
}

}  // namespace

namespace {

// Runs the loader over a document in memory and hands it to `take` (part or description); any
// failure fills `error` and gives a default-constructed result.
template <class Take>
auto loadText(std::string_view text, const std::string& path, LoadError& error, const LoadLimits& limits,
              Take take, bool describeOnly) -> decltype(take(std::declval<Loader&>())) {
  error = LoadError{};
  error.path = path;
  std::string converted;
  std::string_view utf8;
  if (std::string problem = normaliseEncoding(text, converted, utf8); !problem.empty()) {
    error.message = problem;
    return {};
  }
  try {
    Loader loader(utf8, path, limits, describeOnly);
    loader.run();
    return take(loader);
  } catch (const LoadFailure& failure) {
    error.message = failure.message;
    error.line = failure.line;
    error.column = failure.column;
  } catch (const std::bad_alloc&) {
    error.message = "out of memory while reading the file";
  } catch (const std::exception& e) {
    error.message = std::string("cannot read the file: ") + e.what();
  }
  return {};
}

std::shared_ptr<Part> takePart(Loader& loader) { return loader.part(); }
std::shared_ptr<ModelInfo> takeDescription(Loader& loader) { return std::make_shared<ModelInfo>(loader.describe()); }


}  // namespace

std::shared_ptr<Part> loadColladaText(std::string_view text, const std::string& path, LoadError& error,
                                      const LoadLimits& limits) {
  return loadText(text, path, error, limits, takePart, false);
}

std::shared_ptr<ModelInfo> describeColladaText(std::string_view text, const std::string& path, LoadError& error,
                                               const LoadLimits& limits) {
  return loadText(text, path, error, limits, takeDescription, true);
}

std::shared_ptr<Part> loadColladaFile(const std::string& path, LoadError& error, const LoadLimits& limits) {
  ReusedBuffer<FileBytes> bytes;
  return readPartFile(path, error, limits, bytes.text()) ? loadColladaText(bytes.text(), path, error, limits) : nullptr;
}

std::shared_ptr<ModelInfo> describeColladaFile(const std::string& path, LoadError& error, const LoadLimits& limits) {
  ReusedBuffer<FileBytes> bytes;
  return readPartFile(path, error, limits, bytes.text()) ? describeColladaText(bytes.text(), path, error, limits)
                                                         : nullptr;
}

}  // namespace mcl::engine
