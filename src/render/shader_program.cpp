// Reading, compiling and linking GLSL; errors as values.
#include "render/shader_program.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace curvedit::render {
namespace {

core::Result<std::string> readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return core::makeError("cannot read shader file " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The driver's log for a shader or a program (the two differ only in the query functions).
template <class GetIv, class GetLog>
std::string infoLog(GLuint object, GetIv getIv, GetLog getLog) {
    GLint length = 0;
    getIv(object, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(std::max(length, 1)));
    getLog(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
    return log.data();
}

core::Result<Shader> compile(GLenum stage, const std::string& path, const std::string& common) {
    auto body = readFile(path);
    if (!body) return body.error();
    // The #line directive keeps the driver's line numbers pointing into the file itself.
    const std::string source = "#version 330 core\n" + common + "\n#line 1\n" + body.value();
    Shader shader(glCreateShader(stage));
    const char* text = source.c_str();
    glShaderSource(shader.get(), 1, &text, nullptr);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    return core::makeError("shader " + path + " does not compile:\n" +
                           infoLog(shader.get(), glGetShaderiv, glGetShaderInfoLog));
}

}  // namespace

std::string shaderDirectory() {
    if (const char* env = std::getenv("CURVEDIT_SHADER_DIR"); env != nullptr && *env != '\0')
        return env;
#ifdef CURVEDIT_SHADER_DIR
    return CURVEDIT_SHADER_DIR;
#else
    return "shaders";
#endif
}

core::Result<Program> loadProgram(std::string_view vertexFile, std::string_view fragmentFile) {
    const std::string dir = shaderDirectory() + "/";
    auto common = readFile(dir + "common.glsl");
    if (!common) return common.error();
    auto vs = compile(GL_VERTEX_SHADER, dir + std::string(vertexFile), common.value());
    if (!vs) return vs.error();
    auto fs = compile(GL_FRAGMENT_SHADER, dir + std::string(fragmentFile), common.value());
    if (!fs) return fs.error();

    Program program(glCreateProgram());
    glAttachShader(program.get(), vs->get());
    glAttachShader(program.get(), fs->get());
    glLinkProgram(program.get());
    glDetachShader(program.get(), vs->get());
    glDetachShader(program.get(), fs->get());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (ok == GL_TRUE) return program;
    return core::makeError("shaders " + std::string(vertexFile) + " + " + std::string(fragmentFile) +
                           " do not link:\n" +
                           infoLog(program.get(), glGetProgramiv, glGetProgramInfoLog));
}

}  // namespace curvedit::render
