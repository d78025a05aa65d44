// `curvedit sample | export | import | check`: thin shells over io and core. All numbers are
// printed in their shortest round-trip form, so that a script reads back the very same doubles.
#include "app/cli_document_commands.h"

#include "core/continuity.h"
#include "core/curve.h"
#include "core/flatten.h"
#include "core/hull.h"
#include "core/number_format.h"
#include "io/json_format.h"
#include "io/svg_export.h"
#include "io/svg_import.h"
#include "model/joints.h"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace curvedit::app {
namespace {

// A curve's name as the terminal should show it: in quotes, with control characters escaped as
// JSON escapes them (a NUL or a line break would split the report) and the bidirectional
// overrides too (U+202A-U+202E, U+2066-U+2069 reorder what follows on the screen).
std::string quotedName(const std::string& name) {
    std::string out = nlohmann::json(name).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    static const char* const kBidi[][2] = {{"\xE2\x80\xAA", "\\u202a"}, {"\xE2\x80\xAB", "\\u202b"},
                                           {"\xE2\x80\xAC", "\\u202c"}, {"\xE2\x80\xAD", "\\u202d"},
                                           {"\xE2\x80\xAE", "\\u202e"}, {"\xE2\x81\xA6", "\\u2066"},
                                           {"\xE2\x81\xA7", "\\u2067"}, {"\xE2\x81\xA8", "\\u2068"},
                                           {"\xE2\x81\xA9", "\\u2069"}};
    for (const auto& [raw, escaped] : kBidi)
        for (std::size_t at = out.find(raw); at != std::string::npos; at = out.find(raw, at + 6))
            out.replace(at, 3, escaped);
    return out;
}

std::string num(double x) { return core::formatNumber(x == 0.0 ? 0.0 : x); }

/// Options of all four commands; kept alive by the callbacks that share them.
struct Settings {
    std::string file;
    std::string output;
    std::string curve;
    std::optional<int> count;
    std::optional<double> tolerance;
    std::string format = "csv";
    std::string arcs = "nurbs";
    bool controlPolygons = false;
    bool controlPoints = false;
};

/// The curve named NAME, else the one at INDEX (0-based), else an error listing the curves.
core::Result<std::size_t> findCurve(const model::Document& doc, const std::string& file, const std::string& wanted) {
    if (doc.curves.empty()) return core::makeError(file + ": the document has no curves");
    if (wanted.empty()) return std::size_t{0};
    const std::size_t byName = model::findCurve(doc, wanted);
    if (byName < doc.curves.size()) return byName;
    std::size_t index = 0;
    const auto [end, ec] = std::from_chars(wanted.data(), wanted.data() + wanted.size(), index);
    if (ec == std::errc() && end == wanted.data() + wanted.size() && index < doc.curves.size()) return index;
    std::string names;
    for (std::size_t i = 0; i < doc.curves.size() && i < 10; ++i) names += (i ? ", " : "") + std::to_string(i) + " " + quotedName(doc.curves[i].name);
    if (doc.curves.size() > 10) names += ", ...";
    return core::makeError(file + ": no curve named or numbered \"" + wanted + "\" (the curves: " + names + ")");
}

struct Vertex {
    core::Vec2 p;
    double t;
};

int runSample(const Settings& s, std::ostream& out, std::ostream& err) {
    auto doc = io::loadDocument(s.file);
    if (!doc.ok()) return err << "curvedit sample: " << doc.error().message << "\n", 1;
    auto index = findCurve(doc.value(), s.file, s.curve);
    if (!index.ok()) return err << "curvedit sample: " << index.error().message << "\n", 1;
    const model::CurveEntry& entry = doc->curves[index.value()];
    auto curve = core::makeCurve(entry.spec);
    if (!curve.ok()) return err << "curvedit sample: " << s.file << ": " << curve.error().message << "\n", 1;

    std::vector<Vertex> vertices;
    if (s.count) {
        // N+1 exact evaluations at uniformly spaced t; the last one exactly at the domain's end.
        const core::Interval d = curve->domain();
        const int n = *s.count;
        for (int i = 0; i <= n; ++i) {
            const double t = i == n ? d.t1 : d.t0 + (d.t1 - d.t0) * (static_cast<double>(i) / n);
            vertices.push_back({curve->point(t), t});
        }
    } else {
        auto polyline = core::flatten(curve.value(), *s.tolerance);
        if (!polyline.ok()) return err << "curvedit sample: " << s.file << ": curve " << quotedName(entry.name) << ": " << polyline.error().message << "\n", 1;
        for (std::size_t i = 0; i < polyline->points.size(); ++i) vertices.push_back({polyline->points[i], polyline->params[i]});
    }

    std::string text;
    if (s.format == "csv") {
        text = "x,y,t\n";
        for (const Vertex& v : vertices) text += num(v.p.x) + "," + num(v.p.y) + "," + num(v.t) + "\n";
    } else {
        const std::string name = quotedName(entry.name);
        text = "{\"curve\": " + name + ", \"columns\": [\"x\", \"y\", \"t\"], \"vertices\": [";
        for (std::size_t i = 0; i < vertices.size(); ++i)
            text += (i ? ",\n  [" : "\n  [") + num(vertices[i].p.x) + ", " + num(vertices[i].p.y) + ", " + num(vertices[i].t) + "]";
        text += "\n]}\n";
    }
    out << text;
    return 0;
}

int runExport(const Settings& s, std::ostream&, std::ostream& err) {
    auto doc = io::loadDocument(s.file);
    if (!doc.ok()) return err << "curvedit export: " << doc.error().message << "\n", 1;
    io::SvgExportOptions options;
    if (s.tolerance) options.tolerance = *s.tolerance;
    options.controlPolygons = s.controlPolygons;
    options.controlPoints = s.controlPoints;
    if (auto r = io::exportSvgFile(doc.value(), s.output, options); !r.ok())
        return err << "curvedit export: " << r.error().message << "\n", 1;
    return 0;
}

int runImport(const Settings& s, std::ostream&, std::ostream& err) {
    io::SvgImportOptions options;
    options.arcsAsNurbs = s.arcs == "nurbs";
    if (s.tolerance) options.tolerance = *s.tolerance;
    auto doc = io::importSvgFile(s.file, options);
    if (!doc.ok()) return err << "curvedit import: " << doc.error().message << "\n", 1;
    if (doc->curves.empty()) return err << "curvedit import: " << s.file << ": no path with anything drawn in it\n", 1;
    if (auto r = io::saveDocument(doc.value(), s.output); !r.ok()) return err << "curvedit import: " << r.error().message << "\n", 1;
    return 0;
}

int runCheck(const Settings& s, std::ostream& out, std::ostream& err) {
    auto doc = io::loadDocument(s.file);
    if (!doc.ok()) return err << "curvedit check: " << doc.error().message << "\n", 1;
    std::string text = s.file + ": valid curvedit document, " + core::counted(doc->curves.size(), "curve") + "\n";
    for (std::size_t i = 0; i < doc->curves.size(); ++i) {
        const model::CurveEntry& entry = doc->curves[i];
        auto curve = core::makeCurve(entry.spec);  // loadDocument has validated it: cannot fail
        if (!curve.ok()) return err << "curvedit check: " << s.file << ": " << curve.error().message << "\n", 1;
        const core::Curve& c = curve.value();
        const std::size_t segments = c.segmentCount();
        text += "curve " + std::to_string(i) + " " + quotedName(entry.name) + ": " + core::toString(c.type()) + (c.closed() ? " (closed)" : "") +
                ", degree " + std::to_string(c.degree()) + ", domain [" + num(c.domain().t0) + ", " + num(c.domain().t1) + "], " +
                core::counted(segments, "segment") + "\n";
        if (const std::string idle = core::describeIdleControls(c); !idle.empty()) text += "  " + idle + "\n";
        const auto joints = core::analyzeContinuity(c);
        if (joints.empty()) text += "  joints: none\n";
        for (const auto& j : joints) text += "  joint " + core::describeContinuity(j) + "\n";
        if (entry.spec.type == core::CurveType::Bezier) {
            const double extent = model::controlExtent(entry.spec);
            for (std::size_t j = 0; j < model::jointCount(entry.spec); ++j) {
                if (model::jointModeHolds(entry.spec, j, extent)) continue;
                text += "  joint " + std::to_string(j + 1) + " misses its mode (" + core::toString(model::jointMode(entry.spec, j)) +
                        ") by " + num(model::jointModeMiss(entry.spec, j)) + " units: kept as written; a drag of a handle makes it hold\n";
            }
        }
        // Rounding tolerance: 1e-9 of the curve's size, as hull.h suggests.
        double size = 0.0;
        for (const core::Vec2 p : entry.spec.points) size = std::max({size, std::abs(p.x), std::abs(p.y)});
        const auto hull = core::checkCurveInHull(c, 1e-9 * std::max(size, 1.0));
        if (hull.inside) {
            text += "  inside its control hull: yes\n";
        } else {
            text += "  inside its control hull: no, up to " + num(hull.maxOutsideDistance) + " units outside (at t = " +
                    num(hull.maxOutsideT) + "), leaving it first at t = " + num(hull.firstExitT.value_or(hull.maxOutsideT)) + "\n";
        }
    }
    out << text;
    return 0;
}

using Runner = int (*)(const Settings&, std::ostream&, std::ostream&);

void onRun(CLI::App* command, const std::shared_ptr<Settings>& settings, Runner run, int& exitCode, std::ostream& out,
           std::ostream& err) {
    command->callback([settings, run, &exitCode, &out, &err] { exitCode = run(*settings, out, err); });
}

}  // namespace

