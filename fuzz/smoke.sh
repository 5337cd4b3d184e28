#!/usr/bin/env bash
# One harness's smoke run: smoke.sh BINARY CORPUS SCRATCH SECONDS [-dict=FILE]
# (GLINT_FUZZ_SMOKE_SECONDS, when set, replaces SECONDS).
# The seed corpus is read, not written: new inputs go to SCRATCH, which is
# emptied first. Exit status: libFuzzer's (non-zero on any crash, leak,
# timeout or out-of-memory); the crash input is left in SCRATCH.
set -euo pipefail
bin="$1" corpus="$2" scratch="$3" seconds="${GLINT_FUZZ_SMOKE_SECONDS:-$4}"
shift 4
rm -rf "$scratch" && mkdir -p "$scratch/new"
cd "$scratch"
exec "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$scratch/" "$@" "$scratch/new" "$corpus"
