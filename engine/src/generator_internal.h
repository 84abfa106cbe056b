// The compact form of a program that the generator runs (private to engine/src).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mcl/engine/generator.h"

namespace mcl::engine {

inline constexpr std::uint32_t kNone = ~std::uint32_t{0};

// Stack bytecode. Booleans are 0 / 1; conditions test ≠ 0. `and` / `or` evaluate both sides
// (MCL evaluates strictly, spec §4).
enum class Op : std::uint8_t {
  Const, Attribute, Index, Count, Parent, Parameter,
  Negate, Not,
  Or, And, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual,
  Add, Subtract, Multiply, Divide, Modulo,
  Min, Max, Clamp, Abs, Floor, Ceil, Round, Sqrt, Pow, Lerp, Rand,
};

struct Instruction {
  Op op;
  std::uint32_t arg;  // Attribute: slot; Parent: axis; Rand: call site; Parameter: index in the rule
  double value;       // Const
};

struct CompiledExpr {
  std::uint32_t begin = 0, end = 0;  // range in CompiledData::code
  SourceLocation location;
};

// One argument of a rule call (1.2), evaluated in the caller's container: an expression, a model
// by name, or a model parameter of the caller passed on.
struct CompiledArgument {
  std::uint32_t expr = kNone;
  std::uint32_t model = kNone;
  std::uint32_t modelParameter = kNone;
  bool whole = false;  // an int parameter: the value is floored, as a quantifier is
};

struct CompiledCall {
  BuiltinFunction function = BuiltinFunction::Render;
  std::uint32_t quantity = kNone;                  // expression, or kNone for one copy
  std::array<std::uint32_t, 3> scale{kNone, kNone, kNone};  // expressions; kNone = factor 1
  std::array<std::uint32_t, 3> angles{kNone, kNone, kNone};  // rotate(): pitch, yaw, roll; kNone = 0
  std::int8_t align[3] = {0, 0, 0};
  std::uint32_t rule = kNone;
  std::uint32_t model = kNone;
  std::uint32_t modelParameter = kNone;            // render/snap of a model parameter (1.2)
  std::uint32_t firstArgument = 0, argumentCount = 0;  // the rule's arguments, in CompiledData::arguments
  std::string anchor;
  std::uint32_t shapeKey = kNone;                  // shape(): key id
  std::uint32_t shapeValue = kNone;                // shape(): expression
  SourceLocation location;                         // callee through ')'
};

struct CompiledItem {
  std::uint32_t condition = kNone;
  CompiledCall then;
  bool hasOtherwise = false;
  CompiledCall otherwise;
};

struct CompiledRule {
  std::string name;
  SourceLocation nameLocation;
  SourceLocation declaration;  // the whole `Name -> … ;`
  std::uint32_t firstItem = 0, itemCount = 0;
};

struct CompiledShapeKey {
  std::string name;
  std::uint32_t attributeSlot = kNone;  // the attribute of the same name, if any
};

// Paint-layer role of a vertex colour, decided once per part.
enum class Paint : std::uint8_t { Other, White, Black };

struct CompiledModel {
  std::string name;
  std::shared_ptr<const Part> part;
  std::vector<std::uint32_t> keyIds;  // parallel to part->shapeKeys
  std::vector<Paint> paint;           // parallel to part->positions
  glm::vec4 baseColor{1.0f};          // for parts without colours
  bool unitNormals = false;           // every normal has length 1 (then uniform scales skip normalising)
};

struct CompiledData {
  std::vector<AttributeSlot> attributes;
  std::array<std::uint32_t, 3> sizeSlots{kNone, kNone, kNone};  // width, height, length
  std::vector<CompiledShapeKey> shapeKeys;
  std::vector<CompiledModel> models;
  std::vector<CompiledRule> rules;
  std::vector<CompiledItem> items;
  std::vector<CompiledExpr> exprs;
  std::vector<CompiledArgument> arguments;
  std::vector<Instruction> code;
  std::uint32_t maxStack = 1;
  std::uint32_t randSites = 0;
  std::uint32_t startRule = kNone;
  SourceLocation startLocation;
};

// "%g": a number in the generator's messages.
std::string formatNumber(double value);

// Deterministic 64-bit mixing (splitmix64 finaliser) for rand() and randomized attributes.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Uniform in [0, 1) from a hash.
inline double unitInterval(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

}  // namespace mcl::engine
