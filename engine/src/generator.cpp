// Running a compiled program: the container tree of spec §6 and the meshes of its parts.
//
// Geometry is computed in "design space", the vehicle's frame as if no mirror() applied; each
// container also carries the reflection its mirror() ancestors impose (x → sign·x + offset).
// Snapping uses design-space anchors, so a mirrored subtree is exactly the reflection of the
// same subtree unmirrored, whether the snapped-to part lies inside or outside of it.
//
// rotate() (1.2) is real geometry, so it is part of design space: a container below a rotation
// keeps its origin, box and scale in its own frame ("local"), and carries the rigid map from that
// frame to design space (design = rotation · local + shift). A container without a rotation above
// it has the identity map and takes none of these steps, so 1.1 output stays as it was.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "generator_internal.h"
#include "generator_materials.h"
#include "mcl/engine/export.h"

namespace mcl::engine {
namespace {

// Deepest nesting any request gets, whatever its limit says: a few hundred bytes of stack per
// level stay well inside a thread's default 8 MB.
// Recursion runs on the C++ stack: deeper nesting than this is refused whatever the limit asks.
// AddressSanitizer's frames are several times larger, so its builds stop earlier.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::uint32_t kDeepestSupported = 250;
#else
constexpr std::uint32_t kDeepestSupported = 1000;
#endif

// The rotation of rotate(pitch, yaw, roll, …) in degrees: Ry(yaw) · Rx(pitch) · Rz(roll), each
// right-handed (yaw turns +Z towards +X, pitch +Y towards +Z, roll +X towards +Y).
glm::dmat3 rotationMatrix(double pitch, double yaw, double roll) {
  const double kRadians = 3.14159265358979323846 / 180.0;
  const double cp = std::cos(pitch * kRadians), sp = std::sin(pitch * kRadians);
  const double cy = std::cos(yaw * kRadians), sy = std::sin(yaw * kRadians);
  const double cr = std::cos(roll * kRadians), sr = std::sin(roll * kRadians);
  // glm matrices are built column by column.
  const glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, cp, sp), glm::dvec3(0, -sp, cp));
  const glm::dmat3 ry(glm::dvec3(cy, 0, -sy), glm::dvec3(0, 1, 0), glm::dvec3(sy, 0, cy));
  const glm::dmat3 rz(glm::dvec3(cr, sr, 0), glm::dvec3(-sr, cr, 0), glm::dvec3(0, 0, 1));
  return ry * rx * rz;
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

}  // namespace

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

PartSource partSource(PartCache& cache) {
  return [&cache](const std::string& path, std::string& error) -> std::shared_ptr<const Part> {
    LoadError loadError;
    auto part = cache.part(path, &loadError);
    if (!part) error = loadError.format();
    return part;
  };
}

bool parseHexColor(const std::string& text, glm::vec3& linear) {
  if (text.size() != 7 || text[0] != '#') return false;
  int channels[3];
  for (int c = 0; c < 3; ++c) {
    int value = 0;
    for (int d = 0; d < 2; ++d) {
      const char ch = text[1 + 2 * c + d];
      int digit = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : ch >= 'A' && ch <= 'F' ? ch - 'A' + 10 : -1;
      if (digit < 0) return false;
      value = value * 16 + digit;
    }
    channels[c] = value;
  }
  linear = glm::vec3(srgbToLinear(channels[0] / 255.0f), srgbToLinear(channels[1] / 255.0f),
                     srgbToLinear(channels[2] / 255.0f));
  return true;
}

// ---------------------------------------------------------------------------------------------

struct Generator::Workspace {
  // Per container (parallel to scene.nodes).
  struct Container {
    glm::dvec3 origin{0.0};  // design space
    glm::dvec3 size{0.0};
    glm::dvec3 scale{1.0};
    double mirrorSign = 1, mirrorOffset = 0;  // world.x = sign · design.x + offset
    bool rotated = false;                      // a rotate() at or above it: the map below is not the identity
    glm::dmat3 rotation{1.0};                  // design = rotation · local + shift
    glm::dvec3 shift{0.0};
    std::uint32_t rule = kNone;
    std::uint32_t depth = 0;
    std::uint32_t paramsBegin = 0;                 // into params: the arguments its rule runs with (1.2)
    std::uint32_t shapeBegin = 0, shapeEnd = 0;    // into shapes
    std::uint32_t renderBegin = 0, renderEnd = 0;  // into renders
    std::uint32_t finish = kNone;                  // into finishes: the finish() set here, if any
  };
  struct ShapeSetting {
    std::uint32_t key;
    double value;
  };
  struct RenderRecord {
    std::uint32_t model;
    std::uint32_t weightsBegin;  // into weights, part->shapeKeys.size() entries
  };
  // What phase 1 decided for an item: which branch, and how many copies.
  struct Decision {
    const CompiledCall* call;
    std::uint32_t copies;
  };

