#!/usr/bin/env bash
# Whole-result atomicity of `armbench reproduce` and `armbench run` (experiment/staging_dir.hpp):
#  - kill -9 at random instants of a reproduction over a complete earlier one, TRIALS times: --out
#    holds either the previous result intact or the new one complete, never a mix, never nothing;
#    beside it at most the killed run's staging directory, which the next run removes;
#  - SIGTERM / SIGINT during `run` and `reproduce`: nothing at all is left beside --out;
#  - a bad case3.yaml over a complete result: refused before Case 1 runs, nothing replaced.
# Usage: kill_reproduce_test.sh ARMBENCH_EXE SOURCE_DIR SCRATCH [TRIALS]
set -euo pipefail
set -m  # background jobs in their own process groups, so SIGINT is not ignored in them
exe=$1 src=$2 scratch=$3 trials=${4:-20}
rm -rf "$scratch" && mkdir -p "$scratch"
out=$scratch/out
repro=("$exe" reproduce --experiments "$src/experiments" --no-render --quiet --jobs 2)
fail() { echo "FAIL: $*" >&2; exit 1; }

# Content that must not depend on which complete result is there (the manifests hold wall times).
fingerprint() {
  (cd "$1" && find . -type f ! -name manifest.json ! -name trial_marker ! -name user_note.txt | LC_ALL=C sort |
     xargs sha256sum) | sha256sum | cut -d' ' -f1
}

start=$(date +%s.%N)
"${repro[@]}" --out "$out" >/dev/null
duration=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
frac() { awk -v d="$duration" -v f="$1" 'BEGIN { printf "%.3f", d * f }'; }
expected=$(fingerprint "$out")
echo "one reproduction: ${duration} s; fingerprint $expected"
echo "written by the user" > "$out/user_note.txt"   # carried into every new tree

# A bad case3.yaml over that complete result: refused before the first simulation step (no case
# reports its simulated time), status 2 naming the file, the previous result untouched.
bad=$scratch.bad
rm -rf "$bad" && mkdir -p "$bad" && cp -r "$src/experiments" "$bad/" && ln -s "$src/models" "$bad/models"
sed -i 's/^cycles: 1$/cycles: 5000/' "$bad/experiments/case3.yaml"
rc=0
"$exe" reproduce --experiments "$bad/experiments" --no-render --jobs 2 --out "$out" --force >"$bad/stdout" 2>"$bad/stderr" || rc=$?
[ "$rc" = 2 ] || fail "a bad case3.yaml: exit $rc, expected 2"
grep -q 'case3.yaml:25' "$bad/stderr" || fail "a bad case3.yaml: the message does not name case3.yaml:25: $(cat "$bad/stderr")"
if grep -q 'simulated' "$bad/stdout" "$bad/stderr"; then fail "a bad case3.yaml: a case was simulated before it was read"; fi
[ "$(fingerprint "$out")" = "$expected" ] || fail "a bad case3.yaml changed the previous result"
[ -z "$(cd "$scratch" && ls -A | grep -v -x out)" ] || fail "a bad case3.yaml left something beside --out"
rm -rf "$bad"
echo "a bad case3.yaml: refused before any simulation, the previous result intact"

check_out() {  # $1: trial
  [ -d "$out" ] || fail "trial $1: --out is gone"
  [ "$(cat "$out/user_note.txt")" = "written by the user" ] || fail "trial $1: the user's file was lost"
  local marked=0 c
  for c in case1 case2 case3; do [ -e "$out/$c/trial_marker" ] && marked=$((marked + 1)); done
  [ $marked -eq 0 ] || [ $marked -eq 3 ] || fail "trial $1: a mix of old and new case directories ($marked/3 old)"
  [ "$(fingerprint "$out")" = "$expected" ] || fail "trial $1: --out is neither the old nor a complete new result"
  if find "$out" -name '*.tmp-*' | grep -q .; then fail "trial $1: staging left inside --out"; fi
  local extra
  extra=$(cd "$scratch" && ls -A | grep -v -x out | grep -v -E '^out\.tmp-[0-9]+-......$' || true)
  [ -z "$extra" ] || fail "trial $1: left beside --out: $extra"
  for c in case1 case2 case3; do touch "$out/$c/trial_marker"; done
}

for c in case1 case2 case3; do touch "$out/$c/trial_marker"; done
new=0
for trial in $(seq 1 "$trials"); do
  delay=$(frac "$(awk -v r=$RANDOM 'BEGIN { print 1.2 * r / 32767 }')")
  "${repro[@]}" --out "$out" --force >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 $pid 2>/dev/null || true
  wait $pid 2>/dev/null || true
  [ -e "$out/case1/trial_marker" ] || new=$((new + 1))
  check_out "$trial"
done
echo "kill -9: $trials trials, $new of them found the new result complete, the rest the previous one intact"

# The next run removes the staging directories killed runs left.
"${repro[@]}" --out "$out" --force >/dev/null
left=$(cd "$scratch" && ls -A | grep -v -x out || true)
[ -z "$left" ] || fail "stale staging directories not removed: $left"

# SIGTERM and SIGINT: the staging directory is removed before the process dies.
for sig in TERM INT; do
  mkdir -p "$scratch.runs"  # not beside --out of the reproductions: check_out lists that directory
  rm -rf "$scratch.runs/run_$sig"
  "$exe" run "$src/experiments/case1.yaml" --out "$scratch.runs/run_$sig" --controllers sofc --quiet --no-render &
  pid=$!
  sleep "$(frac 0.16)"
  kill -$sig $pid 2>/dev/null || true
  wait $pid 2>/dev/null && echo "(run finished before SIG$sig)"
  if ls -A "$scratch.runs" | grep -q "^run_$sig\.tmp-"; then fail "SIG$sig left a staging directory"; fi
  "${repro[@]}" --out "$out" --force >/dev/null 2>&1 &
  pid=$!
  sleep "$(frac 0.33)"
  kill -$sig $pid 2>/dev/null || true
  wait $pid 2>/dev/null && echo "(reproduce finished before SIG$sig)"
  if ls -A "$scratch" | grep -q '^out\.tmp-'; then fail "SIG$sig left a reproduction staging directory"; fi
  check_out "SIG$sig"
done
echo "PASS"
