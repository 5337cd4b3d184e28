#include "layout_option.hpp"

#include "glint/cubemap/cube.hpp"

namespace glint::cli {

bake::Layout choose_layout(const std::string& name, int size, int levels, const GlossMapping& gloss, bake::LobeKind lobe,
                           double texels) {
  if (bake::parse_layout(name) == bake::LayoutKind::linear)
    return bake::linear_layout(levels == 0 ? cube::max_levels(size) : levels, gloss);
  return bake::texel_layout(size, gloss, lobe, texels, levels);
}

}  // namespace glint::cli
