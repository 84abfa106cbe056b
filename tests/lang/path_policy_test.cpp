// Path confinement (MCL019) and the input limits of one program (MCL020): which files a rule file
// makes the front end read, and that a refused file is never read.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>

#include "fixture_support.h"
#include "mcl/lang/analysis.h"
#include "mcl/lang/path_policy.h"

namespace fs = std::filesystem;

namespace {

// Files by path, remembering every path it was asked for.
class RecordingLoader final : public mcl::SourceLoader {
 public:
  std::map<std::string, std::string> files;
  std::set<std::string> asked;
  std::optional<std::string> read(const std::string& path) override {
    asked.insert(path);
    auto it = files.find(path);
    if (it == files.end()) return std::nullopt;
    return it->second;
  }
};

// Records the parts it is asked to describe; every part exists.
class RecordingModels final : public mcl::ModelProvider {
 public:
  std::set<std::string> asked;
  std::shared_ptr<const mcl::ModelInfo> describe(const std::string& path) override {
    asked.insert(path);
    auto info = std::make_shared<mcl::ModelInfo>();
    info->path = path;
    return info;
  }
};

std::vector<std::string> codes(const mcl::Program& program) {
  std::vector<std::string> out;
  for (const auto& d : program.diagnostics) out.push_back(d.code);
  return out;
}

const mcl::Diagnostic* find(const mcl::Program& program, const std::string& code) {
  for (const auto& d : program.diagnostics)
    if (d.code == code) return &d;
  return nullptr;
}

// A fresh folder outside any checkout, removed at the end of the test.
struct TempFolder {
  fs::path path;
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "mcl-paths-XXXXXX").string();
    REQUIRE(::mkdtemp(pattern.data()));
    path = pattern;
  }
  ~TempFolder() { fs::remove_all(path); }
  void write(const std::string& relative, const std::string& text) const {
    fs::create_directories((path / relative).parent_path());
    std::ofstream(path / relative) << text;
  }
};

}  // namespace

TEST_CASE("paths: inside the entry file's folder is allowed, outside it is refused and not read", "[paths]") {
  RecordingLoader loader;
  RecordingModels models;
  loader.files["/proj/cars/main.mcl"] =
      "include \"../cars/lib/ok.mcl\";\n"
      "include \"../../secret.mcl\";\n"
      "include \"/etc/mcl.mcl\";\n"
      "model Body \"parts/body\";\nmodel Leak \"../../../etc/passwd\";\n"
      "start Car;\nCar -> render(Body), render(Leak);\n";
  loader.files["/proj/cars/lib/ok.mcl"] = "Helper -> render(Body);\n";
  loader.files["/secret.mcl"] = "Secret -> render(Body);\n";
  loader.files["/etc/mcl.mcl"] = "Etc -> render(Body);\n";
  mcl::AnalysisOptions options;
  options.models = &models;
  auto program = mcl::analyze("/proj/cars/main.mcl", loader, options);

  CHECK(codes(*program) == std::vector<std::string>{"MCL019", "MCL019", "MCL019", "MCL101"});
  CHECK(loader.asked == std::set<std::string>{"/proj/cars/main.mcl", "/proj/cars/lib/ok.mcl"});
  CHECK(models.asked == std::set<std::string>{"/proj/cars/parts/body.dae"});
  const auto leak = program->lookup(mcl::SymbolKind::Model, "Leak");
  REQUIRE(leak != mcl::kNoSymbol);
  CHECK(program->symbol(leak)->resolvedPath.empty());  // the generator has nothing to load
  const mcl::Diagnostic* first = find(*program, "MCL019");
  REQUIRE(first);
  CHECK_THAT(first->message, Catch::Contains("'../../secret.mcl'") && Catch::Contains("'/secret.mcl'"));
}