  std::vector<Container> containers;
  std::vector<ShapeSetting> shapes;
  std::vector<RenderRecord> renders;
  std::vector<float> weights;
  std::vector<Decision> decisions;
  std::vector<double> stack;
  std::vector<double> attributes;
  std::vector<double> params;  // per container, its rule's arguments (a model as its index)
  std::vector<std::uint64_t> randDraws;  // per rand() call site: how many values it drew
  std::vector<float> scratchWeights;
  std::vector<SceneMesh> meshPool;  // meshes of the previous generation, buffers kept
  std::vector<PaintFinish> finishes;
  SceneMaterials materials;
  std::vector<std::uint32_t> meshModels;  // the model of each scene mesh
  std::uint32_t currentNode = 0;
  std::uint64_t triangles = 0;
};

namespace {

// State of one generation; the Workspace is reused between generations.
class Run {
 public:
  using W = Generator::Workspace;

  Run(const CompiledProgram& program, const GenerationRequest& request, Scene& scene, W& work,
      std::vector<Diagnostic>& errors)
      : data_(program.data()), request_(request), scene_(scene), w_(work), errors_(errors) {}

  bool execute() {
    w_.containers.clear();
    w_.shapes.clear();
    w_.renders.clear();
    w_.weights.clear();
    w_.decisions.clear();
    w_.params.clear();
    w_.finishes.clear();
    w_.materials.clear();
    w_.meshModels.clear();
    w_.triangles = 0;
    w_.randDraws.assign(data_.randSites, 0);
    w_.stack.resize(data_.maxStack + 4);
    seedHash_ = mix64(request_.seed);
    // Wear in [0, 1] (a redeclared `wear` may range wider: docs/generator.md, "Wear").
    const double wear = data_.wearSlot == kNone ? 0.0 : w_.attributes[data_.wearSlot];
    wear_ = static_cast<float>(std::isfinite(wear) ? std::clamp(wear, 0.0, 1.0) : 0.0);
    primary_ = request_.colors.original ? request_.colors.primary : fadedPaint(request_.colors.primary, wear_);
    secondary_ = request_.colors.original ? request_.colors.secondary : fadedPaint(request_.colors.secondary, wear_);

    const auto& a = w_.attributes;
    const glm::dvec3 size(a[data_.sizeSlots[0]], a[data_.sizeSlots[1]], a[data_.sizeSlots[2]]);
    if (!checkSize(size, data_.startLocation, "the vehicle's size (width, height, length)")) return false;
    const std::uint32_t root = addContainer(kNone, data_.startRule, data_.startLocation);
    W::Container& c = w_.containers[root];
    c.size = size;
    finishNode(root);
    if (!runRule(root)) return false;
    applyWear(data_, w_.meshModels, wear_, seedHash_, size.y, scene_);
    return true;
  }

 private:
  // ---- expressions ----

  double eval(std::uint32_t exprIndex, std::uint32_t container, double index, double count) {
    const CompiledExpr& expr = data_.exprs[exprIndex];
    double* stack = w_.stack.data();
    int top = -1;
    const glm::dvec3& parent = w_.containers[container].size;
    for (std::uint32_t pc = expr.begin; pc < expr.end; ++pc) {
      const Instruction& in = data_.code[pc];
      switch (in.op) {
        case Op::Const: stack[++top] = in.value; break;
        case Op::Attribute: stack[++top] = w_.attributes[in.arg]; break;
        case Op::Index: stack[++top] = index; break;
        case Op::Count: stack[++top] = count; break;
        case Op::Parent: stack[++top] = parent[static_cast<int>(in.arg)]; break;
        case Op::Parameter: stack[++top] = w_.params[w_.containers[container].paramsBegin + in.arg]; break;
        case Op::Negate: stack[top] = -stack[top]; break;
        case Op::Not: stack[top] = stack[top] != 0 ? 0 : 1; break;
        case Op::Abs: stack[top] = std::fabs(stack[top]); break;
        case Op::Floor: stack[top] = std::floor(stack[top]); break;
        case Op::Ceil: stack[top] = std::ceil(stack[top]); break;
        case Op::Round: stack[top] = std::round(stack[top]); break;
        case Op::Sqrt: stack[top] = std::sqrt(stack[top]); break;
        case Op::Clamp: top -= 2; stack[top] = std::min(std::max(stack[top], stack[top + 1]), stack[top + 2]); break;
        case Op::Lerp: top -= 2; stack[top] = stack[top] + (stack[top + 1] - stack[top]) * stack[top + 2]; break;
        case Op::Rand: {
          --top;
          const std::uint64_t draw = w_.randDraws[in.arg]++;
          const double u = unitInterval(mix64(seedHash_ ^ mix64((std::uint64_t{in.arg} << 32) ^ draw)));
          stack[top] = stack[top] + (stack[top + 1] - stack[top]) * u;
          break;
        }
        default: {
          --top;
          const double l = stack[top], r = stack[top + 1];
          double v = 0;
          switch (in.op) {
            case Op::Or: v = (l != 0 || r != 0) ? 1 : 0; break;
            case Op::And: v = (l != 0 && r != 0) ? 1 : 0; break;
            case Op::Less: v = l < r; break;
            case Op::LessEqual: v = l <= r; break;
            case Op::Greater: v = l > r; break;
            case Op::GreaterEqual: v = l >= r; break;
            case Op::Equal: v = l == r; break;
            case Op::NotEqual: v = l != r; break;
            case Op::Add: v = l + r; break;
            case Op::Subtract: v = l - r; break;
            case Op::Multiply: v = l * r; break;
            case Op::Divide: v = l / r; break;
            case Op::Modulo: v = std::fmod(l, r); break;
            case Op::Min: v = std::min(l, r); break;
            case Op::Max: v = std::max(l, r); break;
            case Op::Pow: v = std::pow(l, r); break;
            default: break;
          }
          stack[top] = v;
        }
      }
    }
    return top >= 0 ? stack[top] : 0;
  }

