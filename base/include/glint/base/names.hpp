// Names that become parts of file names, and the one function that builds
// an output path from them (docs/scene.md, "Names"). A name the user gives
// (a view, a probe) must follow the portable file-name rule and is refused
// at its field otherwise; a name that comes from content (a glTF node or
// material, a placement/node path) is escaped into a file name by
// file_name_of, never refused. output_path joins checked components only,
// so nothing a scene says can make glint write outside its output folder.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace glint {

// The longest name a file name may be built from, in bytes.
inline constexpr size_t kMaxNameBytes = 64;

// Empty when `name` may become a file name: 1 to kMaxNameBytes bytes of
// A–Z, a–z, 0–9, '_', '-' and '.', not starting with '.' (so never "." or
// ".." or a hidden file). Otherwise what is wrong, for the message at the
// name's field.
std::string name_problem(std::string_view name);

// Any string as a file-name component: bytes outside the rule (and a
// leading '.', and '%' itself) written as %XX, so different names stay
// different and none takes a user-given name's place (those cannot hold
// '%'); a result past kMaxNameBytes keeps its head and ends in '%' and a
// hash of the whole name.
std::string file_name_of(std::string_view name);

// A component output_path accepts: a name that passes name_problem, or one
// file_name_of made, with a suffix of the same characters (at most 255 bytes).
bool is_file_component(std::string_view component);

// A relative output path from components that each pass is_file_component
// (the last may carry an extension, e.g. "level3.png"). Throws
// std::logic_error for any other: a path is only ever made from checked names.
std::string output_path(std::initializer_list<std::string_view> components);

// `relative` under `out`, lexically; throws std::logic_error if it would
// leave `out` (an absolute path, "..").
std::filesystem::path under(const std::filesystem::path& out, std::string_view relative);

}  // namespace glint
