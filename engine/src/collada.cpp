// The COLLADA part loader: the document as a whole (encoding, the XML parse, units and up axis,
// which scene to walk), the description for the front end, and the entry points. The loader's
// parts and how they fit together: collada_loader.h.
#include "mcl/engine/collada.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

#include "collada_loader.h"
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

namespace collada_detail {

using namespace describe_detail;

namespace {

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

}  // namespace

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
        addInstance(d, glm::mat4(1.0f), nullptr);
      }
    for (const Element* lib = root->firstChildElement("library_controllers"); lib;
         lib = lib->nextSiblingElement("library_controllers"))
      for (const Element* c = lib->firstChildElement("controller"); c; c = c->nextSiblingElement("controller")) {
        const char* id = attr(c, "id");
        if (!c->firstChildElement("morph") || (id && notStandalone.count(id))) continue;
        const std::string url = std::string("#") + (id ? id : "");
        addInstance(deformed(c, url.c_str(), 0), glm::mat4(1.0f), nullptr);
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

}  // namespace collada_detail

namespace {

using collada_detail::FileBytes;
using collada_detail::LoadFailure;
using collada_detail::Loader;
using collada_detail::normaliseEncoding;
using collada_detail::ReusedBuffer;

// Runs the loader over a document in memory and hands it to `take` (part or description); any
// failure fills `error` and gives a default-constructed result.
template <class Take>
auto loadText(std::string_view text, const std::string& path, LoadError& error, const LoadLimits& limits,
              Take take, bool describeOnly, PartDetail detail = PartDetail::Full)
    -> decltype(take(std::declval<Loader&>())) {
  error = LoadError{};
  error.path = path;
  std::string converted;
  std::string_view utf8;
  if (std::string problem = normaliseEncoding(text, converted, utf8); !problem.empty()) {
    error.message = problem;
    return {};
  }
  try {
    Loader loader(utf8, path, limits, describeOnly, detail);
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
                                      const LoadLimits& limits, PartDetail detail) {
  return loadText(text, path, error, limits, takePart, false, detail);
}

std::shared_ptr<ModelInfo> describeColladaText(std::string_view text, const std::string& path, LoadError& error,
                                               const LoadLimits& limits) {
  return loadText(text, path, error, limits, takeDescription, true);
}

std::shared_ptr<Part> loadColladaFile(const std::string& path, LoadError& error, const LoadLimits& limits,
                                      PartDetail detail) {
  ReusedBuffer<FileBytes> bytes;
  return readPartFile(path, error, limits, bytes.text()) ? loadColladaText(bytes.text(), path, error, limits, detail)
                                                         : nullptr;
}

std::shared_ptr<ModelInfo> describeColladaFile(const std::string& path, LoadError& error, const LoadLimits& limits) {
  ReusedBuffer<FileBytes> bytes;
  return readPartFile(path, error, limits, bytes.text()) ? describeColladaText(bytes.text(), path, error, limits)
                                                         : nullptr;
}

}  // namespace mcl::engine
