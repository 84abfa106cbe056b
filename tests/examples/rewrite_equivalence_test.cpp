// The example rule sets were rewritten in MCL 1.2 (parametric rules, an enum for the rim); their
// MCL 1.1 versions are kept in tests/examples/v1_1/. For every example, seeds 1-20 with every
// attribute drawn at random, the gallery's settings (scripts/make-gallery.sh) and each enum
// value set by name, both versions must write the same .glb: a byte-identical BIN chunk and the
// same JSON chunk once the nodes' names are blanked — node names are rule names, and merging
// e.g. two door-specific rules into one parametric rule renames a node. An example that keeps
// every rule name must write byte-identical files (docs/examples.md).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "glb_file.h"
#include "mcl/engine/attribute_values.h"
#include "mcl/engine/export.h"
#include "mcl/engine/generator.h"
#include "mcl/engine/model_provider.h"
#include "mcl/lang/analysis.h"
#include "read_file.h"

namespace {

using namespace mcl;

struct Rewrite {
  const char* gallery;  // the example's name in scripts/make-gallery.sh
  const char* path;     // below examples/, and below tests/examples/v1_1/ for the 1.1 version
  bool keepsRuleNames;  // then the whole file is byte-identical, node names included
};

// No rewrite keeps every rule name: each one fits its one-sided parts with the shared Part and
// MirroredPart rules of common/fittings.mcl instead of a Left/Right pair per part.
const Rewrite kRewrites[] = {
    {"hatchback", "hatchback/hatchback.mcl", false}, {"sports", "sports/sports.mcl", false},
    {"pickup", "pickup/pickup.mcl", false},          {"van", "van/van.mcl", false},
    {"thesis", "thesis/fig4_2.mcl", false},
};

struct Compiled {
  std::unique_ptr<Program> program;
  std::shared_ptr<const engine::CompiledProgram> compiled;
};

// Both versions read their parts through one cache, so each part is loaded once.
Compiled compile(const std::string& path, engine::PartCache& parts) {
  FileSystemLoader loader;
  AnalysisOptions options;
  options.models = &parts;
  Compiled out;
  out.program = analyze(path, loader, options);
  std::vector<Diagnostic> errors;
  out.compiled = engine::CompiledProgram::compile(*out.program, engine::partSource(parts), errors);
  std::string messages;
  for (const auto& d : out.program->diagnostics) messages += d.code + ": " + d.message + "\n";
  for (const auto& d : errors) messages += d.code + ": " + d.message + "\n";
  INFO(path << "\n" << messages);
  REQUIRE(out.compiled);
  return out;
}

struct Setting {
  std::string label;  // the mcl-gen options it stands for
  engine::GenerationRequest request;
};

// The gallery's vehicles: "example|seed|primary|secondary|--set name=value ...".
std::multimap<std::string, Setting> gallerySettings() {
  std::istringstream script(test::readFile(std::string(MCL_SOURCE_DIR) + "/scripts/make-gallery.sh"));
  const std::regex entry(R"re(^\s*"(\w+)\|(\d+)\|(#[0-9a-fA-F]{6})\|(#[0-9a-fA-F]{6})\|([^"]*)"\s*$)re");
  std::multimap<std::string, Setting> settings;
  std::string line;
  std::smatch m;
  while (std::getline(script, line)) {
    if (!std::regex_match(line, m, entry)) continue;
    Setting setting;
    setting.label = "--seed " + m[2].str() + " --primary " + m[3].str() + " --secondary " + m[4].str() + " " + m[5].str();
    setting.request.randomize = true;
    setting.request.seed = std::stoull(m[2].str());
    REQUIRE(engine::parseHexColor(m[3].str(), setting.request.colors.primary));
    REQUIRE(engine::parseHexColor(m[4].str(), setting.request.colors.secondary));
    std::istringstream options(m[5].str());
    std::string option, value, error;
    while (options >> option) {
      INFO(line);
      REQUIRE(option == "--set");  // an option this test does not know would go unchecked
      REQUIRE(options >> value);
      engine::AttributeValue parsed;
      INFO(error);
      REQUIRE(engine::parseAttributeSetting(value, parsed, error));
      setting.request.values.push_back(parsed);
    }
    settings.emplace(m[1].str(), std::move(setting));
  }
  return settings;
}

const engine::AttributeSlot* slotNamed(const engine::CompiledProgram& program, const std::string& name) {
  for (const auto& slot : program.attributes())
    if (slot.name == name) return &slot;
  return nullptr;
}

// The 1.1 request for a 1.2 one: an enum value given by name becomes the number of the int
// attribute it replaced, its index among the values (`rim_style=sport` → `rim_style=2`).
engine::GenerationRequest asVersion11(const engine::GenerationRequest& request, const engine::CompiledProgram& v12) {
  engine::GenerationRequest out = request;
  for (auto& value : out.values) {
    if (value.valueName.empty()) continue;
    const engine::AttributeSlot* slot = slotNamed(v12, value.name);
    REQUIRE(slot);
    const auto found = std::find(slot->enumValues.begin(), slot->enumValues.end(), value.valueName);
    REQUIRE(found != slot->enumValues.end());
    value.value = static_cast<double>(found - slot->enumValues.begin());
    value.valueName.clear();
  }
  return out;
}

std::string generateGlb(const Compiled& program, const engine::GenerationRequest& request) {
  engine::Generator generator(program.compiled);
  engine::Scene scene;
  std::vector<Diagnostic> errors;
  const bool ok = generator.generate(request, scene, errors);
  for (const auto& e : errors) UNSCOPED_INFO(e.code + ": " + e.message);
  REQUIRE(ok);
  std::string bytes;
  engine::writeGlb(scene, {}, bytes);
  return bytes;
}

// Empty when `a` and `b` are equal, else where they first differ, with some of the text
// around it when they are text (a whole .glb's JSON is too long to read in a report).
std::string firstDifference(const std::string& a, const std::string& b, bool showText) {
  if (a == b) return "";
  std::size_t at = 0;
  while (at < a.size() && at < b.size() && a[at] == b[at]) ++at;
  std::string where = std::to_string(a.size()) + " and " + std::to_string(b.size()) + " bytes, first difference at " +
                      std::to_string(at);
  const std::size_t from = at < 60 ? 0 : at - 60;
  if (showText) where += ":\n  1.2: " + a.substr(from, 120) + "\n  1.1: " + b.substr(from, 120);
  return where;
}

std::string withoutNodeNames(const std::string& jsonChunk) {
  nlohmann::json document = nlohmann::json::parse(jsonChunk);
  for (auto& node : document["nodes"]) node["name"] = "";
  return document.dump();
}

// The attribute values a request resolves to, by name.
std::map<std::string, double> resolved(const engine::CompiledProgram& program, const engine::GenerationRequest& request) {
  std::vector<double> values;
  std::vector<Diagnostic> errors;
  REQUIRE(program.resolveAttributes(request, values, errors));
  std::map<std::string, double> byName;
  for (std::size_t i = 0; i < values.size(); ++i) byName[program.attributes()[i].name] = values[i];
  return byName;
}

}  // namespace

TEST_CASE("every 1.2 example writes the .glb of its 1.1 version, for random draws and the gallery", "[examples][rewrite]") {
  engine::PartCache parts;
  const std::multimap<std::string, Setting> gallery = gallerySettings();
  REQUIRE(gallery.size() >= 10);
  for (const Rewrite& rewrite : kRewrites) {
    INFO(rewrite.path);
    const Compiled v12 = compile(std::string(MCL_SOURCE_DIR) + "/examples/" + rewrite.path, parts);
    const Compiled v11 = compile(std::string(MCL_SOURCE_DIR) + "/tests/examples/v1_1/" + rewrite.path, parts);

    std::vector<Setting> settings;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Setting drawn{"--randomize --seed " + std::to_string(seed), {}};
      drawn.request.randomize = true;
      drawn.request.seed = seed;
      settings.push_back(drawn);
    }
    const auto [galleryBegin, galleryEnd] = gallery.equal_range(rewrite.gallery);
    CHECK(galleryBegin != galleryEnd);  // the gallery shows every example
    for (auto it = galleryBegin; it != galleryEnd; ++it) settings.push_back(it->second);
    // Every value of every enum, by name, on top of a random draw.
    for (const auto& slot : v12.compiled->attributes())
      for (const auto& name : slot.enumValues) {
        Setting pinned{"--randomize --seed 3 --set " + slot.name + "=" + name, {}};
        pinned.request.randomize = true;
        pinned.request.seed = 3;
        pinned.request.values.push_back({slot.name, 0, name});
        settings.push_back(pinned);
      }

    bool namesDiffer = false;
    for (const Setting& setting : settings) {
      INFO("mcl-gen " << rewrite.path << " " << setting.label);
      const engine::GenerationRequest request11 = asVersion11(setting.request, *v12.compiled);
      // The same attribute values, an enum's index being the value of the int it replaced.
      CHECK(resolved(*v12.compiled, setting.request) == resolved(*v11.compiled, request11));
      const std::string glb12 = generateGlb(v12, setting.request), glb11 = generateGlb(v11, request11);
      const test::GlbChunks chunks12 = test::splitGlb(glb12), chunks11 = test::splitGlb(glb11);
      CHECK(firstDifference(chunks12.bin, chunks11.bin, false) == "");
      CHECK(firstDifference(withoutNodeNames(chunks12.json), withoutNodeNames(chunks11.json), true) == "");
      if (rewrite.keepsRuleNames) CHECK(firstDifference(glb12, glb11, false) == "");
      namesDiffer = namesDiffer || glb12 != glb11;
    }
    // An example marked as renaming nodes must rename some, or it belongs with the identical ones.
    CHECK(namesDiffer != rewrite.keepsRuleNames);
  }
}

TEST_CASE("an enum attribute is drawn like the int over its value indices that it replaced", "[examples][rewrite]") {
  engine::PartCache parts;
  const Compiled v12 = compile(std::string(MCL_SOURCE_DIR) + "/examples/hatchback/hatchback.mcl", parts);
  const Compiled v11 = compile(std::string(MCL_SOURCE_DIR) + "/tests/examples/v1_1/hatchback/hatchback.mcl", parts);
  const engine::AttributeSlot* rim12 = slotNamed(*v12.compiled, "rim_style");
  const engine::AttributeSlot* rim11 = slotNamed(*v11.compiled, "rim_style");
  REQUIRE(rim12);
  REQUIRE(rim11);
  CHECK(rim12->type == ast::AttrType::Enum);
  CHECK(rim12->enumValues == std::vector<std::string>{"steel", "spoke5", "sport"});
  CHECK(rim11->type == ast::AttrType::Int);
  CHECK(rim12->defaultValue == rim11->defaultValue);
  std::set<double> drawn;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    engine::GenerationRequest request;
    request.randomize = true;
    request.seed = seed;
    const double index = resolved(*v12.compiled, request).at("rim_style");
    CHECK(index == resolved(*v11.compiled, request).at("rim_style"));
    drawn.insert(index);
  }
  CHECK(drawn == std::set<double>{0, 1, 2});  // seeds 1-20 reach every rim
}
