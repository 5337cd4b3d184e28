#include "glint/compiler/block_members.hpp"

#include <array>

namespace glint {
namespace {

bool has_ambient(const Features& f) { return f.has(Term::ambient); }
bool has_diffuse(const Features& f) { return f.has(Term::diffuse); }
bool has_specular(const Features& f) { return f.has(Term::specular); }
bool has_emissive(const Features& f) { return f.has(Term::emissive); }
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
constexpr int kA = int(Term::ambient), kD = int(Term::diffuse), kS = int(Term::specular), kE = int(Term::emissive);

const std::array<BlockMember, 16> kMembers = {{
    {B::material, M::ambient_color, "ambient_color", "vec3", true, kA, S::material, has_ambient, ""},
    {B::material, M::ambient_intensity, "ambient_intensity", "float", true, kA, S::material, has_ambient, ""},
    {B::material, M::diffuse_color, "diffuse_color", "vec3", true, kD, S::material, has_diffuse, ""},
    {B::material, M::diffuse_intensity, "diffuse_intensity", "float", true, kD, S::material, has_diffuse, ""},
    {B::material, M::specular_color, "specular_color", "vec3", true, kS, S::material, has_specular, ""},
    {B::material, M::specular_intensity, "specular_intensity", "float", true, kS, S::material, has_specular, ""},
    {B::material, M::specular_power, "specular_power", "float", false, kS, S::material, has_specular, ""},
    {B::material, M::emissive_color, "emissive_color", "vec3", true, kE, S::material, has_emissive, ""},
    {B::material, M::reflectance, "reflectance", "float", false, -1, S::material, reflects, ""},
    {B::material, M::gloss, "gloss", "float", false, -1, S::material, blurred, ""},
    {B::material, M::environment_lod, "environment_lod", "vec4", false, -1, S::application, blurred,
     "gloss -> level of the environment: (mirror slope, g1, slope, last level)"},
    {B::probe, M::probe_center, "center", "vec4", false, -1, S::probe, corrected, "xyz: capture point C"},
    {B::probe, M::probe_offset_distance, "offset_distance", "float", false, -1, S::probe, offset, "d of offset(d)"},
    {B::probe, M::probe_radius, "radius", "float", false, -1, S::probe, sphere, "proxy sphere around C"},
    {B::probe, M::probe_box_min, "box_min", "vec4", false, -1, S::probe, boxed, "xyz: proxy box minimum"},
    {B::probe, M::probe_box_max, "box_max", "vec4", false, -1, S::probe, boxed, "xyz: proxy box maximum"},
}};

}  // namespace

const char* block_name(Block b) { return b == Block::material ? "Material" : "Probe"; }
const char* block_instance(Block b) { return b == Block::material ? "material" : "probe"; }

std::span<const BlockMember> block_members() { return kMembers; }

std::vector<const BlockMember*> live_members(Block b, const Features& f) {
  std::vector<const BlockMember*> out;
  for (const auto& m : kMembers)
    if (m.block == b && m.live(f)) out.push_back(&m);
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

}  // namespace glint
