// Shared by the binding files: the exception hierarchy (python/mcl/_types.py), findings and
// attributes as Python objects, and the generated vehicle.
#pragma once
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "session.h"

namespace mcl::python {

// Raises mcl.<kind>(message, code=…) (mcl._types); never returns.
[[noreturn]] void raiseError(const char* kind, const std::string& message, const std::string& code);
// Raises mcl.<kind> for `d` with its code and location; `all` (default: `d` alone) as .diagnostics.
[[noreturn]] void raiseDiagnostic(const Session& session, const char* kind, const Diagnostic& d,
                                  const std::vector<Diagnostic>& all = {});

pybind11::list diagnosticList(const Session& session, const std::vector<Diagnostic>& diagnostics);
pybind11::list attributeList(const Session& session, const engine::CompiledProgram& compiled);
// An attribute's value as Python sees it: bool, int or float by the attribute's type.
pybind11::object attributeValue(const engine::AttributeSlot& slot, double value);

// What Program.generate() returns; the arrays of mcl.Vehicle are views into `scene`.
struct VehicleResult {
  std::shared_ptr<Session> session;  // keeps the program (names, attribute list) alive
  std::uint64_t seed = 0;
  std::vector<double> values;  // resolved, in the order of the compiled program's attributes
  engine::Scene scene;
  std::string glb;
  // The merged arrays, made on first use.
  bool merged = false;
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec4> colors;
  std::vector<std::uint32_t> indices;
};

void bindVehicle(pybind11::module_& m);

}  // namespace mcl::python