TEST_CASE("paths: allowed roots let relative and absolute paths reach a folder; confine=false reaches all",
          "[paths]") {
  RecordingLoader loader;
  loader.files["/proj/cars/main.mcl"] =
      "include \"../../shared/a.mcl\";\ninclude \"/shared/b.mcl\";\nstart A;\n";
  loader.files["/shared/a.mcl"] = "A -> B;\n";
  loader.files["/shared/b.mcl"] = "B -> A;\n";
  mcl::AnalysisOptions options;
  options.paths.allowedRoots = {"/shared"};
  auto allowed = mcl::analyze("/proj/cars/main.mcl", loader, options);
  CHECK(find(*allowed, "MCL019") == nullptr);
  CHECK(allowed->files.size() == 3);

  mcl::AnalysisOptions open;
  open.paths.confine = false;
  CHECK(find(*mcl::analyze("/proj/cars/main.mcl", loader, open), "MCL019") == nullptr);

  // A root that only shares a prefix with the path is not its folder.
  mcl::AnalysisOptions prefix;
  prefix.paths.allowedRoots = {"/sha"};
  CHECK(codes(*mcl::analyze("/proj/cars/main.mcl", loader, prefix)) ==
        std::vector<std::string>{"MCL019", "MCL019", "MCL009"});
}

TEST_CASE("paths: the workspace root is the nearest folder with .git, else the outermost with .mcl-check.json",
          "[paths]") {
  TempFolder temp;
  temp.write("repo/a/b/main.mcl", "");
  temp.write("repo/a/.mcl-check.json", "{}");
  const std::string repo = mcl::normalizePath(fs::weakly_canonical(temp.path / "repo").string());
  CHECK(mcl::workspaceRootOf(repo + "/a/b/main.mcl") == repo + "/a");
  temp.write("repo/.mcl-check.json", "{}");
  CHECK(mcl::workspaceRootOf(repo + "/a/b/main.mcl") == repo);
  fs::create_directories(temp.path / "repo/a/.git");
  CHECK(mcl::workspaceRootOf(repo + "/a/b/main.mcl") == repo + "/a");
  CHECK(mcl::workspaceRootOf(repo + "/elsewhere/x.mcl") == repo);
}

TEST_CASE("paths: a symbolic link inside the workspace that leads out of it is refused", "[paths]") {
  TempFolder temp;
  temp.write("outside/secret.mcl", "Secret -> Secret;\n");
  temp.write("project/main.mcl", "include \"link/secret.mcl\";\ninclude \"real/ok.mcl\";\nstart Ok;\n");
  temp.write("project/real/ok.mcl", "Ok -> Ok2;\nOk2 -> Ok;\n");
  fs::create_directory_symlink(temp.path / "outside", temp.path / "project/link");
  mcl::FileSystemLoader loader;
  auto program = mcl::analyze((temp.path / "project/main.mcl").string(), loader);
  const mcl::Diagnostic* refused = find(*program, "MCL019");
  REQUIRE(refused);
  CHECK_THAT(refused->message, Catch::Contains("symbolic link"));
  CHECK(program->files.size() == 2);  // main.mcl and real/ok.mcl, not the linked file
}

TEST_CASE("paths: links are seen per file and per folder when one folder holds many files", "[paths]") {
  // The folder of several paths is resolved once; a file that is a link itself is still caught.
  TempFolder temp;
  temp.write("outside/secret.mcl", "Secret -> Secret;\n");
  temp.write("outside/other.mcl", "Other -> Other;\n");
  temp.write("project/main.mcl",
             "include \"parts/a.mcl\";\ninclude \"parts/leak.mcl\";\ninclude \"parts/b.mcl\";\n"
             "include \"link/secret.mcl\";\ninclude \"link/other.mcl\";\nstart A;\n");
  temp.write("project/parts/a.mcl", "A -> B;\n");
  temp.write("project/parts/b.mcl", "B -> A;\n");
  fs::create_symlink(temp.path / "outside/secret.mcl", temp.path / "project/parts/leak.mcl");
  fs::create_directory_symlink(temp.path / "outside", temp.path / "project/link");
  mcl::FileSystemLoader loader;
  auto program = mcl::analyze((temp.path / "project/main.mcl").string(), loader);
  std::vector<std::string> refused;
  for (const auto& d : program->diagnostics)
    if (d.code == "MCL019") refused.push_back(d.message);
  REQUIRE(refused.size() == 3);
  const char* const links[] = {"'parts/leak.mcl'", "'link/secret.mcl'", "'link/other.mcl'"};
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK_THAT(refused[i], Catch::Contains(links[i]));
    CHECK_THAT(refused[i], Catch::Contains("symbolic link"));
  }
  CHECK(program->files.size() == 3);  // main.mcl, parts/a.mcl and parts/b.mcl
}

