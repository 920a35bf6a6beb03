#!/usr/bin/env bash
# Runs every entry of bad_input/corpus.tsv: the exit status must be the documented one, stderr must
# hold the fragment (and no bare library message), and nothing may be written to $S/out.
# Usage: bad_input_test.sh ARMBENCH_EXE SOURCE_DIR SCRATCH
set -uo pipefail
A=$1 SRC=$2 scratch=$3
here=$(cd "$(dirname "$0")" && pwd)
case1() {  # NAME SED: a derived case file in $S, printed path
  sed -e "s#\.\./models/#$SRC/models/#" -e "$2" "$SRC/experiments/case1.yaml" > "$S/$1.yaml"
  echo "$S/$1.yaml"
}
rm -rf "$scratch" && mkdir -p "$scratch"
before=$(cd "$SRC" && git status --porcelain 2>/dev/null | sha256sum)
failures=0 count=0
while IFS=$'\t' read -r name code fragment command; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  count=$((count + 1))
  S=$scratch/$name
  mkdir -p "$S"
  eval "$command" >"$S/stdout" 2>"$S/stderr" </dev/null
  rc=$?
  problem=""
  [ "$rc" = "$code" ] || problem="exit $rc, expected $code"
  grep -qF -- "$fragment" "$S/stderr" || problem="$problem; stderr lacks '$fragment'"
  grep -qE 'bad_alloc|_M_default_append|bad conversion' "$S/stderr" && problem="$problem; a bare library message"
  [ -e "$S/out" ] && problem="$problem; \$S/out was written"
  if [ -n "$problem" ]; then
    failures=$((failures + 1))
    echo "FAIL $name: $problem"
    sed 's/^/    /' "$S/stderr" | head -5
  else
    echo "ok   $name (exit $rc): $(head -c 160 "$S/stderr" | head -1)"
  fi
done < "$here/bad_input/corpus.tsv"
after=$(cd "$SRC" && git status --porcelain 2>/dev/null | sha256sum)
[ "$before" = "$after" ] || { echo "FAIL: the source tree changed"; failures=$((failures + 1)); }
echo "$((count - failures))/$count entries as documented"
[ "$failures" -eq 0 ]
