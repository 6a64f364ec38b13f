#!/usr/bin/env bash
# Installs every Debian 12 package the build, tests and benchmarks need, skipping what is
# already installed. Runs apt-get as root (with sudo only when not root already).
# libpng-dev: PNG output (io/render). libassimp-dev and assimp-testmodels: the BVH reader's
# peer test (tests/io/mocap/bvh_reader_peer: Assimp on the BVH files Debian ships with it).
set -euo pipefail

packages=(
  build-essential cmake clang clang-format libclang-rt-14-dev
  libeigen3-dev libceres-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libtinygltf-dev
  libtbb-dev libassimp-dev assimp-testmodels
  zlib1g-dev libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-videoio-dev
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev
  libpng-dev
  chromium libjs-three  # test tooling: the headless glTF viewer check (docs/animation_data.md)
)

# Debian's Blender for the cloth scene script's test (scripts/blender/, docs/cloth.md): not
# installed by default, it costs CI about 40 s and 105 MB of downloads (440 MB on disk with
# python3-numpy, which its glTF importer needs); the test skips with a message without it.
if [ "${MANNEQUIN_SETUP_BLENDER:-0}" = 1 ]; then
  packages+=(blender python3-numpy)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
# Test tooling (not needed to build or use mannequin): the Khronos glTF-Validator for the glTF
# tests (npm, into .tools/node of the source tree; the tests assert the same properties in C++
# when it is missing), and Chromium + Debian's three.js for the headless viewer check.
install_test_tools() {
  local root
  root=$(cd "$(dirname "$0")/.." && pwd)
  if command -v npm >/dev/null && [ ! -d "$root/.tools/node/node_modules/gltf-validator" ]; then
    echo "setup: npm install gltf-validator into $root/.tools/node"
    mkdir -p "$root/.tools/node"
    npm install --silent --prefix "$root/.tools/node" gltf-validator@2.0.0-dev.3.10 ||
      echo "setup: npm install failed; the glTF tests fall back to their C++ checks"
  fi
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  install_test_tools
  exit 0
fi
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "setup: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_test_tools
