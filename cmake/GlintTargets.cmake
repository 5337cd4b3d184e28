# Per-target defaults for glint's own code: language level and warnings.
function(glint_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wconversion -Wno-sign-conversion)
  if(GLINT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
