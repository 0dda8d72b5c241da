#!/usr/bin/env bash
# glint against POV-Ray 3.7 on the seven SPD benchmark scenes.
#
# Each scene is rendered as a whole process (parsing included) by POV-Ray
# from ../shared/pov/NAME.pov and by `glint render --spd` from
# ../shared/spd/NAME.nff, both on 2 threads, the two alternating run by run
# so that machine noise hits both alike. Prints the median wall time of each
# and the ratio POV-Ray / glint as a Markdown table.
#
# POV-Ray's line follows ../shared/pov/README.md; its Max_Trace_Level=5
# option is left out because POV-Ray 3.7 refuses it on the command line
# ("Failed to parse command-line option"), and 5 is its default anyway.
#
# Usage: bench/povray.sh [RUNS] [SCENE...]     (default 5 runs, all scenes)
# Needs: povray (apt-get install povray); builds glint in release mode.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
shared=${GLINT_SHARED:-$repo/../shared}
runs=${1:-5}
shift || true
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(tetra teapot tree mount balls rings gears)

command -v povray >/dev/null || { echo "povray not found: apt-get install povray" >&2; exit 1; }
(cd "$repo" && cargo build --release --quiet)
glint=$repo/target/release/glint
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Seconds taken by a command, its output discarded; fails if it fails.
seconds() {
    local t0 t1
    t0=$(date +%s.%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s.%N)
    awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "| scene | POV-Ray 3.7 (s) | glint --spd (s) | POV-Ray / glint |"
echo "| --- | ---: | ---: | ---: |"
for s in "${scenes[@]}"; do
    extra=()
    [ "$s" = teapot ] && extra=(--two-sided)
    pov_times=()
    glint_times=()
    for ((i = 0; i < runs; i++)); do
        pov_times+=("$(seconds povray +I"$shared/pov/$s.pov" +O"$out/$s-pov.png" +W512 +H512 -A -D +WT2 -GA)")
        glint_times+=("$(seconds "$glint" render "$shared/spd/$s.nff" --spd --threads 2 --quiet "${extra[@]}" -o "$out/$s-glint.png")")
    done
    p=$(printf '%s\n' "${pov_times[@]}" | median)
    g=$(printf '%s\n' "${glint_times[@]}" | median)
    printf '| %s | %.3f | %.3f | %.1f |\n' "$s" "$p" "$g" "$(awk -v a="$p" -v b="$g" 'BEGIN { print a / b }')"
done
