#!/usr/bin/env bash
# Set-up (scripts/setup.sh), then open the editor on a bundled example (or the given file).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build="${CURVEDIT_BUILD_DIR:-build}"
exe="$(find "$build" -maxdepth 3 -name curvedit -type f -perm -u+x | head -n 1)"
[ -n "$exe" ] || { echo "edit: the curvedit executable was not built" >&2; exit 1; }
exec "$exe" "${1:-assets/examples/glyph.json}"