TEST_CASE("limits: a rule file over the size limit is reported and not analysed", "[limits]") {
  RecordingLoader loader;
  loader.files["/p/main.mcl"] = "include \"big.mcl\";\nstart Car;\nCar -> Car;\n";
  loader.files["/p/big.mcl"] = std::string(2000, ' ') + "Big -> Big;\n";
  mcl::AnalysisOptions options;
  options.maxFileBytes = 1000;
  auto program = mcl::analyze("/p/main.mcl", loader, options);
  const mcl::Diagnostic* limit = find(*program, "MCL020");
  REQUIRE(limit);
  CHECK(limit->where.file == 0);
  CHECK(limit->where.range.size() == std::string("\"big.mcl\"").size());
  CHECK_THAT(limit->message, Catch::Contains("1000 bytes"));
  CHECK(program->files.size() == 1);
  CHECK(program->lookup(mcl::SymbolKind::Rule, "Big") == mcl::kNoSymbol);

  // The root file itself: one finding, nothing else.
  options.maxFileBytes = 10;
  auto root = mcl::analyze("/p/main.mcl", loader, options);
  CHECK(codes(*root) == std::vector<std::string>{"MCL020"});
}

TEST_CASE("limits: the files of one program and their bytes are bounded", "[limits]") {
  RecordingLoader loader;
  std::string root;
  for (int i = 0; i < 40; ++i) {
    root += "include \"f" + std::to_string(i) + ".mcl\";\n";
    loader.files["/p/f" + std::to_string(i) + ".mcl"] = "R" + std::to_string(i) + " -> R" + std::to_string(i) + ";\n";
  }
  loader.files["/p/main.mcl"] = root;
  mcl::AnalysisOptions options;
  options.maxFiles = 10;
  auto program = mcl::analyze("/p/main.mcl", loader, options);
  CHECK(program->files.size() == 10);
  std::size_t overCount = 0;
  for (const auto& d : program->diagnostics)
    if (d.code == "MCL020" && d.message.find("10 files, the limit") != std::string::npos) ++overCount;
  CHECK(overCount == 31);

  mcl::AnalysisOptions bytes;
  bytes.maxProgramBytes = root.size() + 5 * 10;  // the root and five includes of 10 bytes
  auto bounded = mcl::analyze("/p/main.mcl", loader, bytes);
  CHECK(bounded->files.size() == 6);
  const mcl::Diagnostic* limit = find(*bounded, "MCL020");
  REQUIRE(limit);
  CHECK_THAT(limit->message, Catch::Contains(std::to_string(bytes.maxProgramBytes) + " bytes"));
}

TEST_CASE("limits: the file loader reads no more than the limit and one byte", "[limits]") {
  TempFolder temp;
  temp.write("big.mcl", std::string(5000, 'x'));
  mcl::FileSystemLoader loader(100);
  auto text = loader.read((temp.path / "big.mcl").string());
  REQUIRE(text);
  CHECK(text->size() == 101);
  mcl::FileSystemLoader unlimited;
  CHECK(unlimited.read((temp.path / "big.mcl").string())->size() == 5000);
}
