#include "glint/base/block_members.hpp"

#include <array>

namespace glint {
namespace {

bool always(const Features&) { return true; }
bool has_ambient(const Features& f) { return f.has(Term::ambient); }
bool has_diffuse(const Features& f) { return f.has(Term::diffuse); }
bool has_specular(const Features& f) { return f.has(Term::specular); }
bool has_emissive(const Features& f) { return f.has(Term::emissive); }
bool lit(const Features& f) { return f.lit(); }
bool needs_eye(const Features& f) { return f.needs_eye(); }
bool needs_normal(const Features& f) { return f.needs_normal(); }
bool reflects(const Features& f) { return f.reflection != ReflectionMode::off; }
bool blurred(const Features& f) { return f.reflection == ReflectionMode::blurred; }
// Every correction subtracts C; the distance blur needs it too (it implies a
// correction).
bool corrected(const Features& f) { return f.correction != CorrectionKind::none || f.distance_blur; }
bool offset(const Features& f) { return f.correction == CorrectionKind::offset; }
bool sphere(const Features& f) { return f.correction == CorrectionKind::sphere; }
bool boxed(const Features& f) { return f.correction == CorrectionKind::box || f.correction == CorrectionKind::depth; }

using B = Block;
using M = MemberId;
using S = MemberSource;
using P = MemberShape;
constexpr int kA = int(Term::ambient), kD = int(Term::diffuse), kS = int(Term::specular), kE = int(Term::emissive);

const std::array<BlockMember, 24> kMembers = {{
    {B::transform, M::transform_model, "model", "mat4", P::plain, false, -1, S::application, always, ""},
    {B::transform, M::transform_view_proj, "view_proj", "mat4", P::plain, false, -1, S::application, always, ""},
    {B::transform, M::transform_normal_matrix, "normal_matrix", "mat4", P::plain, false, -1, S::application,
     needs_normal, "inverse transpose of model"},
    {B::lighting, M::lighting_eye, "eye", "vec4", P::plain, false, -1, S::application, needs_eye,
     "xyz: world eye position E"},
    {B::lighting, M::lighting_lights, "lights", "PointLight", P::light_array, false, -1, S::application, lit, ""},
    {B::lighting, M::light_position, "position", "vec4", P::light_field, false, -1, S::application, lit,
     "xyz: world position"},
    {B::lighting, M::light_diffuse, "diffuse", "vec4", P::light_field, false, kD, S::application, has_diffuse,
     "rgb: diffuse intensity I_d"},
    {B::lighting, M::light_specular, "specular", "vec4", P::light_field, false, kS, S::application, has_specular,
     "rgb: specular intensity I_s"},
    {B::material, M::ambient_color, "ambient_color", "vec3", P::plain, true, kA, S::material, has_ambient, ""},
    {B::material, M::ambient_intensity, "ambient_intensity", "float", P::plain, true, kA, S::material, has_ambient, ""},
    {B::material, M::diffuse_color, "diffuse_color", "vec3", P::plain, true, kD, S::material, has_diffuse, ""},
    {B::material, M::diffuse_intensity, "diffuse_intensity", "float", P::plain, true, kD, S::material, has_diffuse, ""},
    {B::material, M::specular_color, "specular_color", "vec3", P::plain, true, kS, S::material, has_specular, ""},
    {B::material, M::specular_intensity, "specular_intensity", "float", P::plain, true, kS, S::material, has_specular,
     ""},
    {B::material, M::specular_power, "specular_power", "float", P::plain, false, kS, S::material, has_specular, ""},
    {B::material, M::emissive_color, "emissive_color", "vec3", P::plain, true, kE, S::material, has_emissive, ""},
    {B::material, M::reflectance, "reflectance", "float", P::plain, false, -1, S::material, reflects, ""},
    {B::material, M::gloss, "gloss", "float", P::plain, false, -1, S::material, blurred, ""},
    {B::material, M::environment_lod, "environment_lod", "vec4", P::plain, false, -1, S::application, blurred,
     "gloss -> level of the environment: (mirror slope, g1, slope, last level)"},
    {B::probe, M::probe_center, "center", "vec4", P::plain, false, -1, S::probe, corrected, "xyz: capture point C"},
    {B::probe, M::probe_offset_distance, "offset_distance", "float", P::plain, false, -1, S::probe, offset,
     "d of offset(d)"},
    {B::probe, M::probe_radius, "radius", "float", P::plain, false, -1, S::probe, sphere, "proxy sphere around C"},
    {B::probe, M::probe_box_min, "box_min", "vec4", P::plain, false, -1, S::probe, boxed, "xyz: proxy box minimum"},
    {B::probe, M::probe_box_max, "box_max", "vec4", P::plain, false, -1, S::probe, boxed, "xyz: proxy box maximum"},
}};

constexpr const char* kBlockNames[] = {"Transform", "Lighting", "Material", "Probe"};
constexpr const char* kBlockInstances[] = {"transform", "lighting", "material", "probe"};

std::vector<double> vec4_of(const glm::dvec3& v) { return {v.x, v.y, v.z, 0.0}; }
glm::dvec3 vec3_of(const std::vector<double>& v) {
  glm::dvec3 out(0.0);
  for (size_t i = 0; i < 3 && i < v.size(); ++i) out[int(i)] = v[i];
  return out;
}

}  // namespace

const char* block_name(Block b) { return kBlockNames[size_t(b)]; }
const char* block_instance(Block b) { return kBlockInstances[size_t(b)]; }

bool parse_block(std::string_view name, Block& out) {
  for (size_t i = 0; i < std::size(kBlockNames); ++i)
    if (name == kBlockNames[i]) {
      out = Block(i);
      return true;
    }
  return false;
}

std::span<const BlockMember> block_members() { return kMembers; }

std::vector<const BlockMember*> live_members(Block b, const Features& f) {
  std::vector<const BlockMember*> out;
  for (const auto& m : kMembers)
    if (m.block == b && m.shape != MemberShape::light_field && m.live(f)) out.push_back(&m);
  return out;
}

std::vector<const BlockMember*> live_light_fields(const Features& f) {
  std::vector<const BlockMember*> out;
  for (const auto& m : kMembers)
    if (m.shape == MemberShape::light_field && m.live(f)) out.push_back(&m);
  return out;
}

const BlockMember& member(MemberId id) {
  for (const auto& m : kMembers)
    if (m.id == id) return m;
  return kMembers[0];  // unreachable: every id has a row
}

const BlockMember* find_member(Block b, std::string_view name) {
  for (const auto& m : kMembers)
    if (m.block == b && name == m.name) return &m;
  return nullptr;
}

int member_components(const BlockMember& m) {
  const std::string_view t = m.glsl_type;
  return t == "mat4" ? 16 : t == "vec4" ? 4 : t == "vec3" ? 3 : t == "vec2" ? 2 : 1;
}

std::vector<double> ProbeBlock::value(MemberId id) const {
  switch (id) {
    case MemberId::probe_center: return vec4_of(center);
    case MemberId::probe_offset_distance: return {offset_distance};
    case MemberId::probe_radius: return {radius};
    case MemberId::probe_box_min: return vec4_of(box_min);
    case MemberId::probe_box_max: return vec4_of(box_max);
    default: return {};
  }
}

bool ProbeBlock::set(MemberId id, const std::vector<double>& v) {
  const double first = v.empty() ? 0.0 : v[0];
  switch (id) {
    case MemberId::probe_center: center = vec3_of(v); return true;
    case MemberId::probe_offset_distance: offset_distance = first; return true;
    case MemberId::probe_radius: radius = first; return true;
    case MemberId::probe_box_min: box_min = vec3_of(v); return true;
    case MemberId::probe_box_max: box_max = vec3_of(v); return true;
    default: return false;
  }
}

}  // namespace glint
