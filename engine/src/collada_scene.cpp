// The COLLADA loader's scene: node transforms, the walk that instances geometry and controllers,
// each instance added to the part in Y-up metres, and the part built from it.
#include "collada_loader.h"

#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "part_building.h"

namespace mcl::engine::collada_detail {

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

void Loader::countNodeVisit(const Element* node) {
  if (++nodeVisits_ > limits_.maxNodeVisits)
    fail(node, "the scene reaches more than " + std::to_string(limits_.maxNodeVisits) +
                   " nodes through instance_node; is a library node instanced exponentially often?");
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
      addInstance(d, world, child);
    } else if (name == "instance_controller") {
      addInstance(deformed(child, attr(child, "url"), 0), world, child);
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

void Loader::addInstance(const Deformed& d, const glm::mat4& nodeWorld, const Element* instance) {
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

  // Resolved when describing too, so that both report a broken binding alike.
  const std::vector<std::uint32_t> materialOfSymbol = boundMaterials(m, instance);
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
    const std::uint32_t material = t / 3 < m.triangleSymbol.size() ? materialOfSymbol[m.triangleSymbol[t / 3]] : kNoPartMaterial;
    triangleMaterial_.push_back(material);
    for (std::size_t c : order) {
      const std::uint32_t position = m.cornerPosition[c];
      glm::vec3 n = m.cornerNormal[c];
      if (!d.normalTransforms.empty()) n = d.normalTransforms[position] * n;
      n = normalMatrix * n;
      const float length = glm::length(n);
      n = length > 1e-20f ? n / length : glm::vec3(0, 1, 0);
      VertexKey key{first + position, n, glm::vec4(1.0f), glm::vec2(0.0f), material};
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
  assignMaterials(part, std::move(materials_), triangleMaterial_);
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
  if (detail_ == PartDetail::Full) addNormalDeltas(part);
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

}  // namespace mcl::engine::collada_detail
