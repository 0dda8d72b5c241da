#!/usr/bin/env bash
# Builds of glint side by side on the SPD scenes (`--spd`, every core):
# each round runs every binary on each scene, rotating which goes first,
# and the table gives per binary the median over the rounds and its ratio
# to the first binary. Alternating in one run is what makes the ratios
# trustworthy on a noisy machine; the absolute times are not. Give the
# baseline twice (a copy under another name) to see the noise: that
# ratio should be 1.
#
#   bench/compare-builds.sh [-r ROUNDS] [-s SCENE,SCENE...] BASELINE BINARY...
#
# Build an older commit with, for example:
#   git worktree add /tmp/glint-old 3629d0a && (cd /tmp/glint-old && cargo build --release)
#   cp /tmp/glint-old/target/release/glint /tmp/glint-old-copy
#   bench/compare-builds.sh -r 15 /tmp/glint-old/target/release/glint /tmp/glint-old-copy target/release/glint
set -euo pipefail
rounds=9
scenes=spd:balls,spd:gears,spd:mount,spd:rings,spd:teapot,spd:tetra,spd:tree
while getopts r:s: opt; do
  case $opt in
    r) rounds=$OPTARG ;;
    s) scenes=$OPTARG ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || { echo "usage: compare-builds.sh [-r ROUNDS] [-s SCENES] BASELINE BINARY..." >&2; exit 2; }
bins=("$@")
IFS=, read -r -a scene_list <<<"$scenes"

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for round in $(seq 1 "$rounds"); do
  for scene in "${scene_list[@]}"; do
    extra=()
    [ "$scene" = spd:teapot ] && extra=(--two-sided)
    n=${#bins[@]}
    for k in $(seq 0 $((n - 1))); do
      i=$(( (k + round) % n ))
      "${bins[$i]}" bench "$scene" --spd "${extra[@]}" --runs 1 --json \
        >>"$out/$i-${scene//[:\/]/_}.json"
    done
  done
done

python3 - "$out" "$scenes" "${bins[@]}" <<'EOF'
import json, statistics, sys
out, scenes, bins = sys.argv[1], sys.argv[2].split(","), sys.argv[3:]
def runs(i, scene):
    with open(f"{out}/{i}-{scene.replace(':', '_').replace('/', '_')}.json") as f:
        text, dec, pos, found = f.read(), json.JSONDecoder(), 0, []
    while True:
        while pos < len(text) and text[pos].isspace():
            pos += 1
        if pos == len(text):
            return found
        value, pos = dec.raw_decode(text, pos)
        found.append(value[0])
for i, b in enumerate(bins):
    print(f"[{i}] {b}")
head = f"{'scene':<12}" + "".join(f" {'['+str(i)+'] trace ms':>14} {'ratio':>6}" for i in range(len(bins)))
print(head + "  rays equal")
for scene in scenes:
    per = [runs(i, scene) for i in range(len(bins))]
    med = [statistics.median(r["stats"]["time_s"]["trace"] * 1e3 for r in p) for p in per]
    same = all(r["rays"] == per[0][0]["rays"] for p in per for r in p)
    row = f"{scene:<12}" + "".join(f" {m:14.1f} {m / med[0]:6.3f}" for m in med)
    print(row + f"  {same}")
EOF
