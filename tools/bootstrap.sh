#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine (run as root) and for CI:
#   bash tools/bootstrap.sh run    install what is missing, build, run the main job
#   bash tools/bootstrap.sh test   install what is missing, build, run the whole test suite,
#                                  then the fuzz smoke (fuzz/README.md) in build-fuzz
# Every step is skipped when there is nothing to do, so reruns are quick.
set -euo pipefail

mode="${1:-run}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${GLINT_BUILD_DIR:-$root/build}"
jobs="$(nproc)"

# Vulkan loaders and tools want a runtime directory.
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/glint-runtime-$(id -u)}"
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"

say() { printf 'bootstrap: %s\n' "$*" >&2; }

# --- Debian packages ---------------------------------------------------------
packages=(
  build-essential cmake pkg-config git
  glslang-dev glslang-tools spirv-tools libspirv-cross-c-shared-dev spirv-cross spirv-headers
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  libglm-dev libopenimageio-dev openimageio-tools libopenexr-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libtinygltf-dev libdraco-dev libxxhash-dev
  libgtest-dev libbenchmark-dev libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libembree-dev
  clang libclang-rt-14-dev
  chromium ninja-build
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from elsewhere (nvm, NodeSource); Debian's only if absent.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
if ((${#missing[@]})); then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# --- npm fixtures: real CC0 HDR maps and glTF models (docs/method.md §6) ----
assets_version=1.7.0
assets_dir="$root/.cache/assets/pmndrs-assets-$assets_version"
if [[ ! -f "$assets_dir/package.json" ]]; then
  say "fetching @pmndrs/assets@$assets_version"
  tmp="$(mktemp -d)"
  if (cd "$tmp" && npm pack --silent "@pmndrs/assets@$assets_version" >/dev/null 2>&1); then
    mkdir -p "$assets_dir"
    tar -xzf "$tmp"/*.tgz -C "$assets_dir" --strip-components=1
  else
    say "warning: could not fetch @pmndrs/assets (offline?); tests that need it will say so"
  fi
  rm -rf "$tmp"
fi

# Decode the base64 data-URI modules into plain .glb / .exr files.
decoded="$root/.cache/assets/decoded"
if [[ -f "$assets_dir/package.json" && ! -f "$decoded/.complete-$assets_version" ]]; then
  mkdir -p "$decoded"
  for js in "$assets_dir"/models/*.glb.js "$assets_dir"/hdri/*.exr.js; do
    [[ -f "$js" ]] || continue
    out="$decoded/$(basename "${js%.js}")"
    sed -e "s/^export default '[^,]*,//" -e "s/'[[:space:]]*;\{0,1\}[[:space:]]*\$//" "$js" | base64 -d >"$out.tmp"
    mv "$out.tmp" "$out"
  done
  touch "$decoded/.complete-$assets_version"
fi

# npm tools the tests use, pinned, installed into .cache/node:
#   ktx-parse        an independent KTX 2.0 reader the tests check glint's files with;
#   playwright-core  drives Debian's chromium headless (tests/browser/); it never
#                    downloads a browser of its own.
node_dir="$root/.cache/node"
node_packages=(ktx-parse@2.0.0 playwright-core@1.66.0)
for spec in "${node_packages[@]}"; do
  name="${spec%@*}"
  want="${spec##*@}"
  have="$(node -p "require('$node_dir/node_modules/$name/package.json').version" 2>/dev/null || true)"
  [[ "$have" == "$want" ]] && continue
  say "installing $spec"
  mkdir -p "$node_dir"
  PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --silent --no-audit --no-fund --prefix "$node_dir" "$spec" \
    >/dev/null 2>&1 || say "warning: could not install $spec (offline?); the tests that need it will say so"
done

# --- build ---------------------------------------------------------------------
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -j "$jobs" -- --no-print-directory >/dev/null 2>"$build/build-errors.log" || {
  cat "$build/build-errors.log" >&2
  exit 1
}

case "$mode" in
  run)
    # The main job: build exactly what the bathroom scene needs — its
    # variants for every target (the package), its probe captured and baked
    # (only the levels its draws sample), every view rendered — and print the
    # funnel, the savings and where the pictures are. With nothing changed it
    # is up to date in milliseconds.
    "$build/tools/glint/glint" build "$root/scenes/bathroom.scene.json" -o "$build/bathroom"
    # Every variant of the sample library against the CPU reference (~15 s
    # warm): GLINT_RUN_VERIFY=1.
    if [[ "${GLINT_RUN_VERIFY:-0}" != 0 ]]; then
      "$build/tools/glint/glint" verify "$root"/materials/*.glint --heatmaps "$build/verify"
    fi
    ;;
  test)
    status=0
    ctest --test-dir "$build" --output-on-failure -j "$jobs" || status=1
    # The fuzz smoke: every libFuzzer harness on its seed corpus for a fixed
    # time, in a build folder of its own (clang, glint's code under ASan and
    # UBSan); any crash fails the run. GLINT_FUZZ_SMOKE=0 skips it.
    if [[ "${GLINT_FUZZ_SMOKE:-1}" != 0 ]]; then
      fuzz_build="${GLINT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
      if [[ ! -f "$fuzz_build/CMakeCache.txt" ]]; then
        cmake -S "$root" -B "$fuzz_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
          -DCMAKE_CXX_COMPILER=clang++ -DGLINT_FUZZ=ON -DGLINT_BUILD_TESTS=OFF -DGLINT_BUILD_BENCH=OFF >/dev/null
      fi
      mkdir -p "$fuzz_build"
      if cmake --build "$fuzz_build" --target glint_fuzz -j "$jobs" -- --no-print-directory >/dev/null \
        2>"$fuzz_build/build-errors.log"; then
        say "fuzz smoke: each harness for ${GLINT_FUZZ_SMOKE_SECONDS:-10} s"
        ctest --test-dir "$fuzz_build" --output-on-failure -j "$jobs" || status=1
      else
        cat "$fuzz_build/build-errors.log" >&2
        status=1
      fi
    fi
    exit "$status"
    ;;
  *)
    say "unknown mode '$mode': expected run or test"
    exit 2
    ;;
esac
