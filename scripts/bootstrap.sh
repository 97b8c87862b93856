#!/usr/bin/env bash
# Quick start, step 1: install the Debian 12 packages the project needs, build everything into
# build/, and run the main job on a shipped sample.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake pkg-config git ca-certificates
  libtree-sitter-dev nlohmann-json3-dev libsqlite3-dev sqlite3
  libboost-dev libboost-program-options-dev doctest-dev
  clang-format python3
  libtomlplusplus-dev pre-commit python3-jsonschema
  libedit-dev
  neovim
)
# Optional: the ROS 1 plug-in (interpreter/plugins/ros, docs/ros.md) and its end-to-end test
# (rosmaster, rospy and the message modules for the mock robot). Without them the plug-in is
# not built and the test is skipped; YAGI_WITHOUT_ROS=1 leaves them out.
ros_packages=(
  libroscpp-dev libstd-msgs-dev libgeometry-msgs-dev libstd-srvs-dev
  python3-rosmaster python3-rospy python3-std-msgs python3-geometry-msgs python3-std-srvs
)
if [ "${YAGI_WITHOUT_ROS:-0}" != 1 ]; then
  packages+=("${ros_packages[@]}")
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "bootstrap: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)"

# The main job: parse a shipped sample and report any syntax error.
build/interpreter/yagi parse samples/hello.y
