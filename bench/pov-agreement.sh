#!/usr/bin/env bash
# Pictures against a peer: renders every scene pair of bench/pov-agreement/
# (NAME.ray for glint's Rayshade reader, NAME.pov for POV-Ray 3.7, the same
# objects in flat colours) and prints, per scene, the fraction of pixels
# whose colours agree and the number that do not. Exits non-zero if POV-Ray's
# camera check fails, a render fails, or a scene agrees below 99 %.
#
# Usage: bench/pov-agreement.sh [SCENE...]          (default: every pair)
# Environment:
#   OUT_DIR       where the renders, difference images (NAME-diff.png:
#                 POV-Ray | glint | mismatches in white) and mismatch lists
#                 go; default a new temporary directory, kept
#   GLINT         the glint binary; default target/release/glint, built
#   POVRAY        the POV-Ray binary; default povray
#   SAMPLE_SHIFT  move POV-Ray's rays by this many pixels along both screen
#                 axes (default 0); -0.5 reproduces a renderer that samples
#                 pixel (i, j) at (i - 1/2, j - 1/2), as Rayshade's
#                 unjittered single sample does (spec 6.1); for diagnosis
# Needs: povray (apt-get install povray), python3 (standard library only).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
dir=$here/pov-agreement
out=${OUT_DIR:-$(mktemp -d -t pov-agreement.XXXXXX)}
mkdir -p "$out"
povray=${POVRAY:-povray}
shift_px=${SAMPLE_SHIFT:-0}

command -v "$povray" >/dev/null || { echo "povray not found: apt-get install povray" >&2; exit 1; }
if [ -z "${GLINT:-}" ]; then
    (cd "$repo" && cargo build --release --quiet)
    GLINT=$repo/target/release/glint
fi

scenes=("$@")
if [ ${#scenes[@]} -eq 0 ]; then
    for f in "$dir"/*.ray; do
        scenes+=("$(basename "$f" .ray)")
    done
fi

# POV-Ray without antialiasing (-A), one ray per pixel through its centre
# (which rayshade.inc moves to Rayshade's sample position), no
# display, linear output (File_Gamma=1.0: Rayshade writes 255·c, spec 10.5).
# Its console output goes to a log, shown only when it fails.
pov() { # SCENE.pov OUT W H [options...]
    local src=$1 dst=$2 w=$3 h=$4
    shift 4
    if ! "$povray" +I"$src" +O"$dst" +L"$dir" +W"$w" +H"$h" -A -D -GA +FP \
        File_Gamma=1.0 Declare=RS_SampleShift="$shift_px" "$@" >"$dst.log" 2>&1; then
        echo "POV-Ray failed on $src:" >&2
        tail -n 20 "$dst.log" >&2
        return 1
    fi
}

status=0
# The camera itself first: POV-Ray must sample Rayshade's screen positions.
pov "$dir/camera-check.pov" "$out/camera-check.ppm" 200 150 +FP16
python3 "$dir/compare.py" camera-check "$out/camera-check.ppm" 200 150 "$shift_px" || status=1

for s in "${scenes[@]}"; do
    # The image size is the scene's own `screen` statement.
    read -r w h < <(awk '$1 == "screen" || $1 == "resolution" { print $2, $3; exit }' "$dir/$s.ray")
    rm -f "$out/$s-pov.ppm" "$out/$s-glint.ppm"
    pov "$dir/$s.pov" "$out/$s-pov.ppm" "$w" "$h" || status=1
    if ! "$GLINT" render "$dir/$s.ray" -o "$out/$s-glint.ppm" --quiet >"$out/$s-glint.log" 2>&1; then
        echo "glint failed on $s.ray:" >&2
        tail -n 20 "$out/$s-glint.log" >&2
        status=1
    fi
done

echo
python3 "$dir/compare.py" scenes "$out" "${scenes[@]}" || status=1
exit $status
