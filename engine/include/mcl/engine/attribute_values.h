// Attribute values as users write them: `name=value` on mcl-gen's command line (--set), and a
// value's text alone where the name comes separately (the Python module's values={...}, the C
// API). Every front end turns text into an AttributeValue here; whether the value fits the
// attribute (name, type, range) is checked once, by CompiledProgram::resolveAttributes (MCL201).
#pragma once
#include <string>
#include <string_view>

#include "mcl/engine/generator.h"

namespace mcl::engine {

// `text` is "true" or "false" (1 / 0) or a whole number in C's floating-point syntax ("3",
// "0.25", "1e3"). False with `error` set ("NAME: 'x' is not a number, true or false").
bool parseAttributeValue(std::string_view name, std::string_view text, double& value, std::string& error);

// `text` as parseAttributeValue reads it, or (1.2) a lower-case name other than true and false:
// the value of an enum attribute, kept by name in `out.valueName` for resolveAttributes().
bool parseAttributeText(std::string_view name, std::string_view text, AttributeValue& out, std::string& error);

// "name=value" as mcl-gen --set takes it. False with `error` set on a missing name or '=', or a
// value parseAttributeText refuses.
bool parseAttributeSetting(std::string_view setting, AttributeValue& out, std::string& error);

}  // namespace mcl::engine
