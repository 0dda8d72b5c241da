#!/usr/bin/env bash
# glint against the Embree 3 SPD tracer (shared/yardstick), side by side:
# whole processes, `--spd`, the same thread count, on the seven SPD scenes
# read from the same NFF files (written by `glint gen`, byte-identical to
# the original generators'). Each round runs every tracer on every scene,
# rotating which goes first; the table gives the medians and each glint's
# time over Embree's. Every tracer writes its image (glint a PPM, so that
# PNG compression is not what is measured).
#
#   bench/yardstick.sh [-r ROUNDS] [-t THREADS] [-s balls,gears,...] [-y YARDSTICK_DIR] [-g GLINT]...
#
# Each -g adds a glint binary to measure (an older build beside the new
# one, say); without -g, this checkout's release build.
#
# Needs `apt-get install libembree-dev`; the yardstick is built in a
# temporary folder from ../shared/yardstick (or -y DIR).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
rounds=5
threads=2
scenes=balls,gears,mount,rings,teapot,tetra,tree
yard_src=$repo/../shared/yardstick
glints=()
while getopts r:t:s:y:g: opt; do
  case $opt in
    r) rounds=$OPTARG ;;
    t) threads=$OPTARG ;;
    s) scenes=$OPTARG ;;
    y) yard_src=$OPTARG ;;
    g) glints+=("$OPTARG") ;;
    *) exit 2 ;;
  esac
done
[ -d "$yard_src" ] || { echo "yardstick.sh: no yardstick at $yard_src (give -y DIR)" >&2; exit 2; }
[ -f /usr/include/embree3/rtcore.h ] || { echo "yardstick.sh: install libembree-dev first" >&2; exit 2; }

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cp -r "$yard_src/." "$out/yardstick"
make -C "$out/yardstick" --quiet >/dev/null
if [ ${#glints[@]} -eq 0 ]; then
  (cd "$repo" && cargo build --release --quiet -p glint-cli)
  glints=("$repo/target/release/glint")
fi
IFS=, read -r -a scene_list <<<"$scenes"
for s in "${scene_list[@]}"; do "${glints[-1]}" gen "$s" -o "$out/$s.nff"; done

python3 - "$out" "$rounds" "$threads" "${scene_list[*]}" "${glints[@]}" <<'PY'
import json, statistics, subprocess, sys, time
out, rounds, threads, scenes, glints = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4].split(), sys.argv[5:]
embree = f"{out}/yardstick/spd_embree"
tracers = glints + [embree]
def command(k, s):
    if tracers[k] == embree:
        return [embree, f"{out}/{s}.nff", "--threads", threads, "--ppm", f"{out}/{s}-embree.ppm"]
    extra = ["--two-sided"] if s == "teapot" else []
    return [tracers[k], "render", f"{out}/{s}.nff", "--spd", "--threads", threads, "--quiet",
            "-o", f"{out}/{s}-{k}.ppm", "--stats-json", f"{out}/{s}-{k}.json"] + extra
def phases(k, s, stdout):
    """The tracer's own (build, trace) seconds and its ray total."""
    if tracers[k] == embree:
        j = json.loads(stdout.strip().splitlines()[-1])
        return j["time_ms"]["build"] / 1e3, j["time_ms"]["trace"] / 1e3, j["rays"]["total"]
    j = json.load(open(f"{out}/{s}-{k}.json"))
    return j["time_s"]["build"], j["time_s"]["trace"], j["rays"]["total"]
runs = {(k, s): [] for k in range(len(tracers)) for s in scenes}
for r in range(rounds):
    for s in scenes:
        for i in range(len(tracers)):
            k = (i + r) % len(tracers)
            t = time.perf_counter()
            p = subprocess.run(command(k, s), check=True, capture_output=True, text=True)
            runs[(k, s)].append((time.perf_counter() - t,) + phases(k, s, p.stdout))
med = statistics.median
e = len(tracers) - 1
print(f"{threads} threads, medians of {rounds} rounds (every tracer once a round, in rotating order), seconds:")
print("whole process, then the tracers' own build and trace times, and glint's over Embree's.")
for k, g in enumerate(glints):
    print(f"[{k}] {g}")
head = "| scene | Embree | Embree build | Embree trace |"
rule = "| --- | ---: | ---: | ---: |"
for k in range(len(glints)):
    head += f" [{k}] | ratio | build | trace | trace ratio |"
    rule += " ---: | ---: | ---: | ---: | ---: |"
print(head + " rays glint / Embree |")
print(rule + " ---: |")
for s in scenes:
    col = lambda k, i: med(x[i] for x in runs[(k, s)])
    row = f"| {s} | {col(e, 0):.3f} | {col(e, 1):.3f} | {col(e, 2):.3f} |"
    for k in range(len(glints)):
        row += (f" {col(k, 0):.3f} | {col(k, 0) / col(e, 0):.2f} | {col(k, 1):.3f} |"
                f" {col(k, 2):.3f} | {col(k, 2) / col(e, 2):.2f} |")
    rays = runs[(0, s)][-1][3] / runs[(e, s)][-1][3]
    print(row + f" {rays:.4f} |")
PY
