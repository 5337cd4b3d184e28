#include "glint/base/features.hpp"

#include <cstdio>

#define XXH_INLINE_ALL
#include <xxhash.h>

namespace glint {

const char* term_name(Term t) {
  switch (t) {
    case Term::ambient: return "ambient";
    case Term::diffuse: return "diffuse";
    case Term::specular: return "specular";
    case Term::emissive: return "emissive";
  }
  return "?";
}
const char* specular_model_name(SpecularModel m) { return m == SpecularModel::phong ? "phong" : "blinn"; }
const char* correction_name(CorrectionKind c) {
  switch (c) {
    case CorrectionKind::none: return "none";
    case CorrectionKind::offset: return "offset";
    case CorrectionKind::sphere: return "sphere";
    case CorrectionKind::box: return "box";
    case CorrectionKind::depth: return "depth";
  }
  return "none";
}
bool has_hit_point(CorrectionKind c) {
  return c == CorrectionKind::sphere || c == CorrectionKind::box || c == CorrectionKind::depth;
}

const char* reflection_mode_name(ReflectionMode m) {
  return m == ReflectionMode::off ? "off" : m == ReflectionMode::mirror ? "mirror" : "blurred";
}
const char* precision_name(Precision p) { return p == Precision::full ? "full" : "relaxed"; }

namespace {
template <class E, size_t N>
bool parse_name(std::string_view text, const E (&values)[N], const char* (*name)(E), E& out) {
  for (E v : values)
    if (text == name(v)) return out = v, true;
  return false;
}
}  // namespace

bool parse_specular_model(std::string_view n, SpecularModel& out) {
  return parse_name(n, kAllSpecularModels, specular_model_name, out);
}
bool parse_correction(std::string_view n, CorrectionKind& out) { return parse_name(n, kAllCorrections, correction_name, out); }
bool parse_reflection_mode(std::string_view n, ReflectionMode& out) {
  return parse_name(n, kAllReflectionModes, reflection_mode_name, out);
}
bool parse_precision(std::string_view n, Precision& out) { return parse_name(n, kAllPrecisions, precision_name, out); }

bool Features::consistent(int max_lights) const {
  for (size_t i = 0; i < 4; ++i)
    if (textured[i] && !term[i]) return false;
  if (!has(Term::specular) && model != SpecularModel::phong) return false;
  if (reflection == ReflectionMode::off && correction != CorrectionKind::none) return false;
  if (correction != CorrectionKind::depth && depth_steps != 0) return false;
  if (depth_steps < 0 || depth_steps > kMaxDepthSteps) return false;
  // The distance-aware level needs a blur to correct and a hit point.
  if (distance_blur && (reflection != ReflectionMode::blurred || !has_hit_point(correction))) return false;
  if (lit() ? (lights < 1 || lights > max_lights) : lights != 0) return false;
  // A variant that outputs nothing is not a shader anyone draws.
  if (!term[0] && !term[1] && !term[2] && !term[3] && reflection == ReflectionMode::off) return false;
  return true;
}

namespace {
// "depth4" for depth; the plain kind name otherwise.
std::string correction_spelling(const Features& f) {
  std::string s = correction_name(f.correction);
  if (f.correction == CorrectionKind::depth) s += std::to_string(f.depth_steps);
  return s;
}
char digit(bool b) { return b ? '1' : '0'; }
}  // namespace

std::string Features::canonical() const {
  std::string s = {'a', digit(term[0]), 'd', digit(term[1]), 's', digit(term[2]), 'e', digit(term[3]), '|', 't',
                   digit(textured[0]), digit(textured[1]), digit(textured[2]), digit(textured[3])};
  s += std::string("|m=") + specular_model_name(model) + "|r=" + reflection_mode_name(reflection) +
       "|c=" + correction_spelling(*this) + "|l=" + std::to_string(lights) + "|p=" + precision_name(precision);
  // New axes append only when not at their default, so older keys stay.
  if (distance_blur) s += "|b=distance";
  return s;
}

Features Features::uncorrected() const {
  Features f = *this;
  if (f.reflection == ReflectionMode::off) return f;
  f.correction = CorrectionKind::none;
  f.depth_steps = 0;
  f.distance_blur = false;
  return f;
}

uint64_t Features::variant_key(std::string_view canonical) {
  const std::string s = "glint.variant.v1|" + std::string(canonical);
  return XXH3_64bits(s.data(), s.size());
}

std::string Features::name() const {
  std::string out;
  auto add = [&](const std::string& part) {
    if (!out.empty()) out += '.';
    out += part;
  };
  static const char* short_names[] = {"amb", "dif", "spec", "emi"};
  for (size_t i = 0; i < 4; ++i) {
    if (!term[i]) continue;
    std::string part = short_names[i];
    if (i == 2) part += std::string("-") + specular_model_name(model);
    if (textured[i]) part += "-tex";
    add(part);
  }
  if (reflection != ReflectionMode::off) {
    std::string part = reflection == ReflectionMode::mirror ? "refl-mirror" : "refl-blur";
    if (correction != CorrectionKind::none) part += "-" + correction_spelling(*this);
    if (distance_blur) part += "-dist";
    add(part);
  }
  if (lights > 0) add("l" + std::to_string(lights));
  add(precision == Precision::full ? "fp32" : "relaxed");
  return out;
}

std::string key_hex(uint64_t key) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(key));
  return buf;
}

