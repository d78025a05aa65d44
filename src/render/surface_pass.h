// SurfacePass: the 3D patch view's drawing — a shaded surface mesh (two-sided Lambert with a
// little specular), isoparameter lines, a floor grid and the control net with point markers.
#pragma once
#include "core/patch.h"
#include "core/result.h"
#include "render/gl_objects.h"
#include "render/orbit_camera.h"
#include "render/palette.h"
#include "render/patch_scene.h"

#include <span>
#include <vector>

namespace curvedit::render {

/// Colours and sizes; widths and diameters in logical pixels.
struct SurfaceStyle {
    Rgba background = kDarkPalette.background;
    Rgba front = rgb(0x4f9fd8);      ///< the side the normal du x dv points to
    Rgba back = rgb(0xd9a04a);       ///< the other side, warm, so a fold is obvious
    Rgba isolines = rgb(0x0e2233, 0.55f);
    Rgba patchBorders = rgb(0x0b1a27, 0.9f);
    Rgba floor = kDarkPalette.gridMajor;
    Rgba net = withAlpha(kDarkPalette.controlPolygon, 0.7f);
    Rgba point = kDarkPalette.pointFill;
    Rgba pointOutline = kDarkPalette.pointOutline;
    Rgba pointHovered = kDarkPalette.pointHovered;
    Rgba pointSelected = kDarkPalette.pointSelected;
    float isolineWidthPx = 1.0f;
    float patchBorderWidthPx = 1.6f;
    float floorWidthPx = 1.0f;
    float netWidthPx = 1.2f;
    float pointDiameterPx = 7.5f;
    float pointOutlineWidthPx = 1.5f;
    /// Opacity of the parts of the net and markers hidden behind the surface (drawn x-ray style
    /// so that no control point is ever lost from sight).
    float hiddenOpacity = 0.3f;
    bool showSurface = true;
    bool showIsolines = true;
    bool showFloor = true;
    bool showNet = true;
    bool operator==(const SurfaceStyle&) const = default;
};

/// The framebuffer drawn into (bound by the caller): device pixels and the HiDPI scale.
struct SurfaceFrame {
    int width = 1;
    int height = 1;
    float pixelScale = 1.0f;  ///< device pixels per logical pixel
    bool clear = true;        ///< clear colour (to the style's background) and depth first
};

/// Markers drawn highlighted (indices into the net's controls, -1 for none).
struct NetMarks {
    int hovered = -1;
    int selected = -1;
    bool operator==(const NetMarks&) const = default;
};

/// The line sets the pass keeps, each a list of polylines.
enum class SurfaceLines { Isolines, PatchBorders, Floor, Count };

class SurfacePass {
public:
    /// Compiles shaders/surface.*, net.* and net_point.*; needs a current GL 3.3 core context.
    static core::Result<SurfacePass> create();

    /// Uploads the mesh (positions and normals as float; storage reused when it is big enough).
    void setSurface(const core::SurfaceMesh& mesh);
    /// Re-uploads just the vertices in `range` after updatePatchScene (same mesh layout as the
    /// last setSurface); the indices stay.
    void updateSurface(const core::SurfaceMesh& mesh, VertexRange range);
    void setLines(SurfaceLines which, std::span<const std::vector<core::Vec3d>> polylines);
    /// The mesh and the three line sets of a scene (the net is set apart: it changes alone).
    void setScene(const PatchScene& scene);
    /// After updatePatchScene: the changed vertices and the isolines (the floor stays).
    void updateScene(const PatchScene& scene, VertexRange range);
    /// The control net: rows x cols points, row-major, drawn as row and column polylines.
    void setNet(std::span<const core::Vec3d> controls, int rows, int cols);

    /// Draws everything set so far through `camera` (whose viewportSize should be the frame's
    /// size in logical pixels). Leaves depth testing and polygon offset off, blending on
    /// (premultiplied), program and vertex array unbound.
    void draw(const OrbitCamera& camera, const SurfaceFrame& frame, const SurfaceStyle& style,
              NetMarks marks = {}) const;

    /// Counts, for tests and the status line.
    std::size_t triangleCount() const { return m_indexCount / 3; }
    std::size_t segmentCount(SurfaceLines which) const { return m_lines[static_cast<int>(which)].count; }
    std::size_t netPointCount() const { return m_netPoints.count; }
    /// Bytes of mesh vertices sent by the last setSurface or updateSurface.
    std::size_t lastSurfaceUploadBytes() const { return m_lastSurfaceUpload; }

private:
    /// Instanced geometry in one buffer: per instance a segment (two vec3) or a point (one vec3).
    struct Instances {
        Buffer buffer;
        VertexArray vao;
        std::size_t count = 0;
        std::size_t capacityBytes = 0;
    };
    struct LineUniforms { GLint viewProj, viewport, halfWidth, colour, alphaScale; };
    struct PointUniforms {
        GLint viewProj, viewport, radius, outlineWidth, fill, outline, hoveredFill, selectedFill,
            hovered, selected, opacity, eye, worldPerPixel;
    };

    SurfacePass(Program surface, Program lines, Program points);
    static void upload(Instances& target, const std::vector<float>& data, std::size_t count);
    void drawLines(const Instances& set, const glm::mat4& viewProj, const SurfaceFrame& frame,
                   Rgba colour, float widthPx) const;

    Program m_surfaceProgram;
    Program m_lineProgram;
    Program m_pointProgram;
    GLint m_surfaceViewProj, m_surfaceView, m_surfaceFront, m_surfaceBack;
    LineUniforms m_lineU;
    PointUniforms m_pointU;

    VertexArray m_meshVao;
    Buffer m_meshVertices;
    Buffer m_meshIndices;
    std::size_t m_meshVertexBytes = 0, m_meshIndexBytes = 0, m_indexCount = 0, m_vertexCount = 0;
    std::size_t m_lastSurfaceUpload = 0;

    Instances m_lines[static_cast<int>(SurfaceLines::Count)];
    Instances m_netLines;
    Instances m_netPoints;
};

}  // namespace curvedit::render
