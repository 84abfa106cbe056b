#include "embedded_program.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "mcl/engine/attribute_values.h"
#include "mcl/engine/export.h"
#include "mcl/project/config.h"
#include "mcl/project/finalize.h"
#include "mcl/project/render.h"

using namespace mcl;
using mcl::capi::Failure;

namespace {

constexpr std::uint32_t kKnownFlags =
    MCL_GENERATE_RANDOMIZE | MCL_GENERATE_KEEP_MORPHS | MCL_GENERATE_ORIGINAL_COLORS;

bool fail(Failure& failure, mcl_status status, std::string message) {
  failure.status = status;
  failure.message = std::move(message);
  return false;
}

mcl_severity severityOf(Severity severity) {
  switch (severity) {
    case Severity::Error: return MCL_SEVERITY_ERROR;
    case Severity::Warning: return MCL_SEVERITY_WARNING;
    case Severity::Info: return MCL_SEVERITY_INFO;
    case Severity::Hint: return MCL_SEVERITY_HINT;
  }
  return MCL_SEVERITY_ERROR;
}

mcl_attribute_type typeOf(ast::AttrType type) {
  switch (type) {
    case ast::AttrType::Int: return MCL_TYPE_INT;
    case ast::AttrType::Float: return MCL_TYPE_FLOAT;
    case ast::AttrType::Bool: return MCL_TYPE_BOOL;
    case ast::AttrType::Enum: return MCL_TYPE_ENUM;
  }
  return MCL_TYPE_FLOAT;
}

mcl_attribute_origin originOf(AttrOrigin origin) {
  switch (origin) {
    case AttrOrigin::Declared: return MCL_ORIGIN_DECLARED;
    case AttrOrigin::BuiltIn: return MCL_ORIGIN_BUILTIN;
    case AttrOrigin::ShapeKey: return MCL_ORIGIN_SHAPE_KEY;
  }
  return MCL_ORIGIN_DECLARED;
}

}  // namespace

void mcl_result::bind() {
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::vec4) == 4 * sizeof(float),
                "mcl_mesh points straight into the scene's arrays");
  meshes.clear();
  meshes.reserve(scene.meshes.size());
  triangles = 0;
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const engine::SceneMesh& mesh = scene.meshes[m];
    const engine::SceneNode& container = scene.nodes[mesh.node];
    mcl_mesh view{};
    view.name = mesh.name.c_str();
    view.rule = container.name.c_str();
    view.node = static_cast<std::uint32_t>(scene.nodes.size() + m);  // as the .glb numbers its nodes
    view.vertex_count = mesh.positions.size();
    view.positions = mesh.positions.empty() ? nullptr : &mesh.positions[0].x;
    view.normals = mesh.normals.empty() ? nullptr : &mesh.normals[0].x;
    view.colors = mesh.colors.empty() ? nullptr : &mesh.colors[0].x;
    view.index_count = mesh.indices.size();
    view.indices = mesh.indices.empty() ? nullptr : mesh.indices.data();
    // The .glb's nodes carry translations only: the world matrix moves to the container's origin.
    for (int i = 0; i < 4; ++i) view.transform[i * 5] = 1.0f;
    for (int axis = 0; axis < 3; ++axis) view.transform[12 + axis] = container.origin[axis];
    triangles += mesh.triangleCount();
    meshes.push_back(view);
  }
}

