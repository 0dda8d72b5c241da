#!/usr/bin/env bash
# How glint grows with the sphereflake's size factor: for balls at sizes
# 3..7, the time to write the database as NFF (`glint gen`), the time and
# peak memory of rendering it in memory under the SPD procedure
# (`glint render spd:balls:N --spd`), and that memory per sphere.
#
# Usage: bench/scaling.sh [RUNS]      (default 3; medians are printed)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
runs=${1:-3}
(cd "$repo" && cargo build --release --quiet)
glint=$repo/target/release/glint
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "| size | spheres | gen (s) | NFF (MB) | render --spd (s) | build (s) | trace (s) | peak memory (MB) | bytes per sphere |"
echo "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for size in 3 4 5 6 7; do
    gen=() render=() build=() trace=() peak=()
    for ((i = 0; i < runs; i++)); do
        gen+=("$( { /usr/bin/time -f '%e' "$glint" gen balls -s "$size" -o "$out/balls.nff" >/dev/null; } 2>&1 | tail -1)")
        line=$( { /usr/bin/time -f '%e %M' "$glint" render "spd:balls:$size" --spd --quiet -o "$out/balls.png" --stats-json "$out/stats.json"; } 2>&1 | tail -1)
        render+=("${line% *}")
        peak+=("${line#* }")
        build+=("$(python3 -c "import json; print(json.load(open('$out/stats.json'))['time_s']['build'])")")
        trace+=("$(python3 -c "import json; print(json.load(open('$out/stats.json'))['time_s']['trace'])")")
    done
    spheres=$(python3 -c "import json; print(json.load(open('$out/stats.json'))['primitives']['sphere'])")
    mb=$(du -m "$out/balls.nff" | cut -f1)
    kb=$(printf '%s\n' "${peak[@]}" | median)
    printf '| %s | %s | %.2f | %s | %.2f | %.3f | %.3f | %.0f | %.0f |\n' "$size" "$spheres" \
        "$(printf '%s\n' "${gen[@]}" | median)" "$mb" "$(printf '%s\n' "${render[@]}" | median)" \
        "$(printf '%s\n' "${build[@]}" | median)" "$(printf '%s\n' "${trace[@]}" | median)" \
        "$(awk -v k="$kb" 'BEGIN { print k / 1024 }')" "$(awk -v k="$kb" -v n="$spheres" 'BEGIN { print k * 1024 / n }')"
done
