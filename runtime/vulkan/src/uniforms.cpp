#include "glint/runtime/uniforms.hpp"

#include <cctype>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "glint/base/block_members.hpp"
#include "glint/package/package.hpp"

namespace glint::vk {
namespace {

using json = nlohmann::json;

std::vector<double> v3(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
std::vector<double> m4(const glm::mat4& m) {
  const float* f = glm::value_ptr(m);  // column-major, as std140 stores it
  return std::vector<double>(f, f + 16);
}

}  // namespace

// The values come from the frame and the material; the packing (offsets,
// strides, padding) is glint::package::BlockWriter's, the one std140 writer.
std::vector<unsigned char> fill_block(const json& block, const FrameValues& frame,
                                      const reference::MaterialValues& m, std::string& error) {
  package::BlockWriter w(block);
  const std::string name = block["block"];
  // HLSL cbuffers carry their members flattened as "<instance>_<member>".
  std::string prefix = name;
  for (auto& ch : prefix) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  prefix += "_";
  auto set = [&](const std::string& member, const std::vector<double>& values) {
    std::string why;
    if (!w.set(member, values, why)) error = why;
  };
  Block b;
  if (!parse_block(name, b)) {
    error = fmt::format("unknown uniform block '{}'", name);
    return w.bytes();
  }
  // One table names the members (glint/base/block_members.hpp).
  for (const auto& member : block["members"]) {
    const std::string full = member["name"];
    std::string n = full;
    if (n.rfind(prefix, 0) == 0) n = n.substr(prefix.size());
    const BlockMember* bm = find_member(b, n);
    if (!bm || bm->shape == MemberShape::light_field) {
      error = fmt::format("unknown {} member '{}'", name, n);
      continue;
    }
    // The Probe block's values come from the probe, member by member.
    if (bm->block == Block::probe) {
      set(full, frame.probe.value(bm->id));
      continue;
    }
    switch (bm->id) {
      case MemberId::transform_model: set(full, m4(frame.model)); break;
      case MemberId::transform_view_proj: set(full, m4(frame.view_proj)); break;
      case MemberId::transform_normal_matrix: set(full, m4(glm::transpose(glm::inverse(frame.model)))); break;
      case MemberId::lighting_eye: set(full, v3(frame.eye)); break;
      case MemberId::lighting_lights: {
        const size_t count = member["array"];
        for (size_t i = 0; i < count && i < frame.lights.size(); ++i)
          for (const auto& field : member["members"]) {
            const std::string f = field["name"];
            const std::string at = fmt::format("{}[{}].{}", full, i, f);
            const BlockMember* fm = find_member(Block::lighting, f);
            const auto& l = frame.lights[i];
            if (!fm || fm->shape != MemberShape::light_field) error = fmt::format("unknown PointLight member '{}'", f);
            else if (fm->id == MemberId::light_position) set(at, v3(l.position));
            else if (fm->id == MemberId::light_diffuse) set(at, v3(l.diffuse));
            else set(at, v3(l.specular));
          }
        break;
      }
      case MemberId::light_position:
      case MemberId::light_diffuse:
      case MemberId::light_specular: break;  // fields of lights[i], set above
      case MemberId::ambient_color: set(full, v3(m.color[0])); break;
      case MemberId::diffuse_color: set(full, v3(m.color[1])); break;
      case MemberId::specular_color: set(full, v3(m.color[2])); break;
      case MemberId::emissive_color: set(full, v3(m.color[3])); break;
      case MemberId::ambient_intensity: set(full, {m.intensity[0]}); break;
      case MemberId::diffuse_intensity: set(full, {m.intensity[1]}); break;
      case MemberId::specular_intensity: set(full, {m.intensity[2]}); break;
      case MemberId::specular_power: set(full, {m.power}); break;
      case MemberId::reflectance: set(full, {m.reflectance}); break;
      case MemberId::gloss: set(full, {m.gloss}); break;
      case MemberId::environment_lod: set(full, frame.environment_lod.components()); break;
      default: break;  // the Probe block's, above
    }
  }
  return w.bytes();
}

}  // namespace glint::vk
