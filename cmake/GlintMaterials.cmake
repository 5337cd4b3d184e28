# glint_add_materials: compile .glint materials into packages at build time
# (docs/integration.md).
#
#   glint_add_materials(TARGET name
#                       SOURCES a.glint b.glint ...   | SCENE file.scene.json
#                       OUTPUT dir
#                       [TARGETS spv;essl300;...] [OPT perf|s|0]
#                       [LIGHTS 1;2] [PRECISION full;relaxed] [MAX_LIGHTS n]
#                       [ROOT dir] [CACHE dir] [JOBS n])
#
# The unit of work is one package per source file: SOURCES a.glint gives the
# package OUTPUT/a/ (OUTPUT/a/manifest.json), built by one `glint compile`
# step with its own depfile (OUTPUT/a.d) and stamp (OUTPUT/a.stamp), so a build system rebuilds exactly the packages
# whose material, imported files or glint itself changed, runs the steps in
# parallel, and can send each to another machine. With SCENE, the unit is the
# scene: one `glint build SCENE -o OUTPUT` step (OUTPUT/package/ and the rest
# of the scene build's outputs; docs/cli.md).
#
# All steps share one cache directory: CACHE, else the GLINT_CACHE_DIR cache
# variable (default BUILD/glint-cache). Processes sharing a cache are safe, so
# it may be a directory shared between machines (docs/integration.md).
#
# The glint executable is GLINT_EXECUTABLE when set, else the imported target
# glint::glint (find_package(glint)). The custom target `name` is built by
# default (ALL); its property GLINT_PACKAGES lists the package directories.
set(GLINT_CACHE_DIR "${CMAKE_BINARY_DIR}/glint-cache" CACHE PATH
    "glint's shader cache for glint_add_materials (may be shared between machines)")

function(glint_add_materials)
  cmake_parse_arguments(PARSE_ARGV 0 _gam ""
    "TARGET;SCENE;OUTPUT;OPT;ROOT;CACHE;JOBS;MAX_LIGHTS" "SOURCES;TARGETS;LIGHTS;PRECISION")
  if(_gam_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "glint_add_materials: unknown arguments: ${_gam_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT _gam_TARGET)
    message(FATAL_ERROR "glint_add_materials: TARGET name is required")
  endif()
  if(NOT _gam_OUTPUT)
    message(FATAL_ERROR "glint_add_materials(${_gam_TARGET}): OUTPUT dir is required")
  endif()
  if(NOT _gam_SOURCES AND NOT _gam_SCENE)
    message(FATAL_ERROR "glint_add_materials(${_gam_TARGET}): give SOURCES a.glint ... or SCENE file")
  endif()
  if(_gam_SOURCES AND _gam_SCENE)
    message(FATAL_ERROR "glint_add_materials(${_gam_TARGET}): SOURCES and SCENE exclude each other (the scene names its materials)")
  endif()
  if(_gam_OPT AND NOT _gam_OPT MATCHES "^(perf|s|0)$")
    message(FATAL_ERROR "glint_add_materials(${_gam_TARGET}): OPT must be perf, s or 0, not '${_gam_OPT}'")
  endif()

  if(GLINT_EXECUTABLE)
    set(_exe "${GLINT_EXECUTABLE}")
    set(_exe_dep "${GLINT_EXECUTABLE}")
  elseif(TARGET glint::glint)
    set(_exe "$<TARGET_FILE:glint::glint>")
    set(_exe_dep glint::glint)
  else()
    message(FATAL_ERROR "glint_add_materials(${_gam_TARGET}): no glint executable: find_package(glint) or set GLINT_EXECUTABLE")
  endif()

  get_filename_component(_out "${_gam_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(_cache "${_gam_CACHE}")
  if(NOT _cache)
    set(_cache "${GLINT_CACHE_DIR}")
  endif()
  get_filename_component(_cache "${_cache}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(_root "${_gam_ROOT}")
  if(NOT _root)
    set(_root "${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
  get_filename_component(_root "${_root}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

  set(_options --cache "${_cache}" -q)
  if(_gam_TARGETS)
    string(REPLACE ";" "," _t "${_gam_TARGETS}")
    list(APPEND _options --targets "${_t}")
  endif()
  if(_gam_OPT)
    list(APPEND _options -O "${_gam_OPT}")
  endif()
  if(_gam_LIGHTS)
    string(REPLACE ";" "," _l "${_gam_LIGHTS}")
    list(APPEND _options --lights "${_l}")
  endif()
  if(_gam_PRECISION)
    string(REPLACE ";" "," _p "${_gam_PRECISION}")
    list(APPEND _options --precision "${_p}")
  endif()
  if(_gam_MAX_LIGHTS)
    list(APPEND _options --max-lights "${_gam_MAX_LIGHTS}")
  endif()
  if(_gam_JOBS)
    list(APPEND _options -j "${_gam_JOBS}")
  endif()

  set(_outputs)
  set(_packages)
  if(_gam_SCENE)
    get_filename_component(_scene "${_gam_SCENE}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    get_filename_component(_name "${_scene}" NAME)
    set(_manifest "${_out}.stamp")
    add_custom_command(OUTPUT "${_manifest}"
      BYPRODUCTS "${_out}/package/manifest.json"
      COMMAND "${_exe}" build "${_scene}" -o "${_out}" --depfile "${_out}.d" --depfile-target "${_manifest}" ${_options}
      COMMAND "${CMAKE_COMMAND}" -E touch "${_manifest}"
      DEPENDS "${_scene}" ${_exe_dep}
      DEPFILE "${_out}.d"
      COMMENT "glint build ${_name}"
      VERBATIM)
    list(APPEND _outputs "${_manifest}")
    list(APPEND _packages "${_out}/package")
  else()
    set(_seen)
    foreach(_src IN LISTS _gam_SOURCES)
      get_filename_component(_abs "${_src}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
      get_filename_component(_name "${_abs}" NAME_WE)
      list(FIND _seen "${_name}" _at)
      if(NOT _at EQUAL -1)
        message(FATAL_ERROR "glint_add_materials(${_gam_TARGET}): two sources make the package '${_name}'; each source file's name must be unique")
      endif()
      list(APPEND _seen "${_name}")
      set(_pkg "${_out}/${_name}")
      # The stamp is the step's output: a rebuild that changes nothing leaves
      # the package's files (and their mtimes) alone, so the manifest cannot
      # tell the build system the step ran.
      add_custom_command(OUTPUT "${_pkg}.stamp"
        BYPRODUCTS "${_pkg}/manifest.json"
        COMMAND "${_exe}" compile "${_abs}" -o "${_pkg}" --root "${_root}" --depfile "${_pkg}.d" --depfile-target "${_pkg}.stamp" ${_options}
        COMMAND "${CMAKE_COMMAND}" -E touch "${_pkg}.stamp"
        DEPENDS "${_abs}" ${_exe_dep}
        DEPFILE "${_pkg}.d"
        COMMENT "glint compile ${_name}.glint"
        VERBATIM)
      list(APPEND _outputs "${_pkg}.stamp")
      list(APPEND _packages "${_pkg}")
    endforeach()
  endif()
  add_custom_target(${_gam_TARGET} ALL DEPENDS ${_outputs})
  set_target_properties(${_gam_TARGET} PROPERTIES GLINT_PACKAGES "${_packages}")
endfunction()
