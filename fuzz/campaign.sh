#!/usr/bin/env bash
# The long fuzzing campaign (fuzz/README.md):
#   bash fuzz/campaign.sh SECONDS [HARNESS...]
# runs each harness (all of them by default) for SECONDS, one after another,
# on one core (-jobs=1 -workers=1), then prints per harness the inputs
# executed, libFuzzer's final coverage (cov: edges, ft: features), the
# corpus size and the number of crash inputs. The harnesses are built in
# build-fuzz (GLINT_FUZZ_BUILD_DIR) as bootstrap.sh's test mode builds them.
# Each harness's corpus grows in build-fuzz/campaign/NAME/corpus across runs,
# starting from fuzz/corpus/NAME; crash inputs are left beside it
# (crash-*, leak-*, timeout-*, oom-*), logs in .../log.txt.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:?usage: campaign.sh SECONDS [HARNESS...]}"
shift
build="${GLINT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
harnesses=("$@")
((${#harnesses[@]})) || harnesses=(fuzz_ktx2 fuzz_cli_numbers fuzz_gltf fuzz_frontend fuzz_image fuzz_scene fuzz_scene_path)

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DGLINT_FUZZ=ON -DGLINT_BUILD_TESTS=OFF -DGLINT_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" --target glint_fuzz -j "${GLINT_FUZZ_BUILD_JOBS:-2}" -- --no-print-directory >/dev/null

summary=()
failed=0
for h in "${harnesses[@]}"; do
  dir="$build/campaign/$h"
  mkdir -p "$dir/corpus"
  dict=()
  [[ -f "$root/fuzz/$h.dict" ]] && dict=(-dict="$root/fuzz/$h.dict")
  echo "campaign: $h for $seconds s" >&2
  rc=0
  (cd "$dir" && "$build/fuzz/$h" -max_total_time="$seconds" -jobs=1 -workers=1 -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$dir/" "${dict[@]}" \
    "$dir/corpus" "$root/fuzz/corpus/$h") >"$dir/log.txt" 2>&1 || rc=$?
  # -jobs=1 sends the fuzzer's output to fuzz-0.log in the working folder.
  log="$dir/log.txt"
  [[ -f "$dir/fuzz-0.log" ]] && cat "$dir/fuzz-0.log" >>"$log" && rm -f "$dir/fuzz-0.log"
  execs="$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*$' || echo '?')"
  last="$(grep -E '^#[0-9]+' "$log" | tail -1)"
  cov="$(grep -o 'cov: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo '?')"
  ft="$(grep -o 'ft: [0-9]*' <<<"$last" | grep -o '[0-9]*' || echo '?')"
  corp="$(find "$dir/corpus" -type f | wc -l)"
  crashes="$(find "$dir" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)"
  ((rc == 0 && crashes == 0)) || failed=$((failed + 1))
  summary+=("$(printf '%-18s %12s %8s %8s %8s %8s %4s' "$h" "$execs" "$cov" "$ft" "$corp" "$crashes" "$rc")")
done
printf '%-18s %12s %8s %8s %8s %8s %4s\n' harness inputs cov ft corpus crashes rc
printf '%s\n' "${summary[@]}"
echo "$((${#harnesses[@]} - failed)) passed, $failed failed"
((failed == 0))
