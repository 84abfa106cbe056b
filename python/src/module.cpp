// mcl._mcl: the native half of the `mcl` package (python/mcl/__init__.py is the public face).
// Binds the C++ libraries directly: project/ decides whether a program may be generated,
// engine/ generates and writes, exactly as mcl-gen does.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <time.h>

#include <chrono>

#include "bindings.h"
#include "mcl/engine/attribute_values.h"
#include "mcl/engine/export.h"
#include "mcl/lang/codes.h"
#include "mcl/project/version.h"

namespace py = pybind11;
using namespace mcl;
using namespace mcl::python;

namespace {

std::shared_ptr<Session> loadSession(const std::string& path, const std::optional<std::string>& text,
                                     const std::vector<std::string>& allowRoots) {
  LoadOptions options;
  options.allowedRoots = allowRoots;
  std::shared_ptr<Session> session;
  {
    py::gil_scoped_release release;
    session = std::make_shared<Session>(path, text, options);
  }
  return session;
}

// The request of Program.generate(): values go through the same conversion as mcl-gen --set.
engine::GenerationRequest buildRequest(const Session& session, std::uint64_t seed, const py::object& values,
                                       bool randomize, const std::optional<std::string>& primary,
                                       const std::optional<std::string>& secondary, bool originalColors,
                                       const engine::Limits& limits) {
  engine::GenerationRequest request;
  request.seed = seed;
  request.randomize = randomize;
  request.colors.original = originalColors;
  request.limits = limits;
  if (!values.is_none() && !py::isinstance<py::dict>(values)) throw py::type_error("values: expected a dict");
  const py::dict named = values.is_none() ? py::dict() : values.cast<py::dict>();
  for (const auto& [key, value] : named) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("values: attribute names must be str");
    engine::AttributeValue attribute;
    attribute.name = key.cast<std::string>();
    if (py::isinstance<py::bool_>(value)) {
      attribute.value = value.cast<bool>() ? 1 : 0;
    } else if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
      attribute.value = value.cast<double>();
    } else if (py::isinstance<py::str>(value)) {
      std::string error;
      if (!engine::parseAttributeText(attribute.name, value.cast<std::string>(), attribute, error))
        raiseError("AttributeValueError", error, codes::InvalidAttributeValue.code());
    } else {
      throw py::type_error("values['" + attribute.name + "']: expected bool, int, float or str, got " +
                           std::string(py::str(value.get_type().attr("__name__"))));
    }
    request.values.push_back(std::move(attribute));
  }
  const auto color = [](const std::optional<std::string>& text, const char* which, glm::vec3& out) {
    if (text && !engine::parseHexColor(*text, out))
      raiseError("MclError", std::string(which) + " expects #rrggbb, got '" + *text + "'", "");
  };
  color(primary, "primary", request.colors.primary);
  color(secondary, "secondary", request.colors.secondary);
  return request;
}

// Refuses, with the blocking error, a program that may not be generated.
const engine::CompiledProgram& generatable(const Session& session) {
  if (!session.configErrors().empty()) raiseError("ConfigError", session.configErrors().front(), "");
  if (!session.compiled() && session.blocker()) raiseDiagnostic(session, "ProgramError", *session.blocker());
  if (!session.compiled()) raiseError("ProgramError", session.path() + ": the program cannot be generated", "");
  return *session.compiled();
}

std::shared_ptr<VehicleResult> generate(const std::shared_ptr<Session>& session, std::uint64_t seed,
                                        const py::object& values, bool randomize,
                                        const std::optional<std::string>& primary,
                                        const std::optional<std::string>& secondary, bool originalColors,
                                        std::optional<std::uint32_t> maxDepth,
                                        std::optional<std::uint32_t> maxContainers,
                                        std::optional<std::uint64_t> maxTriangles) {
  generatable(*session);
  engine::Limits limits;  // mcl-gen's --max-depth, --max-containers, --max-triangles
  limits.maxDepth = maxDepth.value_or(limits.maxDepth);
  limits.maxContainers = maxContainers.value_or(limits.maxContainers);
  limits.maxTriangles = maxTriangles.value_or(limits.maxTriangles);
  const engine::GenerationRequest request =
      buildRequest(*session, seed, values, randomize, primary, secondary, originalColors, limits);
  auto vehicle = std::make_shared<VehicleResult>();
  vehicle->session = session;
  vehicle->seed = seed;
  std::vector<Diagnostic> errors;
  bool ok;
  {
    py::gil_scoped_release release;
    ok = session->compiled()->resolveAttributes(request, vehicle->values, errors) &&
         session->generate(request, vehicle->scene, errors);
    if (ok) engine::writeGlb(vehicle->scene, engine::ExportOptions{}, vehicle->glb);
  }
  if (!ok) {
    const Diagnostic& first = errors.front();
    raiseDiagnostic(*session, first.code == codes::InvalidAttributeValue.code() ? "AttributeValueError" : "GenerationError",
                    first, errors);
  }
  return vehicle;
}

double threadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9;
}

// For bench/bench_python.py only: the C++ loop the module's per-vehicle cost is compared with —
// the same generation and .glb writing, on one generator, without Python in between. Returns
// (wall seconds, this thread's CPU seconds) of the loop alone.
std::pair<double, double> benchmarkCpp(const std::string& path, const std::vector<std::uint64_t>& seeds, bool randomize) {
  const auto session = loadSession(path, std::nullopt, {});
  generatable(*session);
  py::gil_scoped_release release;
  engine::Generator generator(session->compiled());
  engine::Scene scene;
  std::string glb;
  std::vector<Diagnostic> errors;
  const auto started = std::chrono::steady_clock::now();
  const double cpuStarted = threadCpuSeconds();
  for (const std::uint64_t seed : seeds) {
    engine::GenerationRequest request;
    request.seed = seed;
    request.randomize = randomize;
    if (!generator.generate(request, scene, errors))
      throw std::runtime_error("generation failed: " + errors.front().message);
    engine::writeGlb(scene, engine::ExportOptions{}, glb);
  }
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
          threadCpuSeconds() - cpuStarted};
}

}  // namespace

PYBIND11_MODULE(_mcl, m) {
  m.doc() = "Native half of the mcl package; use `import mcl`.";
  m.attr("__version__") = project::kVersion;
  bindVehicle(m);

  py::class_<Session, std::shared_ptr<Session>>(m, "Program", "An analysed rule file (see mcl.load).")
      .def_property_readonly("path", &Session::path, "the rule file's absolute path")
      .def_property_readonly(
          "diagnostics", [](const Session& s) { return diagnosticList(s, s.diagnostics()); },
          "every finding after suppressions and .mcl-check.json, as mcl-check reports them")
      .def_property_readonly(
          "errors", [](const Session& s) {
            std::vector<Diagnostic> errors;
            for (const Diagnostic& d : s.diagnostics())
              if (d.severity == Severity::Error) errors.push_back(d);
            return diagnosticList(s, errors);
          },
          "the findings of severity error")
      .def_property_readonly(
          "may_generate", [](const Session& s) { return s.configErrors().empty() && s.compiled() != nullptr; },
          "True when the program may be generated (mcl-check would pass it)")
      .def_property_readonly(
          "attributes", [](const Session& s) { return attributeList(s, generatable(s)); },
          "the attributes, as mcl-gen --attrs lists them; raises ProgramError when the program has errors")
      .def("check", [](const Session& s) { generatable(s); },
           "raise ProgramError (or ConfigError) when the program may not be generated")
      .def("generate", &generate, py::arg("seed") = 0, py::arg("values") = py::none(), py::arg("randomize") = false,
           py::arg("primary") = py::none(), py::arg("secondary") = py::none(), py::arg("original_colors") = false,
           py::arg("max_depth") = py::none(), py::arg("max_containers") = py::none(),
           py::arg("max_triangles") = py::none(),
           "generate one vehicle (releases the GIL while generating)")
      .def("__repr__", [](const Session& s) {
        return "<mcl.Program " + s.path() + (s.compiled() ? "" : " (has errors)") + ">";
      });

  m.def("load", [](const std::string& path, const std::vector<std::string>& allowRoots) {
    return loadSession(path, std::nullopt, allowRoots);
  }, py::arg("path"), py::arg("allow_roots") = std::vector<std::string>{});
  m.def("load_text", [](const std::string& text, const std::string& path, const std::vector<std::string>& allowRoots) {
    return loadSession(path, text, allowRoots);
  }, py::arg("text"), py::arg("path"), py::arg("allow_roots") = std::vector<std::string>{});
  m.def("_benchmark_cpp", &benchmarkCpp, py::arg("path"), py::arg("seeds"), py::arg("randomize") = true);
}
