// The members of every uniform block a variant declares (Transform,
// Lighting, Material, Probe): one table that the emitter, the uniform
// writers (Vulkan, GL and the consumer library), the package manifest and
// the tests all read, so a member's name, type and the features that make it
// live are written down exactly once (docs/binding-model.md).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "glint/base/features.hpp"

namespace glint {

enum class Block { transform, lighting, material, probe };
const char* block_name(Block b);      // "Transform", "Lighting", "Material", "Probe"
const char* block_instance(Block b);  // "transform", "lighting", "material", "probe"
// The block of a reflection or manifest name ("Material"); false for none.
bool parse_block(std::string_view name, Block& out);

enum class MemberId {
  // Transform (set 0, binding 0), vertex stage
  transform_model, transform_view_proj, transform_normal_matrix,
  // Lighting (set 0, binding 1): the eye, then PointLight lights[N]
  lighting_eye, lighting_lights,
  // PointLight, the element type of Lighting.lights
  light_position, light_diffuse, light_specular,
  // Material (set 1, binding 0)
  ambient_color, ambient_intensity, diffuse_color, diffuse_intensity, specular_color, specular_intensity,
  specular_power, emissive_color, reflectance, gloss, environment_lod,
  // Probe (set 0, binding 2)
  probe_center, probe_offset_distance, probe_radius, probe_box_min, probe_box_max,
};

// Who supplies a member's value at draw time.
enum class MemberSource { material, application, probe };

// What a member is declared as: a plain type, an array of PointLight
// (Lighting.lights, one element per light), or a field of PointLight.
enum class MemberShape { plain, light_array, light_field };

struct BlockMember {
  Block block;
  MemberId id;
  const char* name;       // GLSL member name, also the manifest's uniform name
  const char* glsl_type;  // "float", "vec3", "vec4" (xyz used), "mat4" or "PointLight"
  MemberShape shape;
  bool colour_math;       // mediump (RelaxedPrecision) in relaxed variants
  int term;               // the Term whose colour or intensity it is, -1 for none
  MemberSource source;
  bool (*live)(const Features&);  // present in a variant with these features
  const char* comment;    // emitted after the declaration (may be empty)
};

// Every member, in declaration order (blocks are std140 in this order); the
// PointLight fields follow Lighting's members.
std::span<const BlockMember> block_members();
// The live members of one block for a variant, in declaration order (the
// PointLight fields are not members of Lighting: light_fields gives them).
std::vector<const BlockMember*> live_members(Block b, const Features& f);
// The live fields of PointLight for a variant.
std::vector<const BlockMember*> live_light_fields(const Features& f);
const BlockMember& member(MemberId id);
// nullptr for a name the block does not have (PointLight fields are found
// under Block::lighting).
const BlockMember* find_member(Block b, std::string_view name);
// std140 components of a member's type: float 1, vec3 3, vec4 4, mat4 16.
int member_components(const BlockMember& m);

// The values of the Probe block (docs/binding-model.md): C and the proxy of
// the probe a corrected draw reads. One struct from the scene's probe to the
// manifest, the consumer library, the renderers and the CPU reference.
struct ProbeBlock {
  glm::dvec3 center{0.0};                  // C, the capture point
  glm::dvec3 box_min{0.0}, box_max{0.0};   // box and depth proxies
  double radius = 0.0;                     // sphere proxy around C
  double offset_distance = 0.0;            // d of offset(d)
  // A Probe member's value as std140 components (vec4 with w = 0).
  std::vector<double> value(MemberId id) const;
  // Sets a Probe member from up to its components; false for a member of
  // another block.
  bool set(MemberId id, const std::vector<double>& values);
};

}  // namespace glint
