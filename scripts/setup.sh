#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need. Idempotent: when everything is
# present it only runs dpkg-query and returns.
#   scripts/setup.sh           everything: the tools, the tests, the benchmarks, the Python module,
#                              sanitizers and fuzzing (clang), the editor tests (chromium, neovim)
#   scripts/setup.sh --tools   only what configuring and building the command-line tools needs
#                              (scripts/quickstart.sh)
set -euo pipefail
# Configuring needs Catch2 and Google Benchmark even when only the tools are built (CMake finds
# them once for the whole tree); both are header/small library packages. uuid-dev: Debian's
# static ANTLR runtime links libuuid, and libantlr4-runtime-dev does not depend on it.
# libmeshoptimizer-dev: mcl-gen's levels of detail and EXT_meshopt_compression.
packages=(
  build-essential cmake ninja-build pkg-config python3
  antlr4 libantlr4-runtime-dev uuid-dev
  nlohmann-json3-dev libglm-dev libcli11-dev libmeshoptimizer-dev
  catch2 libbenchmark-dev
)
if [ "${1:-}" != "--tools" ]; then
  packages+=(
    pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml parallel
    assimp-utils
    clang libclang-rt-14-dev
    chromium neovim
  )
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js and npm by command, not by package: a machine may already have a Node.js build that
# bundles npm, and Debian's npm package would conflict with it.
if [ "${1:-}" != "--tools" ]; then
  command -v node >/dev/null 2>&1 || missing+=(nodejs)
  command -v npm >/dev/null 2>&1 || missing+=(npm)
fi
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
