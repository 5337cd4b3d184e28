#!/usr/bin/env bash
# Ninja incremental builds of the sample library through glint_add_materials
# (docs/performance.md, "Incremental builds"): a full build with an empty
# cache, a no-op build, a build after touching a leaf material (walls.glint)
# and after touching the shared base (bathroom_base.glint), after an edit of
# the base that changes what one leaf compiles to, each timed as a
# whole `ninja` process, with the number of glint steps it ran. Ratios are
# against the full build of the same run.
#   bash bench/incremental.sh [GLINT_EXE]     (default: build/tools/glint/glint)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
glint="$(realpath "${1:-$root/build/tools/glint/glint}")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$root/materials" "$work/materials"
cmake -S "$root/bench/incremental" -B "$work/build" -G Ninja -DGLINT_SOURCE_DIR="$root" \
  -DMATERIALS_DIR="$work/materials" -DGLINT_EXECUTABLE="$glint" -DGLINT_CACHE_DIR="$work/cache" >/dev/null

full=""
step() {
  local label="$1"
  local t0 t1 out steps
  t0=$(date +%s.%N)
  out="$(ninja -C "$work/build")"
  t1=$(date +%s.%N)
  steps=$(grep -c "glint compile" <<<"$out" || true)
  local secs
  secs=$(awk "BEGIN { print $t1 - $t0 }")
  [[ -z "$full" ]] && full="$secs"
  printf '%-34s %8.3f s  %7.4f of full  %d glint steps: %s\n' "$label" "$secs" "$(awk "BEGIN { print $secs / $full }")" \
    "$steps" "$(grep -o 'glint compile [a-z_]*' <<<"$out" | sed 's/glint compile //' | sort | tr '\n' ' ')"
}
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); glint: $glint"
step "full build (empty cache)"
step "no-op"
touch "$work/materials/walls.glint"
step "touch walls.glint (leaf)"
touch "$work/materials/bathroom_base.glint"
step "touch bathroom_base.glint"
touch "$work/materials/README-unrelated.txt"
step "touch an unrelated file"
# The metals' highlight model: new shaders for every metal variant.
sed -i '/abstract material metal/,/^}/ s/model: phong/model: blinn/' "$work/materials/bathroom_base.glint"
step "edit bathroom_base.glint (metal)"
rm -rf "$work/build/packages"
step "full build (warm cache)"
