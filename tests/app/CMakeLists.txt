# Tests of the curvedit executable: its command line, and the real window under Xvfb.
if(NOT TARGET curvedit)
  return()
endif()
set(_example ${PROJECT_SOURCE_DIR}/assets/examples/bspline.json)
add_test(NAME app_cli_render
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_render.sh $<TARGET_FILE:curvedit> ${_example}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_render)
set_tests_properties(app_cli_render PROPERTIES TIMEOUT 120)
# Needs xvfb, xdotool and imagemagick (Debian packages); exits 77 (skipped) without them.
add_test(NAME app_smoke_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smoke_xvfb.sh $<TARGET_FILE:curvedit> ${_example}
          ${CMAKE_CURRENT_BINARY_DIR}/smoke_xvfb)
set_tests_properties(app_smoke_xvfb PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# Crash recovery with the real window: edit, autosave, kill -9, the offer, Recover, save.
add_test(NAME app_recovery_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/recovery_xvfb.sh $<TARGET_FILE:curvedit> ${_example}
          ${CMAKE_CURRENT_BINARY_DIR}/recovery_xvfb)
set_tests_properties(app_recovery_xvfb PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# A stop signal with the real window: SIGTERM keeps the unsaved changes and says so; the next
# start's offer says why they were left; SIGINT and SIGHUP with nothing unsaved leave nothing.
add_test(NAME app_stop_signal_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_signal_xvfb.sh $<TARGET_FILE:curvedit> ${_example}
          ${CMAKE_CURRENT_BINARY_DIR}/stop_signal_xvfb)
set_tests_properties(app_stop_signal_xvfb PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# A small screen: the window fits its work area; Tab puts the panels away and back.
add_test(NAME app_small_screen_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/small_screen_xvfb.sh $<TARGET_FILE:curvedit> ${_example}
          ${CMAKE_CURRENT_BINARY_DIR}/small_screen_xvfb)
set_tests_properties(app_small_screen_xvfb PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# Every example exported and drawn by headless Chromium (and Inkscape if installed), compared
# with the curve's sampled points; needs chromium, libxml2-utils and imagemagick, else skipped.
add_test(NAME app_svg_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/svg_browser.sh $<TARGET_FILE:curvedit> ${PROJECT_SOURCE_DIR}/assets/examples
          ${CMAKE_CURRENT_BINARY_DIR}/svg_browser)
set_tests_properties(app_svg_browser PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
# The sanitizer build's runtime options: see tests/CMakeLists.txt.
set_tests_properties(app_cli_render app_svg_browser PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=${CURVEDIT_TEST_ASAN_OPTIONS}")
set_tests_properties(app_smoke_xvfb app_recovery_xvfb app_stop_signal_xvfb app_small_screen_xvfb PROPERTIES
  ENVIRONMENT "ASAN_OPTIONS=${CURVEDIT_TEST_ASAN_OPTIONS}")
if(CURVEDIT_SANITIZE)
  # The real window goes through GLX: Mesa's GLX driver leaks 112 bytes from a library it has
  # unloaded by exit (an "unknown module" that no suppression can name). The headless context
  # pins Mesa to avoid this; the window cannot, so leak checking is off for the window tests only
  # (ASan's other checks and UBSan stay on).
  set_tests_properties(app_smoke_xvfb app_recovery_xvfb app_stop_signal_xvfb app_small_screen_xvfb PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=${CURVEDIT_TEST_ASAN_OPTIONS}:detect_leaks=0")
endif()