std::string canonical_for_draw(std::string_view canonical, int lights, std::string_view precision,
                               bool uncorrected) {
  std::string out;
  size_t start = 0;
  const bool reflective = canonical.find("|r=off") == std::string_view::npos;
  while (start <= canonical.size()) {
    size_t bar = canonical.find('|', start);
    if (bar == std::string_view::npos) bar = canonical.size();
    std::string field(canonical.substr(start, bar - start));
    if (field.rfind("l=", 0) == 0) field = "l=" + std::to_string(lights);
    if (field.rfind("p=", 0) == 0) field = "p=" + std::string(precision);
    if (uncorrected && reflective && field.rfind("c=", 0) == 0) field = "c=none";
    if (uncorrected && field == "b=distance") {
      start = bar + 1;
      continue;
    }
    if (!out.empty()) out += '|';
    out += field;
    start = bar + 1;
  }
  return out;
}

uint64_t feature_space_size(int max_lights) {
  const uint64_t corrections = std::size(kAllCorrections) - 1 + uint64_t(kMaxDepthSteps) + 1;  // depth(0..16)
  return 16 * 16 * std::size(kAllSpecularModels) * std::size(kAllReflectionModes) * corrections * 2 *
         uint64_t(std::max(max_lights, 0) + 1) * std::size(kAllPrecisions);
}

uint64_t for_each_feature_point(int max_lights, const std::function<void(const Features&)>& fn) {
  uint64_t n = 0;
  Features f;
  for (unsigned terms = 0; terms < 16; ++terms)
    for (unsigned tex = 0; tex < 16; ++tex)
      for (auto model : kAllSpecularModels)
        for (auto refl : kAllReflectionModes)
          // Steps are enumerated for depth only: with none, offset, sphere
          // and box, depth(0..16) makes one axis of 21 points.
          for (CorrectionKind kind : kAllCorrections)
            for (int steps = 0; steps <= (kind == CorrectionKind::depth ? kMaxDepthSteps : 0); ++steps)
            for (bool dist : {false, true})
              for (int lights = 0; lights <= max_lights; ++lights)
                for (auto prec : kAllPrecisions) {
                  for (size_t i = 0; i < 4; ++i) {
                    f.term[i] = (terms >> i) & 1u;
                    f.textured[i] = (tex >> i) & 1u;
                  }
                  f.model = model;
                  f.reflection = refl;
                  f.correction = kind;
                  f.depth_steps = steps;
                  f.distance_blur = dist;
                  f.lights = lights;
                  f.precision = prec;
                  ++n;
                  fn(f);
                }
  return n;
}

}  // namespace glint
