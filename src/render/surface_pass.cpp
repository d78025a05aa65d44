// SurfacePass: buffers, uniforms and the draw order (opaque surface, then lines and markers that
// test against its depth without writing their own). Shaders: shaders/surface.*, net.*, net_point.*.
#include "render/surface_pass.h"

#include "render/shader_program.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace curvedit::render {
namespace {

void setColour(GLint location, Rgba c) { glUniform4f(location, c.r, c.g, c.b, c.a); }

// Grows a buffer's storage geometrically and uploads `bytes` at its start.
void uploadBytes(GLenum target, GLuint buffer, std::size_t& capacity, const void* data, std::size_t bytes) {
    glBindBuffer(target, buffer);
    if (bytes > capacity) {
        capacity = std::max(bytes, capacity * 2);
        glBufferData(target, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes > 0) glBufferSubData(target, 0, static_cast<GLsizeiptr>(bytes), data);
}

void pushPoint(std::vector<float>& out, const core::Vec3d& p) {
    out.push_back(static_cast<float>(p.x));
    out.push_back(static_cast<float>(p.y));
    out.push_back(static_cast<float>(p.z));
}

// Mesh vertices [first, first + count) interleaved as the vertex array reads them.
std::vector<float> interleave(const core::SurfaceMesh& mesh, std::size_t first, std::size_t count) {
    std::vector<float> out;
    out.reserve(count * 6);
    for (std::size_t i = first; i < first + count; ++i) {
        pushPoint(out, mesh.positions[i]);
        pushPoint(out, i < mesh.normals.size() ? mesh.normals[i] : core::Vec3d(0.0));
    }
    return out;
}

// Segments of polylines as (start, end) pairs: each segment is one instance of a quad.
std::size_t appendSegments(std::vector<float>& out, std::span<const core::Vec3d> line) {
    for (std::size_t i = 1; i < line.size(); ++i) {
        pushPoint(out, line[i - 1]);
        pushPoint(out, line[i]);
    }
    return line.size() > 1 ? line.size() - 1 : 0;
}

}  // namespace

core::Result<SurfacePass> SurfacePass::create() {
    auto surface = loadProgram("surface.vert", "surface.frag");
    if (!surface) return surface.error();
    auto lines = loadProgram("net.vert", "net.frag");
    if (!lines) return lines.error();
    auto points = loadProgram("net_point.vert", "net_point.frag");
    if (!points) return points.error();
    return SurfacePass(std::move(surface).value(), std::move(lines).value(), std::move(points).value());
}

SurfacePass::SurfacePass(Program surface, Program lines, Program points)
    : m_surfaceProgram(std::move(surface)), m_lineProgram(std::move(lines)),
      m_pointProgram(std::move(points)) {
    const GLuint s = m_surfaceProgram.get();
    m_surfaceViewProj = glGetUniformLocation(s, "u_viewProj");
    m_surfaceView = glGetUniformLocation(s, "u_view");
    m_surfaceFront = glGetUniformLocation(s, "u_front");
    m_surfaceBack = glGetUniformLocation(s, "u_back");
    const GLuint l = m_lineProgram.get();
    m_lineU = {glGetUniformLocation(l, "u_viewProj"), glGetUniformLocation(l, "u_viewportPx"),
               glGetUniformLocation(l, "u_halfWidth"), glGetUniformLocation(l, "u_colour"),
               glGetUniformLocation(l, "u_alphaScale")};
    const GLuint p = m_pointProgram.get();
    m_pointU = {glGetUniformLocation(p, "u_viewProj"),    glGetUniformLocation(p, "u_viewportPx"),
                glGetUniformLocation(p, "u_radius"),      glGetUniformLocation(p, "u_outlineWidth"),
                glGetUniformLocation(p, "u_fill"),        glGetUniformLocation(p, "u_outline"),
                glGetUniformLocation(p, "u_hoveredFill"), glGetUniformLocation(p, "u_selectedFill"),
                glGetUniformLocation(p, "u_hovered"),     glGetUniformLocation(p, "u_selected"),
                glGetUniformLocation(p, "u_opacity"),     glGetUniformLocation(p, "u_eye"),
                glGetUniformLocation(p, "u_worldPerPixel")};

    // The mesh: interleaved position and normal, 6 floats a vertex, and a triangle index list.
    m_meshVao = makeVertexArray();
    m_meshVertices = makeBuffer();
    m_meshIndices = makeBuffer();
    glBindVertexArray(m_meshVao.get());
    glBindBuffer(GL_ARRAY_BUFFER, m_meshVertices.get());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_meshIndices.get());  // recorded in the VAO
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          reinterpret_cast<const void*>(3 * sizeof(float)));

    // Segment sets: attribute 0 the start, 1 the end, one pair per instance.
    const auto makeSegments = [](Instances& set) {
        set.buffer = makeBuffer();
        set.vao = makeVertexArray();
        glBindVertexArray(set.vao.get());
        glBindBuffer(GL_ARRAY_BUFFER, set.buffer.get());
        for (GLuint a = 0; a < 2; ++a) {
            glEnableVertexAttribArray(a);
            glVertexAttribPointer(a, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                                  reinterpret_cast<const void*>(a * 3 * sizeof(float)));
            glVertexAttribDivisor(a, 1);
        }
    };
    for (Instances& set : m_lines) makeSegments(set);
    makeSegments(m_netLines);
    // Markers: one centre per instance.
    m_netPoints.buffer = makeBuffer();
    m_netPoints.vao = makeVertexArray();
    glBindVertexArray(m_netPoints.vao.get());
    glBindBuffer(GL_ARRAY_BUFFER, m_netPoints.buffer.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glVertexAttribDivisor(0, 1);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void SurfacePass::upload(Instances& target, const std::vector<float>& data, std::size_t count) {
    uploadBytes(GL_ARRAY_BUFFER, target.buffer.get(), target.capacityBytes, data.data(),
                data.size() * sizeof(float));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    target.count = count;
}

void SurfacePass::setSurface(const core::SurfaceMesh& mesh) {
    const std::vector<float> vertices = interleave(mesh, 0, mesh.positions.size());
    // The element buffer belongs to the VAO: bind it first so the binding is not disturbed.
    glBindVertexArray(m_meshVao.get());
    uploadBytes(GL_ARRAY_BUFFER, m_meshVertices.get(), m_meshVertexBytes, vertices.data(),
                vertices.size() * sizeof(float));
    uploadBytes(GL_ELEMENT_ARRAY_BUFFER, m_meshIndices.get(), m_meshIndexBytes, mesh.indices.data(),
                mesh.indices.size() * sizeof(unsigned));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_indexCount = mesh.indices.size();
    m_vertexCount = mesh.positions.size();
    m_lastSurfaceUpload = vertices.size() * sizeof(float);
}

void SurfacePass::updateSurface(const core::SurfaceMesh& mesh, VertexRange range) {
    if (mesh.positions.size() != m_vertexCount) {  // not the layout uploaded: start afresh
        setSurface(mesh);
        return;
    }
    range.first = std::min(range.first, m_vertexCount);
    range.count = std::min(range.count, m_vertexCount - range.first);
    const std::vector<float> vertices = interleave(mesh, range.first, range.count);
    glBindBuffer(GL_ARRAY_BUFFER, m_meshVertices.get());
    if (!vertices.empty())
        glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(range.first * 6 * sizeof(float)),
                        static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_lastSurfaceUpload = vertices.size() * sizeof(float);
}

void SurfacePass::updateScene(const PatchScene& scene, VertexRange range) {
    updateSurface(scene.mesh, range);
    setLines(SurfaceLines::Isolines, scene.isolines);
    setLines(SurfaceLines::PatchBorders, scene.patchBorders);
}

void SurfacePass::setLines(SurfaceLines which, std::span<const std::vector<core::Vec3d>> polylines) {
    std::vector<float> data;
    std::size_t count = 0;
    for (const auto& line : polylines) count += appendSegments(data, line);
    upload(m_lines[static_cast<int>(which)], data, count);
}

void SurfacePass::setScene(const PatchScene& scene) {
    setSurface(scene.mesh);
    setLines(SurfaceLines::Isolines, scene.isolines);
    setLines(SurfaceLines::PatchBorders, scene.patchBorders);
    setLines(SurfaceLines::Floor, scene.floor);
}

void SurfacePass::setNet(std::span<const core::Vec3d> controls, int rows, int cols) {
    if (rows < 1 || cols < 1 || controls.size() < static_cast<std::size_t>(rows * cols)) {
        upload(m_netLines, {}, 0);
        upload(m_netPoints, {}, 0);
        return;
    }
    const auto at = [&](int r, int c) { return controls[static_cast<std::size_t>(r * cols + c)]; };
    std::vector<float> segments;
    std::size_t count = 0;
    std::vector<core::Vec3d> line;
    for (int r = 0; r < rows; ++r) {
        line.clear();
        for (int c = 0; c < cols; ++c) line.push_back(at(r, c));
        count += appendSegments(segments, line);
    }
    for (int c = 0; c < cols; ++c) {
        line.clear();
        for (int r = 0; r < rows; ++r) line.push_back(at(r, c));
        count += appendSegments(segments, line);
    }
    upload(m_netLines, segments, count);
    std::vector<float> points;
    for (int i = 0; i < rows * cols; ++i) pushPoint(points, controls[static_cast<std::size_t>(i)]);
    upload(m_netPoints, points, static_cast<std::size_t>(rows * cols));
}

void SurfacePass::drawLines(const Instances& set, const glm::mat4& viewProj, const SurfaceFrame& frame,
                            Rgba colour, float widthPx) const {
    if (set.count == 0) return;
    glUseProgram(m_lineProgram.get());
    glUniformMatrix4fv(m_lineU.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
    glUniform2f(m_lineU.viewport, static_cast<float>(frame.width), static_cast<float>(frame.height));
    // Strokes thinner than a pixel are drawn one pixel wide and fainter, so they do not shimmer.
    const float width = widthPx * frame.pixelScale;
    glUniform1f(m_lineU.halfWidth, 0.5f * std::max(width, 1.0f));
    glUniform1f(m_lineU.alphaScale, std::min(width, 1.0f));
    setColour(m_lineU.colour, colour);
    glBindVertexArray(set.vao.get());
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(set.count));
}

void SurfacePass::draw(const OrbitCamera& camera, const SurfaceFrame& frame, const SurfaceStyle& style,
                       NetMarks marks) const {
    glViewport(0, 0, frame.width, frame.height);
    if (frame.clear) {
        glClearColor(style.background.r, style.background.g, style.background.b, style.background.a);
        glClearDepth(1.0);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    const glm::mat4 view(camera.view());
    const glm::mat4 viewProj(camera.viewProjection());
    glDisable(GL_CULL_FACE);  // both sides of the surface are shown
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);

    // 1. The opaque surface, pushed back a little so that lines lying on it win the depth test.
    if (style.showSurface && m_indexCount > 0) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 2.0f);
        glUseProgram(m_surfaceProgram.get());
        glUniformMatrix4fv(m_surfaceViewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
        glUniformMatrix4fv(m_surfaceView, 1, GL_FALSE, glm::value_ptr(view));
        setColour(m_surfaceFront, style.front);
        setColour(m_surfaceBack, style.back);
        glBindVertexArray(m_meshVao.get());
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m_indexCount), GL_UNSIGNED_INT, nullptr);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }

    // 2. Lines and markers: anti-aliased, blended, tested against the surface but not written, so
    // their soft edges never hide one another.
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    const auto& lines = [&](SurfaceLines which) -> const Instances& { return m_lines[static_cast<int>(which)]; };
    if (style.showFloor) drawLines(lines(SurfaceLines::Floor), viewProj, frame, style.floor, style.floorWidthPx);
    if (style.showSurface && style.showIsolines) {
        drawLines(lines(SurfaceLines::Isolines), viewProj, frame, style.isolines, style.isolineWidthPx);
        drawLines(lines(SurfaceLines::PatchBorders), viewProj, frame, style.patchBorders,
                  style.patchBorderWidthPx);
    }
    if (style.showNet) {
        // Behind the surface first, faint (GL_GREATER: only where the surface is nearer), then the
        // visible part at full strength.
        const bool xray = style.showSurface && m_indexCount > 0;
        const auto markers = [&](float opacity) {
            if (m_netPoints.count == 0) return;
            glUseProgram(m_pointProgram.get());
            glUniformMatrix4fv(m_pointU.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
            glUniform2f(m_pointU.viewport, static_cast<float>(frame.width), static_cast<float>(frame.height));
            glUniform1f(m_pointU.radius, 0.5f * style.pointDiameterPx * frame.pixelScale);
            glUniform1f(m_pointU.outlineWidth, style.pointOutlineWidthPx * frame.pixelScale);
            setColour(m_pointU.fill, style.point);
            setColour(m_pointU.outline, style.pointOutline);
            setColour(m_pointU.hoveredFill, style.pointHovered);
            setColour(m_pointU.selectedFill, style.pointSelected);
            glUniform1i(m_pointU.hovered, marks.hovered);
            glUniform1i(m_pointU.selected, marks.selected);
            glUniform1f(m_pointU.opacity, opacity);
            const glm::vec3 eye(camera.eye());
            glUniform3f(m_pointU.eye, eye.x, eye.y, eye.z);
            glUniform1f(m_pointU.worldPerPixel,
                        static_cast<float>(2.0 * std::tan(0.5 * camera.fovY) / std::max(frame.height, 1)));
            glBindVertexArray(m_netPoints.vao.get());
            glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(m_netPoints.count));
        };
        if (xray) {
            glDepthFunc(GL_GREATER);
            drawLines(m_netLines, viewProj, frame, withAlpha(style.net, style.net.a * style.hiddenOpacity),
                      style.netWidthPx);
            markers(style.hiddenOpacity);
            glDepthFunc(GL_LEQUAL);
        }
        drawLines(m_netLines, viewProj, frame, style.net, style.netWidthPx);
        markers(1.0f);
    }

    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(0);
    glUseProgram(0);
}

}  // namespace curvedit::render
