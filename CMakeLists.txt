# curvedit: a desktop spline curve editor. Layers, one direction:
#   core <- io, render, model <- ui <- app
cmake_minimum_required(VERSION 3.22)
project(curvedit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(CURVEDIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CURVEDIT_BUILD_TESTS "Build the test suite" ON)
option(CURVEDIT_BUILD_BENCH "Build curvedit-bench" ON)
option(CURVEDIT_BUILD_GUI "Build the renderer, the editor and the curvedit executable" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CURVEDIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/third_party)
include(curvedit_dependencies)

# Every layer's sources are globbed so that adding a file needs no edit here.
# A layer with no sources yet is skipped (and so are the layers above it).
function(curvedit_layer name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${dir}/*.cpp)
  if(_src)
    add_library(${name} STATIC ${_src})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    foreach(_dep ${ARGN})
      # Our own layers are linked only once they exist (a layer may still be empty).
      if(NOT _dep MATCHES "^curvedit_" OR TARGET ${_dep})
        target_link_libraries(${name} PUBLIC ${_dep})
      endif()
    endforeach()
  endif()
endfunction()

curvedit_layer(curvedit_core core glm::glm)
curvedit_layer(curvedit_model model curvedit_core)
curvedit_layer(curvedit_io io curvedit_model curvedit_core nlohmann_json::nlohmann_json curvedit_stb)
if(CURVEDIT_BUILD_GUI)
  curvedit_layer(curvedit_render render curvedit_core PkgConfig::EPOXY OpenGL::EGL)
  if(TARGET curvedit_render AND TARGET curvedit_io)
    curvedit_layer(curvedit_ui ui curvedit_render curvedit_io curvedit_model PkgConfig::IMGUI)
  endif()
  add_compile_definitions(CURVEDIT_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
endif()
# The app layer (main, GLFW window, EGL context, CLI) is the curvedit executable.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/app/CMakeLists.txt)
  add_subdirectory(src/app)
endif()

if(CURVEDIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CURVEDIT_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
