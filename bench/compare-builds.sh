#!/usr/bin/env bash
# Two builds of glint side by side on the SPD scenes: each round runs both
# binaries on each scene, alternating which goes first, and the table gives
# the medians over the rounds and the ratio NEW/OLD. Alternating in one run
# is what makes the ratio trustworthy on a noisy machine; the absolute
# times are not.
#
#   bench/compare-builds.sh OLD_BINARY NEW_BINARY [ROUNDS] [SCENE...]
#
# Build an older commit with, for example:
#   git worktree add /tmp/glint-old 3629d0a && (cd /tmp/glint-old && cargo build --release)
#   bench/compare-builds.sh /tmp/glint-old/target/release/glint target/release/glint 9
set -euo pipefail
old=${1:?usage: compare-builds.sh OLD_BINARY NEW_BINARY [ROUNDS] [SCENE...]}
new=${2:?usage: compare-builds.sh OLD_BINARY NEW_BINARY [ROUNDS] [SCENE...]}
rounds=${3:-7}
shift $(( $# < 3 ? $# : 3 ))
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(spd:balls spd:gears spd:mount spd:rings spd:teapot spd:tetra spd:tree)

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for round in $(seq 1 "$rounds"); do
  for scene in "${scenes[@]}"; do
    extra=()
    [ "$scene" = spd:teapot ] && extra=(--two-sided)
    if (( round % 2 )); then order=(old new); else order=(new old); fi
    for which in "${order[@]}"; do
      bin=$old; [ "$which" = new ] && bin=$new
      "$bin" bench "$scene" --spd "${extra[@]}" --runs 1 --json \
        >>"$out/$which-${scene//[:\/]/_}.jsonl"
    done
  done
done

python3 - "$out" "${scenes[@]}" <<'EOF'
import json, statistics, sys
out, scenes = sys.argv[1], sys.argv[2:]
def load(which, scene):
    runs = []
    with open(f"{out}/{which}-{scene.replace(':', '_').replace('/', '_')}.jsonl") as f:
        text = f.read()
    dec, pos = json.JSONDecoder(), 0
    while pos < len(text):
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos == len(text):
            break
        value, pos = dec.raw_decode(text, pos)
        runs.append(value[0])
    return runs
print(f"{'scene':<12} {'old total ms':>12} {'new total ms':>12} {'ratio':>6}   {'old trace':>9} {'new trace':>9} {'ratio':>6}  rays equal")
for scene in scenes:
    o, n = load("old", scene), load("new", scene)
    med = lambda runs, key: statistics.median(r["stats"]["time_s"][key] * 1e3 for r in runs)
    same = all(r["rays"] == o[0]["rays"] for r in o + n)
    ot, nt = med(o, "total"), med(n, "total")
    otr, ntr = med(o, "trace"), med(n, "trace")
    print(f"{scene:<12} {ot:12.1f} {nt:12.1f} {nt/ot:6.3f}   {otr:9.1f} {ntr:9.1f} {ntr/otr:6.3f}  {same}")
EOF
