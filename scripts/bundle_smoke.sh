#!/usr/bin/env bash
# Smoke test of the standalone bundle (make bundle-test; .ci/run after make test).
#
#   scripts/bundle_smoke.sh [BUNDLE_DIR] [INSTALLED_PHOTOTHEO]
#
# The bundle runs in a clean environment: env -i with only PATH=/usr/bin:/bin, HOME an empty
# temporary folder (or no HOME at all) and QT_QPA_PLATFORM=offscreen, so nothing of the build's
# virtualenv can help it. Checked:
#   1. `phototheo solve SAMPLE --json` prints exactly what the installed program prints, with the
#      same exit code, for every bundled sample, from a folder named with spaces and Cyrillic;
#      the report (PDF with its fonts embedded, HTML, XLSX) is written, and `phototheo gsi`
#      prints what the installed program prints, and `phototheo surface` of the surface
#      sample writes its DEM, cloud and contours with the installed program's numbers;
#   2. `phototheo gui SAMPLE --screenshot out.png` writes a valid, non-trivial PNG;
#   3. a copy of the bundle in a read-only folder named with spaces and Cyrillic, started
#      without HOME (as an unprivileged user when run as root, since root ignores read-only
#      permissions), solves, takes the screenshot and says where it keeps its data;
#   4. `install-desktop` from the bundle writes an Exec line that starts that bundle, and
#      `install-desktop --remove` leaves nothing behind.
set -euo pipefail

BUNDLE=$(cd "${1:-dist/phototheo}" && pwd)
INSTALLED=${2:-.venv/bin/phototheo}
PYTHON=${PYTHON:-$(dirname "$INSTALLED")/python}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
[ -x "$BUNDLE/phototheo" ] || { echo "bundle_smoke: no $BUNDLE/phototheo (make bundle)" >&2; exit 2; }

WORK=$(mktemp -d)
chmod 755 "$WORK"  # the unprivileged user of step 3 reads the copies in here
cleanup() { chmod -R u+w "$WORK" 2>/dev/null || true; rm -rf "$WORK"; }
trap cleanup EXIT
FAILED=0
fail() { echo "FAIL: $*" >&2; FAILED=1; }
ok() { echo "ok:   $*"; }

clean_env() {  # clean_env HOME_DIR CMD... (HOME_DIR "-" for no HOME at all)
    local home=$1; shift
    if [ "$home" = "-" ]; then
        env -i PATH=/usr/bin:/bin QT_QPA_PLATFORM=offscreen "$@"
    else
        env -i PATH=/usr/bin:/bin HOME="$home" QT_QPA_PLATFORM=offscreen "$@"
    fi
}

check_png() {  # check_png FILE: a PNG of the window's size with more than a handful of colours
    "$PYTHON" - "$1" <<'EOF'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, w = 8, b"", 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
assert w >= 800 and h >= 500, f"only {w}x{h}"
assert depth == 8 and ctype in (2, 6), f"unexpected PNG type {depth}/{ctype}"
raw, bpp = zlib.decompress(idat), 3 if ctype == 2 else 4
stride = w * bpp + 1
colours = {raw[r * stride + 1 + c * bpp: r * stride + 1 + (c + 1) * bpp]
           for r in range(0, h, 7) for c in range(0, w, 5)}
# the filter bytes make this a rough count; a blank or one-colour window has a few only
assert len(colours) > 50, f"only {len(colours)} distinct values: a blank window?"
print(f"{w}x{h}, {len(data) // 1024} KiB")
EOF
}

SAMPLES="$WORK/Полевые данные 2026"
mkdir -p "$SAMPLES"
# every sample with what it refers to (a field book's scans lie beside it)
find "$ROOT/resources/samples" -maxdepth 1 -type f ! -name "*.py" ! -name "*.truth.json" \
    -exec cp {} "$SAMPLES/" \;
chmod -R a+rX "$SAMPLES"

echo "bundle: $BUNDLE ($(du -sh "$BUNDLE" | cut -f1) unpacked)"

