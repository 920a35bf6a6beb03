#!/usr/bin/python3
"""Checks the provenance a fresh run records in its manifest.json.

Usage: check_manifest.py ARMBENCH_EXE RUN_DIR ARG...      (ARG...: the argv the run was given)

Holds when: "tool" is "armbench" and "format_version" an integer >= 2; "argv" equals ARG...
exactly; "armbench_version" is what `ARMBENCH_EXE --version` prints; "git" has a 40-hex commit,
a "describe" and a boolean "dirty" (and a 64-hex "diff_sha256" when dirty); "build" names the
compiler and flags; "machine" names a CPU model and at least one core; "resolved_configuration"
holds every controller run with its parameters (sofc.gamma for sofc / sfrbfnc) and the plant and
actuator parameters. Exit 0, or 1 with one line per finding.
"""
import json
import os
import re
import subprocess
import sys


def main(argv):
    exe, run_dir, args = argv[1], argv[2], argv[3:]
    with open(os.path.join(run_dir, "manifest.json")) as f:
        m = json.load(f)
    version = subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.strip()
    git, build, machine = m.get("git", {}), m.get("build", {}), m.get("machine", {})
    cfg = m.get("resolved_configuration", {})
    checks = [
        (m.get("tool") == "armbench", "tool is %r" % m.get("tool")),
        (isinstance(m.get("format_version"), int) and m["format_version"] >= 2, "format_version %r" % m.get("format_version")),
        (m.get("argv") == args, "argv %r, the run was given %r" % (m.get("argv"), args)),
        (version == "armbench " + str(m.get("armbench_version")),
         "--version prints %r, the manifest says %r" % (version, m.get("armbench_version"))),
        (re.fullmatch(r"[0-9a-f]{40}", str(git.get("commit"))) is not None, "git.commit %r" % git.get("commit")),
        (isinstance(git.get("dirty"), bool) and bool(git.get("describe")), "git %r" % git),
        (not git.get("dirty") or re.fullmatch(r"[0-9a-f]{64}", str(git.get("diff_sha256"))) is not None,
         "dirty tree without a diff hash: %r" % git),
        (bool(build.get("compiler")) and "cxx_flags" in build, "build %r" % build),
        (bool(machine.get("cpu_model")) and machine.get("logical_cores", 0) >= 1, "machine %r" % machine),
        (set(cfg.get("controllers", {})) == set(m.get("controllers", [])), "resolved controllers %r vs %r" %
         (sorted(cfg.get("controllers", {})), m.get("controllers"))),
        (all("sofc.gamma" in cfg["controllers"][c] for c in cfg.get("controllers", {}) if c in ("sofc", "sfrbfnc")),
         "sofc.gamma missing in the resolved configuration"),
        (len(cfg.get("plant", {})) > 0 and len(cfg.get("actuators", {})) > 0, "no plant / actuator parameters"),
    ]
    findings = [msg for ok, msg in checks if not ok]
    for f in findings:
        print("FAIL: " + f)
    print("manifest %s: %d checks, %d findings" % (os.path.join(run_dir, "manifest.json"), len(checks), len(findings)))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
