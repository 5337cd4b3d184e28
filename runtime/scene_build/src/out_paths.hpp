// Where the scene build puts each output under OUT, built from checked names
// only (glint/base/names.hpp): views and probes are named by the scene, and
// the scene loader has refused any name that could not be a file name.
#pragma once

#include <string>

#include "glint/base/names.hpp"

namespace glint::scene_build {

inline std::string view_file(const std::string& view, const char* extension) {
  return output_path({"views", view + extension});
}
// A probe's cubes lie in the package (which is self-contained): these paths
// are relative to OUT/package/.
inline std::string probe_file(const std::string& probe) { return output_path({"probes", probe + ".ktx2"}); }
inline std::string distance_file(const std::string& probe) {
  return output_path({"probes", probe + "-distance.ktx2"});
}
// The scene's environment map, baked (relative to OUT/package/), and its
// previews: fixed names, so no probe's name can take their place.
inline std::string environment_file() { return output_path({"environment", "map.ktx2"}); }
inline std::string environment_preview(int level) {
  return output_path({"report", "environment", "level" + std::to_string(level) + ".png"});
}
inline std::string in_package(const std::string& relative) { return "package/" + relative; }
inline std::string preview_file(const std::string& probe, int level) {
  return output_path({"report", "probes", probe, "level" + std::to_string(level) + ".png"});
}

}  // namespace glint::scene_build
