// Findings, attributes and exceptions as Python objects.
#include <pybind11/stl.h>

#include "bindings.h"
#include "mcl/project/render.h"

namespace py = pybind11;

namespace mcl::python {
namespace {

// A place in a rule file: absolute path, 1-based line and column (UTF-8 bytes), end exclusive.
struct Place {
  py::object file = py::none(), line = py::none(), column = py::none(), endLine = py::none(), endColumn = py::none();
};

Place placeOf(const Session& session, const SourceLocation& where) {
  Place place;
  const Program& program = session.program();
  if (where.file == kNoFile || where.file >= program.files.size()) return place;
  const SourceFile& file = program.file(where.file);
  const project::Position begin = project::positionOf(file, where.range.begin);
  const project::Position end = project::positionOf(file, where.range.end);
  place.file = py::str(file.path);
  place.line = py::int_(begin.line);
  place.column = py::int_(begin.column);
  place.endLine = py::int_(end.line);
  place.endColumn = py::int_(end.column);
  return place;
}

py::object optionalText(const std::string& text) { return text.empty() ? py::object(py::none()) : py::str(text); }

py::object errorsModule() { return py::module_::import("mcl._types"); }

py::object diagnosticObject(const Session& session, const Diagnostic& d) {
  const Place place = placeOf(session, d.where);
  py::list notes;
  for (const RelatedNote& note : d.notes) {
    const Place at = placeOf(session, note.where);
    notes.append(errorsModule().attr("Note")(note.message, at.file, at.line, at.column));
  }
  return errorsModule().attr("Diagnostic")(d.code, severityName(d.severity), d.message, place.file, place.line,
                                          place.column, place.endLine, place.endColumn, py::tuple(notes),
                                          session.describe(d));
}

}  // namespace

py::list diagnosticList(const Session& session, const std::vector<Diagnostic>& diagnostics) {
  py::list list;
  for (const Diagnostic& d : diagnostics) list.append(diagnosticObject(session, d));
  return list;
}

void raiseError(const char* kind, const std::string& message, const std::string& code) {
  py::object error = errorsModule().attr(kind)(message, py::arg("code") = optionalText(code));
  PyErr_SetObject(error.get_type().ptr(), error.ptr());
  throw py::error_already_set();
}

void raiseDiagnostic(const Session& session, const char* kind, const Diagnostic& d, const std::vector<Diagnostic>& all) {
  const Place place = placeOf(session, d.where);
  py::object error = errorsModule().attr(kind)(
      session.describe(d), py::arg("code") = optionalText(d.code), py::arg("file") = place.file,
      py::arg("line") = place.line, py::arg("column") = place.column, py::arg("end_line") = place.endLine,
      py::arg("end_column") = place.endColumn,
      py::arg("diagnostics") = py::tuple(diagnosticList(session, all.empty() ? std::vector<Diagnostic>{d} : all)));
  PyErr_SetObject(error.get_type().ptr(), error.ptr());
  throw py::error_already_set();
}

py::object attributeValue(const engine::AttributeSlot& slot, double value) {
  if (slot.type == ast::AttrType::Bool) return py::bool_(value != 0);
  if (slot.type == ast::AttrType::Int) return py::int_(static_cast<long long>(value));
  if (slot.type == ast::AttrType::Enum && value >= 0 && value < static_cast<double>(slot.enumValues.size()))
    return py::str(slot.enumValues[static_cast<std::size_t>(value)]);  // an enum's value by name
  return py::float_(value);
}

py::list attributeList(const Session& session, const engine::CompiledProgram& compiled) {
  py::list list;
  for (const engine::AttributeSlot& slot : compiled.attributes()) {
    const bool ranged = slot.hasRange && slot.type != ast::AttrType::Bool && slot.type != ast::AttrType::Enum;
    const Place place = placeOf(session, slot.definition);
    const char* origin = slot.origin == AttrOrigin::BuiltIn    ? "builtin"
                         : slot.origin == AttrOrigin::ShapeKey ? "shapeKey"
                                                               : "declared";
    list.append(errorsModule().attr("Attribute")(
        slot.name, ast::attrTypeName(slot.type), ranged ? attributeValue(slot, slot.min) : py::none(),
        ranged ? attributeValue(slot, slot.max) : py::none(), attributeValue(slot, slot.defaultValue), origin,
        slot.doc, place.file, place.line, place.column, py::tuple(py::cast(slot.enumValues))));
  }
  return list;
}

}  // namespace mcl::python
