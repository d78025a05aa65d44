#!/usr/bin/env bash
# Exported SVG as other programs see it: every example goes through `curvedit export`, must be
# well-formed XML (xmllint), and is drawn by headless Chromium (and by Inkscape when installed).
# The picture is then held against the curve itself: the points of `curvedit sample --tolerance`
# are mapped through the SVG's viewBox (and its y flip) into the screenshot's pixels, and
#  - no ink lies away from the curve: every pixel darker than the background by more than the
#    fuzz has its centre within half the stroke width + 1 px of the sampled curve;
#  - the curve is really drawn: along the curve in steps of half a pixel, at least 99% of the
#    places have an ink pixel centre within 1 px (a pixel grid always has one within 0.71 px).
# The sample tolerance (0.01 units, about 0.01 px here) is far below both.
# Usage: svg_browser.sh CURVEDIT EXAMPLES_DIR OUTDIR     (exit 77: skipped, chromium missing)
set -u
BIN=$1 EXAMPLES=$2 OUT=$3
SAMPLE_TOLERANCE=0.01
SLACK_PX=1          # how far outside the stroke an ink pixel centre may lie
COVER_PX=1          # how near an ink pixel centre must be to each place on the curve
MIN_COVERAGE=0.99
FUZZ=30%            # colours nearer white than this are background (anti-aliasing fringes)

for tool in chromium xmllint convert; do
    command -v "$tool" > /dev/null || { echo "SKIP: $tool is not installed (apt-get install chromium libxml2-utils imagemagick)"; exit 77; }
done
have_inkscape=0
command -v inkscape > /dev/null && have_inkscape=1
[ "$have_inkscape" = 1 ] || echo "note: inkscape is not installed, only Chromium draws the SVG"
mkdir -p "$OUT"
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
# Chromium and Inkscape keep profiles and caches under HOME: a private one per run.
export HOME="$OUT/home" XDG_CONFIG_HOME="$OUT/home/.config" XDG_CACHE_HOME="$OUT/home/.cache"
mkdir -p "$HOME"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# attr FILE XPATH: one attribute's text (namespace-free match on element names).
attr() { xmllint --xpath "string($2)" "$1" 2> /dev/null; }

# browser SVG PNG W H: Chromium's screenshot of the SVG opened as a page of W x H CSS pixels.
# Its stderr carries dbus and GPU warnings on a headless machine; only the PNG counts.
browser() {
    rm -f "$2"
    timeout 90 chromium --headless --disable-gpu --no-sandbox --hide-scrollbars --no-first-run \
        --user-data-dir="$OUT/home/chromium" --window-size="$3,$4" --screenshot="$2" \
        "file://$1" > "$2.log" 2>&1
    [ -s "$2" ] || { echo "chromium wrote no picture for $1:"; tail -5 "$2.log"; return 1; }
}

# inkscape_png SVG PNG: Inkscape's export of the page at 96 dpi (one user unit per pixel here).
inkscape_png() {
    rm -f "$2"
    timeout 90 inkscape --export-type=png --export-filename="$2" --export-area-page \
        --export-background=white --export-background-opacity=1 "$1" > "$2.log" 2>&1
    [ -s "$2" ] || { echo "inkscape wrote no picture for $1:"; tail -5 "$2.log"; return 1; }
}

