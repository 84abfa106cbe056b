// The generator (spec §6–7): a pure function of (program, attribute values, seed, colours) → scene.
//
//   auto compiled = CompiledProgram::compile(*program, parts, diagnostics);   // once
//   Generator generator(compiled);                                            // one per thread
//   generator.generate(request, scene, errors);                               // many times
//
// A CompiledProgram is immutable and shared by any number of threads; a Generator holds one
// thread's scratch memory. Same program, request and seed → the same scene, bit for bit.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mcl/engine/model_provider.h"
#include "mcl/engine/part.h"
#include "mcl/engine/scene.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/codes.h"
#include "mcl/lang/diagnostic.h"

namespace mcl::engine {

// Generation errors use the handles of mcl/lang/codes.h (codes::DepthLimit, …, MCL2xx).

// Supplies the loaded part for an absolute part path; null with `error` set when it cannot.
// Called once per model while compiling; the part cache implements it.
using PartSource = std::function<std::shared_ptr<const Part>(const std::string& path, std::string& error)>;
// The parts of `cache` (which must outlive the returned function).
PartSource partSource(PartCache& cache);

struct Limits {
  std::uint32_t maxDepth = 64;            // nested containers below the root
  std::uint32_t maxContainers = 100000;
  std::uint64_t maxTriangles = 5000000;
};

struct Colors {
  // Linear RGB that paint-layer white and black become (from sRGB #1e5aa8 and #1a1a1a).
  glm::vec3 primary{0.0129f, 0.1022f, 0.3916f};
  glm::vec3 secondary{0.0103f, 0.0103f, 0.0103f};
  bool original = false;  // keep every colour as modelled
};

// "#rrggbb" (sRGB) → linear RGB; false when `text` is not of that form.
bool parseHexColor(const std::string& text, glm::vec3& linear);

// One attribute's value as given by a user: the name and the number (bools as 0 / 1).
struct AttributeValue {
  AttributeValue() = default;
  AttributeValue(std::string attribute, double number, std::string byName = {})
      : name(std::move(attribute)), value(number), valueName(std::move(byName)) {}
  std::string name;
  double value = 0;
  // 1.2: a value given by name (`--set body_style=coupe`), for an enum attribute; then `value` is
  // ignored and resolveAttributes() takes the value's index.
  std::string valueName;
};

struct GenerationRequest {
  std::vector<AttributeValue> values;  // attributes left out take their default
  std::uint64_t seed = 0;
  bool randomize = false;    // draw every attribute not in `values` uniformly in its range (from the seed)
  bool ignoreUnknownAttributes = false;  // the editor's panel may be one edit behind the file
  Colors colors;
  Limits limits;
  bool keepMorphs = false;   // keep shape keys as morph targets instead of baking them
};

// One attribute of a compiled program, as `mcl-gen --attrs --json` and the editor list them.
struct AttributeSlot {
  std::string name;
  ast::AttrType type = ast::AttrType::Float;
  AttrOrigin origin = AttrOrigin::Declared;
  bool hasRange = false;
  double min = 0, max = 0, defaultValue = 0;
  std::vector<std::string> enumValues;  // an enum's values; its value is the index of one (1.2)
  SourceLocation definition;  // kNoFile for built-ins and shape keys
  std::string doc;
};

// Why a value does not fit an attribute: the check resolveAttributes applies to every given
// value, also used by embedders that set values one at a time (the C API).
enum class ValueProblem { None, NotFinite, NotBool, NotWhole, OutOfRange };
// The problem of `value` for `slot`; `message` (when given) then reads "attribute 'wheels' = 2.5
// must be a whole number (int)".
ValueProblem checkAttributeValue(const AttributeSlot& slot, double value, std::string* message = nullptr);


struct CompiledData;  // the compact form; generator.cpp

class CompiledProgram {
 public:
  // Compiles an analysed program. Null, with diagnostics appended, when the program has errors
  // or a rendered part cannot be loaded. `program` must outlive the result (locations and
  // names point into it).
  static std::shared_ptr<const CompiledProgram> compile(const Program& program, const PartSource& parts,
                                                        std::vector<Diagnostic>& diagnostics);
  ~CompiledProgram();

  const Program& program() const { return *program_; }
  const std::vector<AttributeSlot>& attributes() const;
  const CompiledData& data() const { return *data_; }

  // The values a request stands for: defaults, then randomized draws, then the given values,
  // each checked against its type and range. False with `errors` appended on a bad value.
  bool resolveAttributes(const GenerationRequest& request, std::vector<double>& values,
                         std::vector<Diagnostic>& errors) const;

  CompiledProgram(const Program& program, std::unique_ptr<CompiledData> data);

 private:
  const Program* program_;
  std::unique_ptr<CompiledData> data_;
};

class Generator {
 public:
  explicit Generator(std::shared_ptr<const CompiledProgram> program);
  ~Generator();
  Generator(Generator&&) noexcept;

  // Builds the vehicle into `scene` (cleared first). False with `errors` appended (a bad
  // attribute value, a limit, a negative quantity, a snap to a model not rendered above);
  // `scene` then holds what was built before the error.
  bool generate(const GenerationRequest& request, Scene& scene, std::vector<Diagnostic>& errors);

  const CompiledProgram& program() const { return *program_; }

  struct Workspace;  // scratch memory, reused between generations (generator.cpp)

 private:
  std::shared_ptr<const CompiledProgram> program_;
  std::unique_ptr<Workspace> work_;
};

// What the editor's preview needs: the .glb bytes and, per glTF node, where it came from.
struct PreviewNode {
  std::uint32_t node = 0;      // index into the .glb's nodes
  bool isPart = false;         // a rendered part (true) or a container (false)
  std::string name;            // the model (parts) or the rule (containers)
  std::string rule;            // the rule that ran in the container / that rendered the part
  SourceLocation call;         // the render() call / the call that created the container
  SourceLocation ruleRange;    // the whole rule declaration
  std::uint32_t depth = 0;     // containers: 0 for the root (the start rule)
  glm::vec3 boxMin{0.0f}, boxMax{0.0f};  // containers: the box in the glTF frame
};

struct PreviewResult {
  std::string glb;                  // empty when `errors` holds an error
  std::vector<PreviewNode> nodes;
  std::vector<Diagnostic> errors;
};

PreviewResult generatePreview(const CompiledProgram& program, const GenerationRequest& request);

// "Car → Body → Wheel": the rule chain from the root to `node`, for messages and --tree.
std::string ruleChain(const Scene& scene, std::uint32_t node);

}  // namespace mcl::engine
