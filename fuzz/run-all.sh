#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 30) from its corpus,
# with libFuzzer's per-input time limit (10 s; image and rle 90 s) and memory
# limit (2 GiB),
# one after the other. Exits non-zero if any target crashed, hung or ran
# out of memory; the input that did it is in fuzz/artifacts/TARGET/.
# Extra arguments go to libFuzzer (e.g. -jobs=2). Needs the nightly
# toolchain only: the targets are built here with the instrumentation
# flags cargo-fuzz passes (cargo-fuzz 0.13's defaults), so a machine
# without cargo-fuzz (CI) does not spend minutes installing it;
# `cargo fuzz run TARGET` works the same for one target by hand.
#
# No sanitizer: glint forbids unsafe code, so AddressSanitizer would find
# little and halve the executions; overflow checks and debug assertions
# stay on (cargo fuzz's default). FUZZ_OPT_LEVEL (default 3) trades
# executions per second for build time: CI's ten seconds a target use 1.
set -euo pipefail
cd "$(dirname "$0")"
seconds=${1:-30}
shift || true
targets=(nff rayshade_preprocess rayshade heightfield render_tiny rle off obj ply image)
triple=$(rustc +nightly -vV | sed -n 's/^host: //p')

./seed-corpora.sh
RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing \
-Cllvm-args=-simplifycfg-branch-fold-threshold=0 -Cllvm-args=-sanitizer-coverage-stack-depth \
-Cdebug-assertions -Coverflow-checks" \
CARGO_PROFILE_RELEASE_OPT_LEVEL="${FUZZ_OPT_LEVEL:-3}" \
    cargo +nightly build --release --target "$triple" --bins \
    --config 'profile.release.debug="line-tables-only"'
failed=()
for target in "${targets[@]}"; do
    echo "== $target: ${seconds}s"
    mkdir -p "artifacts/$target"
    # libFuzzer exits non-zero on a crash, a timeout (-timeout) or an
    # out-of-memory (-rss_limit_mb, also -malloc_limit_mb by default).
    # A few bytes of image header may ask for up to glint's 2^26 pixels,
    # which the instrumented build takes tens of seconds to fill (a
    # 40-byte RLE file of 65,406 x 511: 26 s; a 20-byte one of 3,072 x
    # 20,483 through the rle target: 20 s; glint itself 3 s): slow, not
    # hung. The targets that read such headers get 90 s.
    limit=10
    case $target in image | rle) limit=90 ;; esac
    if ! "target/$triple/release/$target" "corpus/$target" \
        -artifact_prefix="artifacts/$target/" \
        -max_total_time="$seconds" -timeout="$limit" -rss_limit_mb=2048 \
        -print_final_stats=1 "$@"; then
        failed+=("$target")
    fi
done
if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzzing found problems in: ${failed[*]} (inputs in fuzz/artifacts/)" >&2
    exit 1
fi
echo "fuzzing: no crash, hang or out-of-memory in ${targets[*]}"
