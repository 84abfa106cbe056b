// mcl.Vehicle and mcl.Part: the .glb bytes and numpy views of the generated meshes.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "mcl/engine/export.h"

namespace py = pybind11;

namespace mcl::python {
namespace {

static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec4) == 4 * sizeof(float),
              "the numpy views assume tightly packed glm vectors");

// A read-only (rows × columns) view of `data`, kept alive by `owner`.
template <typename T>
py::array view(const T* data, std::size_t rows, std::size_t columns, py::handle owner) {
  py::array_t<T> array({rows, columns}, {columns * sizeof(T), sizeof(T)}, data, owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(array);
}

py::array vec3View(const std::vector<glm::vec3>& v, py::handle owner) {
  return view(v.empty() ? nullptr : &v[0].x, v.size(), 3, owner);
}
py::array vec4View(const std::vector<glm::vec4>& v, py::handle owner) {
  return view(v.empty() ? nullptr : &v[0].x, v.size(), 4, owner);
}
py::array triangleView(const std::vector<std::uint32_t>& v, py::handle owner) {
  return view(v.empty() ? nullptr : v.data(), v.size() / 3, 3, owner);
}

// Every part's vertices in the vehicle's frame, indices shifted to the merged vertex list.
void merge(VehicleResult& v) {
  if (v.merged) return;
  for (const engine::SceneMesh& mesh : v.scene.meshes) {
    const glm::vec3 origin = mesh.node < v.scene.nodes.size() ? v.scene.nodes[mesh.node].origin : glm::vec3(0.0f);
    const auto base = static_cast<std::uint32_t>(v.positions.size());
    for (const glm::vec3& p : mesh.positions) v.positions.push_back(origin + p);
    v.normals.insert(v.normals.end(), mesh.normals.begin(), mesh.normals.end());
    v.colors.insert(v.colors.end(), mesh.colors.begin(), mesh.colors.end());
    for (const std::uint32_t i : mesh.indices) v.indices.push_back(base + i);
  }
  v.merged = true;
}

// One rendered part: its arrays in its node's frame and where that node sits.
struct PartView {
  std::shared_ptr<VehicleResult> vehicle;
  std::size_t mesh = 0;
  const engine::SceneMesh& get() const { return vehicle->scene.meshes[mesh]; }
  glm::vec3 origin() const {
    const auto node = get().node;
    return node < vehicle->scene.nodes.size() ? vehicle->scene.nodes[node].origin : glm::vec3(0.0f);
  }
};

py::array vectorArray(const glm::vec3& v) {
  py::array_t<double> out(3);
  auto data = out.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) data(i) = v[i];
  return std::move(out);
}

void writeVehicle(const VehicleResult& v, const std::string& path) {
  engine::OutputFormat format;
  if (!engine::formatFromPath(path, format))
    raiseError("WriteError", path + ": the file name must end in .glb, .gltf or .obj", "");
  std::string error;
  bool ok;
  {
    py::gil_scoped_release release;
    std::string other;
    if (format == engine::OutputFormat::Obj) {
      ok = engine::writeObjFiles(v.scene, path, other, error);  // with its .mtl, as mcl-gen writes it
    } else {
      if (format != engine::OutputFormat::Glb) engine::writeScene(v.scene, format, engine::ExportOptions{}, other);
      ok = writeFileAtomically(path, format == engine::OutputFormat::Glb ? v.glb : other, error, /*durable=*/false);
    }
  }
  if (!ok) raiseError("WriteError", error, "");
}

}  // namespace

