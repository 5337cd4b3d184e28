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
# Each failing fixture: exit status 1 and every expected reason printed.
set(_expect_fail [=[out=$("$0" "$1" "$2" 2>&1); rc=$?; printf '%s\n' "$out"; [ $rc -eq 1 ] || exit 1; shift 2; for re in "$@"; do printf '%s\n' "$out" | grep -q -- "FAIL: $re" || { echo "missing: $re"; exit 1; }; done]=])
add_test(NAME browser_page_check_fails_corrupt_image
         COMMAND sh -c "${_expect_fail}" ${GLINT_NODE} ${_browser}/page_check.mjs ${_browser}/fixtures/corrupt_image.html
                 "image not decoded: corrupt.png")
add_test(NAME browser_page_check_fails_missing_image
         COMMAND sh -c "${_expect_fail}" ${GLINT_NODE} ${_browser}/page_check.mjs ${_browser}/fixtures/missing_image.html
                 "failed request: .*no-such-file.png" "console error: fixture: a console error"
                 "image not decoded: no-such-file.png")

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
