#include "glint/compiler/reflection.hpp"

#include <map>

#include <spirv_cross/spirv_cross.hpp>

namespace glint {
namespace {

using json = nlohmann::ordered_json;

std::string type_name(const spirv_cross::Compiler& c, const spirv_cross::SPIRType& t) {
  using BT = spirv_cross::SPIRType::BaseType;
  if (t.basetype == BT::Struct) return c.get_name(t.self).empty() ? "struct" : c.get_name(t.self);
  std::string scalar = t.basetype == BT::Float ? "float" : t.basetype == BT::Int ? "int" : t.basetype == BT::UInt ? "uint" : t.basetype == BT::Boolean ? "bool" : "other";
  std::string prefix = t.basetype == BT::Float ? "" : t.basetype == BT::Int ? "i" : t.basetype == BT::UInt ? "u" : "b";
  if (t.columns > 1) return "mat" + std::to_string(t.columns) + (t.vecsize != t.columns ? "x" + std::to_string(t.vecsize) : "");
  if (t.vecsize > 1) return prefix + "vec" + std::to_string(t.vecsize);
  return scalar;
}

json members_of(const spirv_cross::Compiler& c, const spirv_cross::SPIRType& st) {
  json out = json::array();
  for (uint32_t i = 0; i < st.member_types.size(); ++i) {
    const auto& mt = c.get_type(st.member_types[i]);
    json m;
    m["name"] = c.get_member_name(st.self, i);
    m["type"] = type_name(c, mt);
    m["offset"] = c.type_struct_member_offset(st, i);
    m["size"] = c.get_declared_struct_member_size(st, i);
    if (!mt.array.empty()) {
      m["array"] = mt.array[0];
      m["array_stride"] = c.type_struct_member_array_stride(st, i);
    }
    if (mt.columns > 1) m["matrix_stride"] = c.type_struct_member_matrix_stride(st, i);
    if (mt.basetype == spirv_cross::SPIRType::Struct) m["members"] = members_of(c, mt);
    if (c.has_member_decoration(st.self, i, spv::DecorationRelaxedPrecision)) m["relaxed_precision"] = true;
    out.push_back(std::move(m));
  }
  return out;
}

struct StageInfo {
  json inputs = json::array();
  json outputs = json::array();
  std::map<std::pair<uint32_t, uint32_t>, json> blocks;
  std::map<std::pair<uint32_t, uint32_t>, json> samplers;
  json spec = json::array();
};

StageInfo reflect_stage(const SpirvWords& words) {
  spirv_cross::Compiler c(words);
  StageInfo info;
  auto res = c.get_shader_resources();
  auto io = [&](const auto& list, json& out) {
    std::vector<std::pair<uint32_t, json>> sorted;
    for (const auto& r : list) {
      json j;
      j["name"] = r.name;
      uint32_t loc = c.get_decoration(r.id, spv::DecorationLocation);
      j["location"] = loc;
      j["type"] = type_name(c, c.get_type(r.type_id));
      sorted.emplace_back(loc, std::move(j));
    }
    std::sort(sorted.begin(), sorted.end(), [](auto& a, auto& b) { return a.first < b.first; });
    for (auto& [l, j] : sorted) out.push_back(std::move(j));
  };
  io(res.stage_inputs, info.inputs);
  io(res.stage_outputs, info.outputs);
  for (const auto& ub : res.uniform_buffers) {
    const auto& t = c.get_type(ub.base_type_id);
    uint32_t set = c.get_decoration(ub.id, spv::DecorationDescriptorSet);
    uint32_t binding = c.get_decoration(ub.id, spv::DecorationBinding);
    json j;
    j["block"] = c.get_name(ub.base_type_id);
    j["instance"] = c.get_name(ub.id);
    j["set"] = set;
    j["binding"] = binding;
    j["size"] = c.get_declared_struct_size(t);
    j["members"] = members_of(c, t);
    info.blocks[{set, binding}] = std::move(j);
  }
  for (const auto& s : res.sampled_images) {
    const auto& t = c.get_type(s.type_id);
    uint32_t set = c.get_decoration(s.id, spv::DecorationDescriptorSet);
    uint32_t binding = c.get_decoration(s.id, spv::DecorationBinding);
    json j;
    j["name"] = s.name;
    j["set"] = set;
    j["binding"] = binding;
    j["dim"] = t.image.dim == spv::DimCube ? "cube" : t.image.dim == spv::Dim2D ? "2d" : "other";
    info.samplers[{set, binding}] = std::move(j);
  }
  for (const auto& sc : c.get_specialization_constants()) {
    json j;
    j["name"] = c.get_name(sc.id);
    j["constant_id"] = sc.constant_id;
    info.spec.push_back(std::move(j));
  }
  return info;
}

}  // namespace

json reflect_variant(const SpirvWords& vertex, const SpirvWords& fragment) {
  StageInfo vs = reflect_stage(vertex);
  StageInfo fs = reflect_stage(fragment);
  json out;
  out["vertex_inputs"] = vs.inputs;
  out["varyings"] = vs.outputs;
  out["fragment_outputs"] = fs.outputs;
  // Resources keyed by (set, binding), with the stages that use them.
  auto merge = [](StageInfo& a, StageInfo& b, auto field) {
    std::map<std::pair<uint32_t, uint32_t>, json> all;
    for (auto& [k, j] : a.*field) {
      all[k] = j;
      all[k]["stages"] = json::array({"vert"});
    }
    for (auto& [k, j] : b.*field) {
      if (!all.count(k)) {
        all[k] = j;
        all[k]["stages"] = json::array();
      }
      all[k]["stages"].push_back("frag");
    }
    json arr = json::array();
    for (auto& [k, j] : all) arr.push_back(std::move(j));
    return arr;
  };
  out["uniform_blocks"] = merge(vs, fs, &StageInfo::blocks);
  out["samplers"] = merge(vs, fs, &StageInfo::samplers);
  json spec = vs.spec;
  for (auto& s : fs.spec) spec.push_back(s);
  out["spec_constants"] = spec;
  return out;
}

}  // namespace glint
