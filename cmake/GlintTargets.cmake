# Per-target defaults for glint's own code: language level and warnings.
function(glint_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                         -Wconversion -Wno-sign-conversion)
  # GCC 12's libstdc++ trips its own -Wrestrict inside std::string
  # (GCC bug 105329, a false positive); later compilers are left alone.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(GLINT_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # GLINT_FUZZ: glint's own code is instrumented for libFuzzer and checked by
  # ASan and UBSan; third-party targets keep their packagers' flags.
  if(GLINT_FUZZ)
    target_compile_options(${target} PRIVATE ${GLINT_SANITIZE_FLAGS})
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
