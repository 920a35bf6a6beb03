#!/usr/bin/env bash
# The installed C++ package, from outside the tree (issue 16):
#   1. `cmake --install BUILD --prefix SCRATCH/prefix` (components Unspecified and development);
#   2. only public headers are installed (a private one, plant/multibody_world.hpp, is not), each
#      compiles on its own from the prefix, and no installed file names the source or build tree;
#   3. a consumer project (consumer/) finds the package with find_package(armbench CONFIG), links
#      armbench::control, ::plant and ::experiment, builds and runs (a PID loop on the plant);
#   4. a one-file program builds with `pkg-config --cflags --libs armbench-control` alone and runs.
# Usage: install_consumer_test.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 source=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"   # the test's own scratch directory (under the build tree), made anew each run
mkdir -p "$scratch"
prefix=$scratch/prefix

# The components that install under the prefix (the models are in Unspecified; the hw target's
# `rt` component names an absolute /etc path, which --prefix does not move).
for component in Unspecified development; do
  cmake --install "$build" --prefix "$prefix" --component "$component"
done > "$scratch/install.log"
if grep -v -F "$prefix" "$scratch/install.log" | grep -q -e "Installing:" -e "Up-to-date:"; then
  echo "FAIL: cmake --install wrote outside the prefix:"; grep -v -F "$prefix" "$scratch/install.log"; exit 1
fi
inc=$prefix/include/armbench
test -f "$inc/control/controller_factory.hpp" || { echo "FAIL: public header not installed"; exit 1; }
if [ -e "$inc/plant/multibody_world.hpp" ] || [ -e "$inc/control/core/composed_controller.hpp" ]; then
  echo "FAIL: a private header was installed"; exit 1
fi
if grep -rlF --include="*.cmake" --include="*.pc" --include="*.hpp" -e "$source" -e "$build" "$prefix"; then
  echo "FAIL: the installed files above name the source or build tree"; exit 1
fi
# Each header alone, two compilers at a time (the machine's 2 cores).
export INC=$inc EIGEN_FLAGS=$(pkg-config --cflags eigen3)
count=$(cd "$inc" && find . -name '*.hpp' | wc -l)
(cd "$inc" && find . -name '*.hpp' | sed 's|^\./||' | sort) | xargs -P 2 -I{} sh -c \
  'echo "#include <{}>" | c++ -std=c++20 -fsyntax-only -I"$INC" $EIGEN_FLAGS -x c++ - ||
   { echo "FAIL: {} does not compile on its own from the installed tree"; exit 255; }'
echo "headers: $count public headers compile on their own"

cmake -S "$here/consumer" -B "$scratch/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" > "$scratch/consumer_configure.log"
cmake --build "$scratch/consumer" > "$scratch/consumer_build.log"
"$scratch/consumer/consumer" "$prefix/share/armbench/models" "$source/experiments/case2.yaml"

libdir=$(dirname "$(find "$prefix" -name armbench-control.pc)")
pc_flags=$(PKG_CONFIG_PATH=$libdir pkg-config --cflags --libs armbench-control)
c++ "$here/pkgconfig_consumer.cpp" $pc_flags -o "$scratch/pkgconfig_consumer"
"$scratch/pkgconfig_consumer"
echo "package: ok"
