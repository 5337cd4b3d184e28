#!/usr/bin/env bash
# One harness's smoke run: smoke.sh BINARY CORPUS SCRATCH SECONDS [-dict=FILE]
# (GLINT_FUZZ_SMOKE_SECONDS, when set, replaces SECONDS).
# The seed corpus is read, not written: new inputs go to SCRATCH, which is
# emptied first. Mutations follow a fixed seed (GLINT_FUZZ_SEED, default 1),
# so a smoke repeats the same inputs until timing enters libFuzzer's choices
# (two 5 s runs of fuzz_ktx2 agreed for their first ~3,800 inputs; 10 s of
# fuzz_image is ~600): a red smoke is reproducible, and CI's is the start of
# what a longer smoke ran before landing. campaign.sh explores.
# Exit status: libFuzzer's (non-zero on any crash, leak, timeout or
# out-of-memory); the crash input is left in SCRATCH.
set -euo pipefail
bin="$1" corpus="$2" scratch="$3" seconds="${GLINT_FUZZ_SMOKE_SECONDS:-$4}"
shift 4
rm -rf "$scratch" && mkdir -p "$scratch/new"
cd "$scratch"
exec "$bin" -seed="${GLINT_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$scratch/" "$@" "$scratch/new" "$corpus"