  // ---- errors ----

  bool fail(Code code, SourceLocation where, const std::string& message, std::uint32_t container) {
    errors_.push_back(makeDiagnostic(code, where, message + " (rule chain: " + ruleChain(scene_, container) + ")"));
    return false;
  }

  bool checkSize(const glm::dvec3& size, SourceLocation where, const char* what) {
    for (int axis = 0; axis < 3; ++axis)
      if (!std::isfinite(size[axis]) || size[axis] < 0) {
        errors_.push_back(makeDiagnostic(codes::InvalidNumber, where,
                                    std::string(what) + " must be finite and not negative, got " +
                                        formatNumber(size[axis]) + " on " + "xyz"[axis]));
        return false;
      }
    return true;
  }

  // ---- containers ----

  // The arguments of `call` for a container its rule runs in, evaluated by value in the caller's
  // container `parent` (1.2); returns where they begin in params.
  std::uint32_t bindArguments(std::uint32_t parent, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies) {
    const auto begin = static_cast<std::uint32_t>(w_.params.size());
    for (std::uint32_t a = 0; a < call.argumentCount; ++a) {
      const CompiledArgument& argument = data_.arguments[call.firstArgument + a];
      double value;
      if (argument.expr != kNone) value = eval(argument.expr, parent, copy, copies);
      else if (argument.model != kNone) value = argument.model;
      else value = w_.params[w_.containers[parent].paramsBegin + argument.modelParameter];
      w_.params.push_back(argument.whole ? std::floor(value) : value);
    }
    return begin;
  }

  // The model a render or snap names: by name, or through a model parameter.
  std::uint32_t modelOf(std::uint32_t container, const CompiledCall& call) const {
    if (call.modelParameter == kNone) return call.model;
    return static_cast<std::uint32_t>(w_.params[w_.containers[container].paramsBegin + call.modelParameter]);
  }

  std::uint32_t addContainer(std::uint32_t parent, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies) {
    const std::uint32_t params = bindArguments(parent, call, copy, copies);
    const std::uint32_t child = addContainer(parent, call.rule, call.location);
    w_.containers[child].paramsBegin = params;
    return child;
  }

  std::uint32_t addContainer(std::uint32_t parent, std::uint32_t rule, SourceLocation call) {
    const auto index = static_cast<std::uint32_t>(scene_.nodes.size());
    SceneNode node;
    node.name = data_.rules[rule].name;
    node.parent = parent;
    node.ruleLocation = data_.rules[rule].declaration;
    node.callLocation = call;
    scene_.nodes.push_back(std::move(node));
    W::Container c;
    c.rule = rule;
    if (parent != kNone) {
      const W::Container& p = w_.containers[parent];
      c.depth = p.depth + 1;
      c.scale = p.scale;
      c.mirrorSign = p.mirrorSign;
      c.mirrorOffset = p.mirrorOffset;
      c.rotated = p.rotated;
      c.rotation = p.rotation;
      c.shift = p.shift;
      scene_.nodes[parent].children.push_back(index);
    }
    w_.containers.push_back(c);
    return index;
  }

  // A container's local point in design space, and back (rotate(), 1.2).
  static glm::dvec3 design(const W::Container& c, const glm::dvec3& local) {
    return c.rotated ? c.rotation * local + c.shift : local;
  }
  static glm::dvec3 local(const W::Container& c, const glm::dvec3& designed) {
    return c.rotated ? glm::transpose(c.rotation) * (designed - c.shift) : designed;
  }

