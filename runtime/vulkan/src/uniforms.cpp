#include "glint/runtime/uniforms.hpp"

#include <cctype>
#include <cstring>

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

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
    } else if (name == "Material") {
      static const char* terms[] = {"ambient", "diffuse", "specular", "emissive"};
      bool known = false;
      for (int t = 0; t < 4; ++t) {
        if (n == fmt::format("{}_color", terms[t])) { w.vec3(off, m.color[size_t(t)]); known = true; }
        if (t < 3 && n == fmt::format("{}_intensity", terms[t])) { w.scalar(off, m.intensity[size_t(t)]); known = true; }
      }
      if (known) continue;
      if (n == "specular_power") w.scalar(off, m.power);
      else if (n == "reflectance") w.scalar(off, m.reflectance);
      else if (n == "gloss") w.scalar(off, m.gloss);
      else if (n == "environment_levels") w.scalar(off, frame.environment_levels);
      else if (n == "probe_center") w.vec3(off, m.probe_center);
      else if (n == "sphere_radius") w.scalar(off, m.sphere_radius);
      else if (n == "box_min") w.vec3(off, m.box_min);
      else if (n == "box_max") w.vec3(off, m.box_max);
      else error = fmt::format("unknown Material member '{}'", n);
    } else if (name == "Probe") {
      const reference::ProbeValues& p = frame.probe;
      if (n == "center") w.vec3(off, p.center);
      else if (n == "box_min") w.vec3(off, p.box_min);
      else if (n == "box_max") w.vec3(off, p.box_max);
      else if (n == "radius") w.scalar(off, p.radius);
      else if (n == "offset_distance") w.scalar(off, p.offset_distance);
      else error = fmt::format("unknown Probe member '{}'", n);
    } else {
      error = fmt::format("unknown uniform block '{}'", name);
    }
  }
  return bytes;
}

}  // namespace glint::vk
