#!/usr/bin/env bash
# Renders every scene here with Rayshade 4.0 itself, as the references the
# test `tests/texture_references.rs` compares glint's renders with.
#
#   make-references.sh RAYSHADE GLINT
#
# RAYSHADE: a Rayshade built by the shared folder's rayshade/peer/build.sh
# (cek/rayshade4 with chipyards/rayshade's lex.l and yacc.y; its stand-in
# librle writes binary PPM and reads PPM/PGM image textures). GLINT: a glint
# binary, for `glint convert` from PPM to PNG. Run it from this folder:
# Rayshade opens colormaps and images relative to the working directory.
set -euo pipefail
RAYSHADE=${1:?usage: make-references.sh RAYSHADE GLINT}
GLINT=${2:?usage: make-references.sh RAYSHADE GLINT}
cd "$(dirname "$0")"
mkdir -p reference
tmp=$(mktemp -d)
for scene in *.ray; do
  name=${scene%.ray}
  "$RAYSHADE" -O "$tmp/$name.ppm" "$scene" 2>"$tmp/$name.log" || { cat "$tmp/$name.log"; exit 1; }
  "$GLINT" convert "$tmp/$name.ppm" "reference/$name.png"
done
rm -rf "$tmp"
