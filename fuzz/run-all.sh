#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 30) from its corpus,
# with libFuzzer's per-input time limit (10 s) and memory limit (2 GiB),
# one after the other. Exits non-zero if any target crashed, hung or ran
# out of memory; the input that did it is in fuzz/artifacts/TARGET/.
# Extra arguments go to libFuzzer (e.g. -jobs=2). Needs the nightly
# toolchain and cargo-fuzz (README.md).
#
# No sanitizer: glint forbids unsafe code, so AddressSanitizer would find
# little and halve the executions; overflow checks and debug assertions
# stay on (cargo fuzz's default).
set -euo pipefail
cd "$(dirname "$0")"
seconds=${1:-30}
shift || true
targets=(nff rayshade_preprocess rayshade heightfield render_tiny rle)

./seed-corpora.sh
cargo +nightly fuzz build --sanitizer none
failed=()
for target in "${targets[@]}"; do
    echo "== $target: ${seconds}s"
    # cargo fuzz run exits non-zero on a crash, a timeout (-timeout) or an
    # out-of-memory (-rss_limit_mb, also -malloc_limit_mb by default).
    if ! cargo +nightly fuzz run --sanitizer none "$target" "corpus/$target" -- \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 "$@"; then
        failed+=("$target")
    fi
done
if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzzing found problems in: ${failed[*]} (inputs in fuzz/artifacts/)" >&2
    exit 1
fi
echo "fuzzing: no crash, hang or out-of-memory in ${targets[*]}"
