// The COLLADA loader's meshes: a <geometry>'s positions, and its primitives triangulated into
// corners with their normals, texture coordinates and colour sets.
#include "collada_loader.h"

#include <algorithm>
#include <cstring>

#include "collada_text.h"

namespace mcl::engine::collada_detail {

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

// Reads one primitive of a mesh: its inputs become channels (where each attribute of a corner
// comes from), its <p> (and <vcount>) become corners appended to the mesh, triangulated.
class Loader::PrimitiveReader {
 public:
  PrimitiveReader(Loader& loader, const Element* prim, const Element* verticesElement, Mesh& m)
      : loader_(loader), prim_(prim), verticesElement_(verticesElement), m_(m), kind_(prim->name()),
        polygons_(kind_ == "polygons"), polylist_(kind_ == "polylist"), triangles_(kind_ == "triangles"),
        fans_(kind_ == "trifans"), strips_(kind_ == "tristrips"), currentP_(prim) {}

  // lines, linestrips, vertices, source, extra: not primitives that have faces.
  bool hasFaces() const { return polygons_ || polylist_ || triangles_ || fans_ || strips_; }

  void read() {
    readChannels();
    const std::size_t declaredCount = loader_.unsignedAttr(prim_, "count", 0);
    if (triangles_) {
      readTriangles(declaredCount);
    } else if (polylist_) {
      if (!readPolylist(declaredCount)) return;
    } else {
      readFaces(declaredCount);
    }
    if (!m_.cornerTexcoord.empty() && m_.cornerTexcoord.size() < m_.cornerPosition.size())
      m_.cornerTexcoord.resize(m_.cornerPosition.size(), glm::vec2(0.0f));
    recordMaterialSymbol();
  }

 private:
  struct Channel {
    const Source* source = nullptr;
    std::uint32_t offset = 0;
    bool perPosition = false;  // declared in <vertices>: indexed by the position index
  };
  struct ColorChannel {
    Channel channel;
    std::size_t set;          // index into m.colorSets
    std::uint32_t firstItem;  // of the channel's source in the set
  };

  void addAttribute(const Input& in, std::uint32_t offset, bool perPosition) {
    if (in.semantic == "NORMAL" && !normal_.source) {
      normal_ = {&loader_.source(in.source, 3), offset, perPosition};
    } else if (in.semantic == "TEXCOORD" && in.set < texcoordSet_) {
      texcoordSet_ = in.set;
      texcoord_ = {&loader_.source(in.source, 2), offset, perPosition};
    } else if (in.semantic == "COLOR") {
      const Source& s = loader_.source(in.source, 3);
      std::size_t index = 0;
      while (index < m_.colorSets.size() && m_.colorSets[index].name != s.name) ++index;
      if (index == m_.colorSets.size()) {
        m_.colorSets.emplace_back();
        m_.colorSets.back().name = s.name;
        m_.colorSets.back().perCorner.assign(m_.cornerPosition.size(), kNoColor);
      }
      for (const auto& c : colors_)
        if (c.set == index) return;  // the same set twice on one primitive: the first wins
      Mesh::ColorSet& set = m_.colorSets[index];
      auto known = std::find(set.sources.begin(), set.sources.end(), &s);
      if (known == set.sources.end()) {
        if (s.count >= kNoColor - set.items) loader_.fail(s.element, "the colour set '" + s.name + "' has too many colours");
        set.sources.push_back(&s);
        set.firstItem.push_back(set.items);
        set.items += std::uint32_t(s.count);
        known = set.sources.end() - 1;
      }
      colors_.push_back({{&s, offset, perPosition}, index, set.firstItem[std::size_t(known - set.sources.begin())]});
    }
  }

  // The primitive's `material` symbol for each triangle it added (an empty symbol binds nothing).
  void recordMaterialSymbol() {
    const char* symbol = attr(prim_, "material");
    const std::string name = symbol ? symbol : "";
    auto known = std::find(m_.materialSymbols.begin(), m_.materialSymbols.end(), name);
    if (known == m_.materialSymbols.end()) known = m_.materialSymbols.insert(known, name);
    m_.triangleSymbol.resize(m_.cornerPosition.size() / 3, std::uint32_t(known - m_.materialSymbols.begin()));
  }

  void readChannels() {
    std::uint32_t maxOffset = 0;
    bool haveVertex = false;
    for (const Input& in : loader_.inputsOf(prim_)) {
      maxOffset = std::max(maxOffset, in.offset);
      if (in.semantic == "VERTEX") {
        if (in.source != verticesElement_) loader_.fail(prim_, "the VERTEX input must name this mesh's <vertices>");
        vertexOffset_ = in.offset;
        haveVertex = true;
      } else {
        addAttribute(in, in.offset, false);
      }
    }
    if (!haveVertex) loader_.fail(prim_, "<" + kind_ + "> has no VERTEX input");
    for (const Input& in : loader_.inputsOf(verticesElement_))
      if (in.semantic != "POSITION") addAttribute(in, vertexOffset_, true);
    stride_ = maxOffset + 1;
  }

