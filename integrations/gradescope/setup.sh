#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image (Ubuntu 22.04 or Debian 12
# base): it installs the Debian packages the grader needs and builds it from the copy of this repository
# that the autograder zip carries (see make-autograder-zip.sh), then installs `grader` and `grader-worker`
# into /usr/local/bin, where run_autograder looks for them.
#
# Environment (for testing outside Gradescope):
#   AUTOGRADER_ROOT  the autograder folder (default /autograder)
#   GRADER_SOURCE    the grader's sources (default: $AUTOGRADER_ROOT/source/shader-grader, else
#                    $AUTOGRADER_ROOT/source when the repository itself was zipped)
#   GRADER_PREFIX    where the executables go (default /usr/local; bin/ under it)
#   GRADER_SKIP_APT  1: the packages are already installed (no apt-get)
#   GRADER_BUILD_JOBS  parallel build jobs (default: every core)
set -euo pipefail

root="${AUTOGRADER_ROOT:-/autograder}"
source_dir="${GRADER_SOURCE:-}"
if [ -z "$source_dir" ]; then
  if [ -f "$root/source/shader-grader/CMakeLists.txt" ]; then
    source_dir="$root/source/shader-grader"
  else
    source_dir="$root/source"
  fi
fi
prefix="${GRADER_PREFIX:-/usr/local}"

# The packages of scripts/install-deps.sh that building and running the grader needs (not the test and
# benchmark ones). Debian 12 names; Ubuntu 22.04 has the same.
packages=(
  build-essential cmake ninja-build pkg-config
  libosmesa6-dev libgl-dev
  glslang-dev glslang-tools
  libglm-dev libopenimageio-dev
  libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libfmt-dev
  libarchive-dev libxxhash-dev
  python3
)
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
if [ "${GRADER_SKIP_APT:-0}" != 1 ]; then
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"
fi

# Release build of the two executables only: no tests, no benchmarks.
build_dir="$source_dir/build/gradescope"
cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DGRADER_BUILD_TESTS=OFF -DGRADER_BUILD_BENCH=OFF
cmake --build "$build_dir" --target grader grader-worker --parallel "${GRADER_BUILD_JOBS:-$(nproc)}"
install_cmd=("${sudo_cmd[@]}")
if [ -w "$prefix" ] || { [ ! -e "$prefix" ] && [ -w "$(dirname "$prefix")" ]; }; then install_cmd=(); fi
"${install_cmd[@]}" install -d "$prefix/bin"
"${install_cmd[@]}" install -m 755 "$build_dir/grader/app/grader" "$build_dir/grader/app/grader-worker" "$prefix/bin/"

# Unpacking the zip may lose the executable bit; Gradescope copies run_autograder from here.
[ ! -f "$root/source/run_autograder" ] || chmod +x "$root/source/run_autograder" || true

# A smoke test: the grader starts and knows its catalogue.
"$prefix/bin/grader" explain >/dev/null
echo "setup.sh: grader installed in $prefix/bin"
