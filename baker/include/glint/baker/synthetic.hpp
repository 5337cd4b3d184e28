// Built-in lat-long maps for judging bakes where real maps are kind: a small,
// very bright sun (docs/baking.md, "Synthetic maps"). Each is named
// "synthetic:NAME" and accepted wherever a map path is (load_latlong,
// load_environment, so `glint bake`, its --report and bench_layout):
//   sun-centre  the sun at the centre of the -Z face: (0, 0, -1)
//   sun-edge    on the edge of the +X and +Y faces: (1, 1, 0)/√2
//   sun-corner  on the corner of +X, +Y, +Z: (1, 1, 1)/√3
// The sun is a disc of kSunDiameterDegrees and radiance kSunRadiance, drawn
// with its exact area coverage per texel (so its energy is radiance × the
// disc's solid angle), on a dim sky that rises smoothly from 0.5 at the
// nadir to 1 at the zenith. kSyntheticWidth × kSyntheticWidth/2 texels: the
// disc spans about 3 texels across.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/baker/source.hpp"

namespace glint::bake {

inline constexpr const char* kSyntheticPrefix = "synthetic:";
inline constexpr double kSunRadiance = 1e5;
inline constexpr double kSunDiameterDegrees = 0.5;
inline constexpr int kSyntheticWidth = 2048;

// The full names ("synthetic:sun-centre", ...), in the order above.
std::vector<std::string> synthetic_names();
// Whether `path` asks for a synthetic map (starts with kSyntheticPrefix).
bool is_synthetic(const std::string& path);
// The sun's unit direction of a full name; nullopt for an unknown one.
std::optional<glm::dvec3> synthetic_sun_direction(const std::string& name);
// The sky's radiance in a direction (the map is the sky plus the sun).
glm::dvec3 synthetic_sky(const glm::dvec3& direction);
// The map of a full name; false with `error` naming the known ones.
bool synthetic_latlong(const std::string& name, LatLong& out, std::string& error);

}  // namespace glint::bake
