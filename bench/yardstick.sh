#!/usr/bin/env bash
# glint against the Embree 3 SPD tracer (shared/yardstick), side by side:
# whole processes, `--spd`, the same thread count, on the seven SPD scenes
# read from the same NFF files (written by `glint gen`, byte-identical to
# the original generators'). Each round runs both tracers on every scene,
# alternating which goes first; the table gives the medians and glint's
# time over Embree's. Both write their image (glint a PPM, so that PNG
# compression is not what is measured).
#
#   bench/yardstick.sh [-r ROUNDS] [-t THREADS] [-s balls,gears,...] [-y YARDSTICK_DIR] [-g GLINT]
#
# -g measures another glint binary (an older build) instead of this
# checkout's release build.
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
glint=
while getopts r:t:s:y:g: opt; do
  case $opt in
    r) rounds=$OPTARG ;;
    t) threads=$OPTARG ;;
    s) scenes=$OPTARG ;;
    y) yard_src=$OPTARG ;;
    g) glint=$OPTARG ;;
    *) exit 2 ;;
  esac
done
[ -d "$yard_src" ] || { echo "yardstick.sh: no yardstick at $yard_src (give -y DIR)" >&2; exit 2; }
[ -f /usr/include/embree3/rtcore.h ] || { echo "yardstick.sh: install libembree-dev first" >&2; exit 2; }

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cp -r "$yard_src/." "$out/yardstick"
make -C "$out/yardstick" --quiet >/dev/null
if [ -z "$glint" ]; then
  (cd "$repo" && cargo build --release --quiet -p glint-cli)
  glint=$repo/target/release/glint
fi
IFS=, read -r -a scene_list <<<"$scenes"
for s in "${scene_list[@]}"; do "$glint" gen "$s" -o "$out/$s.nff"; done

python3 - "$out" "$glint" "$rounds" "$threads" "${scene_list[@]}" <<'EOF'
import json, statistics, subprocess, sys, time
out, glint, rounds, threads, scenes = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5:]
def glint_cmd(s):
    extra = ["--two-sided"] if s == "teapot" else []
    return [glint, "render", f"{out}/{s}.nff", "--spd", "--threads", threads, "--quiet",
            "-o", f"{out}/{s}-glint.ppm", "--stats-json", f"{out}/{s}-glint.json"] + extra
def embree_cmd(s):
    return [f"{out}/yardstick/spd_embree", f"{out}/{s}.nff", "--threads", threads,
            "--ppm", f"{out}/{s}-embree.ppm"]
def timed(cmd, stdout):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=stdout, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t
times = {s: ([], []) for s in scenes}
# Per scene, each run's (build, trace) seconds: glint's, then Embree's.
phases = {s: ([], []) for s in scenes}
for r in range(rounds):
    for s in scenes:
        order = [0, 1] if r % 2 == 0 else [1, 0]
        for k in order:
            if k == 0:
                times[s][0].append(timed(glint_cmd(s), subprocess.DEVNULL))
                t = json.load(open(f"{out}/{s}-glint.json"))["time_s"]
                phases[s][0].append((t["build"], t["trace"]))
            else:
                with open(f"{out}/{s}-embree.json", "w") as f:
                    times[s][1].append(timed(embree_cmd(s), f))
                t = json.loads(open(f"{out}/{s}-embree.json").read().strip().splitlines()[-1])["time_ms"]
                phases[s][1].append((t["build"] / 1e3, t["trace"] / 1e3))
print(f"{threads} threads, medians of {rounds} alternated runs, seconds; whole process, then the tracers' own build and trace times")
print("| scene | glint | Embree | glint / Embree | glint build | Embree build | glint trace | Embree trace | trace ratio | rays glint / Embree |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
med = statistics.median
for s in scenes:
    g, e = (med(t) for t in times[s])
    gb, gt = med(p[0] for p in phases[s][0]), med(p[1] for p in phases[s][0])
    eb, et = med(p[0] for p in phases[s][1]), med(p[1] for p in phases[s][1])
    gj = json.load(open(f"{out}/{s}-glint.json"))
    ej = json.loads(open(f"{out}/{s}-embree.json").read().strip().splitlines()[-1])
    rays = gj["rays"]["total"] / ej["rays"]["total"]
    print(f"| {s} | {g:.3f} | {e:.3f} | {g / e:.2f} | {gb:.3f} | {eb:.3f} | {gt:.3f} | {et:.3f} | {gt / et:.2f} | {rays:.4f} |")
EOF
