#!/usr/bin/env bash
# Writes the seed corpora, fuzz/corpus/TARGET/, from the repository's real
# files: the small SPD reference scenes (decompressed), the Rayshade
# examples, glint's own scene, and a few heightfields written here (spec
# rayshade.md section 15: an int32 n, then n*n float32, little- or
# big-endian) and Utah RLE images (rle(5): a 15-byte header, background,
# colour map, comments, then instructions). The corpora are not committed: libFuzzer adds what it finds
# to them, and this script only adds seeds, never deletes what is there.
set -euo pipefail
cd "$(dirname "$0")"
data=../crates/glint/tests/data
mkdir -p corpus/{nff,rayshade_preprocess,rayshade,heightfield,render_tiny,rle,off,obj,ply,image}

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
# glint's showcase (soft shadows, glass, fog), and a scene with every
# other stochastic effect: a lens, an extended light, gloss, motion blur.
cp ../crates/glint/src/formats/showcase.ray corpus/rayshade/
{ printf '1'; cat ../crates/glint/src/formats/showcase.ray; } > corpus/render_tiny/showcase.ray
stochastic='aperture 0.2 focaldist 6 sample 2 filter gauss contrast 0.1 0.1 0.1 shutter 0.5
light 1 extended 0.5 2 -3 4 light 1 area 0 0 5 1 0 5 2 0 1 5 2
atmosphere mist 1 1 1 5 5 5 0 1 fog .5 .5 .5 9 9 9
sphere 1 0 0 0 translate (time) 0 0 texture gloss 0.7
plane 0 0 -1 0 0 1'
printf '%s\n' "$stochastic" > corpus/rayshade/stochastic.ray
{ printf '1'; printf '%s\n' "$stochastic"; } > corpus/render_tiny/stochastic.ray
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

# Utah RLE: what pnmtorle writes of a 3 x 2 image (with a comment), a grey
# image with a background to clear to and a long run, RGB with alpha, a
# palette (a 3-channel colour map of 2 entries on a grey image), and a
# header with no EOF.
rle=corpus/rle
printf '\x52\xcc\0\0\0\0\x03\0\x02\0\x0a\x03\x08\0\x08\0''\x04\0H=x\0' > $rle/pnmtorle.rle
printf '\x02\0\x05\x02\xff\x01\x04\0\x02\x01\x05\x02\0\x02\x05\0\x02\x02\x05\x02\x80\x03\x06\0' >> $rle/pnmtorle.rle
printf '\x01\x01\x02\0\x06\x02\x10\0\x02\x01\x06\x02\x20\0\x02\x02\x06\x02\x30\0\x07\0' >> $rle/pnmtorle.rle
printf '\x52\xcc\0\0\0\0\x2c\x01\x03\0\x01\x01\x08\0\x08\x21' > $rle/grey-clear.rle
printf '\x41\0\x01\0\x02\0\x43\0\x0a\0\x46\0\x1f\x01\x07\0\x07\0' >> $rle/grey-clear.rle
printf '\x52\xcc\0\0\0\0\x02\0\x01\0\x06\x03\x08\0\x08\0' > $rle/alpha.rle
printf '\x02\xff\x05\x01\xff\x80\x02\0\x06\x01\x10\0\x02\x01\x05\x01\x01\x02\x02\x02\x06\x01\x33\0\x07\0' >> $rle/alpha.rle
printf '\x52\xcc\0\0\0\0\x02\0\x01\0\x02\x01\x08\x03\x01\0' > $rle/palette.rle
printf '\0\x10\0\x20\0\x30\0\x40\0\x50\0\xff''\x02\0\x05\x01\0\x01\x07\0' >> $rle/palette.rle
printf '\x52\xcc\0\0\0\0\x01\0\x01\0\x02\x03\x08\0\x08\0''\x02\0\x06\0\x05\0' > $rle/no-eof.rle

# Images, the first byte naming the format (fuzz_targets/image.rs: 0 PPM,
# 1 PGM, 2 PFM, 3 PNG, 4 OpenEXR, 5 Utah RLE, 6 JPEG): raw and plain PPM
# and PGM at 8 and 16 bits, PFM of both byte orders (with a NaN), a PNG of
# the test data, and the RLE seeds above.
im=corpus/image
printf '\0P6\n2 1\n255\n\x10\x20\x30\xff\x00\x80' > $im/raw.ppm
printf '\0P3\n# plain\n1 1\n15\n1 2 3\n' > $im/plain.ppm
printf '\0P6\n1 1\n65535\n\x01\x02\x03\x04\x05\x06' > $im/sixteen.ppm
printf '\1P5\n2 2\n255\n\x00\x40\x80\xff' > $im/raw.pgm
printf '\1P2\n2 1\n255\n0 255\n' > $im/plain.pgm
printf '\2PF\n1 1\n-1.0\n\x00\x00\x80\x3f\x00\x00\x00\x3f\x00\x00\xc0\x7f' > $im/le.pfm
printf '\2Pf\n2 1\n1.0\n\x3f\x80\x00\x00\x40\x00\x00\x00' > $im/be.pfm
{ printf '\3'; cat "$data"/glint-160x120.png; } > $im/glint.png
for r in $rle/*.rle; do { printf '\5'; cat "$r"; } > "$im/$(basename "$r")"; done

# Meshes: a tetrahedron in OFF (plain, with colours and normals, with
# every prefix), OBJ (flat, smooth, with materials named but not read),
# and PLY (ASCII with colours and normals, binary of both byte orders).
m=corpus/off
printf 'OFF\n4 4 6\n1 1 1\n-1 -1 1\n-1 1 -1\n1 -1 -1\n3 0 1 2\n3 0 2 3 255 0 0\n3 0 3 1 0.5 0.5 1\n3 1 3 2 7\n' > $m/tetra.off
printf 'CNOFF\n# normals and colours\n3 1 0\n0 0 0 0 0 1 1 0 0 1\n1 0 0 0 0 1 0 1 0 1\n0 1 0 0 0 1 0 0 1 1\n3 0 1 2\n' > $m/cnoff.off
printf 'STCN4nOFF\n3\n3 1 0\n0 0 0 2 0 0 1 1 0 0 1 0 0\n2 0 0 2 0 0 1 0 1 0 1 1 0\n0 2 0 2 0 0 1 0 0 1 1 0 1\n4 0 1 2 0\n' > $m/all-prefixes.off
m=corpus/obj
printf 'mtllib none.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0 0.5 0.5 0.5\nvn 0 0 1\nvt 0 0\ng flat\nusemtl red\nf 1 2 4 3\ng smooth\nf 1/1/1 2/1/1 3/1/1\nf -1//1 -2//1 -3//1\n' > $m/quad.obj
m=corpus/ply
printf 'ply\nformat ascii 1.0\ncomment seed\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0 0 1 255 0 0\n1 0 0 0 0 1 0 255 0\n0 1 0 0 0 1 0 0 255\n3 0 1 2\n' > $m/ascii.ply
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' > $m/le.ply
printf '\0\0\0\0\0\0\0\0\0\0\0\0''\0\0\x80\x3f\0\0\0\0\0\0\0\0''\0\0\0\0\0\0\x80\x3f\0\0\0\0''\x03\0\0\0\0\x01\0\0\0\x02\0\0\0' >> $m/le.ply
printf 'ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' > $m/be.ply
printf '\0\0\0\0\0\0\0\0\0\0\0\0''\x3f\x80\0\0\0\0\0\0\0\0\0\0''\0\0\0\0\x3f\x80\0\0\0\0\0\0''\x03\0\0\0\0\0\0\0\x01\0\0\0\x02' >> $m/be.ply