  // Fills the node's frame data from its container once origin, size and reflection are set.
  void finishNode(std::uint32_t index) {
    if (w_.containers[index].rotated) return finishRotatedNode(index);
    const W::Container& c = w_.containers[index];
    SceneNode& node = scene_.nodes[index];
    const auto world = [&](const glm::dvec3& p) {
      return glm::vec3(static_cast<float>(c.mirrorSign * p.x + c.mirrorOffset), static_cast<float>(p.y),
                       static_cast<float>(p.z));
    };
    node.origin = world(c.origin);
    const glm::dvec3 lo(c.origin.x - c.size.x / 2, c.origin.y, c.origin.z - c.size.z / 2);
    const glm::dvec3 hi(c.origin.x + c.size.x / 2, c.origin.y + c.size.y, c.origin.z + c.size.z / 2);
    node.boxMin = glm::min(world(lo), world(hi));
    node.boxMax = glm::max(world(lo), world(hi));
    node.scale = glm::vec3(c.scale);
    node.mirrored = c.mirrorSign < 0;
    node.translation = node.parent == kNone ? node.origin : node.origin - scene_.nodes[node.parent].origin;
  }

  // finishNode() below a rotation: the box in the vehicle's frame holds the rotated box's corners.
  void finishRotatedNode(std::uint32_t index) {
    const W::Container& c = w_.containers[index];
    SceneNode& node = scene_.nodes[index];
    const auto world = [&](const glm::dvec3& p) {
      const glm::dvec3 d = design(c, p);
      return glm::vec3(static_cast<float>(c.mirrorSign * d.x + c.mirrorOffset), static_cast<float>(d.y), static_cast<float>(d.z));
    };
    node.origin = world(c.origin);
    node.boxMin = glm::vec3(std::numeric_limits<float>::infinity());
    node.boxMax = -node.boxMin;
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec3 p(c.origin.x + (corner & 1 ? 0.5 : -0.5) * c.size.x, c.origin.y + (corner & 2 ? c.size.y : 0.0),
                         c.origin.z + (corner & 4 ? 0.5 : -0.5) * c.size.z);
      node.boxMin = glm::min(node.boxMin, world(p));
      node.boxMax = glm::max(node.boxMax, world(p));
    }
    node.scale = glm::vec3(c.scale);
    node.mirrored = c.mirrorSign < 0;
    node.translation = node.parent == kNone ? node.origin : node.origin - scene_.nodes[node.parent].origin;
  }

  bool checkNewContainer(std::uint32_t parent, const CompiledCall& call) {
    if (scene_.nodes.size() >= request_.limits.maxContainers)
      return fail(codes::ContainerLimit, call.location,
                  "more than " + std::to_string(request_.limits.maxContainers) + " containers", parent);
    // Rules recurse on the C++ stack, so the depth a request may ask for is capped.
    const std::uint32_t maxDepth = std::min(request_.limits.maxDepth, kDeepestSupported);
    if (w_.containers[parent].depth + 1 > maxDepth)
      return fail(codes::DepthLimit, call.location,
                  "containers nested deeper than " + std::to_string(maxDepth) + " levels", parent);
    return true;
  }

  // ---- rules ----

