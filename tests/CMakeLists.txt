# One GoogleTest executable per test file, tests/<layer>/test_<name>.cpp -> test_<layer>_<name>,
# so a broken file breaks only its own target. Layers: core links curvedit_core, and so on.
include(GoogleTest)
# The sanitizer build's runtime options for every test (and every curvedit a test starts).
# intercept_tls_get_addr=0: up to GCC 13 the runtime's __tls_get_addr interceptor takes a dynamic
# TLS block that malloc happened to place at offset 16 of a page for a pre-2.25 glibc header and
# reads a bogus range from it; LeakSanitizer's tracer then dies scanning that range at exit
# ("Tracer caught signal 11"), after the test body passed (google/sanitizers#1322). Mesa's
# drivers allocate such blocks, so which GL test hits it depends only on the heap layout, which
# is why CI hit it every time on 2 tests and this machine never. LeakSanitizer no longer scans
# dynamic TLS for pointers; leaks are still reported.
set(CURVEDIT_TEST_ASAN_OPTIONS "intercept_tls_get_addr=0")
function(curvedit_tests layer lib)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  file(GLOB _support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/support_*.cpp)
  # The layer's support files are compiled once and linked into every test of the layer.
  set(_support_lib "")
  if(_support)
    set(_support_lib test_support_${layer})
    add_library(${_support_lib} OBJECT ${_support})
    target_link_libraries(${_support_lib} PUBLIC ${lib} GTest::gtest)
    target_include_directories(${_support_lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${_support_lib} PUBLIC
      CURVEDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CURVEDIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  endif()
  foreach(_file ${_tests})
    get_filename_component(_name ${_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" _name ${_name})
    set(_target test_${layer}_${_name})
    add_executable(${_target} ${_file})
    target_link_libraries(${_target} PRIVATE ${lib} ${_support_lib} GTest::gtest GTest::gtest_main)
    target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${_target} PRIVATE
      CURVEDIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CURVEDIT_BINARY_DIR="${PROJECT_BINARY_DIR}")
    # ctest runs each test case as a test of its own, in parallel. The golden comparison's own
    # tests share one golden and its output folder (a passing comparison clears the pictures a
    # failing one just wrote): one at a time.
    set(_lock "")
    if(_target STREQUAL "test_render_golden_support")
      set(_lock RESOURCE_LOCK golden_selftest)
    endif()
    gtest_discover_tests(${_target} DISCOVERY_MODE PRE_TEST
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      PROPERTIES TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=${CURVEDIT_TEST_ASAN_OPTIONS}" ${_lock})
  endforeach()
endfunction()

foreach(_layer core model io render ui)
  if(TARGET curvedit_${_layer})
    curvedit_tests(${_layer} curvedit_${_layer})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
