#!/usr/bin/env bash
# Instructions, not seconds: glint against Rayshade 4.0 on Rayshade's own
# examples, each counted by callgrind as a whole process at the file's own
# settings (glint with --threads 1). Counts are deterministic, so they show
# a change of a few percent that this machine's timing noise hides; they
# do not show cache misses or how many instructions a cycle retires, so
# bench/rayshade.sh's seconds remain the measure of speed.
#
# Prints a Markdown table: Rayshade's count and, for each glint binary,
# its count and the ratio glint / Rayshade (below 1: glint executes fewer).
#
# Usage: RAYSHADE=/path/to/rayshade bench/rayshade-instructions.sh
#            [--glint BIN]... [EXAMPLE...]
#   --glint BIN   a glint binary to count (repeatable; default: the release
#                 build of this checkout, built first)
#   EXAMPLE       ashtray balls blob boxball csg glass mtv planet (default all)
# Needs valgrind; a Rayshade built as bench/rayshade.sh or
# shared/rayshade/peer/README.md says; cpp at run time.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
data=$repo/crates/glint/tests/data/rayshade
glints=()
examples=()
while [ $# -gt 0 ]; do
    case $1 in
        --glint) glints+=("$(realpath "${2:?--glint needs a binary}")"); shift 2 ;;
        -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
        -*) echo "unknown option $1 (see --help)" >&2; exit 2 ;;
        *) examples+=("$1"); shift ;;
    esac
done
rayshade=${RAYSHADE:?set RAYSHADE to a built Rayshade 4.0 (bench/rayshade.sh says how to build one)}
[ -x "$rayshade" ] || { echo "Rayshade not found at $rayshade" >&2; exit 1; }
command -v valgrind > /dev/null || { echo "needs valgrind (apt-get install valgrind)" >&2; exit 1; }
[ ${#examples[@]} -gt 0 ] || examples=(ashtray balls blob boxball csg glass mtv planet)
for e in "${examples[@]}"; do
    [ -f "$data/$e.ray" ] || { echo "no example '$e' in $data" >&2; exit 2; }
done
if [ ${#glints[@]} -eq 0 ]; then
    (cd "$repo" && cargo build --release --quiet -p glint-cli)
    glints=("${CARGO_TARGET_DIR:-$repo/target}/release/glint")
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Both run in a copy of the examples' folder: Rayshade finds includes and
# planet.map in the current directory; ashtray's IMAGEFILE is the stand-in.
cp "$data"/*.ray "$data"/planet.map "$data"/stand-in.ppm "$work/"
cd "$work"

# The instructions of the command's own process (callgrind's total for it;
# Rayshade's cpp child is a process of its own and not counted).
count() {
    valgrind --tool=callgrind --callgrind-out-file="$work/cg.out" "$@" 2> "$work/cg.log" > /dev/null
    sed -n 's/^==[0-9]*== Collected : //p' "$work/cg.log"
}

header="| example | Rayshade |"
rule="| --- | ---: |"
for i in "${!glints[@]}"; do
    header+=" glint [$i] | [$i] / Rayshade |"
    rule+=" ---: | ---: |"
done
echo "$header"
echo "$rule"
for e in "${examples[@]}"; do
    r=$(count "$rayshade" -q -P "-DIMAGEFILE=stand-in.ppm" -O "$work/out.rle" "$e.ray")
    row="| $e | $(printf '%.3g' "$r") |"
    for g in "${glints[@]}"; do
        n=$(count "$g" render "$e.ray" -D IMAGEFILE=stand-in.ppm --threads 1 --quiet -o "$work/out.png")
        row+=" $(printf '%.3g' "$n") | $(python3 -c "print(f'{$n / $r:.2f}')") |"
    done
    echo "$row"
done
for i in "${!glints[@]}"; do
    echo "[$i] ${glints[$i]}"
done
