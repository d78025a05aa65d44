# The curvedit executable: main and its CLI, the GLFW window, the headless render command.
if(NOT TARGET curvedit_ui)
  message(STATUS "curvedit executable not built yet: the ui layer (render and io first) is missing")
  return()
endif()
file(GLOB _app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(curvedit ${_app_sources})
target_link_libraries(curvedit PRIVATE curvedit_ui PkgConfig::GLFW3 OpenGL::EGL CLI11::CLI11 Threads::Threads)
target_compile_definitions(curvedit PRIVATE CURVEDIT_VERSION="${PROJECT_VERSION}")
# At the top of the build folder, where the README and the tests look for it.
set_target_properties(curvedit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(curvedit PRIVATE CURVEDIT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/assets/examples")
