// Attribute values of a generation: the given ones checked against their slots (by name for an
// enum's value, 1.2), the others their defaults or, when randomized, drawn from the seed.
#include <cmath>

#include "generator_internal.h"

namespace mcl::engine {
namespace {

// "'sedan', 'coupe', 'wagon'"
std::string enumValueList(const AttributeSlot& slot) {
  std::string out;
  for (const auto& v : slot.enumValues) out += (out.empty() ? "'" : ", '") + v + "'";
  return out;
}

// The index of `valueName` among the values of enum `slot`; false with `message` set if none.
bool enumIndex(const AttributeSlot& slot, const std::string& valueName, double& index, std::string& message) {
  if (slot.type != ast::AttrType::Enum) {
    // As parseAttributeValue says it: a word is a value only for an enum.
    message = slot.name + ": '" + valueName + "' is not a number, true or false";
    return false;
  }
  for (std::size_t i = 0; i < slot.enumValues.size(); ++i)
    if (slot.enumValues[i] == valueName) {
      index = static_cast<double>(i);
      return true;
    }
  message = "enum attribute '" + slot.name + "' has no value '" + valueName + "'; its values are " + enumValueList(slot);
  const auto near = nearestNames(valueName, slot.enumValues);
  if (!near.empty()) message += "; did you mean '" + near.front() + "'?";
  return false;
}

}  // namespace

ValueProblem checkAttributeValue(const AttributeSlot& slot, double value, std::string* message) {
  const auto fail = [&](ValueProblem problem, const std::string& why) {
    if (message) *message = "attribute '" + slot.name + "' = " + formatNumber(value) + " " + why;
    return problem;
  };
  if (!std::isfinite(value)) return fail(ValueProblem::NotFinite, "is not a finite number");
  if (slot.type == ast::AttrType::Bool && value != 0 && value != 1)
    return fail(ValueProblem::NotBool, "must be true or false");
  if (slot.type == ast::AttrType::Int && value != std::floor(value))
    return fail(ValueProblem::NotWhole, "must be a whole number (int)");
  if (slot.type == ast::AttrType::Enum && (value != std::floor(value) || value < 0 || value >= static_cast<double>(slot.enumValues.size())))
    return fail(ValueProblem::OutOfRange, "is not the index of one of its values (" + enumValueList(slot) + ")");
  if (slot.hasRange && (value < slot.min || value > slot.max))
    return fail(ValueProblem::OutOfRange,
                "is outside its range [" + formatNumber(slot.min) + ", " + formatNumber(slot.max) + "]");
  return ValueProblem::None;
}


bool CompiledProgram::resolveAttributes(const GenerationRequest& request, std::vector<double>& values,
                                        std::vector<Diagnostic>& errors) const {
  const auto& slots = data_->attributes;
  values.resize(slots.size());
  std::vector<bool> given(slots.size(), false);
  bool ok = true;
  for (const AttributeValue& v : request.values) {
    std::uint32_t slot = kNone;
    for (std::uint32_t i = 0; i < slots.size(); ++i)
      if (slots[i].name == v.name) slot = i;
    if (slot == kNone) {
      if (request.ignoreUnknownAttributes) continue;
      std::vector<std::string> names;
      for (const auto& s : slots) names.push_back(s.name);
      std::string message = "unknown attribute '" + v.name + "'";
      const auto near = nearestNames(v.name, names);
      if (!near.empty()) message += "; did you mean '" + near.front() + "'?";
      errors.push_back(makeDiagnostic(codes::InvalidAttributeValue, data_->startLocation, message));
      ok = false;
      continue;
    }
    const AttributeSlot& s = slots[slot];
    const SourceLocation where = s.definition.file == kNoFile ? data_->startLocation : s.definition;
    std::string problem;
    double value = v.value;
    if (!v.valueName.empty() && !enumIndex(s, v.valueName, value, problem)) {
      errors.push_back(makeDiagnostic(codes::InvalidAttributeValue, where, std::move(problem)));
      ok = false;
      continue;
    }
    if (checkAttributeValue(s, value, &problem) != ValueProblem::None) {
      errors.push_back(makeDiagnostic(codes::InvalidAttributeValue, where, std::move(problem)));
      ok = false;
      continue;
    }
    values[slot] = value;
    given[slot] = true;
  }
  for (std::uint32_t i = 0; i < slots.size(); ++i) {
    if (given[i]) continue;
    const AttributeSlot& s = slots[i];
    values[i] = s.defaultValue;
    if (!request.randomize) continue;
    // Each attribute draws from its own stream of the seed, so adding one leaves the others be.
    std::uint64_t h = mix64(request.seed ^ 0xA77E1B07E5ull);
    for (char c : s.name) h = mix64(h ^ static_cast<unsigned char>(c));
    const double u = unitInterval(h);
    if (s.type == ast::AttrType::Bool) values[i] = u < 0.5 ? 0 : 1;
    else if (s.type == ast::AttrType::Enum && !s.enumValues.empty())  // uniform over the values
      values[i] = std::min(static_cast<double>(s.enumValues.size() - 1), std::floor(u * static_cast<double>(s.enumValues.size())));
    else if (!s.hasRange) continue;
    else if (s.type == ast::AttrType::Int) {
      const double lo = std::ceil(s.min), hi = std::floor(s.max);
      values[i] = hi < lo ? s.defaultValue : std::min(hi, lo + std::floor(u * (hi - lo + 1)));
    } else {
      values[i] = s.min + u * (s.max - s.min);
    }
  }
  return ok;
}

}  // namespace mcl::engine
