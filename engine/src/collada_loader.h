// Internal to the COLLADA loader: the loader's state and the types it builds a part from, shared
// by its parts — collada_xml.cpp (errors, XML helpers, arrays and sources, the number arrays cut
// out of the text), collada_mesh.cpp (meshes and their primitives), collada_controllers.cpp
// (morphs and skins), collada_scene.cpp (the node tree, instances, the part) and collada.cpp
// (the document as a whole, the description, the entry points). One pass over the XML tree
// builds an id index; geometry, sources and controllers are then parsed on demand as the visual
// scene (or, without one, the libraries) reaches them. Every failure is a LoadFailure thrown at
// the element that is wrong and turned into a LoadError at the top; nothing else escapes.
#pragma once
#include "xml_document.h"

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <glm/glm.hpp>

#include "mcl/engine/collada.h"
#include "mcl/engine/model_provider.h"
#include "mcl/engine/part.h"

namespace mcl::engine::collada_detail {

using xml::Element;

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
  // The material symbol of each triangle (an index into materialSymbols): the `material`
  // attribute of the primitive it came from, bound per instance by <instance_material>.
  std::vector<std::string> materialSymbols;
  std::vector<std::uint32_t> triangleSymbol;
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

// In the header: the scene reads a colour per corner.
inline glm::vec4 Mesh::ColorSet::colorOf(std::uint32_t item) const {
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

// XML's whitespace; std::isspace is a library call per character on hot paths.
inline bool isXmlSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

// Whether an anchor layer's colour marks its region (luminance at least kWhiteLuminance).
inline bool isWhite(const glm::vec4& c) {
  return c.x != kAbsent && 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z >= kWhiteLuminance;
}

class Loader {
 public:
  // `describeOnly`: describe() will be asked, part() not; render vertices are not welded then.
  Loader(std::string_view text, const std::string& path, const LoadLimits& limits, bool describeOnly = false,
         PartDetail detail = PartDetail::Full)
      : text_(text), path_(path), limits_(limits), describeOnly_(describeOnly), detail_(detail) {}

  // Parses and validates the whole document; every LoadFailure is thrown from here.
  void run();
  // After run(): the part, or only what the front end needs of it (the same as describePart of
  // the part, without building its per-vertex arrays and shape-key normals).
  std::shared_ptr<Part> part();
  ModelInfo describe() const;

 private:
  // --- errors -----------------------------------------------------------------------------
  [[noreturn]] void fail(const Element* at, const std::string& message) const;
  // For a bad token inside an element's text: the line and column of the token itself.
  [[noreturn]] void failInText(const Element* at, std::string_view elementText, std::size_t offset,
                               const std::string& message) const;
  std::uint32_t columnOf(std::uint32_t line, const std::string& needle) const;

  // --- XML helpers --------------------------------------------------------------------------
  std::string_view textOf(const Element* e) const;
  bool hollowBulkText(std::string& hollowed, std::vector<std::string_view>& spans) const;
  bool mapBulkText(const std::vector<std::string_view>& spans);
  static const char* attr(const Element* e, const char* name) { return e->attribute(name); }
  std::size_t unsignedAttr(const Element* e, const char* name, std::size_t fallback) const;
  // Resolves a "#id" reference; a reference into another file is refused.
  const Element* resolve(const Element* from, const char* attributeName, const char* expectedTag) const;
  const Element* resolveUrl(const Element* from, std::string_view url, const char* expectedTag) const;
  const Element* findId(const Element* from, std::string_view id, const char* expectedTag) const;
  void indexIds(const Element* root);

  // --- arrays and sources -----------------------------------------------------------------
  const std::vector<float>& floatArray(const Element* array);
  const Source& source(const Element* sourceElement, std::size_t components);
  Source readSource(const Element* sourceElement);
  std::vector<std::string> nameArray(const Element* sourceElement);
  std::vector<Input> inputsOf(const Element* parent);

  // --- meshes -----------------------------------------------------------------------------
  const Mesh& mesh(const Element* geometry);
  void readPrimitive(const Element* primitive, const Element* verticesElement, Mesh& mesh);
  class PrimitiveReader;  // readPrimitive's state (collada_mesh.cpp)
  static void triangulate(const std::vector<glm::vec3>& points, std::vector<std::uint32_t>& out);

  // --- controllers and scene ----------------------------------------------------------------
  Deformed deformed(const Element* from, const char* url, int depth);
  void applyMorph(const Element* morph, Deformed& base);
  void applySkin(const Element* skin, Deformed& base);
  glm::mat4 localTransform(const Element* node);
  void computeNodeWorlds(const Element* node, const glm::mat4& parent, int depth);
  void walkNode(const Element* node, const glm::mat4& parent, int depth);
  // instance_node can reuse a node many times at every level: bound the whole walk, not just its depth.
  void countNodeVisit(const Element* node);
  std::size_t nodeVisits_ = 0;
  std::size_t shapeKeyValues_ = 0;
  void addInstance(const Deformed& d, const glm::mat4& nodeWorld, const Element* instance);

  // --- materials (collada_materials.cpp) ------------------------------------------------------
  // The part material of each of the mesh's symbols for this instance: what its
  // <bind_material> binds the symbol to, UINT32_MAX where it binds nothing.
  std::vector<std::uint32_t> boundMaterials(const Mesh& mesh, const Element* instance);
  const Element* materialWithId(std::string_view id) const;
  std::uint32_t partMaterial(const Element* material);
  PartMaterial readMaterial(const Element* material);
  std::vector<PartMaterial> materials_;
  std::unordered_map<const Element*, std::uint32_t> materialOfElement_;
  std::vector<std::uint32_t> triangleMaterial_;  // per triangle of indices_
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
    std::uint32_t material;  // corners of different materials stay apart (their colours may differ)
    bool operator==(const VertexKey& o) const {
      return position == o.position && normal == o.normal && color == o.color && texcoord == o.texcoord &&
             material == o.material;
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
  const PartDetail detail_;  // part(): whether the shape keys' normals are built
  std::vector<bool> positionUsed_;  // describeOnly_: positions that some triangle corner uses
  std::size_t triangles_ = 0;       // describeOnly_: triangles seen
  std::vector<PartKey> keys_;
  std::optional<MorphMethod> morphMethod_;
  std::map<std::string, std::set<std::uint32_t>> anchorPositions_;  // name → white position indices
  std::vector<std::string> anchorOrder_;
  std::vector<StaticAnchor> staticAnchors_;
};

}  // namespace mcl::engine::collada_detail