void bindVehicle(py::module_& m) {
  using Vehicle = std::shared_ptr<VehicleResult>;
  py::class_<PartView>(m, "Part", "One rendered part of a vehicle; arrays in the part's node frame.")
      .def_property_readonly("name", [](const PartView& p) { return p.get().name; }, "the model's name")
      .def_property_readonly("translation", [](const PartView& p) { return vectorArray(p.origin()); },
                             "where the node frame's origin sits in the vehicle's frame (metres)")
      .def_property_readonly("transform", [](const PartView& p) {
        py::array_t<double> matrix({4, 4});
        auto data = matrix.mutable_unchecked<2>();
        const glm::vec3 origin = p.origin();
        for (py::ssize_t r = 0; r < 4; ++r)
          for (py::ssize_t c = 0; c < 4; ++c) data(r, c) = r == c ? 1.0 : c == 3 && r < 3 ? origin[r] : 0.0;
        return matrix;
      }, "4×4 matrix from the node frame to the vehicle's frame (a translation: scale and mirror are baked in)")
      .def_property_readonly("positions", [](py::object self) {
        const PartView& p = self.cast<const PartView&>();
        return vec3View(p.get().positions, self);
      }, "float32 (n, 3)")
      .def_property_readonly("normals", [](py::object self) {
        return vec3View(self.cast<const PartView&>().get().normals, self);
      }, "float32 (n, 3)")
      .def_property_readonly("colors", [](py::object self) {
        return vec4View(self.cast<const PartView&>().get().colors, self);
      }, "float32 (n, 4), linear RGBA")
      .def_property_readonly("indices", [](py::object self) {
        return triangleView(self.cast<const PartView&>().get().indices, self);
      }, "uint32 (triangles, 3), counter-clockwise seen from outside")
      .def("__repr__", [](const PartView& p) {
        return "<mcl.Part " + p.get().name + ": " + std::to_string(p.get().triangleCount()) + " triangles>";
      });

  py::class_<VehicleResult, Vehicle>(m, "Vehicle", "One generated vehicle.")
      .def_readonly("seed", &VehicleResult::seed)
      .def_property_readonly("glb", [](const VehicleResult& v) { return py::bytes(v.glb); },
                             "the .glb file, byte-identical to mcl-gen's")
      .def_property_readonly("values", [](const VehicleResult& v) {
        py::dict values;
        const auto& slots = v.session->compiled()->attributes();
        for (std::size_t a = 0; a < slots.size() && a < v.values.size(); ++a)
          values[py::str(slots[a].name)] = attributeValue(slots[a], v.values[a]);
        return values;
      }, "every attribute's value as used (defaults, randomized draws and the values given)")
      .def_property_readonly("parts", [](const Vehicle& v) {
        py::list parts;
        for (std::size_t i = 0; i < v->scene.meshes.size(); ++i) parts.append(PartView{v, i});
        return parts;
      })
      .def_property_readonly("positions", [](py::object self) {
        VehicleResult& v = self.cast<VehicleResult&>();
        merge(v);
        return vec3View(v.positions, self);
      }, "every part's vertices in the vehicle's frame, float32 (n, 3)")
      .def_property_readonly("normals", [](py::object self) {
        VehicleResult& v = self.cast<VehicleResult&>();
        merge(v);
        return vec3View(v.normals, self);
      })
      .def_property_readonly("colors", [](py::object self) {
        VehicleResult& v = self.cast<VehicleResult&>();
        merge(v);
        return vec4View(v.colors, self);
      })
      .def_property_readonly("indices", [](py::object self) {
        VehicleResult& v = self.cast<VehicleResult&>();
        merge(v);
        return triangleView(v.indices, self);
      }, "uint32 (triangles, 3) into the merged positions")
      .def_property_readonly("bounds", [](const VehicleResult& v) -> py::object {
        glm::vec3 lo, hi;
        if (!v.scene.bounds(lo, hi)) return py::none();
        return py::make_tuple(vectorArray(lo), vectorArray(hi));
      }, "(min, max) of every vertex in the vehicle's frame, or None without geometry")
      .def_property_readonly("triangle_count", [](const VehicleResult& v) { return v.scene.triangleCount(); })
      .def_property_readonly("vertex_count", [](const VehicleResult& v) { return v.scene.vertexCount(); })
      .def("write", &writeVehicle, py::arg("path"), "write .glb, .gltf or .obj (by the extension), atomically")
      .def("__repr__", [](const VehicleResult& v) {
        return "<mcl.Vehicle seed " + std::to_string(v.seed) + ": " + std::to_string(v.scene.meshes.size()) +
               " parts, " + std::to_string(v.scene.triangleCount()) + " triangles>";
      });
}

}  // namespace mcl::python
