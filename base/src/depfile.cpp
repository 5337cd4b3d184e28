#include "glint/base/depfile.hpp"

#include <set>

namespace glint {

std::string escape_depfile_path(const std::string& path) {
  std::string out;
  out.reserve(path.size());
  for (char c : path) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

std::string make_depfile(const std::filesystem::path& target, const std::vector<std::filesystem::path>& dependencies) {
  std::string out = escape_depfile_path(target.generic_string()) + ":";
  std::set<std::string> seen;
  for (const auto& d : dependencies) {
    const std::string p = d.generic_string();
    if (!seen.insert(p).second) continue;
    out += " \\\n  " + escape_depfile_path(p);
  }
  out += "\n";
  return out;
}

}  // namespace glint
