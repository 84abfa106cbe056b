// analyze() through a ParseCache (as the language server runs it) must give exactly what a
// fresh analysis gives, edit after edit.
#include <catch2/catch.hpp>

#include <map>

#include "mcl/lang/analysis.h"
#include "mcl/lang/incremental.h"

namespace {

class Buffers final : public mcl::SourceLoader {
 public:
  std::map<std::string, std::string> files;
  std::optional<std::string> read(const std::string& path) override {
    auto it = files.find(path);
    if (it == files.end()) return std::nullopt;
    return it->second;
  }
};

std::vector<std::string> findings(const mcl::Program& program) {
  std::vector<std::string> out;
  for (const auto& d : program.diagnostics)
    out.push_back(d.code + "@" + std::to_string(d.where.file) + ":" + std::to_string(d.where.range.begin) + "-" +
                  std::to_string(d.where.range.end) + " " + d.message);
  return out;
}

}  // namespace

TEST_CASE("analysis through a parse cache equals a fresh analysis after every edit", "[analysis][incremental]") {
  Buffers buffers;
  buffers.files["/p/main.mcl"] =
      "include \"wheels.mcl\";\nattr float power (0, 1);\nmodel Body \"body\";\nstart Car;\n"
      "Car -> render(Body), power > 0.5 ? container(Wheels) : container(Wheel);\n";
  buffers.files["/p/wheels.mcl"] = "Wheels -> container(Wheel) * 4;\nWheel -> render(Body);\n";
  mcl::ParseCache cache;
  mcl::AnalysisOptions cached;
  cached.parseCache = &cache;

  const std::vector<std::pair<std::string, std::string>> edits = {
      {"/p/main.mcl", "Car -> render(Body), power > 0.5 ? container(Wheelz) : container(Wheel);\n"},
      {"/p/wheels.mcl", "Wheels -> container(Wheel) * 4;\nWheel -> render(Body), render(Cody);\n"},
      {"/p/main.mcl", "Car -> render(Body), power > 0.5 ? container(Wheels) : container(Wheel;\n"},
      {"/p/main.mcl", "Car -> render(Body), power > 0.5 ? container(Wheels) : container(Wheel);\n"},
  };
  auto baseline = mcl::analyze("/p/main.mcl", buffers);
  auto first = mcl::analyze("/p/main.mcl", buffers, cached);
  CHECK(findings(*first) == findings(*baseline));
  for (const auto& [path, lastLine] : edits) {
    std::string& text = buffers.files[path];
    std::size_t cut = path == "/p/main.mcl" ? text.find("Car ->") : text.find("Wheels ->");
    text = text.substr(0, cut) + lastLine;
    auto fresh = mcl::analyze("/p/main.mcl", buffers);
    auto incremental = mcl::analyze("/p/main.mcl", buffers, cached);
    INFO(text);
    CHECK(findings(*incremental) == findings(*fresh));
    REQUIRE(incremental->symbols.size() == fresh->symbols.size());
    for (std::size_t i = 0; i < fresh->symbols.size(); ++i) {
      CHECK(incremental->symbols[i].name == fresh->symbols[i].name);
      CHECK(incremental->symbols[i].uses.size() == fresh->symbols[i].uses.size());
    }
  }
}
