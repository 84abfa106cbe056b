// The C++ side of the C API's handles: a loaded program (analysis, the tools' finalize step and
// generation rule, the compiled form, the values set) and one generated vehicle. mcl.cpp only
// checks arguments, turns failures into statuses and keeps the thread's last error.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "embedded_io.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/scene.h"
#include "mcl/lang/analysis.h"
#include "mcl/mcl.h"

namespace mcl::capi {

// A failed operation: the status and the message mcl_last_error() shows.
struct Failure {
  mcl_status status = MCL_OK;
  std::string message;
};

struct LoadRequest {
  std::string path;                     // as the caller named it (made absolute here)
  std::optional<std::string> text;      // mcl_program_load_text: the root's text
  mcl_read_fn read = nullptr;
  void* readUserData = nullptr;
  std::vector<std::string> allowedRoots;
  bool readConfiguration = true;
};

// A location of a program's file, with the strings the C struct points at.
struct LocationView {
  std::string file;
  mcl_location c{};
  void bind() { c.file = file.empty() ? nullptr : file.c_str(); }
};

}  // namespace mcl::capi

// Not copied or moved once bound: the views point into the scene's strings.
struct mcl_result {
  mcl::engine::Scene scene;
  std::string glb;
  std::vector<mcl_mesh> meshes;  // point into `scene`
  std::size_t triangles = 0;
  // Fills `meshes` from `scene` (after the scene is complete: the pointers go into its arrays).
  void bind();
};

struct mcl_program {
  // Loads `request`; null with `failure` set when the root cannot be read or a configuration
  // file is refused. A program with errors loads (its diagnostics say which).
  static std::unique_ptr<mcl_program> load(const mcl::capi::LoadRequest& request, mcl::capi::Failure& failure);

  bool mayGenerate() const { return compiled_ != nullptr; }
  const std::vector<mcl_diagnostic>& diagnostics() const { return diagnosticViews_; }
  const std::vector<mcl_attribute>& attributes() const { return attributeViews_; }
  // The attribute of that name, or null with an "unknown attribute …; did you mean" failure.
  const mcl_attribute* findAttribute(const std::string& name, mcl::capi::Failure& failure) const;

  // What kind of setter the value came through; a bool setter fits only bools and a number
  // setter only numbers, while the text form (mcl-gen --set) fits any type.
  enum class ValueKind { Number, Bool, Text };
  bool setValue(const std::string& name, double value, ValueKind kind, mcl::capi::Failure& failure);
  bool setText(const std::string& name, const std::string& text, mcl::capi::Failure& failure);
  bool value(const std::string& name, double& value, mcl::capi::Failure& failure) const;
  void resetValues();
  bool setColors(const char* primary, const char* secondary, mcl::capi::Failure& failure);
  void setLimits(std::uint32_t maxDepth, std::uint32_t maxContainers, std::uint64_t maxTriangles);

  // One vehicle into `result`'s scene and .glb; false with `failure` set.
  bool generate(std::uint64_t seed, std::uint32_t flags, mcl_result& result, mcl::capi::Failure& failure);
  // The .glb of (values, seed, flags), reusing the last one when nothing changed since.
  const std::string* generateGlb(std::uint64_t seed, std::uint32_t flags, mcl::capi::Failure& failure);

  ~mcl_program();

 private:
  mcl_program() = default;
  bool prepare(mcl::capi::Failure& failure) const;
  mcl::capi::LocationView locationOf(const mcl::SourceLocation& where) const;
  std::string renderGcc(const mcl::Diagnostic& d) const;
  void buildViews();

  std::string rootPath_;
  std::unique_ptr<mcl::capi::CallbackFiles> files_;
  std::unique_ptr<mcl::capi::EmbeddedParts> parts_;
  std::unique_ptr<mcl::Program> program_;
  std::shared_ptr<const mcl::engine::CompiledProgram> compiled_;
  std::vector<mcl::Diagnostic> diagnostics_;  // the finalized findings, then the compile errors

  struct DiagnosticStrings {
    std::string code, message, text;
    mcl::capi::LocationView location;
  };
  struct AttributeStrings {
    std::string name, doc;
    mcl::capi::LocationView location;
    std::vector<const char*> enumValues;  // into the compiled program's slot, which outlives it
  };
  std::vector<DiagnosticStrings> diagnosticStrings_;
  std::vector<mcl_diagnostic> diagnosticViews_;
  std::vector<AttributeStrings> attributeStrings_;
  std::vector<mcl_attribute> attributeViews_;

  std::vector<mcl::engine::AttributeValue> values_;  // in the order first set
  mcl::engine::Colors colors_;
  mcl::engine::Limits limits_;
  std::optional<mcl::engine::Generator> generator_;
  // mcl_program_generate_glb's last output, for the second call of the size-query pattern.
  std::uint64_t inputVersion_ = 0;  // bumped by every change of values or colours
  struct LastGlb {
    bool valid = false;
    std::uint64_t seed = 0, version = 0;
    std::uint32_t flags = 0;
    mcl_result result;
  } last_;
};
