#include "layout_option.hpp"

#include "glint/cubemap/cube.hpp"

namespace glint::cli {

bake::Layout choose_layout(const std::string& name, int size, int levels, double gloss_scale, double gloss_bias,
                           bake::LobeKind lobe, double texels) {
  if (bake::parse_layout(name) == bake::LayoutKind::linear)
    return bake::linear_layout(levels == 0 ? cube::max_levels(size) : levels, gloss_scale, gloss_bias);
  return bake::texel_layout(size, gloss_scale, gloss_bias, lobe, texels, levels);
}

}  // namespace glint::cli
