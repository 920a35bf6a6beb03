#!/usr/bin/env bash
# The Debian package of armbench-rt: built by cpack from this build tree, installed by
# scripts/flash into a scratch root, and the installed binary passes --self-test against the
# virtual card using only files from inside that root.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR SCRATCH CPACK BINDIR SYSCONFDIR DATADIR
set -euo pipefail
build=$1 src=$2 scratch=$3 cpack=$4 bindir=$5 sysconfdir=$6 datadir=$7
rm -rf "$scratch" && mkdir -p "$scratch/pkgs"
( cd "$build" && "$cpack" -G DEB -B "$scratch/cpack" -D CPACK_OUTPUT_FILE_PREFIX="$scratch/pkgs" >"$scratch/cpack.log" 2>&1 ) || { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/pkgs/armbench-rt_*.deb)
echo "package: $deb"
dpkg-deb --info "$deb" | grep "Package: armbench-rt" >/dev/null  # (no -q: an early exit would SIGPIPE dpkg-deb under pipefail)
contents=$(dpkg-deb --contents "$deb")
for f in "$bindir/armbench-rt" "$sysconfdir/armbench/rt.yaml" "$datadir/armbench/experiments/case2.yaml" \
         "$datadir/armbench/models/rvm1_slide.urdf" "armbench-rt.service"; do
  grep -q -- "${f#/}" <<<"$contents" || { echo "missing in package: $f"; exit 1; }
done
# The conffile and the unit's real-time settings.
dpkg-deb --ctrl-tarfile "$deb" | tar -xO ./conffiles | grep -x "$sysconfdir/armbench/rt.yaml" >/dev/null
root="$scratch/root"
"$src/scripts/flash" --root "$root" "$deb"
unit=$(find "$root" -name armbench-rt.service)
grep -q '^CPUSchedulingPolicy=fifo' "$unit" && grep -q '^LimitMEMLOCK=infinity' "$unit"
# The virtual card reads the robot model installed in the root.
cat >"$scratch/card.yaml" <<YAML
urdf: $root$datadir/armbench/models/rvm1_slide.urdf
actuators: $root$datadir/armbench/models/rvm1_slide.actuators.yaml
write_log: $scratch/writes.csv
YAML
ARMBENCH_VPCI8136_CONFIG="$scratch/card.yaml" "$root$bindir/armbench-rt" --config "$root$sysconfdir/armbench/rt.yaml" \
  --self-test | tee "$scratch/selftest.txt"
grep -q "self-test: PASS" "$scratch/selftest.txt"
# Every write of the self-test was 0 V, on all six channels.
test "$(awk -F, '$2=="write" && $4==0.0 {n++} END {print n+0}' "$scratch/writes.csv")" -ge 6
test "$(awk -F, '$2=="write" && $4!=0.0 {n++} END {print n+0}' "$scratch/writes.csv")" -eq 0
echo "package test: PASS"
