#!/usr/bin/env bash
# Writes the seed corpora, fuzz/corpus/TARGET/, from the repository's real
# files: the small SPD reference scenes (decompressed), the Rayshade
# examples, glint's own scene, and a few heightfields written here (spec
# rayshade.md section 15: an int32 n, then n*n float32, little- or
# big-endian). The corpora are not committed: libFuzzer adds what it finds
# to them, and this script only adds seeds, never deletes what is there.
set -euo pipefail
cd "$(dirname "$0")"
data=../crates/glint/tests/data
mkdir -p corpus/{nff,rayshade_preprocess,rayshade,heightfield,render_tiny}

# NFF: the size-1 and size-2 SPD scenes under 40 KB (the full-size ones
# are hundreds of KB each) and scenes/glint.nff.
for gz in "$data"/spd/*-s1.nff.gz "$data"/spd/*-s2.nff.gz "$data"/spd/jacks.nff.gz; do
    name=$(basename "$gz" .gz)
    gunzip -c "$gz" > "corpus/nff/$name"
    # Large seeds slow every run down and add little to what small ones
    # reach.
    if [ "$(wc -c < "corpus/nff/$name")" -gt 40000 ]; then
        rm "corpus/nff/$name"
        continue
    fi
    # render_tiny: an even first byte picks NFF.
    { printf '0'; cat "corpus/nff/$name"; } > "corpus/render_tiny/$name"
done
cp ../scenes/glint.nff corpus/nff/

# Rayshade: the examples (their #include files too, for the preprocessor).
for ray in "$data"/rayshade/*.ray; do
    name=$(basename "$ray")
    cp "$ray" corpus/rayshade/
    cp "$ray" corpus/rayshade_preprocess/
    # render_tiny: an odd first byte picks Rayshade.
    { printf '1'; cat "$ray"; } > "corpus/render_tiny/$name"
done
# Inputs that use the sandbox's files (fuzz/sandbox).
printf '#include "inc.ray"\nheightfield hf.bin\n' > corpus/rayshade/sandbox.ray
cp corpus/rayshade/sandbox.ray corpus/rayshade_preprocess/
printf '1#include "inc.ray"\nheightfield hf.bin\n' > corpus/render_tiny/sandbox.ray

# Heightfields: 2 x 2 flat, 3 x 3 little- and big-endian with a hole
# (-1000) and a NaN, and a damaged header.
hf=corpus/heightfield
printf '\x02\x00\x00\x00''\x00\x00\x00\x00''\x00\x00\x80\x3f''\x00\x00\x00\x3f''\x00\x00\x00\x00' > $hf/flat2-le.hf
printf '\x03\x00\x00\x00' > $hf/holes3-le.hf
printf '\x00\x00\x00\x00''\x00\x00\x80\x3f''\x00\x00\x7a\xc4''\x00\x00\x00\x3f''\x00\x00\xc0\x7f''\x00\x00\x80\x3f''\x00\x00\x00\x00''\x00\x00\x00\x3f''\x00\x00\x80\x3f' >> $hf/holes3-le.hf
printf '\x00\x00\x00\x03' > $hf/ramp3-be.hf
for k in 00 3e 3f 40 40 41 41 42 42; do printf "\\x$k\\x00\\x00\\x00" >> $hf/ramp3-be.hf; done
printf '\xff\xff\xff\x7f\x00\x00\x00\x00' > $hf/bad-header.hf
cp ../fuzz/sandbox/hf.bin $hf/sandbox.hf
