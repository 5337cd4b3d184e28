# The installed package as a user meets it (docs/integration.md): install into
# a prefix under the build tree, move it, then build projects against it.
set(_work ${CMAKE_CURRENT_BINARY_DIR})
set(_env "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/tests/xdg-runtime;GLINT_CACHE_DIR=${CMAKE_BINARY_DIR}/tests/test-cache")
add_test(NAME install_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${_work} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(install_prefix PROPERTIES FIXTURES_SETUP glint_prefix ENVIRONMENT "${_env}")
add_test(NAME install_consumer_example
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${_work} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_example.cmake)
add_test(NAME install_incremental_materials
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${_work}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/incremental_materials.cmake)
set_tests_properties(install_consumer_example install_incremental_materials PROPERTIES
                     FIXTURES_REQUIRED glint_prefix ENVIRONMENT "${_env}")