  bool runRule(std::uint32_t container) {
    const CompiledRule& rule = data_.rules[w_.containers[container].rule];
    const auto decisionsBegin = static_cast<std::uint32_t>(w_.decisions.size());

    // Phase 1: conditions and quantities in source order, then shape() and render(), so that
    // every part of this container is known (and shaped) before any child snaps to it.
    for (std::uint32_t i = 0; i < rule.itemCount; ++i) {
      const CompiledItem& item = data_.items[rule.firstItem + i];
      const CompiledCall* call = &item.then;
      if (item.condition != kNone && eval(item.condition, container, 0, 1) == 0)
        call = item.hasOtherwise ? &item.otherwise : nullptr;
      if (!call) continue;
      std::uint32_t copies = 1;
      if (call->quantity != kNone) {
        const double n = eval(call->quantity, container, 0, 1);
        if (!(n >= 0)) {
          return fail(codes::NegativeQuantifier, data_.exprs[call->quantity].location,
                      "quantifier is " + formatNumber(n) + "; it must not be negative", container);
        }
        if (n > request_.limits.maxContainers)
          return fail(codes::ContainerLimit, data_.exprs[call->quantity].location,
                      "quantifier " + formatNumber(n) + " exceeds the limit of " +
                          std::to_string(request_.limits.maxContainers) + " containers",
                      container);
        copies = static_cast<std::uint32_t>(std::floor(n));
      }
      if (copies > 0) w_.decisions.push_back({call, copies});
    }
    const auto decisionsEnd = static_cast<std::uint32_t>(w_.decisions.size());

    w_.containers[container].shapeBegin = static_cast<std::uint32_t>(w_.shapes.size());
    for (std::uint32_t d = decisionsBegin; d < decisionsEnd; ++d) {
      const W::Decision decision = w_.decisions[d];
      if (decision.call->function != BuiltinFunction::Shape) continue;
      for (std::uint32_t copy = 0; copy < decision.copies; ++copy) {
        const double value = eval(decision.call->shapeValue, container, copy, decision.copies);
        if (!std::isfinite(value))
          return fail(codes::InvalidNumber, decision.call->location,
                      "shape key '" + data_.shapeKeys[decision.call->shapeKey].name + "' weight is " +
                          formatNumber(value), container);
        w_.shapes.push_back({decision.call->shapeKey, value});
      }
    }
    w_.containers[container].shapeEnd = static_cast<std::uint32_t>(w_.shapes.size());
    for (std::uint32_t d = decisionsBegin; d < decisionsEnd; ++d)
      if (decision(d).function == BuiltinFunction::Finish && !setFinish(container, w_.decisions[d])) return false;

    w_.containers[container].renderBegin = static_cast<std::uint32_t>(w_.renders.size());
    for (std::uint32_t d = decisionsBegin; d < decisionsEnd; ++d) {
      const W::Decision decision = w_.decisions[d];
      if (decision.call->function != BuiltinFunction::Render) continue;
      for (std::uint32_t copy = 0; copy < decision.copies; ++copy)
        if (!render(container, *decision.call)) return false;
    }
    w_.containers[container].renderEnd = static_cast<std::uint32_t>(w_.renders.size());

    // Phase 2: child containers in source order.
    for (std::uint32_t d = decisionsBegin; d < decisionsEnd; ++d) {
      const W::Decision decision = w_.decisions[d];
      for (std::uint32_t copy = 0; copy < decision.copies; ++copy) {
        bool ok = true;
        switch (decision.call->function) {
          case BuiltinFunction::Container: ok = childContainer(container, *decision.call, copy, decision.copies); break;
          case BuiltinFunction::SnapContainer: ok = snapContainer(container, *decision.call, copy, decision.copies); break;
          case BuiltinFunction::Mirror: ok = mirrorContainer(container, *decision.call, copy, decision.copies); break;
          case BuiltinFunction::Rotate: ok = rotateContainer(container, *decision.call, copy, decision.copies); break;
          default: break;
        }
        if (!ok) return false;
      }
    }
    w_.decisions.resize(decisionsBegin);
    return true;
  }

  bool scaleFactors(std::uint32_t container, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies,
                    glm::dvec3& factors) {
    for (int axis = 0; axis < 3; ++axis) {
      factors[axis] = call.scale[axis] == kNone ? 1.0 : eval(call.scale[axis], container, copy, copies);
      if (!std::isfinite(factors[axis]) || factors[axis] < 0)
        return fail(codes::InvalidNumber, call.scale[axis] == kNone ? call.location : data_.exprs[call.scale[axis]].location,
                    std::string("scale factor ") + "xyz"[axis] + " is " + formatNumber(factors[axis]) +
                        "; it must be finite and not negative",
                    container);
    }
    return true;
  }

  bool childContainer(std::uint32_t parent, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies) {
    glm::dvec3 factors;
    if (!scaleFactors(parent, call, copy, copies, factors) || !checkNewContainer(parent, call)) return false;
    const W::Container p = w_.containers[parent];
    // The parent's box, or for a quantified call the copy's slot of it along z (back to front).
    glm::dvec3 lo(p.origin.x - p.size.x / 2, p.origin.y, p.origin.z - p.size.z / 2);
    glm::dvec3 hi(p.origin.x + p.size.x / 2, p.origin.y + p.size.y, p.origin.z + p.size.z / 2);
    glm::dvec3 available = p.size;
    if (call.quantity != kNone && copies > 0) {
      available.z = p.size.z / copies;
      lo.z = lo.z + available.z * copy;
      hi.z = lo.z + available.z;
    }
    const glm::dvec3 size = available * factors;
    glm::dvec3 boxLo;
    for (int axis = 0; axis < 3; ++axis) {
      const int side = call.align[axis];
      boxLo[axis] = side > 0 ? hi[axis] - size[axis] : side < 0 ? lo[axis] : (lo[axis] + hi[axis] - size[axis]) / 2;
    }
    const std::uint32_t child = addContainer(parent, call, copy, copies);
    W::Container& c = w_.containers[child];
    c.size = size;
    c.origin = glm::dvec3(boxLo.x + size.x / 2, boxLo.y, boxLo.z + size.z / 2);
    c.scale = p.scale * factors;
    finishNode(child);
    return runRule(child);
  }

  bool snapContainer(std::uint32_t parent, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies) {
    glm::dvec3 factors;
    if (!scaleFactors(parent, call, copy, copies, factors) || !checkNewContainer(parent, call)) return false;
    glm::dvec3 anchor(0.0);
    if (!findAnchor(parent, call, anchor)) return false;
    const W::Container p = w_.containers[parent];
    const std::uint32_t child = addContainer(parent, call, copy, copies);
    W::Container& c = w_.containers[child];
    c.size = p.size * factors;
    c.origin = local(p, anchor);
    c.scale = p.scale * factors;
    finishNode(child);
    return runRule(child);
  }

