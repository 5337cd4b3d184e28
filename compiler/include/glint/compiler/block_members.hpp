// The members of the uniform blocks a material variant declares (Material,
// Probe): one table that the emitter, the uniform writer, the package
// manifest and the tests all read, so a member's name, type and the features
// that make it live are written down exactly once (docs/binding-model.md).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "glint/compiler/features.hpp"

namespace glint {

enum class Block { material, probe };
const char* block_name(Block b);      // "Material", "Probe"
const char* block_instance(Block b);  // "material", "probe"

enum class MemberId {
  // Material (set 1, binding 0)
  ambient_color, ambient_intensity, diffuse_color, diffuse_intensity, specular_color, specular_intensity,
  specular_power, emissive_color, reflectance, gloss, environment_lod,
  // Probe (set 0, binding 2)
  probe_center, probe_offset_distance, probe_radius, probe_box_min, probe_box_max,
};

// Who supplies a member's value at draw time.
enum class MemberSource { material, application, probe };

struct BlockMember {
  Block block;
  MemberId id;
  const char* name;       // GLSL member name, also the manifest's uniform name
  const char* glsl_type;  // "float", "vec3" or "vec4" (xyz used)
  bool colour_math;       // mediump (RelaxedPrecision) in relaxed variants
  int term;               // the Term whose colour or intensity it is, -1 for none
  MemberSource source;
  bool (*live)(const Features&);  // present in a variant with these features
  const char* comment;    // emitted after the declaration (may be empty)
};

// Every member, in declaration order (blocks are std140 in this order).
std::span<const BlockMember> block_members();
// The live members of one block for a variant, in declaration order.
std::vector<const BlockMember*> live_members(Block b, const Features& f);
const BlockMember& member(MemberId id);
// nullptr for a name the block does not have.
const BlockMember* find_member(Block b, std::string_view name);

}  // namespace glint
