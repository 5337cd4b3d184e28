// Make-format dependency files (`glint compile --depfile`, `glint build
// --depfile`): the rule a build system (Ninja, Make) reads to know that an
// output must be rebuilt when any file it was made from changes, including
// the files a material imports and the textures it samples.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace glint {

// "TARGET: DEP DEP ...\n", one dependency per continued line, each path
// escaped for Make and Ninja (space and '#' by a backslash, '$' as '$$');
// duplicates are dropped, order kept.
std::string make_depfile(const std::filesystem::path& target, const std::vector<std::filesystem::path>& dependencies);

// One path escaped as make_depfile writes it.
std::string escape_depfile_path(const std::string& path);

}  // namespace glint
