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
