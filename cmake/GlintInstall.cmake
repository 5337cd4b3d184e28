# What `cmake --install` puts in a prefix (docs/integration.md):
#   bin/glint                               the command line (glint::glint)
#   lib/libglint_base.a                     glint::base, the floor both libraries stand on
#   lib/libglint_compiler.a                 glint::compiler
#   lib/libglint_package.a                  glint::package, the consumer library
#   lib/glint/libglint_{oiio,exr}.so        the image modules glint dlopens
#   include/glint/{base,compiler,package}/  public headers
#   lib/cmake/glint/                        glintConfig.cmake, version, targets,
#                                           glint_add_materials (GlintMaterials.cmake)
#   lib/pkgconfig/glint.pc                  glint::package for pkg-config
# Every installed path is relative to the prefix (GNUInstallDirs), so the
# prefix can be moved. One export set per component, so a consumer that only
# loads packages (COMPONENTS package) needs nlohmann_json and GLM (header-only)
# and nothing else.
include(CMakePackageConfigHelpers)

set(GLINT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/glint CACHE STRING
    "Where the glint CMake package goes, relative to the prefix")
set(GLINT_INSTALL_MODULEDIR ${CMAKE_INSTALL_LIBDIR}/glint)

# The command line. Its image modules go to lib/glint/, where an installed
# glint looks for them relative to its own path (runtime/image).
install(TARGETS glint EXPORT glintToolTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS glint_oiio glint_exr LIBRARY DESTINATION ${GLINT_INSTALL_MODULEDIR})
install(EXPORT glintToolTargets NAMESPACE glint:: DESTINATION ${GLINT_INSTALL_CMAKEDIR})

# The floor and its headers.
install(TARGETS glint_base EXPORT glintBaseTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/base/include/glint/base
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glint FILES_MATCHING PATTERN "*.hpp")
install(EXPORT glintBaseTargets NAMESPACE glint:: DESTINATION ${GLINT_INSTALL_CMAKEDIR})

# The compiler library and its headers.
install(TARGETS glint_compiler EXPORT glintCompilerTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/compiler/include/glint/compiler
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glint FILES_MATCHING PATTERN "*.hpp")
install(EXPORT glintCompilerTargets NAMESPACE glint:: DESTINATION ${GLINT_INSTALL_CMAKEDIR})

# The consumer library (runtime/package).
if(TARGET glint_package)
  set_target_properties(glint_package PROPERTIES EXPORT_NAME package)
  install(TARGETS glint_package EXPORT glintPackageTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/package/include/glint/package
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glint FILES_MATCHING PATTERN "*.hpp")
  install(EXPORT glintPackageTargets NAMESPACE glint:: DESTINATION ${GLINT_INSTALL_CMAKEDIR})
  set(GLINT_HAVE_PACKAGE_LIBRARY ON)
else()
  set(GLINT_HAVE_PACKAGE_LIBRARY OFF)
endif()

# The CMake package.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/package/glintConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/glintConfig.cmake
  INSTALL_DESTINATION ${GLINT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/glintConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/glintConfig.cmake ${PROJECT_BINARY_DIR}/package/glintConfigVersion.cmake
        ${PROJECT_SOURCE_DIR}/cmake/GlintSpirvCross.cmake ${PROJECT_SOURCE_DIR}/cmake/GlintMaterials.cmake
        DESTINATION ${GLINT_INSTALL_CMAKEDIR})

# pkg-config: prefix found from the .pc file's own place (${pcfiledir}).
set(GLINT_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH GLINT_PC_TO_PREFIX /prefix/${GLINT_INSTALL_PKGCONFIGDIR} /prefix)
string(REGEX REPLACE "/$" "" GLINT_PC_TO_PREFIX "${GLINT_PC_TO_PREFIX}")
if(GLINT_HAVE_PACKAGE_LIBRARY)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/package/glint.pc.in ${PROJECT_BINARY_DIR}/package/glint.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/package/glint.pc DESTINATION ${GLINT_INSTALL_PKGCONFIGDIR})
endif()