  bool mirrorContainer(std::uint32_t parent, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies) {
    if (!checkNewContainer(parent, call)) return false;
    const W::Container p = w_.containers[parent];
    const std::uint32_t child = addContainer(parent, call, copy, copies);
    W::Container& c = w_.containers[child];
    c.size = p.size;
    c.origin = p.origin;
    // Reflect about the plane x = origin.x (design space), then apply the parent's reflection.
    c.mirrorSign = -p.mirrorSign;
    c.mirrorOffset = p.mirrorSign * 2 * design(p, p.origin).x + p.mirrorOffset;
    finishNode(child);
    return runRule(child);
  }

  // rotate(yaw, Rule) / rotate(pitch, yaw, roll, Rule) (1.2): the parent's box and origin, turned
  // about that origin. Degrees, right-handed, applied as yaw about +Y, then pitch about the turned
  // +X, then roll about the turned +Z (intrinsic Y-X-Z; docs/language.md).
  bool rotateContainer(std::uint32_t parent, const CompiledCall& call, std::uint32_t copy, std::uint32_t copies) {
    if (!checkNewContainer(parent, call)) return false;
    double degrees[3] = {0, 0, 0};
    for (int axis = 0; axis < 3; ++axis) {
      if (call.angles[axis] == kNone) continue;
      degrees[axis] = eval(call.angles[axis], parent, copy, copies);
      if (!std::isfinite(degrees[axis]))
        return fail(codes::InvalidNumber, data_.exprs[call.angles[axis]].location,
                    std::string("rotation angle ") + (axis == 0 ? "pitch" : axis == 1 ? "yaw" : "roll") + " is " +
                        formatNumber(degrees[axis]),
                    parent);
    }
    const W::Container p = w_.containers[parent];
    const std::uint32_t child = addContainer(parent, call, copy, copies);
    W::Container& c = w_.containers[child];
    c.size = p.size;
    c.origin = p.origin;
    const glm::dmat3 turn = rotationMatrix(degrees[0], degrees[1], degrees[2]);
    // design(p) = P·(o + T·(local − o)) + s, with P and s the parent's map and o its origin.
    c.rotated = true;
    c.rotation = p.rotation * turn;
    c.shift = p.rotation * (p.origin - turn * p.origin) + p.shift;
    finishNode(child);
    return runRule(child);
  }

  // The design-space anchor of the nearest rendering of call.model in `container` or above.
  bool findAnchor(std::uint32_t container, const CompiledCall& call, glm::dvec3& out) {
    const std::uint32_t modelIndex = modelOf(container, call);
    const CompiledModel& model = data_.models[modelIndex];
    for (std::uint32_t c = container; c != kNone; c = scene_.nodes[c].parent) {
      const W::Container& holder = w_.containers[c];
      for (std::uint32_t r = holder.renderBegin; r < holder.renderEnd; ++r) {
        if (w_.renders[r].model != modelIndex) continue;
        const std::size_t keys = model.part->shapeKeys.size();
        w_.scratchWeights.assign(w_.weights.begin() + w_.renders[r].weightsBegin,
                                 w_.weights.begin() + w_.renders[r].weightsBegin + keys);
        glm::vec3 local;
        if (!model.part->anchorPosition(call.anchor, w_.scratchWeights, local))
          return fail(codes::SnapTargetMissing, call.location, "model " + model.name + " has no anchor '" + call.anchor + "'",
                      container);
        out = design(holder, holder.origin + holder.scale * glm::dvec3(local));
        return true;
      }
    }
    return fail(codes::SnapTargetMissing, call.location,
                "snap_container: model " + model.name + " is not rendered in this container or an ancestor", container);
  }

  const CompiledCall& decision(std::uint32_t d) const { return *w_.decisions[d].call; }

  // finish(): the last copy's values hold (every copy is evaluated, for its errors).
  bool setFinish(std::uint32_t container, const W::Decision& d) {
    const CompiledCall& call = *d.call;
    PaintFinish finish;
    if (call.namedFinish != kNone) {
      const FinishName& named = finishNames()[call.namedFinish];
      finish = paintFinish(named.roughness, named.metalness, named.clearcoat, named.name);
    }
    for (std::uint32_t copy = 0; copy < d.copies && call.namedFinish == kNone; ++copy) {
      double values[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) {
        if (call.finishValues[k] == kNone) continue;
        values[k] = eval(call.finishValues[k], container, copy, d.copies);
        if (!std::isfinite(values[k]))
          return fail(codes::InvalidNumber, data_.exprs[call.finishValues[k]].location,
                      "finish value is " + formatNumber(values[k]), container);
      }
      finish = paintFinish(values[0], values[1], values[2], "");
    }
    w_.containers[container].finish = static_cast<std::uint32_t>(w_.finishes.size());
    w_.finishes.push_back(finish);
    return true;
  }

