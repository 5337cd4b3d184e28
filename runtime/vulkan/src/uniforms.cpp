#include "glint/runtime/uniforms.hpp"

#include <cctype>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "glint/compiler/block_members.hpp"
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
  for (const auto& member : block["members"]) {
    const std::string full = member["name"];
    std::string n = full;
    if (n.rfind(prefix, 0) == 0) n = n.substr(prefix.size());
    if (name == "Transform") {
      if (n == "model") set(full, m4(frame.model));
      else if (n == "view_proj") set(full, m4(frame.view_proj));
      else if (n == "normal_matrix") set(full, m4(glm::transpose(glm::inverse(frame.model))));
      else error = fmt::format("unknown Transform member '{}'", n);
    } else if (name == "Lighting") {
      if (n == "eye") {
        set(full, v3(frame.eye));
      } else if (n == "lights") {
        const size_t count = member["array"];
        for (size_t i = 0; i < count && i < frame.lights.size(); ++i)
          for (const auto& field : member["members"]) {
            const std::string f = field["name"];
            const std::string at = fmt::format("{}[{}].{}", full, i, f);
            const auto& l = frame.lights[i];
            if (f == "position") set(at, v3(l.position));
            else if (f == "diffuse") set(at, v3(l.diffuse));
            else if (f == "specular") set(at, v3(l.specular));
            else error = fmt::format("unknown PointLight member '{}'", f);
          }
      } else {
        error = fmt::format("unknown Lighting member '{}'", n);
      }
    } else if (name == "Material" || name == "Probe") {
      // One table names the members (glint/compiler/block_members.hpp).
      const BlockMember* bm = find_member(name == "Material" ? Block::material : Block::probe, n);
      if (!bm) {
        error = fmt::format("unknown {} member '{}'", name, n);
        continue;
      }
      const reference::ProbeValues& p = frame.probe;
      switch (bm->id) {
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
        case MemberId::probe_center: set(full, v3(p.center)); break;
        case MemberId::probe_offset_distance: set(full, {p.offset_distance}); break;
        case MemberId::probe_radius: set(full, {p.radius}); break;
        case MemberId::probe_box_min: set(full, v3(p.box_min)); break;
        case MemberId::probe_box_max: set(full, v3(p.box_max)); break;
      }
    } else {
      error = fmt::format("unknown uniform block '{}'", name);
    }
  }
  return w.bytes();
}

}  // namespace glint::vk
