// The COLLADA loader's controllers: morphs (shape keys) and skins (posed by the scene's joints).
#include "collada_loader.h"

#include <algorithm>
#include <charconv>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "collada_text.h"

namespace mcl::engine::collada_detail {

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

}  // namespace mcl::engine::collada_detail
