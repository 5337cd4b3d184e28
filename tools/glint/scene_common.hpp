// Scene loading for the scene-driven subcommands (capture, probes): the
// scene file validated, its materials analysed, every error printed once.
#pragma once

#include <optional>
#include <string>

#include "glint/probes/scene_setup.hpp"

namespace glint::cli {

std::optional<probes::ResolvedScene> load_resolved_scene(const std::string& file);

}  // namespace glint::cli
