// The levels of detail's settings as users write them, and the screen coverage of a chain.
#include "mcl/engine/lod.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace mcl::engine {
namespace {

constexpr int kMaxLevels = 8;  // LOD 0 … LOD 7: past 2^-7 a vehicle is a few boxes

// A finite number filling the whole of `text` (C's syntax); false otherwise.
bool parseNumber(std::string_view text, double& value) {
  const std::string copy(text);
  if (copy.empty() || std::isspace(static_cast<unsigned char>(copy[0]))) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size() && errno == 0 && std::isfinite(value);
}

}  // namespace

std::size_t LodLevel::triangleCount() const {
  std::size_t triangles = 0;
  for (const SceneMesh& mesh : meshes) triangles += mesh.triangleCount();
  return triangles;
}

// A level with a k-th of the triangles looks alike at about 1/sqrt(k) of the size on screen
// (triangles per pixel stay constant), so LOD k hands over to LOD k+1 at 0.6 · sqrt(r(k+1)) of
// the screen height; 0.6 is where LOD 0 usually ends in engines' defaults (Unity's LOD group).
std::vector<float> screenCoverageFor(const std::vector<float>& ratios) {
  std::vector<float> coverage;
  for (float ratio : ratios) coverage.push_back(0.6f * std::sqrt(ratio));
  coverage.push_back(0.0f);
  return coverage;
}

bool parseLodLevels(std::string_view text, std::vector<float>& ratios, std::string& error) {
  ratios.clear();
  const auto expected = [&](const std::string& why) {
    error = "--lod expects a number of levels (2 to " + std::to_string(kMaxLevels) +
            ", counting LOD 0) or decreasing triangle ratios between 0 and 1 (e.g. 0.5,0.25); got '" +
            std::string(text) + "': " + why;
    ratios.clear();
    return false;
  };
  if (text.find_first_not_of("0123456789") == std::string_view::npos && !text.empty()) {
    if (text.size() > 2) return expected("too many levels");
    const int levels = std::atoi(std::string(text).c_str());
    if (levels < 2) return expected("a chain needs LOD 0 and at least one simplified level");
    if (levels > kMaxLevels) return expected("too many levels");
    for (int k = 1; k < levels; ++k) ratios.push_back(std::ldexp(1.0f, -k));
    return true;
  }
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string_view item = text.substr(begin, comma == std::string_view::npos ? text.npos : comma - begin);
    double ratio = 0;
    if (!parseNumber(item, ratio)) return expected("'" + std::string(item) + "' is not a number");
    if (!(ratio > 0 && ratio < 1)) return expected(std::string(item) + " is not between 0 and 1 (both excluded)");
    if (!ratios.empty() && !(ratio < ratios.back()))
      return expected("each ratio must be smaller than the one before it");
    ratios.push_back(static_cast<float>(ratio));
    if (ratios.size() >= static_cast<std::size_t>(kMaxLevels)) return expected("too many levels");
    if (comma == std::string_view::npos) return true;
    begin = comma + 1;
  }
}

bool parseLodError(std::string_view text, float& error, std::string& message) {
  double value = 0;
  if (!parseNumber(text, value) || !(value > 0 && value <= 1)) {
    message = "--lod-error expects a number in (0, 1], the deviation allowed relative to each part's size "
              "(e.g. 0.02 for 2%); got '" + std::string(text) + "'";
    return false;
  }
  error = static_cast<float>(value);
  return true;
}

bool parseLodForm(std::string_view text, LodForm& form, std::string& error) {
  if (text == "msft") form = LodForm::MsftLod;
  else if (text == "nodes") form = LodForm::SiblingNodes;
  else {
    error = "--lod-form expects 'msft' (the MSFT_lod extension) or 'nodes' (sibling NAME_LODn nodes); got '" +
            std::string(text) + "'";
    return false;
  }
  return true;
}

}  // namespace mcl::engine