std::unique_ptr<mcl_program> mcl_program::load(const capi::LoadRequest& request, Failure& failure) {
  std::unique_ptr<mcl_program> loaded(new mcl_program);
  mcl_program& self = *loaded;
  self.rootPath_ = normalizePath(std::filesystem::absolute(request.path).string());
  self.files_ = std::make_unique<capi::CallbackFiles>(request.read, request.readUserData);
  self.parts_ = std::make_unique<capi::EmbeddedParts>(*self.files_);

  std::optional<std::string> rootText = request.text;
  if (!rootText) rootText = capi::readRoot(*self.files_, self.rootPath_);
  if (!rootText) {
    fail(failure, MCL_ERROR_NOT_FOUND, "cannot read '" + self.rootPath_ + "'");
    return nullptr;
  }
  capi::RulesLoader loader(self.rootPath_, std::move(*rootText), *self.files_);

  // What mcl-gen does before it generates: analysis with the parts, the configuration, the one
  // finalize step, the one generation rule, then compiling with the same parts.
  project::ConfigResolver configs(nullptr, request.readConfiguration);
  AnalysisOptions options;
  options.models = self.parts_.get();
  PathPolicy paths;
  paths.allowedRoots = request.allowedRoots;
  options.paths = project::pathPolicyFor(self.rootPath_, paths, &configs);
  self.program_ = analyze(self.rootPath_, loader, options);
  project::FinalizeOptions finalizing;
  finalizing.configs = &configs;
  project::finalize(*self.program_, finalizing);
  const std::vector<std::string> configErrors = configs.errors();
  if (!configErrors.empty()) {
    std::string message;
    for (const std::string& error : configErrors) message += (message.empty() ? "" : "\n") + error;
    fail(failure, MCL_ERROR_CONFIGURATION, message);
    return nullptr;
  }
  self.diagnostics_ = self.program_->diagnostics;
  if (project::mayGenerate(self.diagnostics_)) {
    std::vector<Diagnostic> compileErrors;
    self.compiled_ = engine::CompiledProgram::compile(*self.program_, self.parts_->source(), compileErrors);
    self.diagnostics_.insert(self.diagnostics_.end(), compileErrors.begin(), compileErrors.end());
  }
  self.buildViews();
  return loaded;
}

mcl_program::~mcl_program() = default;

capi::LocationView mcl_program::locationOf(const SourceLocation& where) const {
  capi::LocationView view;
  if (where.file == kNoFile || where.file >= program_->files.size()) return view;
  const SourceFile& file = program_->file(where.file);
  view.file = file.path;
  const project::Position begin = project::positionOf(file, where.range.begin);
  const project::Position end = project::positionOf(file, where.range.end);
  view.c = {nullptr, where.range.begin, where.range.end, begin.line, begin.column, end.line, end.column};
  return view;
}

