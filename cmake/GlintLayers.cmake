# The layers of glint's libraries (docs/architecture.md, "Layers"): each may
# use only libraries on lower layers, so every dependency points down.
#   0  base                     the floor: keys, gloss table, block members, targets, manifest records, files
#   1  compiler cubemap image   what stands on the floor alone
#      truth package
#   2  reference baker          the CPU reference shading; environment maps → cube chains
#   3  runtime                  the headless Vulkan renderer and its verification
#   4  gl scene baker_vulkan    the GL route; scene files; the baker's Vulkan method
#   5  probes                   captures, ray-traced truth, the probes report
#   6  scene_build              glint build
#   7  the executables          glint, glint-scenegen
# Each row: library:layer:source folder:public include prefix (glint/X).
set(GLINT_LAYERS
  "glint_base:0:base:base"
  "glint_compiler:1:compiler:compiler"
  "glint_cubemap:1:runtime/cubemap:cubemap"
  "glint_image:1:runtime/image:image"
  "glint_truth:1:runtime/truth:truth"
  "glint_package:1:runtime/package:package"
  "glint_reference:2:runtime/reference:reference"
  "glint_baker:2:baker:baker"
  "glint_runtime:3:runtime/vulkan:runtime"
  "glint_gl:4:runtime/gl:gl"
  "glint_scene:4:runtime/scene:scene"
  "glint_baker_vulkan:4:baker/vulkan:baker_vulkan"
  "glint_probes:5:runtime/probes:probes"
  "glint_scene_build:6:runtime/scene_build:scene_build"
  "glint:7:tools/glint:-"
  "glint-scenegen:7:tools/scenegen:-")

# Configure fails on a link that points up or sideways: a glint library
# linking one on its own layer or above.
function(glint_check_layering)
  foreach(_row IN LISTS GLINT_LAYERS)
    string(REPLACE ":" ";" _row "${_row}")
    list(GET _row 0 _lib)
    list(GET _row 1 _layer)
    set(_layer_of_${_lib} ${_layer})
  endforeach()
  foreach(_row IN LISTS GLINT_LAYERS)
    string(REPLACE ":" ";" _row "${_row}")
    list(GET _row 0 _lib)
    if(NOT TARGET ${_lib})
      continue()
    endif()
    get_target_property(_links ${_lib} LINK_LIBRARIES)
    if(NOT _links)
      continue()
    endif()
    foreach(_dep IN LISTS _links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" _dep "${_dep}")
      if(DEFINED _layer_of_${_dep} AND NOT _layer_of_${_dep} LESS _layer_of_${_lib})
        message(FATAL_ERROR "layering: ${_lib} (layer ${_layer_of_${_lib}}) links ${_dep} (layer "
                            "${_layer_of_${_dep}}); a library may use only lower layers (cmake/GlintLayers.cmake)")
      endif()
    endforeach()
  endforeach()
endfunction()