  void readIndices(const Element* p) {
    currentP_ = p;
    indices_.clear();
    const std::string_view body = loader_.textOf(p);
    std::size_t bad = 0;
    if (!parseIndexList(body, indices_, bad)) loader_.failInText(p, body, bad, "not a non-negative index in <p>:");
    if (indices_.size() % stride_ != 0)
      loader_.fail(p, "<p> holds " + std::to_string(indices_.size()) + " indices, not a multiple of the " +
                          std::to_string(stride_) + " inputs per corner");
  }

  std::uint32_t itemOf(const Channel& c, const std::uint32_t* corner, std::uint32_t position) const {
    const std::uint32_t item = c.perPosition ? position : corner[c.offset];
    if (item >= c.source->count)
      loader_.fail(currentP_, "index " + std::to_string(item) + " is out of range for source '" + c.source->name +
                                  "' (" + std::to_string(c.source->count) + " entries)");
    return item;
  }

  // Validates one corner's indices and appends its attributes.
  void emitCorner(const std::uint32_t* corner) {
    const std::uint32_t position = corner[vertexOffset_];
    if (position >= m_.positions.size())
      loader_.fail(currentP_, "index " + std::to_string(position) + " is out of range: the mesh has " +
                                  std::to_string(m_.positions.size()) + " positions");
    m_.cornerPosition.push_back(position);
    if (normal_.source) {
      const std::uint32_t i = itemOf(normal_, corner, position);
      m_.cornerNormal.push_back({normal_.source->at(i, 0), normal_.source->at(i, 1), normal_.source->at(i, 2)});
    } else {
      m_.cornerNormal.push_back(glm::vec3(kAbsent));
    }
    if (texcoord_.source) {
      if (m_.cornerTexcoord.size() + 1 < m_.cornerPosition.size()) m_.cornerTexcoord.resize(m_.cornerPosition.size() - 1);
      const std::uint32_t i = itemOf(texcoord_, corner, position);
      m_.cornerTexcoord.push_back({texcoord_.source->at(i, 0), texcoord_.source->at(i, 1)});
    } else if (!m_.cornerTexcoord.empty()) {
      m_.cornerTexcoord.push_back(glm::vec2(0.0f));
    }
    if (colors_.size() == m_.colorSets.size()) {  // the usual case: this primitive has every set
      for (const auto& c : colors_) m_.colorSets[c.set].perCorner.push_back(c.firstItem + itemOf(c.channel, corner, position));
    } else {
      for (auto& set : m_.colorSets) set.perCorner.push_back(kNoColor);
      for (const auto& c : colors_) m_.colorSets[c.set].perCorner.back() = c.firstItem + itemOf(c.channel, corner, position);
    }
  }

  // Room for `more` corners in every per-corner array, growing geometrically: pushing corner by
  // corner into the colour sets' arrays was a good part of loading a part.
  void reserveCorners(std::size_t more) {
    const std::size_t wanted = m_.cornerPosition.size() + more;
    if (wanted <= m_.cornerPosition.capacity()) return;
    const std::size_t capacity = std::max(wanted, 2 * m_.cornerPosition.capacity());
    m_.cornerPosition.reserve(capacity);
    m_.cornerNormal.reserve(capacity);
    if (texcoord_.source || !m_.cornerTexcoord.empty()) m_.cornerTexcoord.reserve(capacity);
    for (auto& set : m_.colorSets) set.perCorner.reserve(capacity);
  }

  void checkTriangleBudget(std::size_t more) const {
    if (m_.cornerPosition.size() / 3 + more > loader_.limits_.maxTriangles)
      loader_.fail(prim_, "more than " + std::to_string(loader_.limits_.maxTriangles) + " triangles");
  }

  // One face of `corners` corners starting at `first` (a corner index into `indices_`).
  void emitPolygon(std::size_t first, std::size_t corners) {
    if (corners < 3) return;  // degenerate faces carry no area
    if (corners > loader_.limits_.maxPolygonCorners)
      loader_.fail(currentP_, "a polygon with " + std::to_string(corners) + " corners exceeds the limit of " +
                                  std::to_string(loader_.limits_.maxPolygonCorners));
    checkTriangleBudget(corners - 2);
    if (corners == 3) {
      for (std::size_t k = 0; k < 3; ++k) emitCorner(&indices_[(first + k) * stride_]);
      return;
    }
    polygonPoints_.clear();
    for (std::size_t k = 0; k < corners; ++k) {
      const std::uint32_t position = indices_[(first + k) * stride_ + vertexOffset_];
      if (position >= m_.positions.size())
        loader_.fail(currentP_, "index " + std::to_string(position) + " is out of range: the mesh has " +
                                    std::to_string(m_.positions.size()) + " positions");
      polygonPoints_.push_back(m_.positions[position]);
    }
    triangulate(polygonPoints_, polygonTriangles_);
    for (std::uint32_t k : polygonTriangles_) emitCorner(&indices_[(first + k) * stride_]);
  }

