#!/usr/bin/python3
"""The translation units of src/ and hw/src that a change touches: what scripts/lint --changed-since checks.

Inputs : a built build directory (-p; its compile_commands.json and ninja's dependency log) and the
         changed files (paths relative to the repository root, one per line on stdin: git diff --name-only).
Work   : a unit is touched when its .cpp changed or when any file it included at its last compile did
         (ninja -t deps: the headers each object was compiled from, transitively, as the compiler saw them);
         a unit the build has not compiled yet (no dependency record) counts as touched: nothing says it is not.
Output : the touched units' absolute paths, one per line, sorted; exit 0 (none is not an error), 2 when the
         build directory has no compile_commands.json or no dependency log (build it first).
"""
import argparse
import json
import os
import re
import subprocess
import sys

UNIT = re.compile(r".*/(src|hw/src)/.*\.cpp$")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-p", "--build-dir", default="build/release")
    opt = ap.parse_args()
    build = os.path.realpath(opt.build_dir)
    db_path = os.path.join(build, "compile_commands.json")
    if not os.path.exists(db_path) or not os.path.exists(os.path.join(build, ".ninja_deps")):
        print(f"changed_units: {build} has no compile_commands.json or .ninja_deps (build it first)", file=sys.stderr)
        return 2
    root = os.getcwd()
    changed = {os.path.realpath(os.path.join(root, line.strip())) for line in sys.stdin if line.strip()}
    with open(db_path) as f:
        db = json.load(f)
    # object (as ninja names it, relative to the build directory) -> its unit
    units = {}
    for e in db:
        path = os.path.realpath(os.path.join(e["directory"], e["file"]))
        if not UNIT.match(path):
            continue
        out = e.get("output")
        if out is None:
            args = e.get("arguments") or e["command"].split()
            out = args[args.index("-o") + 1]
        units[os.path.normpath(out)] = path
    touched = {u for u in units.values() if u in changed}
    deps = subprocess.run(["ninja", "-C", build, "-t", "deps"], capture_output=True, text=True, check=True).stdout
    current = None
    recorded = set()
    for line in deps.splitlines():
        if line and not line.startswith(" "):
            obj, record = line.split(":", 1)
            current = units.get(os.path.normpath(obj))
            if current and "(VALID)" in record:
                recorded.add(current)
        elif current and line.strip():
            if os.path.realpath(os.path.join(build, line.strip())) in changed:
                touched.add(current)
    touched |= set(units.values()) - recorded
    for u in sorted(touched):
        print(u)
    return 0


if __name__ == "__main__":
    sys.exit(main())
