#include "glint/runtime/uniforms.hpp"

#include <cctype>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "glint/compiler/block_members.hpp"

namespace glint::vk {
namespace {

using json = nlohmann::json;

struct Writer {
  std::vector<unsigned char>& bytes;
  void floats(size_t offset, const float* v, size_t n) {
    if (offset + n * 4 > bytes.size()) return;
    std::memcpy(bytes.data() + offset, v, n * 4);
  }
  void scalar(size_t offset, double v) {
    float f = float(v);
    floats(offset, &f, 1);
  }
  void vec3(size_t offset, const glm::dvec3& v) {
    float f[3] = {float(v.x), float(v.y), float(v.z)};
    floats(offset, f, 3);
  }
  void mat4(size_t offset, const glm::mat4& m) { floats(offset, glm::value_ptr(m), 16); }
};

}  // namespace

std::vector<unsigned char> fill_block(const json& block, const FrameValues& frame,
                                      const reference::MaterialValues& m, std::string& error) {
  std::vector<unsigned char> bytes(block["size"].get<size_t>(), 0);
  Writer w{bytes};
  const std::string name = block["block"];
  // HLSL cbuffers carry their members flattened as "<instance>_<member>".
  std::string prefix = name;
  for (auto& ch : prefix) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  prefix += "_";
  for (const auto& member : block["members"]) {
    std::string n = member["name"];
    if (n.rfind(prefix, 0) == 0) n = n.substr(prefix.size());
    const size_t off = member["offset"];
    if (name == "Transform") {
      if (n == "model") w.mat4(off, frame.model);
      else if (n == "view_proj") w.mat4(off, frame.view_proj);
      else if (n == "normal_matrix") w.mat4(off, glm::transpose(glm::inverse(frame.model)));
      else error = fmt::format("unknown Transform member '{}'", n);
    } else if (name == "Lighting") {
      if (n == "eye") {
        w.vec3(off, frame.eye);
      } else if (n == "lights") {
        const size_t count = member["array"], stride = member["array_stride"];
        for (size_t i = 0; i < count && i < frame.lights.size(); ++i)
          for (const auto& field : member["members"]) {
            const std::string f = field["name"];
            const size_t at = off + i * stride + field["offset"].get<size_t>();
            const auto& l = frame.lights[i];
            if (f == "position") w.vec3(at, l.position);
            else if (f == "diffuse") w.vec3(at, l.diffuse);
            else if (f == "specular") w.vec3(at, l.specular);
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
        case MemberId::ambient_color: w.vec3(off, m.color[0]); break;
        case MemberId::diffuse_color: w.vec3(off, m.color[1]); break;
        case MemberId::specular_color: w.vec3(off, m.color[2]); break;
        case MemberId::emissive_color: w.vec3(off, m.color[3]); break;
        case MemberId::ambient_intensity: w.scalar(off, m.intensity[0]); break;
        case MemberId::diffuse_intensity: w.scalar(off, m.intensity[1]); break;
        case MemberId::specular_intensity: w.scalar(off, m.intensity[2]); break;
        case MemberId::specular_power: w.scalar(off, m.power); break;
        case MemberId::reflectance: w.scalar(off, m.reflectance); break;
        case MemberId::gloss: w.scalar(off, m.gloss); break;
        case MemberId::environment_levels: w.scalar(off, frame.environment_levels); break;
        case MemberId::probe_center: w.vec3(off, p.center); break;
        case MemberId::probe_offset_distance: w.scalar(off, p.offset_distance); break;
        case MemberId::probe_radius: w.scalar(off, p.radius); break;
        case MemberId::probe_box_min: w.vec3(off, p.box_min); break;
        case MemberId::probe_box_max: w.vec3(off, p.box_max); break;
      }
    } else {
      error = fmt::format("unknown uniform block '{}'", name);
    }
  }
  return bytes;
}

}  // namespace glint::vk