  void readTriangles(std::size_t declaredCount) {
    std::vector<std::uint32_t> all;
    for (const Element* p = prim_->firstChildElement("p"); p; p = p->nextSiblingElement("p")) {
      readIndices(p);
      all.insert(all.end(), indices_.begin(), indices_.end());
    }
    indices_.swap(all);
    if (indices_.size() % (3 * stride_) != 0)
      loader_.fail(currentP_, "<triangles> <p> holds " + std::to_string(indices_.size() / stride_) +
                                  " corners, not a multiple of 3");
    const std::size_t triangleCount = indices_.size() / (3 * stride_);
    if (attr(prim_, "count") && declaredCount != triangleCount)
      loader_.fail(prim_, "<triangles> count=\"" + std::to_string(declaredCount) + "\" but <p> holds " +
                              std::to_string(triangleCount) + " triangles");
    checkTriangleBudget(triangleCount);
    reserveCorners(triangleCount * 3);
    for (std::size_t c = 0; c < triangleCount * 3; ++c) emitCorner(&indices_[c * stride_]);
  }

  // False when the <polylist> has no <p> and no faces: nothing to read.
  bool readPolylist(std::size_t declaredCount) {
    const Element* vcountElement = prim_->firstChildElement("vcount");
    const Element* p = prim_->firstChildElement("p");
    if (!p) {
      if (declaredCount == 0) return false;
      loader_.fail(prim_, "<polylist> has no <p>");
    }
    std::vector<std::uint32_t> vcount;
    if (vcountElement) {
      const std::string_view body = loader_.textOf(vcountElement);
      std::size_t bad = 0;
      if (!parseIndexList(body, vcount, bad)) loader_.failInText(vcountElement, body, bad, "not a corner count in <vcount>:");
    }
    if (vcount.size() != declaredCount)
      loader_.fail(vcountElement ? vcountElement : prim_, "<polylist> count=\"" + std::to_string(declaredCount) +
                                                               "\" but <vcount> lists " + std::to_string(vcount.size()) + " faces");
    readIndices(p);
    std::size_t totalCorners = 0;
    for (std::uint32_t n : vcount) totalCorners += n;
    if (totalCorners * stride_ != indices_.size())
      loader_.fail(p, "<vcount> adds up to " + std::to_string(totalCorners) + " corners but <p> holds " +
                          std::to_string(indices_.size() / stride_));
    std::size_t triangleCorners = 0;
    for (std::uint32_t n : vcount) triangleCorners += n >= 3 ? 3 * (std::size_t(n) - 2) : 0;
    if (triangleCorners / 3 <= loader_.limits_.maxTriangles) reserveCorners(triangleCorners);
    std::size_t first = 0;
    for (std::uint32_t n : vcount) {
      emitPolygon(first, n);
      first += n;
    }
    return true;
  }

  // <polygons>, <trifans>, <tristrips>: one <p> per face (or fan, or strip); <ph> wraps a face
  // with holes, of which the outer boundary is kept.
  void readFaces(std::size_t declaredCount) {
    std::size_t faces = 0;
    for (const Element* child = prim_->firstChildElement(); child; child = child->nextSiblingElement()) {
      const Element* p = nullptr;
      if (std::strcmp(child->name(), "p") == 0) p = child;
      else if (std::strcmp(child->name(), "ph") == 0) p = child->firstChildElement("p");
      if (!p) continue;
      ++faces;
      readIndices(p);
      const std::size_t corners = indices_.size() / stride_;
      if (polygons_) {
        emitPolygon(0, corners);
      } else if (corners >= 3) {
        checkTriangleBudget(corners - 2);
        for (std::size_t k = 0; k + 2 < corners; ++k) {
          std::size_t a = fans_ ? 0 : k, b = k + 1, c = k + 2;
          if (strips_ && (k % 2 == 1)) std::swap(b, c);  // strips alternate their winding
          emitCorner(&indices_[a * stride_]);
          emitCorner(&indices_[b * stride_]);
          emitCorner(&indices_[c * stride_]);
        }
      }
    }
    if (attr(prim_, "count") && declaredCount != faces)
      loader_.fail(prim_, "<" + kind_ + "> count=\"" + std::to_string(declaredCount) + "\" but it holds " +
                              std::to_string(faces) + " faces");
  }

  Loader& loader_;
  const Element* const prim_;
  const Element* const verticesElement_;
  Mesh& m_;
  const std::string kind_;
  const bool polygons_, polylist_, triangles_, fans_, strips_;
  Channel normal_, texcoord_;
  std::vector<ColorChannel> colors_;
  std::uint32_t vertexOffset_ = 0, stride_ = 1;
  int texcoordSet_ = 1 << 30;
  std::vector<std::uint32_t> indices_;
  const Element* currentP_;  // the <p> being read, where index errors are reported
  std::vector<glm::vec3> polygonPoints_;
  std::vector<std::uint32_t> polygonTriangles_;
};

void Loader::readPrimitive(const Element* prim, const Element* verticesElement, Mesh& m) {
  PrimitiveReader reader(*this, prim, verticesElement, m);
  if (reader.hasFaces()) reader.read();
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

}  // namespace mcl::engine::collada_detail
