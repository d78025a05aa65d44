// The document subcommands of `curvedit`: sample, export, import and check (issue 4 section 6),
// registered on the CLI11 app that main() owns.
#pragma once
#include <CLI/CLI.hpp>

#include <iostream>

namespace curvedit::app {

/// Registers `sample`, `export`, `import` and `check` on app. Each runs from its CLI11 callback
/// during app.parse(), prints its result to out and any failure as one line to err, and stores its
/// exit code in exitCode: 0 success, 1 bad input (unreadable or invalid document, no such curve,
/// a tolerance the curve cannot honour). A usage error (an unknown option, --count with
/// --tolerance, neither of them) is thrown as a CLI::ParseError like CLI11's own, for main to
/// turn into exit code 2. exitCode is left as it was when no document command ran, so main does:
///     int documentExit = -1;
///     addDocumentCommands(cli, documentExit);
///     ... cli.parse(argc, argv) ...
///     if (documentExit >= 0) return documentExit;
void addDocumentCommands(CLI::App& app, int& exitCode, std::ostream& out = std::cout, std::ostream& err = std::cerr);

}  // namespace curvedit::app
