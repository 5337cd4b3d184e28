#include "glint/compiler/sema.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "glint/base/gltf_values.hpp"
#include "glint/base/suggest.hpp"

namespace glint {

const char* blur_mode_name(BlurMode b) { return b == BlurMode::gloss ? "gloss" : "distance"; }

const Param* Material::find_param(std::string_view n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

double Material::value(const ScalarInput& s) const {
  const Param* p = s.param ? find_param(*s.param) : nullptr;
  return p ? p->default_value.x : s.constant;
}

glm::dvec3 Material::value(const ColorInput& c) const {
  const Param* p = c.param ? find_param(*c.param) : nullptr;
  return p ? p->default_value : c.constant;
}

const LightTerm& Material::term(Term t) const {
  static const LightTerm none;
  switch (t) {
    case Term::ambient: return ambient;
    case Term::diffuse: return diffuse;
    case Term::specular: return specular;
    case Term::emissive: return none;
  }
  return none;
}

const std::optional<std::string>& Material::term_texture(Term t) const {
  return t == Term::emissive ? emissive.texture : term(t).color.texture;
}

const Material* Library::find(std::string_view name) const {
  for (const auto& m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

std::vector<const Material*> Library::buildable() const {
  std::vector<const Material*> out;
  for (const auto& n : build_names)
    if (const Material* m = find(n)) out.push_back(m);
  return out;
}

namespace {

enum class PropKind { color, scalar, model, correction, blur };

struct PropSpec {
  const char* name;
  PropKind kind;
  PropertyRange range;
};

struct BlockSpec {
  const char* name;
  std::vector<PropSpec> props;
};

const std::vector<BlockSpec>& block_specs() {
  static const std::vector<BlockSpec> specs = {
      {"ambient", {{"color", PropKind::color, kColorRange}, {"intensity", PropKind::scalar, kIntensityRange}}},
      {"diffuse", {{"color", PropKind::color, kColorRange}, {"intensity", PropKind::scalar, kIntensityRange}}},
      {"specular",
       {{"color", PropKind::color, kColorRange},
        {"intensity", PropKind::scalar, kIntensityRange},
        {"power", PropKind::scalar, kPowerRange},
        {"model", PropKind::model, {}}}},
      {"emissive", {{"color", PropKind::color, kColorRange}}},
      {"reflect",
       {{"reflectance", PropKind::scalar, kUnitRange},
        {"gloss", PropKind::scalar, kUnitRange},
        {"correction", PropKind::correction, {}},
        {"blur", PropKind::blur, {}}}},
  };
  return specs;
}

std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string best = nearest(word, candidates);
  return best.empty() ? "" : fmt::format("; did you mean '{}'?", best);
}

std::string fmt_num(double v) { return fmt::format("{}", v); }

const char* expr_kind_name(const ast::Expr& e) {
  switch (e.kind) {
    case ast::ExprKind::number: return "a number";
    case ast::ExprKind::string: return "a string";
    case ast::ExprKind::hex_color: return "a colour";
    case ast::ExprKind::identifier: return "a name";
    case ast::ExprKind::call:
      if (e.text == "rgb") return "a colour";
      if (e.text == "texture") return "a texture";
      if (e.text == "vec3") return "a vector";
      return "a call";
    case ast::ExprKind::product: return "a product";
  }
  return "a value";
}

// One material declaration with where it came from.
struct Decl {
  const ast::Material* ast;
  size_t file;
};

class Analyzer {
 public:
  Analyzer(const SourceSet& src, DiagnosticSink& sink) : src_(src), sink_(sink) {}

  Library run() {
    collect();
    compute_visibility();
    Library lib;
    for (const auto& [name, decl] : decls_) {
      (void)name;
      std::optional<Material> m = resolve(decl);
      if (!m) continue;
      if (!m->is_abstract && src_.is_input[decl.file]) lib.build_names.push_back(m->name);
      lib.materials.push_back(std::move(*m));
    }
    std::sort(lib.build_names.begin(), lib.build_names.end());
    lib.root = src_.root;
    return lib;
  }

 private:
  void error(DiagCode code, const SourceLocation& loc, std::string msg) {
    // Inherited properties are resolved once per descendant: report each
    // problem once, at the place it was written.
    auto key = fmt::format("{}:{}:{}:{}", loc.file, loc.line, loc.column, msg);
    if (!reported_.insert(key).second) return;
    sink_.error(code, loc, std::move(msg));
  }

  void collect() {
    for (size_t f = 0; f < src_.files.size(); ++f) {
      for (const auto& m : src_.files[f].materials) {
        auto [it, inserted] = decls_.emplace(m.name, Decl{&m, f});
        if (!inserted) {
          const auto& first = it->second.ast->loc;
          error(DiagCode::duplicate_material, m.loc,
                fmt::format("duplicate material '{}'; first defined at {}:{}:{}", m.name, first.file,
                            first.line, first.column));
        }
      }
    }
  }

  // A file sees its own materials and those of everything it imports,
  // transitively. Asked per (file, base file): a base in the same file or a
  // direct import answers at once, so a chain of N files that each extend
  // the next costs O(N); a farther base walks the import graph once per
  // asking file and keeps the answer as one bit per file (the transitive
  // closure as std::set<size_t> per file cost 2.5 GB for 10,000 files).
  void compute_visibility() { reach_.resize(src_.files.size()); }

  bool sees(size_t from, size_t to) {
    if (from == to) return true;
    const auto& direct = src_.imports[from];
    if (std::find(direct.begin(), direct.end(), to) != direct.end()) return true;
    std::vector<bool>& r = reach_[from];
    if (r.empty()) {
      r.assign(src_.files.size(), false);
      std::vector<size_t> todo{from};
      while (!todo.empty()) {
        size_t g = todo.back();
        todo.pop_back();
        if (r[g]) continue;
        r[g] = true;
        for (size_t h : src_.imports[g]) todo.push_back(h);
      }
    }
    return r[to];
  }

  // The parameters and properties a material ends up with, merged along its
  // base chain (the leaf wins). Kept per declaration, so each material merges
  // its own declaration once onto its base's result: a chain of N materials
  // costs O(N), not the O(N^2) of walking every chain from its root.
  struct Merged {
    std::map<std::string, const ast::Param*> params;
    std::map<std::string, std::map<std::string, const ast::Property*>> blocks;
    std::map<std::string, SourceLocation> block_locs;
    size_t depth = 0;         // bases above this material
    bool failed = false;      // the chain is broken (cycle, unknown base, too deep): nothing merged
    bool bad = false;         // a merge error here or above: values checked, no material
  };

  // nullptr while the chain is being walked (a cycle when met again).
  const Merged* merged_of(const Decl& leaf) {
    std::vector<Decl> pending;
    const Merged* base_state = nullptr;
    Decl cur = leaf;
    for (;;) {
      if (auto m = merged_.find(cur.ast); m != merged_.end()) {
        if (m->second) { base_state = m->second.get(); break; }
        // Met again while walking: the chain loops.
        std::string path;
        for (const auto& d : pending) path += d.ast->name + " : ";
        path += cur.ast->name;
        error(DiagCode::cyclic_inheritance, leaf.ast->loc, fmt::format("cyclic inheritance: {}", path));
        return fail_all(pending);
      }
      merged_[cur.ast] = nullptr;
      pending.push_back(cur);
      if (!cur.ast->base) break;
      const std::string& base = *cur.ast->base;
      auto it = decls_.find(base);
      if (it == decls_.end() || !sees(cur.file, it->second.file)) {
        std::vector<std::string> names;
        for (const auto& [n, d] : decls_)
          if (n != cur.ast->name && sees(cur.file, d.file)) names.push_back(n);
        std::string hint = suggestion(base, names);
        if (it != decls_.end())
          hint = fmt::format("; it is defined in {}, which this file does not import",
                             src_.files[it->second.file].name);
        error(DiagCode::unknown_material, cur.ast->base_loc,
              fmt::format("unknown base material '{}'{}", base, hint));
        return fail_all(pending);
      }
      cur = it->second;
    }
    // Merge from the top of the walk down to the leaf.
    for (size_t i = pending.size(); i-- > 0;) {
      const Decl& d = pending[i];
      auto m = std::make_unique<Merged>();
      if (base_state) {
        if (base_state->failed) m->failed = true;
        else *m = *base_state;  // `bad` too: a base's merge error fails its descendants
        m->depth = base_state->depth + 1;
      }
      if (!m->failed && m->depth > kMaxInheritanceDepth) {
        error(DiagCode::inheritance_too_deep, d.ast->loc,
              fmt::format("material '{}' has more than {} levels of base materials above it "
                          "(the inheritance depth limit)",
                          d.ast->name, kMaxInheritanceDepth));
        m->failed = true;
      }
      if (!m->failed) merge_own(d, *m);
      auto& slot = merged_[d.ast];
      slot = std::move(m);
      base_state = slot.get();
    }
    return base_state;
  }

  const Merged* fail_all(const std::vector<Decl>& pending) {
    const Merged* last = nullptr;
    for (const auto& d : pending) {
      auto m = std::make_unique<Merged>();
      m->failed = true;
      last = m.get();
      merged_[d.ast] = std::move(m);
    }
    return last;
  }

  // One declaration's own params and blocks over what its bases gave.
  void merge_own(const Decl& d, Merged& into) {
    auto& params = into.params;
    auto& blocks = into.blocks;
    auto& block_locs = into.block_locs;
    const size_t errors_before = sink_.error_count();
    {
      std::set<std::string> own_params;
      for (const auto& p : d.ast->params) {
        if (!own_params.insert(p.name).second) {
          error(DiagCode::duplicate_param, p.loc,
                fmt::format("duplicate parameter '{}' in material '{}'", p.name, d.ast->name));
          continue;
        }
        params[p.name] = &p;
      }
      std::set<std::string> own_blocks;
      for (const auto& b : d.ast->blocks) {
        const BlockSpec* spec = find_block(b.name);
        if (!spec) {
          std::vector<std::string> names;
          for (const auto& s : block_specs()) names.push_back(s.name);
          error(DiagCode::unknown_block, b.loc,
                fmt::format("unknown block '{}': expected ambient, diffuse, specular, emissive or reflect{}",
                            b.name, suggestion(b.name, names)));
          continue;
        }
        if (!own_blocks.insert(b.name).second) {
          error(DiagCode::duplicate_property, b.loc,
                fmt::format("duplicate '{}' block in material '{}'", b.name, d.ast->name));
          continue;
        }
        block_locs[b.name] = b.loc;
        auto& props = blocks[b.name];
        std::set<std::string> own_props;
        for (const auto& p : b.properties) {
          if (b.name == "reflect" && p.name == "probe") {
            error(DiagCode::unknown_property, p.loc,
                  "a material names no probe: the scene assigns each reflective draw its probe (docs/scene.md, "
                  "\"Probe assignment\"); remove 'probe'");
            continue;
          }
          if (!find_prop(*spec, p.name)) {
            std::vector<std::string> names;
            for (const auto& s : spec->props) names.push_back(s.name);
            error(DiagCode::unknown_property, p.loc,
                  fmt::format("unknown property '{}' in '{}' block{}", p.name, b.name,
                              suggestion(p.name, names)));
            continue;
          }
          if (!own_props.insert(p.name).second) {
            error(DiagCode::duplicate_property, p.loc,
                  fmt::format("duplicate property '{}' in '{}' block", p.name, b.name));
            continue;
          }
          props[p.name] = &p;
        }
      }
    }
    if (sink_.error_count() != errors_before) into.bad = true;
  }

  std::optional<Material> resolve(const Decl& decl) {
    const Merged* merged = merged_of(decl);
    if (!merged || merged->failed) return std::nullopt;
    // A merge error (here or in a base) was reported already: check the
    // values still, for their own messages, but build no material.
    size_t errors_before = sink_.error_count();
    const auto& params = merged->params;
    const auto& blocks = merged->blocks;
    auto block_locs = merged->block_locs;

    Material m;
    m.name = decl.ast->name;
    m.loc = decl.ast->loc;
    m.file = src_.paths[decl.file].string();
    m.is_abstract = decl.ast->is_abstract;
    m.base = decl.ast->base;
    for (const auto& [name, p] : params)
      if (auto rp = resolve_param(*p)) m.params.push_back(*rp);
    current_ = &m;

    auto get = [&](const char* block, const char* prop) -> const ast::Property* {
      auto b = blocks.find(block);
      if (b == blocks.end()) return nullptr;
      auto p = b->second.find(prop);
      return p == b->second.end() ? nullptr : p->second;
    };
    auto light_term = [&](const char* block, LightTerm& t) {
      if (!blocks.count(block)) return;
      t.present = true;
      t.color = color_input(get(block, "color"), kColorRange, block_locs[block]);
      t.intensity = scalar_input(get(block, "intensity"), kIntensityRange, 1.0, block_locs[block]);
    };
    light_term("ambient", m.ambient);
    light_term("diffuse", m.diffuse);
    light_term("specular", m.specular);
    if (blocks.count("specular")) {
      m.power = scalar_input(get("specular", "power"), kPowerRange, kDefaultSpecularPower, block_locs["specular"]);
      if (const ast::Property* p = get("specular", "model")) m.model = model_of(*p);
    }
    if (blocks.count("emissive")) {
      m.emissive_present = true;
      m.emissive = color_input(get("emissive", "color"), kColorRange, block_locs["emissive"]);
    }
    if (blocks.count("reflect")) {
      auto& r = m.reflection;
      r.present = true;
      r.reflectance = scalar_input(get("reflect", "reflectance"), kUnitRange, 1.0, block_locs["reflect"]);
      r.gloss = scalar_input(get("reflect", "gloss"), kUnitRange, 1.0, block_locs["reflect"]);
      if (const ast::Property* p = get("reflect", "correction")) r.correction = correction_of(*p);
      if (const ast::Property* p = get("reflect", "blur")) {
        r.blur = blur_of(*p);
        r.blur_loc = p->value.loc;
        // The distance-aware level needs a hit point; none and offset have none.
        const CorrectionKind k = r.correction.kind;
        if (r.blur == BlurMode::distance && !has_hit_point(k) && !merged->bad &&
            sink_.error_count() == errors_before)
          error(DiagCode::bad_enum, p->value.loc,
                fmt::format("'blur: distance' needs a hit point: use correction sphere, box or depth (got {})",
                            correction_name(k)));
      }
    }
    current_ = nullptr;
    if (merged->bad || sink_.error_count() != errors_before) return std::nullopt;
    return m;
  }

  static const BlockSpec* find_block(std::string_view name) {
    for (const auto& s : block_specs())
      if (name == s.name) return &s;
    return nullptr;
  }
  static const PropSpec* find_prop(const BlockSpec& b, std::string_view name) {
    for (const auto& p : b.props)
      if (name == p.name) return &p;
    return nullptr;
  }

  std::optional<double> number(const ast::Expr& e, const char* what) {
    if (e.kind == ast::ExprKind::number) {
      if (!std::isfinite(e.number)) {
        error(DiagCode::out_of_range, e.loc, fmt::format("{} {} is not a finite number", what, e.text));
        return std::nullopt;
      }
      return e.number;
    }
    error(DiagCode::wrong_type, e.loc, fmt::format("{} must be a number, got {}", what, expr_kind_name(e)));
    return std::nullopt;
  }

  std::optional<glm::dvec3> triple(const ast::Expr& e, const char* ctor, const char* what) {
    if (e.kind == ast::ExprKind::hex_color && std::string_view(ctor) == "rgb") {
      last_triple_locs_ = {e.loc, e.loc, e.loc};
      return glm::dvec3(e.args[0].number, e.args[1].number, e.args[2].number);
    }
    if (e.kind != ast::ExprKind::call || e.text != ctor) {
      error(DiagCode::wrong_type, e.loc, fmt::format("{} must be {}(x, y, z), got {}", what, ctor, expr_kind_name(e)));
      return std::nullopt;
    }
    if (e.args.size() != 3) {
      error(DiagCode::wrong_type, e.loc,
            fmt::format("{}() takes 3 numbers, got {} argument{}", ctor, e.args.size(), e.args.size() == 1 ? "" : "s"));
      return std::nullopt;
    }
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) {
      auto n = number(e.args[size_t(i)], "each component");
      if (!n) return std::nullopt;
      v[i] = *n;
    }
    last_triple_locs_ = {e.args[0].loc, e.args[1].loc, e.args[2].loc};
    return v;
  }

  bool check_range(double v, PropertyRange r, const SourceLocation& loc, const std::string& what) {
    if (v >= r.min && v <= r.max) return true;
    error(DiagCode::out_of_range, loc,
          fmt::format("{} {} is out of range [{}, {}]", what, fmt_num(v), fmt_num(r.min), fmt_num(r.max)));
    return false;
  }

  std::optional<Param> resolve_param(const ast::Param& p) {
    Param out;
    out.name = p.name;
    out.loc = p.loc;
    if (p.type == "float") {
      out.type = ParamType::scalar;
    } else if (p.type == "color") {
      out.type = ParamType::color;
    } else {
      error(DiagCode::wrong_type, p.type_loc,
            fmt::format("unknown parameter type '{}': expected 'float' or 'color'", p.type));
      return std::nullopt;
    }
    const bool color = out.type == ParamType::color;
    if (color) {
      auto v = triple(p.default_value, "rgb", fmt::format("default of colour parameter '{}'", p.name).c_str());
      if (!v) return std::nullopt;
      out.default_value = *v;
    } else {
      auto v = number(p.default_value, "the default of a float parameter");
      if (!v) return std::nullopt;
      out.default_value = glm::dvec3(*v);
    }
    // Without a declared range a parameter takes the range of the property
    // it feeds; checked where it is used.
    out.min = -INFINITY;
    out.max = INFINITY;
    if (p.range_min && p.range_max) {
      auto lo = number(*p.range_min, "range bound");
      auto hi = number(*p.range_max, "range bound");
      if (!lo || !hi) return std::nullopt;
      if (*lo > *hi) {
        error(DiagCode::bad_range, p.range_min->loc,
              fmt::format("empty range [{}, {}] for parameter '{}'", fmt_num(*lo), fmt_num(*hi), p.name));
        return std::nullopt;
      }
      out.min = *lo;
      out.max = *hi;
      for (int i = 0; i < (color ? 3 : 1); ++i)
        if (out.default_value[i] < *lo || out.default_value[i] > *hi) {
          error(DiagCode::out_of_range, p.default_value.loc,
                fmt::format("default {} of parameter '{}' is outside its range [{}, {}]",
                            fmt_num(out.default_value[i]), p.name, fmt_num(*lo), fmt_num(*hi)));
          return std::nullopt;
        }
    }
    if (p.source) param_source(p, out);
    return out;
  }

  // A parameter reference; checks type and that its range fits the property.
  std::optional<std::string> param_ref(const ast::Expr& e, ParamType want, PropertyRange range,
                                       const std::string& what) {
    const Param* p = current_->find_param(e.text);
    if (!p) {
      std::vector<std::string> names;
      for (const auto& q : current_->params) names.push_back(q.name);
      error(DiagCode::unknown_name, e.loc,
            fmt::format("unknown parameter '{}'{}", e.text, suggestion(e.text, names)));
      return std::nullopt;
    }
    if (p->type != want) {
      error(DiagCode::wrong_type, e.loc,
            fmt::format("{} expects a {} but parameter '{}' is a {}", what,
                        want == ParamType::color ? "colour" : "number", p->name,
                        p->type == ParamType::color ? "colour" : "float"));
      return std::nullopt;
    }
    double lo = std::isfinite(p->min) ? p->min : range.min;
    double hi = std::isfinite(p->max) ? p->max : range.max;
    if (lo < range.min || hi > range.max) {
      error(DiagCode::out_of_range, e.loc,
            fmt::format("parameter '{}' has range [{}, {}], wider than {}'s [{}, {}]", p->name, fmt_num(lo),
                        fmt_num(hi), what, fmt_num(range.min), fmt_num(range.max)));
      return std::nullopt;
    }
    for (int i = 0; i < (want == ParamType::color ? 3 : 1); ++i)
      if (!check_range(p->default_value[i], range, p->loc, fmt::format("default of '{}'", p->name)))
        return std::nullopt;
    return p->name;
  }

  ScalarInput scalar_input(const ast::Property* prop, PropertyRange range, double fallback,
                           const SourceLocation& block_loc) {
    ScalarInput s;
    s.constant = fallback;
    s.loc = block_loc;
    if (!prop) return s;
    s.loc = prop->value.loc;
    const ast::Expr& e = prop->value;
    std::string what = fmt::format("'{}'", prop->name);
    if (e.kind == ast::ExprKind::identifier) {
      s.param = param_ref(e, ParamType::scalar, range, what);
      return s;
    }
    if (e.kind != ast::ExprKind::number) {
      error(DiagCode::wrong_type, e.loc, fmt::format("{} expects a number or float parameter, got {}", what, expr_kind_name(e)));
      return s;
    }
    if (auto v = number(e, what.c_str())) {
      if (check_range(*v, range, e.loc, what)) s.constant = *v;
    }
    return s;
  }

  // texture("NAME") names a scene texture; texture(gltf("SLOT")) the draw's
  // glTF material's texture in that slot (glint/base/gltf_values.hpp).
  std::optional<std::string> texture_name(const ast::Expr& tex) {
    const ast::Expr* arg = tex.args.size() == 1 ? &tex.args[0] : nullptr;
    if (arg && arg->kind == ast::ExprKind::call && arg->text == "gltf") {
      auto slot = gltf_argument(*arg);
      if (!slot) return std::nullopt;
      if (!find_gltf_texture(*slot)) {
        std::vector<std::string> names;
        for (const auto& t : kGltfTextures) names.push_back(t.name);
        error(DiagCode::unknown_name, arg->args[0].loc,
              fmt::format("a glTF material has no texture '{}' glint can sample (it can: {}){}", *slot,
                          fmt::join(names, ", "), suggestion(*slot, names)));
        return std::nullopt;
      }
      return gltf_texture_name(*slot);
    }
    if (!arg || arg->kind != ast::ExprKind::string || arg->text.empty()) {
      error(DiagCode::wrong_type, tex.loc,
            "texture() takes one non-empty string, the texture's name, or gltf(\"SLOT\")");
      return std::nullopt;
    }
    if (is_gltf_texture(arg->text)) {
      error(DiagCode::wrong_type, arg->loc,
            fmt::format("texture names starting with 'gltf:' are reserved; write texture(gltf(\"{}\"))",
                        gltf_texture_slot(arg->text)));
      return std::nullopt;
    }
    return arg->text;
  }

  // The string of gltf("NAME"); reported and nothing when malformed.
  std::optional<std::string> gltf_argument(const ast::Expr& e) {
    if (e.kind != ast::ExprKind::call || e.text != "gltf" || e.args.size() != 1 ||
        e.args[0].kind != ast::ExprKind::string) {
      error(DiagCode::wrong_type, e.loc, "expected gltf(\"NAME\"), a value of the draw's glTF material");
      return std::nullopt;
    }
    return e.args[0].text;
  }

  // `from gltf("NAME")`: a glTF value of the parameter's own type.
  void param_source(const ast::Param& p, Param& out) {
    auto name = gltf_argument(*p.source);
    if (!name) return;
    const GltfValue* v = find_gltf_value(*name);
    const GltfValueType want = out.type == ParamType::color ? GltfValueType::color : GltfValueType::scalar;
    std::vector<std::string> names;
    for (const auto& x : kGltfValues)
      if (x.type == want) names.push_back(x.name);
    if (!v) {
      error(DiagCode::unknown_name, p.source->args[0].loc,
            fmt::format("a glTF material gives no value '{}' (a {} parameter can take: {}){}", *name,
                        out.type == ParamType::color ? "color" : "float", fmt::join(names, ", "),
                        suggestion(*name, names)));
      return;
    }
    if (v->type != want) {
      error(DiagCode::wrong_type, p.source->args[0].loc,
            fmt::format("gltf(\"{}\") is a {}, but parameter '{}' is a {} (it can take: {})", *name,
                        v->type == GltfValueType::color ? "colour" : "number", p.name,
                        out.type == ParamType::color ? "color" : "float", fmt::join(names, ", ")));
      return;
    }
    out.gltf = v->name;
  }

  ColorInput color_input(const ast::Property* prop, PropertyRange range, const SourceLocation& block_loc) {
    ColorInput c;
    c.loc = block_loc;
    if (!prop) return c;
    c.loc = prop->value.loc;
    const ast::Expr* factor = &prop->value;
    const ast::Expr* tex = nullptr;
    if (prop->value.kind == ast::ExprKind::product) {
      const auto& a = prop->value.args[0];
      const auto& b = prop->value.args[1];
      bool a_tex = a.kind == ast::ExprKind::call && a.text == "texture";
      bool b_tex = b.kind == ast::ExprKind::call && b.text == "texture";
      if (a_tex == b_tex) {
        error(DiagCode::wrong_type, prop->value.loc,
              "a product must be texture(\"name\") times a colour factor");
        return c;
      }
      tex = a_tex ? &a : &b;
      factor = a_tex ? &b : &a;
    } else if (prop->value.kind == ast::ExprKind::call && prop->value.text == "texture") {
      tex = &prop->value;
      factor = nullptr;
    }
    if (tex) {
      c.texture = texture_name(*tex);
      if (!c.texture) return c;
    }
    if (!factor) return c;
    std::string what = fmt::format("'{}'", prop->name);
    if (factor->kind == ast::ExprKind::identifier) {
      c.param = param_ref(*factor, ParamType::color, range, what);
      return c;
    }
    if (factor->kind == ast::ExprKind::number) {
      error(DiagCode::wrong_type, factor->loc,
            fmt::format("{} expects a colour (rgb(r, g, b), #rrggbb, a colour parameter or a texture), got a number",
                        what));
      return c;
    }
    if (auto v = triple(*factor, "rgb", what.c_str())) {
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i)
        ok = check_range((*v)[i], range, last_triple_locs_[size_t(i)], what + " component");
      if (ok) c.constant = *v;
    }
    return c;
  }

  SpecularModel model_of(const ast::Property& p) {
    if (p.value.kind == ast::ExprKind::identifier) {
      if (p.value.text == "phong") return SpecularModel::phong;
      if (p.value.text == "blinn") return SpecularModel::blinn;
    }
    error(DiagCode::bad_enum, p.value.loc,
          fmt::format("'model' must be phong or blinn, got {}",
                      p.value.kind == ast::ExprKind::identifier ? "'" + p.value.text + "'" : expr_kind_name(p.value)));
    return SpecularModel::phong;
  }

  Correction correction_of(const ast::Property& p) {
    Correction c;
    c.loc = p.value.loc;
    const ast::Expr& e = p.value;
    if (e.kind == ast::ExprKind::identifier) {
      if (CorrectionKind kind; parse_correction(e.text, kind)) {
        c.kind = kind;
        if (kind == CorrectionKind::depth) c.depth_steps = kDefaultDepthSteps;
        return c;
      }
    }
    if (e.kind == ast::ExprKind::call && e.text == "depth") {
      if (e.args.size() != 1) {
        error(DiagCode::wrong_type, e.loc, "depth() takes one integer: the number of refinement steps");
        return c;
      }
      auto n = number(e.args[0], "the number of depth steps");
      if (!n) return c;
      if (*n != std::floor(*n) || *n < 0 || *n > kMaxDepthSteps) {
        error(DiagCode::out_of_range, e.args[0].loc,
              fmt::format("depth steps {} must be an integer in [0, {}]", fmt_num(*n), kMaxDepthSteps));
        return c;
      }
      c.kind = CorrectionKind::depth;
      c.depth_steps = int(*n);
      return c;
    }
    // The proxy used to be written here; it is scene data now.
    if (e.kind == ast::ExprKind::call && (e.text == "sphere" || e.text == "box" || e.text == "offset")) {
      error(DiagCode::bad_enum, e.loc,
            fmt::format("'correction: {}(...)' no longer takes a proxy: the proxy (and the capture point) now "
                        "belongs to the scene's probe (docs/scene.md); write 'correction: {};'",
                        e.text, e.text));
      return c;
    }
    error(DiagCode::bad_enum, e.loc,
          fmt::format("'correction' must be none, offset, sphere, box, depth or depth(steps), got {}",
                      e.kind == ast::ExprKind::identifier ? "'" + e.text + "'" : expr_kind_name(e)));
    return c;
  }

  BlurMode blur_of(const ast::Property& p) {
    if (p.value.kind == ast::ExprKind::identifier) {
      if (p.value.text == "gloss") return BlurMode::gloss;
      if (p.value.text == "distance") return BlurMode::distance;
    }
    error(DiagCode::bad_enum, p.value.loc,
          fmt::format("'blur' must be gloss or distance, got {}",
                      p.value.kind == ast::ExprKind::identifier ? "'" + p.value.text + "'" : expr_kind_name(p.value)));
    return BlurMode::gloss;
  }

  const SourceSet& src_;
  DiagnosticSink& sink_;
  std::map<std::string, Decl> decls_;
  std::vector<std::vector<bool>> reach_;  // per asking file, filled on first need
  std::map<const ast::Material*, std::unique_ptr<Merged>> merged_;
  std::set<std::string> reported_;
  const Material* current_ = nullptr;
  std::array<SourceLocation, 3> last_triple_locs_;  // component positions of the last triple()
};

}  // namespace

Library analyze(const SourceSet& sources, DiagnosticSink& sink) { return Analyzer(sources, sink).run(); }

Library analyze_source(std::string_view file, std::string_view text, DiagnosticSink& sink) {
  LoadOptions opts;
  std::string content(text);
  opts.read_file = [content](const std::filesystem::path&) { return std::optional<std::string>(content); };
  SourceSet set = load_sources({std::string(file)}, opts, sink);
  return analyze(set, sink);
}

bool AnalyzedSources::ok() const {
  for (const auto& d : diagnostics)
    if (d.severity == Severity::error) return false;
  return true;
}

std::vector<std::string> AnalyzedSources::formatted_errors() const {
  std::vector<std::string> out;
  for (const auto& d : diagnostics)
    if (d.severity == Severity::error) out.push_back(format_diagnostic(d, &sources.texts));
  return out;
}

int AnalyzedSources::file_index(const std::filesystem::path& canonical) const {
  for (size_t i = 0; i < sources.paths.size(); ++i)
    if (sources.paths[i] == canonical) return int(i);
  return -1;
}

std::vector<size_t> AnalyzedSources::closure(size_t index) const {
  std::vector<size_t> out{index};
  std::vector<bool> seen(sources.paths.size(), false);
  if (index < seen.size()) seen[index] = true;
  for (size_t k = 0; k < out.size(); ++k)
    if (out[k] < sources.imports.size())
      for (size_t i : sources.imports[out[k]])
        if (i < seen.size() && !seen[i]) seen[i] = true, out.push_back(i);
  return out;
}

std::map<std::filesystem::path, std::string_view> AnalyzedSources::texts_by_path() const {
  std::map<std::filesystem::path, std::string_view> out;
  for (size_t i = 0; i < sources.paths.size() && i < sources.files.size(); ++i)
    if (const std::string* text = sources.texts.find(sources.files[i].name)) out.emplace(sources.paths[i], *text);
  return out;
}

AnalyzedSources load_and_analyze(const std::vector<std::string>& files, const LoadOptions& options) {
  AnalyzedSources a;
  DiagnosticSink sink;
  a.sources = load_sources(files, options, sink);
  a.library = analyze(a.sources, sink);
  a.diagnostics = sink.all();
  return a;
}

}  // namespace glint
