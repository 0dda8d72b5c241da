#!/usr/bin/env bash
# Instancing is real: one object of 2,000 spheres placed N times (up to
# 10,000, i.e. 20 million spheres) renders in memory that grows with the
# instances, not with the spheres. Writes a Rayshade scene per N, renders it
# at 512 x 512 with one sample per pixel, and prints peak memory (GNU time's
# maximum resident set) and wall time. Usage: bench/instancing.sh [N...]
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
GLINT=${GLINT:-target/release/glint}
DIR=$(mktemp -d)
trap 'rm -rf "$DIR"' EXIT
counts=("$@")
[ ${#counts[@]} -gt 0 ] || counts=(1 10 100 1000 10000)
printf '| instances | spheres | peak memory (MB) | bytes per instance | time (s) |\n| ---: | ---: | ---: | ---: | ---: |\n'
base=""
for n in "${counts[@]}"; do
  python3 - "$n" > "$DIR/inst.ray" <<'PY'
import math, random, sys
n = int(sys.argv[1])
rng = random.Random(1)
print("eyep 0 -260 120\nlookp 0 0 0\nup 0 0 1\nfov 40\nscreen 512 512")
print("light 1 directional 1 -1 2\nsurface s diffuse .7 .6 .5 specular .3 .3 .3 specpow 20")
print("name cluster list")
for _ in range(2000):
    # A ball of balls, radius about 5.
    r = 5 * rng.random() ** (1 / 3)
    t, p = rng.uniform(0, 2 * math.pi), math.acos(rng.uniform(-1, 1))
    print(f"sphere s 0.25 {r*math.sin(p)*math.cos(t):.4f} {r*math.sin(p)*math.sin(t):.4f} {r*math.cos(p):.4f}")
print("end")
side = math.ceil(n ** 0.5)
for k in range(n):
    x, y = k % side, k // side
    s = 0.6 + 0.4 * rng.random()
    print(f"object cluster scale {s:.3f} {s:.3f} {s:.3f} rotate 0 0 1 {rng.uniform(0, 360):.1f} "
          f"translate {(x - side / 2) * 12 * 100 / max(side, 1) / 8:.3f} {(y - side / 2) * 12 * 100 / max(side, 1) / 8:.3f} 0")
PY
  /usr/bin/time -f '%M %e' -o "$DIR/time" "$GLINT" render "$DIR/inst.ray" --samples 1 -q -o "$DIR/inst.png"
  read -r kb secs < "$DIR/time"
  [ -n "$base" ] || base=$kb
  # Memory per instance beyond the first count's run (none for that run).
  per=$(( n > counts[0] ? (kb - base) * 1024 / (n - counts[0]) : 0 ))
  printf '| %s | %s | %s | %s | %s |\n' "$n" "$((n * 2000))" "$((kb / 1024))" "$per" "$secs"
done