std::string mcl_program::renderGcc(const Diagnostic& d) const {
  project::RenderOptions render;
  render.style = project::RenderStyle::Gcc;
  render.tool = "mcl";
  const Program* program = program_.get();
  std::ostringstream out;
  project::renderDiagnostic(
      out, d,
      [program](FileId id) -> const SourceFile* { return id < program->files.size() ? &program->file(id) : nullptr; },
      render);
  std::string text = out.str();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

void mcl_program::buildViews() {
  // Strings first, pointers after: the vectors no longer move once they are complete.
  for (const Diagnostic& d : diagnostics_)
    diagnosticStrings_.push_back({d.code, d.message, renderGcc(d), locationOf(d.where)});
  for (std::size_t i = 0; i < diagnostics_.size(); ++i) {
    DiagnosticStrings& strings = diagnosticStrings_[i];
    strings.location.bind();
    diagnosticViews_.push_back({strings.code.c_str(), severityOf(diagnostics_[i].severity), strings.message.c_str(),
                                strings.location.c, strings.text.c_str()});
  }
  if (!compiled_) return;
  const auto& slots = compiled_->attributes();
  for (const engine::AttributeSlot& slot : slots)
    attributeStrings_.push_back({slot.name, slot.doc, locationOf(slot.definition), {}});
  for (std::size_t i = 0; i < slots.size(); ++i) {
    AttributeStrings& strings = attributeStrings_[i];
    strings.location.bind();
    mcl_attribute view{};
    view.name = strings.name.c_str();
    view.type = typeOf(slots[i].type);
    view.origin = originOf(slots[i].origin);
    view.has_range = slots[i].hasRange ? 1 : 0;
    view.min = slots[i].min;
    view.max = slots[i].max;
    view.default_value = slots[i].defaultValue;
    view.location = strings.location.c;
    view.doc = strings.doc.c_str();
    for (const std::string& value : slots[i].enumValues) strings.enumValues.push_back(value.c_str());
    view.enum_values = strings.enumValues.empty() ? nullptr : strings.enumValues.data();
    view.enum_value_count = strings.enumValues.size();
    attributeViews_.push_back(view);
  }
}

bool mcl_program::prepare(Failure& failure) const {
  if (compiled_) return true;
  const Diagnostic* blocker = project::generationBlocker(diagnostics_);
  if (!blocker && !diagnostics_.empty()) blocker = &diagnostics_.back();  // a compile error (MCL207)
  std::string message = rootPath_ + " has errors; nothing generated";
  if (blocker) message += ": " + renderGcc(*blocker);
  return fail(failure, MCL_ERROR_PROGRAM_HAS_ERRORS, message);
}

const mcl_attribute* mcl_program::findAttribute(const std::string& name, Failure& failure) const {
  if (!prepare(failure)) return nullptr;
  for (const mcl_attribute& attribute : attributeViews_)
    if (name == attribute.name) return &attribute;
  // The generator's own message for an unknown name, with its "did you mean".
  engine::GenerationRequest probe;
  probe.values.push_back({name, 0});
  std::vector<double> values;
  std::vector<Diagnostic> errors;
  compiled_->resolveAttributes(probe, values, errors);
  fail(failure, MCL_ERROR_UNKNOWN_ATTRIBUTE, errors.empty() ? "unknown attribute '" + name + "'" : renderGcc(errors.front()));
  return nullptr;
}

bool mcl_program::setValue(const std::string& name, double value, ValueKind kind, Failure& failure) {
  const mcl_attribute* attribute = findAttribute(name, failure);
  if (!attribute) return false;
  const engine::AttributeSlot& slot = compiled_->attributes()[static_cast<std::size_t>(attribute - attributeViews_.data())];
  const bool isBool = slot.type == ast::AttrType::Bool;
  if (kind != ValueKind::Text && (kind == ValueKind::Bool) != isBool)
    return fail(failure, MCL_ERROR_ATTRIBUTE_TYPE,
                "attribute '" + name + "' is " + (isBool ? "a bool; set it with mcl_program_set_bool" :
                                                  std::string("a number (") + ast::attrTypeName(slot.type) +
                                                      "); set it with mcl_program_set_float or mcl_program_set_int"));
  // The generator's check and message, as mcl-gen --set reports them.
  engine::GenerationRequest probe;
  probe.values.push_back({name, value});
  std::vector<double> values;
  std::vector<Diagnostic> errors;
  if (!compiled_->resolveAttributes(probe, values, errors)) {
    const engine::ValueProblem problem = engine::checkAttributeValue(slot, value);
    return fail(failure, problem == engine::ValueProblem::OutOfRange ? MCL_ERROR_OUT_OF_RANGE : MCL_ERROR_ATTRIBUTE_TYPE,
                errors.empty() ? "attribute '" + name + "': bad value" : renderGcc(errors.front()));
  }
  ++inputVersion_;
  for (engine::AttributeValue& given : values_)
    if (given.name == name) {
      given.value = value;
      return true;
    }
  values_.push_back({name, value});
  return true;
}

bool mcl_program::setText(const std::string& name, const std::string& text, Failure& failure) {
  engine::AttributeValue setting;
  std::string error;
  if (!engine::parseAttributeText(name, text, setting, error)) {
    if (!findAttribute(name, failure)) return false;  // an unknown name is the first thing to say
    return fail(failure, MCL_ERROR_ATTRIBUTE_TYPE, "attribute " + error);
  }
  if (!setting.valueName.empty()) {  // an enum's value by name (1.2): set as its index
    const mcl_attribute* attribute = findAttribute(name, failure);
    if (!attribute) return false;
    const engine::AttributeSlot& slot = compiled_->attributes()[static_cast<std::size_t>(attribute - attributeViews_.data())];
    const auto at = std::find(slot.enumValues.begin(), slot.enumValues.end(), setting.valueName);
    if (at == slot.enumValues.end())
      return fail(failure, MCL_ERROR_ATTRIBUTE_TYPE,
                  "attribute " + name + ": '" + setting.valueName + "' is not " +
                      (slot.type == ast::AttrType::Enum ? "one of its values" : "a number, true or false"));
    setting.value = static_cast<double>(at - slot.enumValues.begin());
  }
  return setValue(name, setting.value, ValueKind::Text, failure);
}

bool mcl_program::value(const std::string& name, double& value, Failure& failure) const {
  const mcl_attribute* attribute = findAttribute(name, failure);
  if (!attribute) return false;
  value = attribute->default_value;
  for (const engine::AttributeValue& given : values_)
    if (given.name == name) value = given.value;
  return true;
}

void mcl_program::resetValues() {
  values_.clear();
  ++inputVersion_;
}

bool mcl_program::setColors(const char* primary, const char* secondary, Failure& failure) {
  engine::Colors colors = colors_;
  if (primary && !engine::parseHexColor(primary, colors.primary))
    return fail(failure, MCL_ERROR_INVALID_ARGUMENT, std::string("primary colour: expected #rrggbb, got '") + primary + "'");
  if (secondary && !engine::parseHexColor(secondary, colors.secondary))
    return fail(failure, MCL_ERROR_INVALID_ARGUMENT,
                std::string("secondary colour: expected #rrggbb, got '") + secondary + "'");
  colors_ = colors;
  ++inputVersion_;
  return true;
}

void mcl_program::setLimits(std::uint32_t maxDepth, std::uint32_t maxContainers, std::uint64_t maxTriangles) {
  if (maxDepth) limits_.maxDepth = maxDepth;
  if (maxContainers) limits_.maxContainers = maxContainers;
  if (maxTriangles) limits_.maxTriangles = maxTriangles;
  ++inputVersion_;
}

bool mcl_program::generate(std::uint64_t seed, std::uint32_t flags, mcl_result& result, Failure& failure) {
  if (!prepare(failure)) return false;
  if (flags & ~kKnownFlags) return fail(failure, MCL_ERROR_INVALID_ARGUMENT, "unknown generation flags " + std::to_string(flags & ~kKnownFlags));
  engine::GenerationRequest request;
  request.values = values_;
  request.seed = seed;
  request.randomize = (flags & MCL_GENERATE_RANDOMIZE) != 0;
  request.keepMorphs = (flags & MCL_GENERATE_KEEP_MORPHS) != 0;
  request.colors = colors_;
  request.limits = limits_;
  request.colors.original = (flags & MCL_GENERATE_ORIGINAL_COLORS) != 0;
  if (!generator_) generator_.emplace(compiled_);
  std::vector<Diagnostic> errors;
  if (!generator_->generate(request, result.scene, errors)) {
    std::string message;
    for (const Diagnostic& d : errors) message += (message.empty() ? "" : "\n") + renderGcc(d);
    return fail(failure, MCL_ERROR_GENERATION, message.empty() ? "generation failed" : message);
  }
  engine::writeGlb(result.scene, engine::ExportOptions{}, result.glb);  // the bytes mcl-gen writes
  result.bind();
  return true;
}

const std::string* mcl_program::generateGlb(std::uint64_t seed, std::uint32_t flags, Failure& failure) {
  if (last_.valid && last_.seed == seed && last_.flags == flags && last_.version == inputVersion_) return &last_.result.glb;
  last_.valid = false;
  if (!generate(seed, flags, last_.result, failure)) return nullptr;
  last_.valid = true;
  last_.seed = seed;
  last_.flags = flags;
  last_.version = inputVersion_;
  return &last_.result.glb;
}