void addDocumentCommands(CLI::App& app, int& exitCode, std::ostream& out, std::ostream& err) {
    auto settings = std::make_shared<Settings>();

    CLI::App* sample = app.add_subcommand("sample", "Print the vertices of one curve: exact points at uniform t (--count) or the adaptive polyline (--tolerance)");
    sample->add_option("file", settings->file, "curvedit JSON document")->required();
    sample->add_option("--curve", settings->curve, "NAME or 0-based INDEX of the curve (default: the first)");
    CLI::Option* count = sample->add_option("--count", settings->count, "N: print N+1 points at uniformly spaced t over the whole domain")
                             ->check(CLI::Range(1, 100'000'000));
    CLI::Option* tolerance = sample->add_option("--tolerance", settings->tolerance, "EPS: the adaptive polyline within EPS document units")
                                 ->check(CLI::PositiveNumber);
    count->excludes(tolerance);
    sample->add_option("--format", settings->format, "csv (header x,y,t) or json")->check(CLI::IsMember({"csv", "json"}));
    sample->callback([settings, &exitCode, &out, &err] {
        if (!settings->count && !settings->tolerance) throw CLI::RequiredError("sample needs --count N or --tolerance EPS");
        exitCode = runSample(*settings, out, err);
    });

    CLI::App* exportCmd = app.add_subcommand("export", "Write the document as SVG 1.1 (exact for polynomial curves of degree <= 3)");
    exportCmd->add_option("file", settings->file, "curvedit JSON document")->required();
    exportCmd->add_option("-o,--output", settings->output, "SVG file to write")->required();
    exportCmd->add_option("--tolerance", settings->tolerance, "EPS: how far approximated curves (NURBS, degree > 3) may stray, default 0.01")
        ->check(CLI::PositiveNumber);
    exportCmd->add_flag("--control-polygons", settings->controlPolygons, "Add a layer with the control polygons");
    exportCmd->add_flag("--control-points", settings->controlPoints, "Add a layer with the control points");
    onRun(exportCmd, settings, runExport, exitCode, out, err);

    CLI::App* importCmd = app.add_subcommand("import", "Turn the paths of an SVG file into a curvedit JSON document");
    importCmd->add_option("file", settings->file, "SVG file")->required();
    importCmd->add_option("-o,--output", settings->output, "curvedit JSON document to write")->required();
    importCmd->add_option("--arcs", settings->arcs, "nurbs (exact, default) or cubic (within --tolerance)")->check(CLI::IsMember({"nurbs", "cubic"}));
    importCmd->add_option("--tolerance", settings->tolerance, "EPS for arcs as cubics, default 0.01")->check(CLI::PositiveNumber);
    onRun(importCmd, settings, runImport, exitCode, out, err);

    CLI::App* check = app.add_subcommand("check", "Validate a document; print each curve's type, degree, domain, segments, joint continuity and hull containment");
    check->add_option("file", settings->file, "curvedit JSON document")->required();
    onRun(check, settings, runCheck, exitCode, out, err);
}

}  // namespace curvedit::app
