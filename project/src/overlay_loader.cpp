#include "mcl/project/overlay_loader.h"

namespace mcl::project {

std::optional<std::string> OverlayLoader::read(const std::string& path) {
  if (overlay_)
    if (const std::string* text = overlay_(path)) return *text;
  return disk_.read(path);
}

}  // namespace mcl::project
