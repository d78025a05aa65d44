# libFuzzer targets, a project of their own (clang only): fuzz/run.sh configures and runs it.
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.22)
project(curvedit_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(NOT TARGET glm::glm)
  add_library(glm::glm ALIAS glm)
endif()

set(_root ${CMAKE_CURRENT_SOURCE_DIR}/..)
# The code under test: the layers the loader and the importer use (not PNG, which needs stb).
file(GLOB _sources CONFIGURE_DEPENDS ${_root}/src/core/*.cpp ${_root}/src/model/*.cpp ${_root}/src/io/*.cpp)
list(FILTER _sources EXCLUDE REGEX "/src/io/png[^/]*$")
set(_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_library(curvedit_fuzzed STATIC ${_sources})
target_include_directories(curvedit_fuzzed PUBLIC ${_root}/src)
target_link_libraries(curvedit_fuzzed PUBLIC glm::glm nlohmann_json::nlohmann_json)
target_compile_options(curvedit_fuzzed PUBLIC ${_sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(curvedit_fuzzed PUBLIC ${_sanitizers})

foreach(_target fuzz_document fuzz_svg_path)
  add_executable(${_target} ${_target}.cpp)
  target_link_libraries(${_target} PRIVATE curvedit_fuzzed)
  target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
endforeach()