  // The innermost finish() in force for a part rendered in `container`, else Gloss.
  PaintFinish finishFor(std::uint32_t container) const {
    for (std::uint32_t c = container; c != kNone; c = scene_.nodes[c].parent)
      if (w_.containers[c].finish != kNone) return w_.finishes[w_.containers[c].finish];
    return defaultFinish();
  }

  // ---- parts ----

  // The weight of `key` for a part rendered in `container`: the innermost shape() in force,
  // else the attribute of the same name, else 0.
  double shapeWeight(std::uint32_t container, std::uint32_t key) const {
    for (std::uint32_t c = container; c != kNone; c = scene_.nodes[c].parent) {
      const W::Container& holder = w_.containers[c];
      for (std::uint32_t s = holder.shapeEnd; s > holder.shapeBegin; --s)
        if (w_.shapes[s - 1].key == key) return w_.shapes[s - 1].value;
    }
    const std::uint32_t slot = data_.shapeKeys[key].attributeSlot;
    return slot == kNone ? 0.0 : w_.attributes[slot];
  }

  bool render(std::uint32_t container, const CompiledCall& call) {
    const std::uint32_t modelIndex = modelOf(container, call);
    const CompiledModel& model = data_.models[modelIndex];
    const Part& part = *model.part;
    const std::size_t triangles = part.indices.size() / 3;
    if (w_.triangles + triangles > request_.limits.maxTriangles)
      return fail(codes::TriangleLimit, call.location,
                  "more than " + std::to_string(request_.limits.maxTriangles) + " triangles", container);
    w_.triangles += triangles;

    w_.currentNode = container;
    W::RenderRecord record{modelIndex, static_cast<std::uint32_t>(w_.weights.size())};
    bool anyWeight = false;
    for (std::uint32_t key : model.keyIds) {
      const float weight = static_cast<float>(shapeWeight(container, key));
      anyWeight = anyWeight || weight != 0;
      w_.weights.push_back(weight);
    }
    w_.renders.push_back(record);
    w_.containers[container].renderEnd = static_cast<std::uint32_t>(w_.renders.size());

    const W::Container& c = w_.containers[container];
    const glm::vec3 linear(static_cast<float>(c.mirrorSign * c.scale.x), static_cast<float>(c.scale.y),
                           static_cast<float>(c.scale.z));
    SceneMesh& mesh = newMesh();
    mesh.name = model.name;
    mesh.node = container;
    mesh.callLocation = call.location;
    const float* weights = w_.weights.data() + record.weightsBegin;
    const bool bake = anyWeight && !request_.keepMorphs;
    const std::size_t n = part.positions.size();
    if (bake) {
      w_.scratchWeights.assign(weights, weights + model.keyIds.size());
      part.morphedPositions(w_.scratchWeights, mesh.positions);
      for (glm::vec3& p : mesh.positions) p *= linear;
    } else {
      mesh.positions.resize(n);
      for (std::size_t v = 0; v < n; ++v) mesh.positions[v] = linear * part.positions[v];
    }

    // Normals transform with the inverse transpose, which for a diagonal matrix is 1 / scale;
    // a uniform scale only flips signs, so unit normals stay unit and need no square root.
    glm::vec3 inverse;
    for (int axis = 0; axis < 3; ++axis) inverse[axis] = linear[axis] == 0 ? 0.0f : 1.0f / linear[axis];
    const auto transformNormal = [&](glm::vec3 normal) {
      normal *= inverse;
      const float length = glm::length(normal);
      return length > 1e-20f && std::isfinite(length) ? normal / length : glm::vec3(0, 1, 0);
    };
    const float magnitude = std::fabs(linear.y);
    const bool uniform = magnitude > 0 && std::fabs(linear.x) == magnitude && std::fabs(linear.z) == magnitude;
    const bool hasNormals = part.normals.size() == n;
    bool normalsMorph = false;
    if (bake)
      for (std::size_t k = 0; k < part.shapeKeys.size(); ++k)
        normalsMorph = normalsMorph || (weights[k] != 0 && part.shapeKeys[k].normalDeltas.size() == n);
    mesh.normals.resize(n);
    if (hasNormals && model.unitNormals && uniform && !normalsMorph) {
      const glm::vec3 sign(linear.x < 0 ? -1.0f : 1.0f, linear.y < 0 ? -1.0f : 1.0f, linear.z < 0 ? -1.0f : 1.0f);
      for (std::size_t v = 0; v < n; ++v) mesh.normals[v] = sign * part.normals[v];
    } else {
      for (std::size_t v = 0; v < n; ++v) {
        glm::vec3 normal = hasNormals ? part.normals[v] : glm::vec3(0, 1, 0);
        if (normalsMorph)
          for (std::size_t k = 0; k < part.shapeKeys.size(); ++k)
            if (weights[k] != 0 && part.shapeKeys[k].normalDeltas.size() == n)
              normal += weights[k] * part.shapeKeys[k].normalDeltas[v];
        mesh.normals[v] = transformNormal(normal);
      }
    }

    mesh.colors.resize(n);
    const bool hasColors = part.colors.size() == n;
    const glm::vec3& primary = primary_;
    const glm::vec3& secondary = secondary_;
    for (std::size_t v = 0; v < n; ++v) {
      const glm::vec4 color = hasColors ? glm::clamp(part.colors[v], 0.0f, 1.0f) : glm::vec4(1.0f);
      const Paint paint = request_.colors.original ? Paint::Other : model.paint[v];
      mesh.colors[v] = paint == Paint::White   ? glm::vec4(primary, color.a)
                       : paint == Paint::Black ? glm::vec4(secondary, color.a)
                                               : color;
    }

    // An odd number of reflections turns triangles inside out: restore counter-clockwise order.
    mesh.indices.assign(part.indices.begin(), part.indices.end());
    if (linear.x * linear.y * linear.z < 0)
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
    addSurfaces(model, finishFor(container), wear_, scene_, w_.materials, mesh);
    w_.meshModels.push_back(modelIndex);  // as rendered: by name or through a model parameter

    if (request_.keepMorphs) {
      for (std::size_t k = 0; k < part.shapeKeys.size(); ++k) {
        const ShapeKey& key = part.shapeKeys[k];
        MorphTarget target;
        target.name = key.name;
        target.weight = weights[k];
        target.positionDeltas.resize(n);
        for (std::size_t v = 0; v < n && v < key.positionDeltas.size(); ++v)
          target.positionDeltas[v] = linear * key.positionDeltas[v];
        if (hasNormals && key.normalDeltas.size() == n) {
          target.normalDeltas.resize(n);
          for (std::size_t v = 0; v < n; ++v)
            target.normalDeltas[v] = transformNormal(part.normals[v] + key.normalDeltas[v]) - mesh.normals[v];
        }
        mesh.morphTargets.push_back(std::move(target));
      }
    }
    if (c.rotated) rotateMesh(c, mesh);
    return true;
  }

