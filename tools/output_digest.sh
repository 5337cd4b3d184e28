#!/usr/bin/env bash
# Digest of everything `glint compile`, `glint build` and `glint bake` write
# for the sample library, the bathroom and two real maps, one line per file:
#   <sha256>  <path>
# Two glints (before and after a refactor) are compared by diffing their
# digests, run on the same machine (the fast filter's results depend on the
# tap loop the CPU selects):
#   bash tools/output_digest.sh OLD/glint /tmp/old > /tmp/old.txt
#   bash tools/output_digest.sh build/tools/glint/glint /tmp/new > /tmp/new.txt
#   diff /tmp/old.txt /tmp/new.txt
# timings.json is left out (wall-clock seconds). report.json's inputs.key
# hashes the running glint's build ID, so it differs between any two
# binaries; the digest lists report.json with that one field blanked.
set -euo pipefail
glint="$(realpath "$1")"
work="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rm -rf "$work"
mkdir -p "$work"
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/glint-runtime-$(id -u)}"
mkdir -p "$XDG_RUNTIME_DIR"

"$glint" compile "$root"/materials/*.glint -o "$work/compile" --no-cache >/dev/null 2>&1
"$glint" compile "$root"/materials/*.glint -o "$work/compile-spv-essl" --targets spv,essl300 -O s --no-cache \
  >/dev/null 2>&1
GLINT_CACHE_DIR="$work/cache" "$glint" build "$root/scenes/bathroom.scene.json" -o "$work/build" --quiet >/dev/null 2>&1
mkdir -p "$work/bake"
for map in venice forest; do
  src="$root/.cache/assets/decoded/$map.exr"
  [[ -f "$src" ]] || continue
  "$glint" bake "$src" -o "$work/bake/$map.ktx2" --size 64 --quiet >/dev/null 2>&1
  "$glint" bake "$src" -o "$work/bake/$map-linear.ktx2" --size 32 --layout linear --quiet >/dev/null 2>&1
done
rm -rf "$work/cache"

cd "$work"
find . -type f ! -name timings.json ! -name report.json | LC_ALL=C sort | xargs sha256sum
# report.json with the build-ID-dependent key blanked.
find . -type f -name report.json | LC_ALL=C sort | while read -r f; do
  printf '%s  %s (inputs.key blanked)\n' \
    "$(sed -E 's/("key": )"[0-9a-f]{32}"/\1""/' "$f" | sha256sum | cut -d' ' -f1)" "$f"
done
