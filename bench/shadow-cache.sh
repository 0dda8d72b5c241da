#!/usr/bin/env bash
# The shadow-cache table of the source text (Andrew Pearce, "A Suggestion
# for Speeding Up Shadow Testing Using Voxels", RTNews 3.4), measured with
# glint's uniform grid on the sparse (scale 0.2) and dense (scale 1.0)
# jittered-polygon fields and on the SPD balls and tree scenes.
#
# Each scene is rendered RUNS times with each of `--shadow-cache off`,
# `object` and `voxel`, the three alternating run by run so that machine
# noise hits them alike. Rows, as in the article:
#   number of rays              all rays: eye, reflection, refraction, shadow
#   "last object" success rate  shadow rays blocked by the light's last
#                               blocker / shadow rays that tested it
#   "last voxel" success rate   shadow rays blocked by another object of the
#                               last blocker's voxel / voxel tests (made only
#                               when the last object missed)
#   "last voxel" speed-up       1 - median trace time with the voxel cache /
#                               median without any cache; the article timed
#                               the whole run (parsing and subdivision
#                               included), so the whole-run figure is printed
#                               too, and so is the speed-up over the last
#                               object cache alone (Pearce added the voxel to
#                               Haines's last object, so that may be the
#                               article's baseline)
#   average hits per ray        confirmed intersections (tests that found a
#                               hit, nearest or not) / all rays
#   average hits per primary    the same / eye rays
# Counts come from the last voxel-cache run (the caches change what is
# tested, never what is found, so ray counts are the same in every mode).
#
# The jittered fields are written by `glint gen jitter -s SIZE --scale F
# --precise` (SIZE^3 polygons of 8 triangles, 15 lights, 645 x 486, no
# reflection or refraction; every number as glint computed it, not rounded
# to the originals' six digits) and rendered with 4 samples per pixel as in
# the article; the SPD scenes follow the SPD procedure (--spd).
#
# Usage: bench/shadow-cache.sh [RUNS] [SCENE...]
#   RUNS    runs per mode and scene (default 3)
#   SCENE   sparse, dense, balls, tree, or an NFF file (default: the four)
# Environment: JITTER_SIZE (default 40, the article's), THREADS (default 2),
# SAMPLES (samples per pixel for an NFF file given by name, default 1; 4 for
# a jittered field written beforehand), GLINT_SHARED (default ../shared
# beside the checkout), CARGO_TARGET_DIR.
# Needs: jq. Builds glint in release mode.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
shared=${GLINT_SHARED:-$repo/../shared}
runs=${1:-3}
shift || true
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(sparse dense balls tree)
size=${JITTER_SIZE:-40}
threads=${THREADS:-2}

command -v jq >/dev/null || { echo "jq not found: apt-get install jq" >&2; exit 1; }
(cd "$repo" && cargo build --release --quiet -p glint-cli)
glint=${CARGO_TARGET_DIR:-$repo/target}/release/glint
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# "12.3 %", or "-" when nothing was tried.
rate() { awk -v h="$1" -v t="$2" 'BEGIN { if (t > 0) printf "%.1f %%", 100 * h / t; else print "-" }'; }

# 1 - new / old, as a percentage.
speedup() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f %%", 100 * (1 - b / a) }'; }

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# Sets `file` and `args` for a scene name; fails if it cannot be had.
scene_setup() {
    case "$1" in
    sparse | dense)
        local scale=0.2
        [ "$1" = dense ] && scale=1.0
        file=$out/$1.nff
        if ! "$glint" gen jitter -s "$size" --scale "$scale" --precise -o "$file" >/dev/null 2>"$out/gen.err"; then
            echo "note: cannot generate the $1 field ($(head -n 1 "$out/gen.err")); skipped" >&2
            return 1
        fi
        args=(--samples 4)
        ;;
    balls | tree)
        file=$shared/spd/$1.nff
        args=(--spd)
        ;;
    *)
        file=$1
        args=(--samples "${SAMPLES:-1}")
        ;;
    esac
    [ -r "$file" ] || { echo "note: $file not found; skipped" >&2; return 1; }
}

names=()
declare -A row
for scene in "${scenes[@]}"; do
    scene_setup "$scene" || continue
    s=$(basename "$scene" .nff)
    names+=("$s")
    declare -A trace=() total=()
    for ((i = 0; i < runs; i++)); do
        for mode in off object voxel; do
            "$glint" render "$file" "${args[@]}" --accel grid --shadow-cache "$mode" \
                --threads "$threads" --quiet -o "$out/image.png" --stats-json "$out/$mode.json"
            trace[$mode]+="$(jq .time_s.trace "$out/$mode.json") "
            total[$mode]+="$(jq .time_s.total "$out/$mode.json") "
        done
    done
    j=$out/voxel.json
    lights=$("$glint" info "$file" | awk '$1 == "lights" { print $2 }')
    row[$s,prims]=$(jq .primitives.total "$j")
    row[$s,lights]=$lights
    row[$s,rays]=$(jq .rays.total "$j")
    row[$s,object]=$(rate "$(jq .shadow_cache.object_hits "$j")" "$(jq .shadow_cache.object_tests "$j")")
    row[$s,voxel]=$(rate "$(jq .shadow_cache.voxel_hits "$j")" "$(jq .shadow_cache.voxel_tests "$j")")
    declare -A t=() w=()
    for mode in off object voxel; do
        t[$mode]=$(printf '%s\n' ${trace[$mode]} | median)
        w[$mode]=$(printf '%s\n' ${total[$mode]} | median)
    done
    row[$s,times]=$(awk -v a="${t[off]}" -v b="${t[object]}" -v c="${t[voxel]}" \
        'BEGIN { printf "%.3f / %.3f / %.3f s", a, b, c }')
    row[$s,speedup]=$(speedup "${t[off]}" "${t[voxel]}")
    row[$s,whole]=$(speedup "${w[off]}" "${w[voxel]}")
    row[$s,over_object]=$(speedup "${t[object]}" "${t[voxel]}")
    hits=$(jq '[.hits[]] | add' "$j")
    row[$s,per_ray]=$(awk -v h="$hits" -v r="$(jq .rays.total "$j")" 'BEGIN { printf "%.3f", h / r }')
    row[$s,per_eye]=$(awk -v h="$hits" -v r="$(jq .rays.eye "$j")" 'BEGIN { printf "%.3f", h / r }')
done

[ ${#names[@]} -gt 0 ] || { echo "no scene could be measured" >&2; exit 1; }
line() {
    printf '| %s |' "$1"
    for s in "${names[@]}"; do printf ' %s |' "${row[$s,$2]}"; done
    printf '\n'
}
printf '| scene |'
for s in "${names[@]}"; do printf ' %s |' "$s"; done
printf '\n| --- |'
for s in "${names[@]}"; do printf ' ---: |'; done
printf '\n'
line "primitives" prims
line "shadow-casting lights" lights
line "number of rays" rays
line '"last object" success rate' object
line '"last voxel" success rate' voxel
line "trace time, off / object / voxel (median of $runs)" times
line '"last voxel" speed-up over no cache, tracing' speedup
line '"last voxel" speed-up over no cache, whole run' whole
line '"last voxel" speed-up over "last object", tracing' over_object
line "average hits per ray" per_ray
line "average hits per primary ray" per_eye
