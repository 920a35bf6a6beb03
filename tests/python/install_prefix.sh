#!/usr/bin/env bash
# Installs the whole build (`cmake --install`: the program, the models, the C++ package and the
# Python module) into a scratch prefix the Python tests import armbench from (tests/python).
# Usage: install_prefix.sh BUILD_DIR PREFIX
set -euo pipefail
build=$1 prefix=$2
rm -rf "$prefix"   # the test's own scratch prefix under the build tree, made anew each run
cmake --install "$build" --prefix "$prefix" > "$prefix.log"
site=$(find "$prefix" -type d -name armbench -path '*-packages/armbench')
test -f "$site/__init__.py" && ls "$site"/_core*.so > /dev/null
echo "installed: $prefix ($site)"