# compare_curve PNG SVG POINTS.csv: the two checks above. POINTS.csv holds "curve,x,y" rows in
# document units, one polyline per curve index. Prints a summary; fails when a check fails.
compare_curve() {
    local png=$1 svg=$2 points=$3
    local vb w h stroke
    vb=$(attr "$svg" '/*[local-name()="svg"]/@viewBox')
    w=$(attr "$svg" '/*[local-name()="svg"]/@width')
    h=$(attr "$svg" '/*[local-name()="svg"]/@height')
    stroke=$(attr "$svg" '//*[local-name()="g"][@id="curves"]/@stroke-width')
    local size
    size=$(identify -format '%w %h' "$png")
    convert "$png" -alpha off -fuzz "$FUZZ" -transparent white sparse-color:- | tr ' ' '\n' > "$png.ink"
    awk -F, -v vb="$vb" -v w="$w" -v h="$h" -v stroke="$stroke" -v size="$size" \
        -v slack="$SLACK_PX" -v cover="$COVER_PX" -v minCoverage="$MIN_COVERAGE" -v name="$png" '
    function mapx(x) { return ox + (x - vbx) * s }
    function mapy(y) { return oy + (ySum - y - vby) * s }  # export: y_svg = y0 + y1 - y
    function segdist(px, py, ax, ay, bx, by,   dx, dy, l2, u) {
        dx = bx - ax; dy = by - ay; l2 = dx * dx + dy * dy
        u = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0
        u = u < 0 ? 0 : u > 1 ? 1 : u
        dx = ax + u * dx - px; dy = ay + u * dy - py
        return sqrt(dx * dx + dy * dy)
    }
    # Marks every pixel whose centre is within r of segment a-b in set (near or ink-probe).
    function mark(ax, ay, bx, by, r,   i, j, i0, i1, j0, j1) {
        i0 = int((ax < bx ? ax : bx) - r - 1); i1 = int((ax > bx ? ax : bx) + r + 1)
        j0 = int((ay < by ? ay : by) - r - 1); j1 = int((ay > by ? ay : by) + r + 1)
        for (i = i0; i <= i1; i++) for (j = j0; j <= j1; j++)
            if (segdist(i + 0.5, j + 0.5, ax, ay, bx, by) <= r) near[i "," j] = 1
    }
    BEGIN {
        split(vb, v, /[ ,]+/); vbx = v[1]; vby = v[2]; vbw = v[3]; vbh = v[4]
        split(size, p, " "); pw = p[1]; ph = p[2]
        if (!(vbw > 0 && vbh > 0 && w > 0 && h > 0 && stroke > 0)) { print name ": bad SVG box: viewBox=" vb " width=" w " height=" h " stroke-width=" stroke; exit 2 }
        ySum = 2 * vby + vbh
        # preserveAspectRatio xMidYMid meet: uniform scale, centred (here w, h equal the viewBox).
        s = w / vbw < h / vbh ? w / vbw : h / vbh
        ox = (w - vbw * s) / 2; oy = (h - vbh * s) / 2
        radius = stroke * s / 2 + slack
    }
    FNR == 1 { file++ }
    file == 1 {  # the curve polylines
        c = $1; x = mapx($2); y = mapy($3)
        if (c in lastx) { n++; ax[n] = lastx[c]; ay[n] = lasty[c]; bx[n] = x; by[n] = y }
        lastx[c] = x; lasty[c] = y; points++
        next
    }
    file == 2 && NF >= 2 { inkx[++inks] = $1; inky[inks] = $2; ink[$1 "," $2] = 1 }
    END {
        if (points < 2) { print name ": no curve points"; exit 2 }
        for (k = 1; k <= n; k++) mark(ax[k], ay[k], bx[k], by[k], radius)
        stray = 0
        for (k = 1; k <= inks; k++) if (!((inkx[k] "," inky[k]) in near)) {
            if (stray < 5) printf "  stray ink at pixel (%d, %d)\n", inkx[k], inky[k]
            stray++
        }
        # Coverage: places every half pixel along each segment, an ink centre within cover.
        places = 0; covered = 0
        for (k = 1; k <= n; k++) {
            len = sqrt((bx[k] - ax[k]) ^ 2 + (by[k] - ay[k]) ^ 2)
            steps = int(len / 0.5) + 1
            for (q = 0; q < steps; q++) {
                u = q / steps; x = ax[k] + u * (bx[k] - ax[k]); y = ay[k] + u * (by[k] - ay[k])
                places++; hit = 0
                for (i = int(x - cover - 1); i <= int(x + cover + 1) && !hit; i++)
                    for (j = int(y - cover - 1); j <= int(y + cover + 1) && !hit; j++)
                        if ((i "," j) in ink && (i + 0.5 - x) ^ 2 + (j + 0.5 - y) ^ 2 <= cover * cover) hit = 1
                if (hit) covered++; else if (places - covered <= 3) printf "  no ink near (%.1f, %.1f)\n", x, y
            }
        }
        coverage = places ? covered / places : 0
        printf "%s: %dx%d px, %d ink pixels, %d farther than %.2f px from the curve, coverage %.4f of %d places\n",
               name, pw, ph, inks, stray, radius, coverage, places
        exit !(stray == 0 && coverage >= minCoverage && inks > 0)
    }' "$points" "$png.ink"
}

