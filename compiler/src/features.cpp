#include "glint/compiler/features.hpp"

#include <fmt/format.h>
#include <xxhash.h>

namespace glint {

const char* reflection_mode_name(ReflectionMode m) {
  return m == ReflectionMode::off ? "off" : m == ReflectionMode::mirror ? "mirror" : "blurred";
}
const char* precision_name(Precision p) { return p == Precision::full ? "full" : "relaxed"; }

bool Features::consistent(int max_lights) const {
  for (size_t i = 0; i < 4; ++i)
    if (textured[i] && !term[i]) return false;
  if (!has(Term::specular) && model != SpecularModel::phong) return false;
  if (reflection == ReflectionMode::off && correction != CorrectionKind::none) return false;
  if (lit() ? (lights < 1 || lights > max_lights) : lights != 0) return false;
  // A variant that outputs nothing is not a shader anyone draws.
  if (!term[0] && !term[1] && !term[2] && !term[3] && reflection == ReflectionMode::off) return false;
  return true;
}

std::string Features::canonical() const {
  return fmt::format("a{:d}d{:d}s{:d}e{:d}|t{:d}{:d}{:d}{:d}|m={}|r={}|c={}|l={}|p={}", term[0], term[1],
                     term[2], term[3], textured[0], textured[1], textured[2], textured[3],
                     specular_model_name(model), reflection_mode_name(reflection),
                     correction_name(correction), lights, precision_name(precision));
}

uint64_t Features::key() const {
  // Versioned so a change of encoding can never alias old keys.
  std::string s = "glint.variant.v1|" + canonical();
  return XXH3_64bits(s.data(), s.size());
}

std::string Features::name() const {
  std::string out;
  auto add = [&](std::string part) {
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
    if (correction != CorrectionKind::none) part += std::string("-") + correction_name(correction);
    add(part);
  }
  if (lights > 0) add(fmt::format("l{}", lights));
  add(precision == Precision::full ? "fp32" : "relaxed");
  return out;
}

std::string key_hex(uint64_t key) { return fmt::format("{:016x}", key); }

uint64_t for_each_feature_point(int max_lights, const std::function<void(const Features&)>& fn) {
  uint64_t n = 0;
  Features f;
  for (unsigned terms = 0; terms < 16; ++terms)
    for (unsigned tex = 0; tex < 16; ++tex)
      for (auto model : {SpecularModel::phong, SpecularModel::blinn})
        for (auto refl : {ReflectionMode::off, ReflectionMode::mirror, ReflectionMode::blurred})
          for (auto corr : {CorrectionKind::none, CorrectionKind::sphere, CorrectionKind::box})
            for (int lights = 0; lights <= max_lights; ++lights)
              for (auto prec : {Precision::full, Precision::relaxed}) {
                for (size_t i = 0; i < 4; ++i) {
                  f.term[i] = (terms >> i) & 1u;
                  f.textured[i] = (tex >> i) & 1u;
                }
                f.model = model;
                f.reflection = refl;
                f.correction = corr;
                f.lights = lights;
                f.precision = prec;
                ++n;
                fn(f);
              }
  return n;
}

}  // namespace glint