# 1. the same answers as the installed program, run in the same clean environment: a variable
#    such as OPENBLAS_CORETYPE picks other BLAS kernels, and the last digits follow them
for sample in "$SAMPLES"/*.csv "$SAMPLES"/*.phototheo; do
    name=$(basename "$sample")
    set +e
    clean_env "$(mktemp -d "$WORK/home.XXXX")" "$INSTALLED" solve "$sample" --json > "$WORK/want.json" 2> "$WORK/want.err"; want=$?
    home=$(mktemp -d "$WORK/home.XXXX")  # an empty HOME for every run
    clean_env "$home" "$BUNDLE/phototheo" solve "$sample" --json \
        > "$WORK/got.json" 2> "$WORK/got.err"; got=$?
    set -e
    if [ "$want" != "$got" ]; then
        fail "solve $name: exit $got, the installed program $want ($(head -c 300 "$WORK/got.err"))"
    elif ! cmp -s "$WORK/want.json" "$WORK/got.json"; then
        fail "solve $name --json differs from the installed program's"
        diff "$WORK/want.json" "$WORK/got.json" | head -20 >&2 || true
    elif [ ! -s "$WORK/got.json" ]; then
        fail "solve $name printed nothing"
    else
        ok "solve $name --json equals the installed program's (exit $got)"
    fi
done
# the report: PDF through Qt (fonts from matplotlib's data, plots through QtSvg), HTML, XLSX
if clean_env "$(mktemp -d "$WORK/home.XXXX")" "$BUNDLE/phototheo" solve \
        "$SAMPLES/example.phototheo" --report "$WORK/отчёт 1.pdf" --xlsx "$WORK/tables.xlsx" \
        --lang ru > /dev/null 2> "$WORK/report.err" \
        && clean_env "$(mktemp -d "$WORK/home.XXXX")" "$BUNDLE/phototheo" solve \
        "$SAMPLES/example.phototheo" --report "$WORK/report.html" > /dev/null 2>> "$WORK/report.err" \
        && [ "$(head -c 5 "$WORK/отчёт 1.pdf")" = "%PDF-" ] \
        && [ "$(stat -c %s "$WORK/отчёт 1.pdf")" -gt 20000 ] \
        && grep -aq "DejaVu" "$WORK/отчёт 1.pdf" \
        && [ "$(head -c 2 "$WORK/tables.xlsx")" = "PK" ] \
        && grep -q "<svg" "$WORK/report.html"; then
    ok "solve --report .pdf/.html and --xlsx ($(( $(stat -c %s "$WORK/отчёт 1.pdf") / 1024 )) KiB PDF)"
else
    fail "the report: $(tail -3 "$WORK/report.err")"
fi

# the other commands that read files answer the same too (when the program has them)
if "$INSTALLED" gsi --help > /dev/null 2>&1; then
    for gsi in "$SAMPLES"/*_L.gsi; do
        set +e
        clean_env "$(mktemp -d "$WORK/home.XXXX")" "$INSTALLED" gsi "$gsi" --station L --ref-azimuth 73.5 > "$WORK/want.csv" 2>&1; want=$?
        clean_env "$(mktemp -d "$WORK/home.XXXX")" "$BUNDLE/phototheo" gsi "$gsi" --station L \
            --ref-azimuth 73.5 > "$WORK/got.csv" 2>&1; got=$?
        set -e
        if [ "$want" = "$got" ] && [ -s "$WORK/got.csv" ] && cmp -s "$WORK/want.csv" "$WORK/got.csv"; then
            ok "gsi $(basename "$gsi") prints what the installed program prints (exit $got)"
        else
            fail "gsi $(basename "$gsi"): exit $got (installed $want): $(head -c 300 "$WORK/got.csv")"
        fi
    done
fi
# the commands that carry scipy into the bundle: the marks found and the points matched
for cmd in "fiducials" "match"; do
    sample="$SAMPLES/scanned_pair.csv"
    set +e
    clean_env "$(mktemp -d "$WORK/home.XXXX")" "$INSTALLED" $cmd "$sample" --json > "$WORK/want.json" 2> "$WORK/want.err"; want=$?
    clean_env "$(mktemp -d "$WORK/home.XXXX")" "$BUNDLE/phototheo" $cmd "$sample" --json \
        > "$WORK/got.json" 2> "$WORK/got.err"; got=$?
    set -e
    if [ "$want" = "$got" ] && [ -s "$WORK/got.json" ] && cmp -s "$WORK/want.json" "$WORK/got.json"; then
        ok "$cmd scanned_pair.csv prints what the installed program prints (exit $got)"
    else
        fail "$cmd scanned_pair.csv: exit $got (installed $want): $(head -c 300 "$WORK/got.err")"
    fi
done
# the surface (§15): OpenCV, contourpy, pyproj, tifffile and laspy in the bundle
set +e
clean_env "$(mktemp -d "$WORK/home.XXXX")" "$INSTALLED" surface "$SAMPLES/surface_pair.csv" --cell 10 --crs EPSG:32632 --json \
    > "$WORK/want.json" 2> "$WORK/want.err"; want=$?
clean_env "$(mktemp -d "$WORK/home.XXXX")" "$BUNDLE/phototheo" surface \
    "$SAMPLES/surface_pair.csv" --cell 10 --crs EPSG:32632 --json -o "$WORK/dem.tif" \
    --cloud "$WORK/pts.las" --contours 10 --contours-out "$WORK/plan.dxf" \
    > "$WORK/got.json" 2> "$WORK/got.err"; got=$?
set -e
if [ "$want" = "$got" ] && [ "$got" = 0 ] && [ -s "$WORK/dem.tif" ] && [ -s "$WORK/pts.las" ] \
        && [ -s "$WORK/plan.dxf" ] && "$PYTHON" - "$WORK/want.json" "$WORK/got.json" <<'EOF'
import json, sys
want, got = (json.load(open(p))["surface"] for p in sys.argv[1:])
keys = ("points", "cells", "coverage")
assert {k: want[k] for k in keys} == {k: got[k] for k in keys}, (want, got)
EOF
then
    ok "surface surface_pair.csv: the installed program's DEM, with its GeoTIFF, LAS and DXF"
else
    fail "surface surface_pair.csv: exit $got (installed $want): $(head -c 300 "$WORK/got.err")"
fi
mkdir -p "$WORK/home1"

# 2. the window's picture
if clean_env "$WORK/home1" "$BUNDLE/phototheo" gui "$SAMPLES/example.phototheo" \
        --screenshot "$WORK/out.png" 2> "$WORK/gui.err" && info=$(check_png "$WORK/out.png"); then
    ok "gui --screenshot wrote a PNG ($info)"
else
    fail "gui --screenshot: $(tail -3 "$WORK/gui.err")"
fi

# the Russian window (our catalogue and Qt's own from the bundle) is not the English one
if clean_env "$WORK/home1" "$BUNDLE/phototheo" gui "$SAMPLES/example.phototheo" --lang ru \
        --screenshot "$WORK/ru.png" 2> "$WORK/gui.err" && check_png "$WORK/ru.png" > /dev/null \
        && ! cmp -s "$WORK/out.png" "$WORK/ru.png"; then
    ok "gui --lang ru --screenshot differs from the English window"
else
    fail "gui --lang ru: the same picture as in English, or: $(tail -3 "$WORK/gui.err")"
fi

# 3. read-only folder with spaces and Cyrillic, no HOME
RO="$WORK/Программы только чтение/Photo Theo"
mkdir -p "$RO"
cp -a "$BUNDLE/." "$RO/"
chmod -R a+rX,a-w "$RO"
OUT="$WORK/вывод"
mkdir -p "$OUT"
chmod 777 "$OUT"
AS=()
if [ "$(id -u)" = 0 ]; then
    AS=(setpriv --reuid=65534 --regid=65534 --clear-groups)  # nobody: read-only means it
fi
set +e
"${AS[@]}" env -i PATH=/usr/bin:/bin QT_QPA_PLATFORM=offscreen \
    "$RO/phototheo" solve "$SAMPLES/general_pair.csv" --json > "$OUT/ro.json" 2> "$OUT/ro.err"
ro=$?
clean_env "$(mktemp -d "$WORK/home.XXXX")" "$INSTALLED" solve "$SAMPLES/general_pair.csv" --json > "$OUT/want.json" 2>/dev/null
"${AS[@]}" env -i PATH=/usr/bin:/bin QT_QPA_PLATFORM=offscreen \
    "$RO/phototheo" gui "$SAMPLES/general_pair.csv" --screenshot "$OUT/ro.png" 2> "$OUT/gui.err"
rg=$?
"${AS[@]}" env -i PATH=/usr/bin:/bin QT_QPA_PLATFORM=offscreen \
    "$RO/phototheo" --version --verbose > "$OUT/version.txt" 2>&1
rv=$?
set -e
if [ "$ro" = 0 ] && cmp -s "$OUT/want.json" "$OUT/ro.json"; then
    ok "read-only folder, no HOME${AS:+, as nobody}: solve --json equals the installed program's"
else
    fail "read-only folder, no HOME: solve exit $ro: $(head -c 300 "$OUT/ro.err")"
fi
if [ "$rg" = 0 ] && info=$(check_png "$OUT/ro.png") \
        && grep -q "keeps its data under" "$OUT/gui.err"; then
    ok "read-only folder, no HOME: gui --screenshot ($info); it says: $(grep -o 'PhotoTheo keeps.*' "$OUT/gui.err")"
else
    fail "read-only folder, no HOME: gui exit $rg: $(tail -3 "$OUT/gui.err")"
fi
if [ "$rv" = 0 ] && grep -q "recovery" "$OUT/version.txt" && grep -q "(bundle)" "$OUT/version.txt"; then
    ok "read-only folder, no HOME: --version --verbose names the data folders"
    sed 's/^/      /' "$OUT/version.txt"
else
    fail "--version --verbose: $(tail -3 "$OUT/version.txt")"
fi
if [ -n "$(find "$RO" -newer "$OUT/want.json" -print -quit)" ]; then
    fail "the bundle wrote into its own folder"
fi
if [ "${#AS[@]}" != 0 ]; then  # the home the unprivileged user was given in the temp folder
    home=$(sed -n 's/.*PhotoTheo keeps its data under //p' "$OUT/gui.err" | head -1)
    case "$home" in /tmp/phototheo-*) rm -rf "$home" ;; esac
fi

# 4. desktop integration from the bundle: the Exec line starts this bundle
XDG="$WORK/xdg data"
mkdir -p "$WORK/home2"
if clean_env "$WORK/home2" env XDG_DATA_HOME="$XDG" "$RO/phototheo" install-desktop \
        > "$WORK/desk.out" 2>&1; then
    exec_line=$(sed -n 's/^Exec=//p' "$XDG/applications/phototheo.desktop")
    # a desktop entry's string escapes first (\\ -> \), then the Exec quoting (shell-like)
    # shellcheck disable=SC2016
    mapfile -t argv < <("$PYTHON" -c 'import shlex, sys
line = sys.argv[1].replace("\\\\", "\\")
for a in shlex.split(line):
    print(a)' "$exec_line")
    cmd=()
    for a in "${argv[@]}"; do
        if [ "$a" = "%f" ]; then cmd+=("$SAMPLES/example.phototheo"); else cmd+=("$a"); fi
    done
    if [ "${cmd[0]}" = "$RO/phototheo" ] && clean_env "$WORK/home2" "${cmd[@]}" \
            --screenshot "$WORK/desk.png" 2>/dev/null && check_png "$WORK/desk.png" >/dev/null; then
        ok "install-desktop: Exec=$exec_line opens a project"
    else
        fail "install-desktop: Exec=$exec_line did not open the project"
    fi
    clean_env "$WORK/home2" env XDG_DATA_HOME="$XDG" "$RO/phototheo" install-desktop --remove \
        > /dev/null 2>&1 || fail "install-desktop --remove failed"
    left=$(find "$XDG" -type f | head -5)
    if [ -z "$left" ]; then ok "install-desktop --remove left nothing"; else fail "left: $left"; fi
else
    fail "install-desktop: $(tail -3 "$WORK/desk.out")"
fi

if [ "$FAILED" != 0 ]; then
    echo "bundle smoke test FAILED" >&2
    exit 1
fi
echo "bundle smoke test passed in ${SECONDS} s"
