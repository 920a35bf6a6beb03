#!/usr/bin/env bash
# A full disk (issue 12): `armbench run`, `reproduce` and `render` into a small tmpfs that holds a
# previous complete run. Each must fail with a documented non-zero status and a message naming the
# path it could not write, leave nothing in the tmpfs beyond what was there before (no partial
# file, no staging directory) and the previous result byte for byte as it was. A run whose numbers
# fit but whose pictures do not publishes the numbers without any picture (status 4).
# The tmpfs is mounted in a private mount namespace (unshare), so it never shows in the host's mount
# table and is gone with the test even if the test is killed; it is unmounted at the end. Without
# the right to mount (neither root nor an unprivileged user namespace) the test is skipped (77).
# Usage: full_disk_test.sh ARMBENCH_EXE SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 scratch=$3
if [ "${ARMBENCH_FULL_DISK_NAMESPACE:-}" != 1 ]; then
  export ARMBENCH_FULL_DISK_NAMESPACE=1
  if [ "$(id -u)" = 0 ] && unshare --mount --propagation private true 2>/dev/null; then
    exec unshare --mount --propagation private "$0" "$@"
  elif unshare --user --map-root-user --mount true 2>/dev/null; then
    exec unshare --user --map-root-user --mount "$0" "$@"
  fi
  echo "skipped: cannot make a private mount namespace here (not root, no user namespaces)"
  exit 77
fi

disk=$scratch/disk
rm -rf "$scratch" && mkdir -p "$disk"
# 3 MiB: a one-cycle PID run of Case 1 (about 0.35 MB) fits; a reproduction (about 17 MB), a run of
# every controller (about 11 MB) and the frames of a rendering do not.
if ! mount -t tmpfs -o size=3m,mode=0755 armbench-full-disk "$disk" 2>"$scratch/mount.err"; then
  echo "skipped: cannot mount a tmpfs here: $(cat "$scratch/mount.err")"
  exit 77
fi
trap 'umount "$disk"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# The previous complete result, and what the tmpfs holds with it.
"$exe" run "$src/experiments/case1.yaml" --out "$disk/previous" --controllers pid --cycles 1 --quiet --no-render ||
  { echo "FAIL: the previous run does not fit a 3 MiB tmpfs"; exit 1; }
echo "the tmpfs before: $(du -sk "$disk" | cut -f1) kB used of $(df -k --output=size "$disk" | tail -1 | tr -d ' ') kB"
snapshot() { (cd "$disk" && find . -printf '%y %p %s\n' | LC_ALL=C sort && find . -type f -exec sha256sum {} + | LC_ALL=C sort); }
before=$(snapshot)

# expect NAME STATUS FRAGMENT COMMAND...: the status, the fragment (a path in the tmpfs) on stderr,
# no bare library message, and the tmpfs exactly as before.
expect() {
  local name=$1 status=$2 fragment=$3
  shift 3
  "$@" >"$scratch/$name.out" 2>"$scratch/$name.err"
  local rc=$?
  echo "$name: exit $rc: $(head -c 300 "$scratch/$name.err" | head -2 | tr '\n' ' ')"
  [ "$rc" = "$status" ] || fail "$name: exit $rc, expected $status"
  grep -qF -- "$fragment" "$scratch/$name.err" || fail "$name: stderr does not name $fragment"
  if grep -qE 'basic_ios|bad_alloc|filesystem error: cannot' "$scratch/$name.err"; then
    fail "$name: a bare library message"
  fi
  [ "$(snapshot)" = "$before" ] || {
    fail "$name: the tmpfs is not as it was:"
    diff <(echo "$before") <(snapshot) | head -10
  }
}

expect reproduce 2 "$disk/reproduction" \
  "$exe" reproduce --out "$disk/reproduction" --experiments "$src/experiments" --no-render --quiet
expect run_over_previous 2 "$disk/previous" \
  "$exe" run "$src/experiments/case1.yaml" --out "$disk/previous" --force --quiet --no-render
expect run_new 2 "$disk/run" \
  "$exe" run "$src/experiments/case1.yaml" --out "$disk/run" --quiet --no-render
if "$exe" --help | grep -qE '^  render +'; then
  expect render 2 "$disk/frames" "$exe" render --case "$src/results/case3" --model "$src/models/rvm1_slide.urdf" --out "$disk/frames" --no-video
  # The numbers fit but their pictures do not: status 4 (the rendering failed after every number
  # was written), --out holds the complete numbers and no picture at all (all or none).
  "$exe" run "$src/experiments/case1.yaml" --out "$disk/pictures" --controllers pid --cycles 1 --quiet \
    2>"$scratch/run_pictures.err"
  rc=$?
  echo "run_pictures: exit $rc: $(head -c 300 "$scratch/run_pictures.err" | head -2 | tr '\n' ' ')"
  [ "$rc" = 4 ] || fail "run_pictures: exit $rc, expected 4"
  grep -qF "$disk/pictures" "$scratch/run_pictures.err" || fail "run_pictures: stderr does not name $disk/pictures"
  for f in metrics.csv timeseries_pid_c1.csv learned_pid.txt manifest.json; do
    [ -s "$disk/pictures/$f" ] || fail "run_pictures: $f is missing from the published numbers"
  done
  left=$(cd "$disk/pictures" && find . -name '*.png' -o -name '*.mp4' -o -name frames -o -name '.pictures*')
  [ -z "$left" ] || fail "run_pictures: pictures left beside the numbers: $left"
  rm -rf "$disk/pictures"
  [ "$(snapshot)" = "$before" ] || fail "run_pictures: something besides --out was left in the tmpfs"
else
  echo "render: not in this build (ARMBENCH_BUILD_RENDER off)"
fi

echo "the tmpfs after: $(du -sk "$disk" | cut -f1) kB used"
[ "$failures" -eq 0 ] && echo "PASS: every command refused the full disk cleanly"
exit $((failures > 0))