# check_picture PNG SVG POINTS W H: the PNG has the page size and shows the curve.
check_picture() {
    local got
    got=$(identify -format '%wx%h' "$1" 2> /dev/null)
    [ "$got" = "$4x$5" ] || { fail "$1 is ${got:-not a picture}, expected $4x$5"; return; }
    compare_curve "$1" "$2" "$3" || fail "$1 does not show the curve of $2"
}

checked=0
for example in "$EXAMPLES"/*.json; do
    name=$(basename "$example" .json)
    svg="$OUT/$name.svg"
    rm -f "$svg"
    "$BIN" export "$example" -o "$svg" 2> "$OUT/$name.export.err" || { fail "$name: export failed: $(cat "$OUT/$name.export.err")"; continue; }
    xmllint --noout "$svg" 2> "$OUT/$name.xmllint" || { fail "$name: not well-formed XML: $(head -3 "$OUT/$name.xmllint")"; continue; }
    [ "$(attr "$svg" '/*[local-name()="svg"]/@version')" = 1.1 ] || fail "$name: the root is not <svg version=\"1.1\">"

    # The curve: each curve's adaptive polyline, as "curve,x,y" rows.
    curves=$("$BIN" check "$example" | sed -n '1s/.*, \([0-9]*\) curves\{0,1\}$/\1/p')
    [ -n "$curves" ] && [ "$curves" -gt 0 ] || { fail "$name: curvedit check gave no curve count"; continue; }
    : > "$OUT/$name.points.csv"
    for ((c = 0; c < curves; c++)); do
        "$BIN" sample "$example" --curve "$c" --tolerance "$SAMPLE_TOLERANCE" > "$OUT/$name.sample.csv" ||
            fail "$name: curvedit sample --curve $c failed"
        awk -F, -v c="$c" 'NR > 1 { print c "," $1 "," $2 }' "$OUT/$name.sample.csv" >> "$OUT/$name.points.csv"
    done
    [ -s "$OUT/$name.points.csv" ] || { fail "$name: no sampled points"; continue; }

    # The page is the SVG's own size, so one user unit is one CSS pixel.
    W=$(attr "$svg" '/*[local-name()="svg"]/@width' | awk '{printf "%d", ($1 == int($1)) ? $1 : int($1) + 1}')
    H=$(attr "$svg" '/*[local-name()="svg"]/@height' | awk '{printf "%d", ($1 == int($1)) ? $1 : int($1) + 1}')
    if browser "$svg" "$OUT/$name.chromium.png" "$W" "$H"; then
        check_picture "$OUT/$name.chromium.png" "$svg" "$OUT/$name.points.csv" "$W" "$H"
    else
        fail "$name: chromium did not render the SVG"
    fi
    if [ "$have_inkscape" = 1 ]; then
        if inkscape_png "$svg" "$OUT/$name.inkscape.png"; then
            check_picture "$OUT/$name.inkscape.png" "$svg" "$OUT/$name.points.csv" "$W" "$H"
        else
            fail "$name: inkscape did not render the SVG"
        fi
    fi
    checked=$((checked + 1))
done
[ "$checked" -gt 0 ] || fail "no example found in $EXAMPLES"

# The checks must be able to fail: the first example with its curves moved 3 px to the right,
# as an export with a wrong offset would draw them, must be caught.
first=$(ls "$EXAMPLES"/*.json | head -1)
name=$(basename "$first" .json)
if [ -f "$OUT/$name.chromium.png" ]; then
    sed 's/<g id="curves"/<g transform="translate(3 0)" id="curves"/' "$OUT/$name.svg" > "$OUT/shifted.svg"
    read -r W H < <(identify -format '%w %h' "$OUT/$name.chromium.png")
    if ! grep -q 'translate(3 0)' "$OUT/shifted.svg"; then
        fail "could not make the shifted copy of $name.svg"
    elif ! browser "$OUT/shifted.svg" "$OUT/shifted.chromium.png" "$W" "$H"; then
        fail "chromium did not render shifted.svg"
    elif compare_curve "$OUT/shifted.chromium.png" "$OUT/shifted.svg" "$OUT/$name.points.csv" > "$OUT/shifted.txt"; then
        fail "a curve shifted by 3 px passed the comparison: $(tail -1 "$OUT/shifted.txt")"
    else
        echo "self-check: the curve shifted by 3 px is caught: $(tail -1 "$OUT/shifted.txt")"
    fi
fi
if [ "$failures" -gt 0 ]; then echo "svg_browser: $failures failure(s)"; exit 1; fi
echo "svg_browser: passed ($checked examples)"
exit 0
