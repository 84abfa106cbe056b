#include "mcl/engine/attribute_values.h"

#include <cstdlib>

namespace mcl::engine {

bool parseAttributeValue(std::string_view name, std::string_view text, double& value, std::string& error) {
  if (text == "true" || text == "false") {
    value = text == "true" ? 1 : 0;
    return true;
  }
  const std::string copy(text);  // strtod needs a terminated string
  char* end = nullptr;
  value = std::strtod(copy.c_str(), &end);
  if (copy.empty() || *end != '\0') {
    error = std::string(name) + ": '" + copy + "' is not a number, true or false";
    return false;
  }
  return true;
}

bool parseAttributeText(std::string_view name, std::string_view text, AttributeValue& out, std::string& error) {
  const bool word = !text.empty() && ((text[0] >= 'a' && text[0] <= 'z') || text[0] == '_') && text != "true" &&
                    text != "false" && text != "inf" && text != "nan" && text != "infinity";
  if (!word) return parseAttributeValue(name, text, out.value, error);
  out.valueName = std::string(text);
  return true;
}

bool parseAttributeSetting(std::string_view setting, AttributeValue& out, std::string& error) {
  const auto eq = setting.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    error = "expected name=value, got '" + std::string(setting) + "'";
    return false;
  }
  out.name = std::string(setting.substr(0, eq));
  return parseAttributeText(out.name, setting.substr(eq + 1), out, error);
}

}  // namespace mcl::engine
