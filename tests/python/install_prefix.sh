#!/usr/bin/env bash
# Installs the build (`cmake --install`: the program, the models, the C++ package and the Python
# module) into a scratch prefix the Python tests import armbench from (tests/python).
# Usage: install_prefix.sh BUILD_DIR PREFIX
set -euo pipefail
build=$1 prefix=$2
rm -rf "$prefix"   # the test's own scratch prefix under the build tree, made anew each run
# Only the components that install under the prefix: the hw target's `rt` component names an
# absolute /etc path (hw/packaging.cmake), which --prefix does not move.
for component in Unspecified development python; do
  cmake --install "$build" --prefix "$prefix" --component "$component"
done > "$prefix.log"
if grep -v -F "$prefix" "$prefix.log" | grep -q -e "Installing:" -e "Up-to-date:"; then
  echo "FAIL: cmake --install wrote outside the prefix:"; grep -v -F "$prefix" "$prefix.log"; exit 1
fi
site=$(find "$prefix" -type d -name armbench -path '*-packages/armbench')
test -f "$site/__init__.py" && ls "$site"/_core*.so > /dev/null
echo "installed: $prefix ($site)"
