# One GoogleTest executable per test file, tests/<layer>/test_<name>.cpp -> test_<layer>_<name>,
# so a broken file breaks only its own target. Layers: core links curvedit_core, and so on.
include(GoogleTest)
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
    if(CURVEDIT_SANITIZE)
      # Reruns a test only when LeakSanitizer's tracer itself crashed (see the script).
      set_target_properties(${_target} PROPERTIES
        CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_retry.sh)
    endif()
    gtest_discover_tests(${_target} DISCOVERY_MODE PRE_TEST
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES TIMEOUT 300)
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