  // Below a rotation the mesh, made as if unrotated (scaled and mirrored), is turned as well: its
  // linear map M·R·S equals (M·R·M)·(M·S) for the mirror M, and M·R·M is a rotation, so normals
  // turn with the positions and the winding the mirror chose stays right.
  static void rotateMesh(const W::Container& c, SceneMesh& mesh) {
    glm::dmat3 turn = c.rotation;
    if (c.mirrorSign < 0) {
      const glm::dmat3 mirror(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
      turn = mirror * turn * mirror;
    }
    const glm::mat3 q(turn);
    for (glm::vec3& p : mesh.positions) p = q * p;
    for (glm::vec3& n : mesh.normals) n = q * n;
    for (MorphTarget& target : mesh.morphTargets) {
      for (glm::vec3& d : target.positionDeltas) d = q * d;
      for (glm::vec3& d : target.normalDeltas) d = q * d;
    }
  }

  // A mesh appended to the scene, reusing the buffers of an earlier generation's mesh.
  SceneMesh& newMesh() {
    const auto index = static_cast<std::uint32_t>(scene_.meshes.size());
    scene_.nodes[w_.currentNode].meshes.push_back(index);
    if (w_.meshPool.empty()) {
      scene_.meshes.emplace_back();
    } else {
      scene_.meshes.push_back(std::move(w_.meshPool.back()));
      w_.meshPool.pop_back();
      scene_.meshes.back().morphTargets.clear();
    }
    return scene_.meshes.back();
  }

  const CompiledData& data_;
  const GenerationRequest& request_;
  Scene& scene_;
  W& w_;
  std::vector<Diagnostic>& errors_;
  std::uint64_t seedHash_ = 0;
  float wear_ = 0;
  glm::vec3 primary_{0.0f}, secondary_{0.0f};  // the request's paint colours, faded by wear
};

}  // namespace

Generator::Generator(std::shared_ptr<const CompiledProgram> program)
    : program_(std::move(program)), work_(std::make_unique<Workspace>()) {}
Generator::~Generator() = default;
Generator::Generator(Generator&&) noexcept = default;

bool Generator::generate(const GenerationRequest& request, Scene& scene, std::vector<Diagnostic>& errors) {
  for (SceneMesh& mesh : scene.meshes) work_->meshPool.push_back(std::move(mesh));
  scene.clear();
  if (!program_->resolveAttributes(request, work_->attributes, errors)) return false;
  return Run(*program_, request, scene, *work_, errors).execute();
}

}  // namespace mcl::engine
