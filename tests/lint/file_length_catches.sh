#!/usr/bin/env bash
# lint.file_length_catches: scripts/function_metrics.py reports a file of 351 lines and not one of
# 350 (the house limit). The two fixtures are written into SCRATCH, a directory no
# compile_commands.json entry lies under, so only the file-length check runs on it.
# Usage: file_length_catches.sh SCRATCH BUILD_DIR PYTHON FUNCTION_METRICS
set -euo pipefail
scratch=$1 build=$2
shift 2
rm -rf "$scratch" && mkdir -p "$scratch"
seq 351 | sed 's|.*|// a line|' > "$scratch/long.cpp"
seq 350 | sed 's|.*|// a line|' > "$scratch/at_limit.hpp"
[ "$(wc -l < "$scratch/long.cpp")" -eq 351 ] && [ "$(wc -l < "$scratch/at_limit.hpp")" -eq 350 ]
status=0
out=$("$@" -p "$build" "$scratch" 2>&1) || status=$?
echo "$out"
[ "$status" -eq 1 ] || { echo "expected exit 1 (a finding), got $status"; exit 1; }
grep -q "long.cpp: 351 lines > 350" <<<"$out" || { echo "the 351-line file was not reported"; exit 1; }
if grep -q "at_limit" <<<"$out"; then echo "the 350-line file was reported"; exit 1; fi
echo "file length: 351 reported, 350 not"
