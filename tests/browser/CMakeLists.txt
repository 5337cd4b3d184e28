# Browser tests: headless Debian chromium driven by playwright-core
# (tests/browser/launch.mjs; both installed by tools/bootstrap.sh).
find_program(GLINT_NODE node REQUIRED)
set(_browser ${CMAKE_CURRENT_SOURCE_DIR})

# page_check.mjs on fixtures: a good page passes; a page with an image that
# does not decode, and one with a missing image and a console error, fail
# with the reason named (so the checker can fail at all).
add_test(NAME browser_page_check_good
         COMMAND ${GLINT_NODE} ${_browser}/page_check.mjs ${_browser}/fixtures/good.html)
set_tests_properties(browser_page_check_good PROPERTIES PASS_REGULAR_EXPRESSION "1 decoded: swatch.png 4x3.*page_check: ok")
foreach(fixture_reason "corrupt_image|image not decoded: corrupt.png"
                       "missing_image|failed request: .*no-such-file.png"
                       "missing_image|console error: fixture: a console error")
  string(REPLACE "|" ";" _fr "${fixture_reason}")
  list(GET _fr 0 _fixture)
  list(GET _fr 1 _reason)
  string(MAKE_C_IDENTIFIER "${_reason}" _id)
  string(SUBSTRING "${_id}" 0 24 _id)
  add_test(NAME browser_page_check_fails_${_fixture}_${_id}
           COMMAND sh -c "out=$(\"$0\" \"$1\" \"$2\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; [ $rc -eq 1 ] && printf '%s\\n' \"$out\" | grep -q -- \"$3\""
                   ${GLINT_NODE} ${_browser}/page_check.mjs ${_browser}/fixtures/${_fixture}.html "FAIL: ${_reason}")
endforeach()

# ESSL 3.00 in the browser: every variant of the sample library compiled and
# linked in WebGL2 with empty logs, and verified by pixels against the CPU
# reference shaded from the browser's own AOVs (glint-webgl-reference).
add_executable(glint-webgl-reference webgl_reference.cpp)
glint_target_defaults(glint-webgl-reference)
target_link_libraries(glint-webgl-reference PRIVATE glint_runtime glint_compiler fmt::fmt)
# The sample library, and axes.glint for the feature values it does not use.
file(GLOB _glint_sample_materials ${PROJECT_SOURCE_DIR}/materials/*.glint)
list(APPEND _glint_sample_materials ${_browser}/materials/axes.glint)
add_test(NAME browser_essl300_variants
         COMMAND ${GLINT_NODE} ${_browser}/essl_variants.mjs --glint $<TARGET_FILE:glint>
                 --reference $<TARGET_FILE:glint-webgl-reference> --work ${CMAKE_CURRENT_BINARY_DIR}/essl300
                 ${_glint_sample_materials})
set_tests_properties(browser_essl300_variants PROPERTIES
  ENVIRONMENT "GLINT_CACHE_DIR=${CMAKE_BINARY_DIR}/tests/test-cache;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/tests/xdg-runtime")
