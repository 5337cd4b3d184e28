// Features: the static shape of one shader variant, i.e. one point in the
// permutation space. Every axis is listed here, with its canonical encoding,
// stable 64-bit key and readable name. The compiler's planner and package
// writer and the consumer library's variant selection all derive keys from
// this one definition (docs/permutations.md).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace glint {

enum class Term { ambient, diffuse, specular, emissive };
inline constexpr Term kAllTerms[] = {Term::ambient, Term::diffuse, Term::specular, Term::emissive};
const char* term_name(Term t);

enum class SpecularModel { phong, blinn };
inline constexpr SpecularModel kAllSpecularModels[] = {SpecularModel::phong, SpecularModel::blinn};
const char* specular_model_name(SpecularModel m);

// Every correction kind, in the order the language, the manifest and the
// probes report list them: a new kind is a value here, its name, and its
// code in the emitter and the CPU reference.
enum class CorrectionKind { none, offset, sphere, box, depth };
inline constexpr CorrectionKind kAllCorrections[] = {CorrectionKind::none, CorrectionKind::offset,
                                                     CorrectionKind::sphere, CorrectionKind::box,
                                                     CorrectionKind::depth};
const char* correction_name(CorrectionKind c);
// sphere, box and depth find the point the reflected ray hits (so the
// distance-aware blur can use its distance); none and offset do not.
bool has_hit_point(CorrectionKind c);

enum class ReflectionMode { off, mirror, blurred };
inline constexpr ReflectionMode kAllReflectionModes[] = {ReflectionMode::off, ReflectionMode::mirror,
                                                         ReflectionMode::blurred};
enum class Precision { full, relaxed };
inline constexpr Precision kAllPrecisions[] = {Precision::full, Precision::relaxed};
const char* reflection_mode_name(ReflectionMode m);
const char* precision_name(Precision p);

// Each axis value back from its name; false for a name that is none.
bool parse_specular_model(std::string_view name, SpecularModel& out);
bool parse_correction(std::string_view name, CorrectionKind& out);
bool parse_reflection_mode(std::string_view name, ReflectionMode& out);
bool parse_precision(std::string_view name, Precision& out);

inline constexpr int kDefaultMaxLights = 4;
// `depth(S)`: S refinement steps; `depth` alone means kDefaultDepthSteps.
inline constexpr int kMaxDepthSteps = 16;
inline constexpr int kDefaultDepthSteps = 4;
// depth(S): a refined hit with |f| = | |X - C| / d(X - C) - 1 | above this is
// an occlusion edge seen from C, not a surface, and falls back to the box
// (docs/shading.md). Shared by the emitter and the CPU reference.
inline constexpr double kDepthSurfaceTolerance = 0.05;

struct Features {
  std::array<bool, 4> term{};      // indexed by Term
  std::array<bool, 4> textured{};  // colour input of each term from a texture
  SpecularModel model = SpecularModel::phong;
  ReflectionMode reflection = ReflectionMode::off;
  CorrectionKind correction = CorrectionKind::none;
  int depth_steps = 0;             // regula falsi steps of `depth`; 0 for every other kind
  bool distance_blur = false;      // level corrected by the hit distance (blurred sphere/box/depth)
  int lights = 0;                  // point lights; 0 exactly when unlit
  Precision precision = Precision::full;

  bool has(Term t) const { return term[static_cast<size_t>(t)]; }
  bool is_textured(Term t) const { return textured[static_cast<size_t>(t)]; }
  bool lit() const { return has(Term::diffuse) || has(Term::specular); }
  bool any_texture() const { return textured[0] || textured[1] || textured[2] || textured[3]; }
  bool needs_eye() const { return has(Term::specular) || reflection != ReflectionMode::off; }
  // What the vertex stage passes on: a normal for lighting and reflection, a
  // position wherever a light or the eye is involved.
  bool needs_normal() const { return lit() || reflection != ReflectionMode::off; }
  bool needs_position() const { return lit() || needs_eye(); }
  // Any of the local terms (method §1): without one the local colour is 0.
  bool has_local() const { return term[0] || term[1] || term[2] || term[3]; }
  bool corrected() const { return correction != CorrectionKind::none; }
  // The same drawn with no probe, reflecting the scene's environment as it
  // is (docs/scene.md, "Probe assignment"): correction none, and no
  // distance-aware blur (it needs a hit point). Unchanged when not reflective.
  Features uncorrected() const;

  // Internally consistent: no axis set that its feature does not use.
  bool consistent(int max_lights) const;

  // "a1d1s1e0|t0100|m=phong|r=blurred|c=box|l=2|p=full"; the key hashes this.
  // `depth` spells its steps in the c field (`c=depth4`) and distance blur
  // appends `|b=distance`, so the strings of older features never move.
  std::string canonical() const;
  uint64_t key() const { return variant_key(canonical()); }
  // Readable and file-system safe, e.g. "amb.dif-tex.spec-blinn.refl-blur-box.l2.fp32".
  std::string name() const;

  // The key of a canonical string: XXH3-64 of "glint.variant.v1|" + canonical
  // (versioned, so a change of encoding can never alias old keys).
  static uint64_t variant_key(std::string_view canonical);

  friend bool operator==(const Features&, const Features&) = default;
};

// 16 lowercase hex digits.
std::string key_hex(uint64_t key);

// A material's variants share every axis but the draw's: a canonical string
// with its light count (`l=`) and precision (`p=`) fields replaced. The
// package manifest records each material's canonical string, and a consumer
// selects a draw's variant by the key of this.
// `uncorrected`: a reflective draw with no probe reflects the scene's
// environment as it is (docs/scene.md, "Probe assignment"): its correction
// becomes none (`c=none`) and distance-aware blur, which needs a hit point,
// is dropped (`|b=distance`).
std::string canonical_for_draw(std::string_view canonical, int lights, std::string_view precision,
                               bool uncorrected = false);

// Calls fn for every point of the full axis product (consistent or not) and
// returns how many there were (feature_space_size). Tests and audits walk
// it; the planner does not need to.
uint64_t for_each_feature_point(int max_lights, const std::function<void(const Features&)>& fn);
// The number of points of that product, the "space" of the planner's
// funnel, without walking it.
uint64_t feature_space_size(int max_lights);

}  // namespace glint
