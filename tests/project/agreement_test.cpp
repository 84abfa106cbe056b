// One verdict per program and configuration: mcl-check (exit status), mcl-gen (a file written or
// not), the language server (an error among the published diagnostics or not) and its preview
// (a vehicle or an error) and the C API (mcl.h) must all say "may be generated" or all say
// "refused".
#include <catch2/catch.hpp>

#include <unistd.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lsp_client.h"
#include "mcl/mcl.h"
#include "mcl/project/version.h"

namespace fs = std::filesystem;
using mcl::test::LspClient;
using Json = nlohmann::json;

namespace {

void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

int run(const std::string& command) {
  const int status = std::system((command + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

struct Program {
  const char* name;
  std::string text;
};

struct Configuration {
  const char* name;
  std::string json;  // empty: no .mcl-check.json
};

const std::string kRender = "start Car;\nCar -> render(Body);\n";

const std::vector<Program> kPrograms = {
    {"clean", "model Body \"parts/body\";\n" + kRender},
    {"unknown rule", "model Body \"parts/body\";\nstart Car;\nCar -> render(Body), container(1, 1, 1, Bottom, Whel);\n"},
    {"unknown rule, suppressed",
     "model Body \"parts/body\";\nstart Car;\nCar -> render(Body), container(1, 1, 1, Bottom, Whel);  // mcl-ignore MCL002\n"},
    {"warning", "attr float unused (0, 1, 0.5);\nmodel Body \"parts/body\";\n" + kRender},
    {"warning, suppressed", "attr float unused (0, 1, 0.5);  // mcl-ignore MCL103\nmodel Body \"parts/body\";\n" + kRender},
    {"warning in lib/", "include \"lib/extra.mcl\";\nmodel Body \"parts/body\";\n" + kRender},
    {"missing part", "model Body \"parts/nothere\";\n" + kRender},
    {"broken part", "model Body \"parts/broken\";\n" + kRender},
    {"part outside the workspace", "model Body \"../shared/body\";\n" + kRender},
    {"part outside, suppressed", "model Body \"../shared/body\";  // mcl-ignore MCL019\n" + kRender},
};

const std::vector<Configuration> kConfigurations = {
    {"none", ""},
    {"MCL103 error", R"({"severity": {"MCL103": "error"}})"},
    {"MCL103 error, lib/ ignored", R"({"severity": {"MCL103": "error"}, "ignore": ["lib/"]})"},
    {"prefix MCL0 off", R"({"severity": {"MCL0": "off"}})"},
    {"prefix MCL off", R"({"severity": {"MCL": "off"}})"},
    {"allowedRoots ../shared", R"({"allowedRoots": ["../shared"]})"},
    {"MCL002 off (refused)", R"({"severity": {"MCL002": "off"}})"},
    {"MCL010 warning (refused)", R"({"severity": {"MCL010": "warning"}})"},
    {"MCL019 off (refused)", R"({"severity": {"MCL019": "off"}})"},
};

// What every tool must say: true when the program may be generated.
bool expectedGenerated(const std::string& program, const std::string& configuration) {
  if (configuration.find("refused") != std::string::npos) return false;  // the configuration is
  if (program == "clean" || program == "warning, suppressed") return true;
  if (program == "warning") return configuration.rfind("MCL103 error", 0) != 0;
  if (program == "warning in lib/") return configuration != "MCL103 error";
  if (program.rfind("part outside", 0) == 0) return configuration == "allowedRoots ../shared";
  return false;  // an error of the analysis: no setting hides it
}

struct Verdicts {
  bool check = false, gen = false, editor = false, preview = false, capi = false;
};

// The C API's verdict: the program loads, may be generated and a vehicle comes out.
bool generatedThroughCApi(const fs::path& rules) {
  mcl_program* program = nullptr;
  if (mcl_program_load_file(rules.c_str(), nullptr, &program) != MCL_OK) return false;
  mcl_result* result = nullptr;
  const bool generated = mcl_program_may_generate(program) && mcl_program_generate(program, 1, 0, &result) == MCL_OK;
  mcl_result_free(result);
  mcl_program_free(program);
  return generated;
}

}  // namespace

TEST_CASE("mcl-check, mcl-gen, the language server, the preview and the C API agree on every program and configuration",
          "[project][agreement]") {
  const fs::path base = fs::temp_directory_path() / ("mcl-agreement-" + std::to_string(::getpid()));
  fs::remove_all(base);
  const fs::path part = fs::path(MCL_SOURCE_DIR) / "examples/parts/door_handle.glb";
  fs::create_directories(base / "shared");
  fs::copy_file(part, base / "shared/body.glb");

  LspClient client;
  client.initialize();
  int index = 0;
  std::string table;
  for (const Configuration& configuration : kConfigurations) {
    for (const Program& program : kPrograms) {
      // A fresh workspace per cell, so that no cache (configurations, parts) carries over.
      const fs::path workspace = base / ("ws" + std::to_string(++index));
      fs::create_directories(workspace / "parts");
      fs::copy_file(part, workspace / "parts/body.glb");
      writeFile(workspace / "parts/broken.glb", "this is not a glTF file\n");
      if (!configuration.json.empty()) writeFile(workspace / ".mcl-check.json", configuration.json);
      const fs::path rules = workspace / "car.mcl";
      writeFile(rules, program.text);
      writeFile(workspace / "lib/extra.mcl", "attr float spare (0, 1, 0.5);\n");
      const fs::path output = workspace / "car.glb";

      Verdicts v;
      v.check = run("'" MCL_CHECK_BINARY "' --no-cache " + quoted(rules)) == 0;
      const int genStatus = run("'" MCL_GEN_BINARY "' " + quoted(rules) + " -o " + quoted(output));
      v.gen = genStatus == 0 && fs::exists(output);
      CHECK((genStatus == 0) == fs::exists(output));  // a refusal writes nothing
      v.capi = generatedThroughCApi(rules);

      // The editor's verdict: no error in the rule file or in its include, if any, opened after it
      // (so that it is analysed as part of the program).
      const std::string uri = "file://" + rules.string();
      std::vector<std::string> documents{uri};
      if (program.text.find("lib/extra.mcl") != std::string::npos)
        documents.push_back("file://" + (workspace / "lib/extra.mcl").string());
      v.editor = true;
      for (const std::string& document : documents) {
        client.open(document, document == uri ? program.text : "attr float spare (0, 1, 0.5);\n");
        auto published = client.waitDiagnostics(document);
        REQUIRE(published);
        for (const auto& d : (*published)["params"]["diagnostics"])
          if (d.value("severity", 1) == 1) v.editor = false;
      }
      Json preview = client.result("mcl/preview", Json{{"textDocument", {{"uri", uri}}}, {"seed", 1}});
      v.preview = preview.contains("glb") && !preview.contains("error");
      for (const std::string& document : documents)
        client.notify("textDocument/didClose", Json{{"textDocument", {{"uri", document}}}});

      const bool expected = expectedGenerated(program.name, configuration.name);
      auto word = [](bool generated) { return generated ? "generated" : "refused"; };
      INFO("program: " << program.name << "; configuration: " << configuration.name);
      INFO("mcl-check " << word(v.check) << ", mcl-gen " << word(v.gen) << ", editor " << word(v.editor)
                        << ", preview " << word(v.preview) << ", C API " << word(v.capi) << "; expected "
                        << word(expected));
      CHECK(v.check == expected);
      CHECK(v.gen == expected);
      CHECK(v.editor == expected);
      CHECK(v.preview == expected);
      CHECK(v.capi == expected);
    }
  }
  client.call("shutdown", nullptr);
  client.notify("exit", nullptr);
  CHECK(client.waitExit() == 0);
  fs::remove_all(base);
}

TEST_CASE("a configuration that turns a locked code off names the way out", "[project][agreement]") {
  const fs::path base = fs::temp_directory_path() / ("mcl-locked-" + std::to_string(::getpid()));
  fs::remove_all(base);
  writeFile(base / "ws/.mcl-check.json", "{\n  \"severity\": {\n    \"MCL019\": \"off\"\n  }\n}\n");
  writeFile(base / "ws/car.mcl", "model Body \"../shared/body\";\n" + kRender);
  const std::string command = "'" MCL_CHECK_BINARY "' --no-cache " + quoted(base / "ws/car.mcl") + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string output;
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  INFO(output);
  CHECK(WEXITSTATUS(status) == 2);
  CHECK(output.find(".mcl-check.json:3:5: \"severity\": MCL019 cannot be turned off or lowered") != std::string::npos);
  CHECK(output.find("allowedRoots") != std::string::npos);
  CHECK(output.find("--allow-root") != std::string::npos);

  // --ignore MCL019 is refused as a usage error; a prefix never reaches it.
  CHECK(run("'" MCL_CHECK_BINARY "' --no-config --ignore MCL019 " + quoted(base / "ws/car.mcl")) == 2);
  CHECK(run("'" MCL_CHECK_BINARY "' --no-config --ignore MCL0 " + quoted(base / "ws/car.mcl")) == 1);
  fs::remove_all(base);
}

TEST_CASE("every tool prints the one version", "[project][version]") {
  for (const char* tool : {MCL_CHECK_BINARY, MCL_GEN_BINARY, MCL_LSP_BINARY}) {
    const std::string command = std::string("'") + tool + "' --version";
    FILE* pipe = ::popen(command.c_str(), "r");
    REQUIRE(pipe);
    std::string output;
    std::array<char, 256> buffer;
    while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) output.append(buffer.data(), n);
    ::pclose(pipe);
    INFO(tool);
    CHECK(output.find(std::string(" ") + mcl::project::kVersion) != std::string::npos);
  }
  LspClient client;
  Json initialized = client.initialize();
  CHECK(initialized["serverInfo"]["version"] == mcl::project::kVersion);
}
