// The COLLADA loader's materials: <instance_material> bindings of the primitives' symbols, and
// each <material>'s <effect> (profile_COMMON) turned into a metallic-roughness material
// (docs/parts.md, "Materials").
#include "collada_loader.h"
#include "part_building.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace mcl::engine::collada_detail {

namespace {

// The <technique> of an effect's profile_COMMON: its lambert, phong, blinn or constant shader.
const Element* commonShader(const Element* effect) {
  const Element* profile = effect->firstChildElement("profile_COMMON");
  const Element* technique = profile ? profile->firstChildElement("technique") : nullptr;
  if (!technique) return nullptr;
  for (const char* shader : {"phong", "blinn", "lambert", "constant"})
    if (const Element* e = technique->firstChildElement(shader)) return e;
  return nullptr;
}

float luminance(const glm::vec4& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

}  // namespace

// A binding to nothing leaves its triangles paint instead of refusing the part: materials only
// dress the geometry, and exporters do write such bindings (an id that no element has).
const Element* Loader::materialWithId(std::string_view id) const {
  auto it = ids_.find(id);
  return it != ids_.end() && std::strcmp(it->second->name(), "material") == 0 ? it->second : nullptr;
}

std::vector<std::uint32_t> Loader::boundMaterials(const Mesh& mesh, const Element* instance) {
  std::vector<std::uint32_t> out(mesh.materialSymbols.size(), kNoPartMaterial);
  const Element* bind = instance ? instance->firstChildElement("bind_material") : nullptr;
  const Element* common = bind ? bind->firstChildElement("technique_common") : nullptr;
  for (std::size_t s = 0; s < mesh.materialSymbols.size(); ++s) {
    const std::string& symbol = mesh.materialSymbols[s];
    if (symbol.empty()) continue;
    const Element* bound = nullptr;
    for (const Element* im = common ? common->firstChildElement("instance_material") : nullptr; im && !bound;
         im = im->nextSiblingElement("instance_material")) {
      const char* name = attr(im, "symbol");
      const char* target = attr(im, "target");
      if (name && symbol == name && target && target[0] == '#') bound = materialWithId(target + 1);
    }
    // Without a binding (a file without a visual scene, or an exporter that leaves it out) a
    // symbol that is a material's id names that material.
    if (!bound) bound = materialWithId(symbol);
    if (bound) out[s] = partMaterial(bound);
  }
  return out;
}

std::uint32_t Loader::partMaterial(const Element* material) {
  const auto known = materialOfElement_.find(material);
  if (known != materialOfElement_.end()) return known->second;
  const auto index = std::uint32_t(materials_.size());
  materials_.push_back(readMaterial(material));
  materialOfElement_.emplace(material, index);
  return index;
}

PartMaterial Loader::readMaterial(const Element* element) {
  PartMaterial out;
  Material& m = out.material;
  const char* name = attr(element, "name");
  const char* id = attr(element, "id");
  m.name = name && *name ? name : id ? id : "material";
  m.materialClass = classOfMaterialName(m.name);
  const Element* instanceEffect = element->firstChildElement("instance_effect");
  if (!instanceEffect) return out;  // a material without an effect: default factors
  const char* url = attr(instanceEffect, "url");
  const auto effect = url && url[0] == '#' ? ids_.find(std::string_view(url + 1)) : ids_.end();
  if (effect == ids_.end() || std::strcmp(effect->second->name(), "effect") != 0) return out;  // as unbound
  const Element* shader = commonShader(effect->second);
  if (!shader) return out;
  // A colour parameter: its <color>, or a <texture>, which parts do not carry.
  auto color = [&](const char* parameter, glm::vec4& value) {
    const Element* p = shader->firstChildElement(parameter);
    if (!p) return false;
    if (const Element* c = p->firstChildElement("color")) {
      const auto v = floats(c, 0);
      if (v.size() != 3 && v.size() != 4) fail(c, "<color> needs 3 or 4 numbers, it has " + std::to_string(v.size()));
      value = {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0f};
      return true;
    }
    if (p->firstChildElement("texture")) out.ignoredTextures = true;
    return false;
  };
  auto number = [&](const char* parameter, float& value) {
    const Element* p = shader->firstChildElement(parameter);
    const Element* f = p ? p->firstChildElement("float") : nullptr;
    if (f) value = floats(f, 1)[0];
    return f != nullptr;
  };
  glm::vec4 diffuse(1.0f), emission(0.0f);
  color("diffuse", diffuse);
  if (color("emission", emission)) m.emissive = glm::clamp(glm::vec3(emission), 0.0f, 1.0f);
  // Blinn-Phong's exponent n and GGX's roughness r match where alpha = r² = sqrt(2 / (n + 2)).
  float shininess = 0;
  if (number("shininess", shininess))
    m.roughness = shininess > 0 ? std::clamp(std::pow(2.0f / (shininess + 2.0f), 0.25f), 0.0f, 1.0f) : 1.0f;
  float ior = 0;
  if (number("index_of_refraction", ior) && ior >= 1.0f) m.ior = ior;
  // Opacity as COLLADA 1.4.1 defines it for each opaque mode (A_ONE is the default).
  float transparency = 1.0f;
  number("transparency", transparency);
  glm::vec4 transparent(1.0f);
  if (const Element* t = shader->firstChildElement("transparent"); t && color("transparent", transparent)) {
    const char* mode = attr(t, "opaque");
    const std::string_view opaque = mode ? mode : "A_ONE";
    float opacity = transparent.a * transparency;
    if (opaque == "A_ZERO") opacity = 1.0f - transparent.a * transparency;
    else if (opaque == "RGB_ZERO") opacity = 1.0f - luminance(transparent) * transparency;
    else if (opaque == "RGB_ONE") opacity = luminance(transparent) * transparency;
    diffuse.a *= std::clamp(opacity, 0.0f, 1.0f);
  }
  m.baseColor = glm::clamp(diffuse, 0.0f, 1.0f);
  if (m.baseColor.a < 1.0f) m.alphaMode = AlphaMode::Blend;
  return out;
}

}  // namespace mcl::engine::collada_detail
