// Helpers shared by the COLLADA tests: fixture paths, loading that fails the test with the
// loader's message, and geometry comparisons.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "mcl/engine/collada.h"

namespace collada_test {

std::string fixture(const std::string& name);  // tests/collada/fixtures/<name>
std::string corpus(const std::string& relative);  // the shared public corpus
bool corpusAvailable();

// Loads or fails the current test with the load error.
std::shared_ptr<mcl::engine::Part> load(const std::string& path);
// Loads a document given as text (for the bad-input table); returns the error.
mcl::engine::LoadError loadError(const std::string& text);

// A COLLADA document around `body` (geometry and scene libraries), Y-up metres unless told.
std::string document(const std::string& body, const std::string& asset = "<unit meter=\"1\"/><up_axis>Y_UP</up_axis>");

// Triangles as corner positions after `weights`.
std::vector<std::array<glm::vec3, 3>> triangles(const mcl::engine::Part& part, const std::vector<float>& weights);
double surfaceArea(const mcl::engine::Part& part, const std::vector<float>& weights = {});

}  // namespace collada_test
