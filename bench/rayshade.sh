#!/usr/bin/env bash
# glint against Rayshade 4.0 on Rayshade's own example scenes, single-threaded.
#
# Each complete example of crates/glint/tests/data/rayshade is rendered at the
# file's own settings as a whole process (parsing included) by
# `glint render NAME.ray --threads 1` (release build) and by Rayshade, the two
# alternating run by run so that machine noise hits both alike; ashtray's
# IMAGEFILE is the committed stand-in texture both take. Prints a Markdown
# table: the median wall time of each, the ratio Rayshade / glint (above 1:
# glint is faster), and how close glint's picture is to Rayshade's reference
# picture (tests/data/rayshade/reference), by `glint compare`: the share of
# pixels whose background/not-background classification agrees (at full
# resolution; the background is the file's own `background`, black if none)
# and the PSNR after a 4×4 box downsample, and the share of pixels alike
# (every channel within one level). The last two columns render once more
# with Rayshade's own sampler and random numbers (`--rayshade-sampling`,
# not timed): the share alike and the PSNR after a 4×4 downsample.
# docs/rayshade.md holds the table.
#
# Rayshade is $RAYSHADE if set. Otherwise it is built as
# ../shared/rayshade/peer/README.md says, into a temporary folder, from the
# extracted trees $RAYSHADE_SRC (cek/rayshade4) and $RAYSHADE_FULL
# (chipyards/rayshade, for its complete lex.l and yacc.y), or from shallow
# clones of those GitHub repositories when the two are not set.
#
# Usage: bench/rayshade.sh [--runs N] [--pictures DIR] [EXAMPLE...]
#   --runs N        runs of each renderer per example (default 5)
#   --pictures DIR  also write glint's pictures as DIR/NAME-glint.png and the
#                   reference beside each as DIR/NAME-rayshade.png
#   EXAMPLE         ashtray balls blob boxball csg glass mtv planet (default all)
# Needs: cargo, python3; to build Rayshade: gcc, flex, bison, git (unless the
# trees are given); cpp at run time (Rayshade pipes every scene through it).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
shared=${GLINT_SHARED:-$repo/../shared}
data=$repo/crates/glint/tests/data/rayshade
runs=5
pictures=
examples=()
while [ $# -gt 0 ]; do
    case $1 in
        --runs) runs=${2:?--runs needs a number}; shift 2 ;;
        --pictures) pictures=${2:?--pictures needs a folder}; shift 2 ;;
        -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
        -*) echo "unknown option $1 (see --help)" >&2; exit 2 ;;
        *) examples+=("$1"); shift ;;
    esac
done
[ ${#examples[@]} -gt 0 ] || examples=(ashtray balls blob boxball csg glass mtv planet)
for e in "${examples[@]}"; do
    [ -f "$data/$e.ray" ] && [ -f "$data/reference/$e.png" ] || { echo "no example '$e' in $data" >&2; exit 2; }
done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

(cd "$repo" && cargo build --release --quiet -p glint-cli)
glint=${CARGO_TARGET_DIR:-$repo/target}/release/glint

rayshade=${RAYSHADE:-}
if [ -z "$rayshade" ]; then
    src=${RAYSHADE_SRC:-} full=${RAYSHADE_FULL:-}
    if [ -z "$src" ]; then
        git clone --quiet --depth 1 https://github.com/cek/rayshade4 "$work/rayshade4"
        src=$work/rayshade4
    fi
    if [ -z "$full" ]; then
        git clone --quiet --depth 1 https://github.com/chipyards/rayshade "$work/rayshade-full"
        full=$work/rayshade-full
    fi
    BUILD=$work/rayshade-build "$shared/rayshade/peer/build.sh" "$src" "$full" >&2
    rayshade=$work/rayshade-build/rayshade
fi
[ -x "$rayshade" ] || { echo "Rayshade not found at $rayshade" >&2; exit 1; }

# Both run in a copy of the examples' folder: Rayshade finds includes and
# planet.map in the current directory.
scenes=$work/scenes
mkdir -p "$scenes" "$work/out"
cp "$data"/*.ray "$data"/planet.map "$data"/stand-in.ppm "$scenes/"
out=$work/out
if [ -n "$pictures" ]; then
    mkdir -p "$pictures"
    pictures=$(cd "$pictures" && pwd)
fi

# Seconds taken by a command, its output discarded; fails if it fails.
seconds() {
    local t0 t1
    t0=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# The file's `background R G B` as R,G,B; Rayshade's default is black.
background() { awk '$1 == "background" { bg = $2 "," $3 "," $4 } END { print (bg == "") ? "0,0,0" : bg }' "$1"; }

# One field of `glint compare --json`: a number, or inf for PSNR's null.
field() { python3 -c "import json, sys; v = json.loads(sys.argv[1])[sys.argv[2]]; print('inf' if v is None else v)" "$1" "$2"; }

echo "| example | glint (s) | Rayshade (s) | Rayshade / glint | mask agreement (%) | PSNR (dB) | alike (%) | Rayshade's sampler: alike (%) | its PSNR (dB) |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
cd "$scenes"
for e in "${examples[@]}"; do
    glint_times=()
    rayshade_times=()
    for ((i = 0; i < runs; i++)); do
        glint_times+=("$(seconds "$glint" render "$e.ray" -D IMAGEFILE=stand-in.ppm --threads 1 --quiet -o "$out/$e-glint.png")")
        rayshade_times+=("$(seconds "$rayshade" -P "-DIMAGEFILE=stand-in.ppm" -O "$out/$e-rayshade.ppm" "$e.ray")")
    done
    reference=$data/reference/$e.png
    # A Rayshade that does not reproduce the reference is not the peer the
    # table claims to measure.
    same=$("$glint" compare "$out/$e-rayshade.ppm" "$reference" --json)
    [ "$(field "$same" max_difference)" = 0 ] \
        || echo "warning: this Rayshade's $e differs from the reference (PSNR $(field "$same" psnr_db) dB)" >&2
    c=$("$glint" compare "$out/$e-glint.png" "$reference" --downsample 4 --background "$(background "$e.ray")" --json)
    # glint with Rayshade's own sampler and random numbers (not timed).
    "$glint" render "$e.ray" -D IMAGEFILE=stand-in.ppm --rayshade-sampling --quiet -o "$out/$e-rs.png"
    a=$("$glint" compare "$out/$e-glint.png" "$reference" --json)
    rs=$("$glint" compare "$out/$e-rs.png" "$reference" --downsample 4 --json)
    rs_alike=$("$glint" compare "$out/$e-rs.png" "$reference" --json)
    g=$(printf '%s\n' "${glint_times[@]}" | median)
    r=$(printf '%s\n' "${rayshade_times[@]}" | median)
    psnr=$(field "$c" psnr_db)
    [ "$psnr" = inf ] || psnr=$(printf '%.1f' "$psnr")
    rs_psnr=$(field "$rs" psnr_db)
    [ "$rs_psnr" = inf ] || rs_psnr=$(printf '%.1f' "$rs_psnr")
    printf '| %s | %.2f | %.2f | %.2f | %.2f | %s | %.2f | %.2f | %s |\n' "$e" "$g" "$r" \
        "$(awk -v a="$r" -v b="$g" 'BEGIN { print a / b }')" "$(field "$c" mask_agreement_percent)" "$psnr" \
        "$(field "$a" alike_percent)" "$(field "$rs_alike" alike_percent)" "$rs_psnr"
    if [ -n "$pictures" ]; then
        cp -f "$out/$e-glint.png" "$pictures/$e-glint.png"
        cp -f "$reference" "$pictures/$e-rayshade.png"
    fi
done
