#include "glint/base/bindings.hpp"

namespace glint {

std::span<const BindingPoint> binding_points() {
  using namespace binding;
  // Texture binding = kTextureBindingBase + Term index; registers and MSL
  // indices of samplers equal their binding. MSL blocks sit at buffer(16..19),
  // clear of the low buffer indices that vertex fetch uses.
  static constexpr BindingPoint kPoints[] = {
      {"Transform", true, kFrameSet, kTransformBinding, 0, 16},
      {"Lighting", true, kFrameSet, kLightingBinding, 1, 17},
      {"Material", true, kMaterialSet, kMaterialBinding, 2, 18},
      {"Probe", true, kFrameSet, kProbeBinding, 3, 19},
      {"ambient_texture", false, kMaterialSet, kTextureBindingBase + 0, kTextureBindingBase + 0, kTextureBindingBase + 0},
      {"diffuse_texture", false, kMaterialSet, kTextureBindingBase + 1, kTextureBindingBase + 1, kTextureBindingBase + 1},
      {"specular_texture", false, kMaterialSet, kTextureBindingBase + 2, kTextureBindingBase + 2, kTextureBindingBase + 2},
      {"emissive_texture", false, kMaterialSet, kTextureBindingBase + 3, kTextureBindingBase + 3, kTextureBindingBase + 3},
      {"environment", false, kMaterialSet, kEnvironmentBinding, kEnvironmentBinding, kEnvironmentBinding},
      {"probe_distance", false, kMaterialSet, kProbeDistanceBinding, kProbeDistanceBinding, kProbeDistanceBinding},
  };
  return kPoints;
}

}  // namespace glint
