// Shader programs built from the GLSL files in shaders/, with every compile or link failure
// returned as an Error that names the file and carries the driver's log.
#pragma once
#include "core/result.h"
#include "render/gl_objects.h"

#include <string>
#include <string_view>

namespace curvedit::render {

/// The folder the shader files are read from: $CURVEDIT_SHADER_DIR when set, else the source
/// tree's shaders/ folder compiled in as CURVEDIT_SHADER_DIR.
std::string shaderDirectory();

/// Compiles `<dir>/<vertexFile>` and `<dir>/<fragmentFile>` and links them. Each stage is
/// prefixed with `#version 330 core` and `<dir>/common.glsl` (the view uniforms and helpers that
/// every pass shares), so the files themselves start with their own declarations.
core::Result<Program> loadProgram(std::string_view vertexFile, std::string_view fragmentFile);

}  // namespace curvedit::render
