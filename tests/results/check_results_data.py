#!/usr/bin/python3
"""Checks a results/ tree against its data dictionary (results/DATA.md).

Usage: check_results_data.py RESULTS_DIR [DATA.md]     (default RESULTS_DIR/DATA.md)

For every CSV under RESULTS_DIR: it must match a file pattern of a DATA.md section, load with
pandas.read_csv(path) and no options, and have exactly the documented columns in order (the
templates <i>, <u>, <a> expanded; rows marked "Cartesian cases only" present all or none), each
with the pandas dtype of its documented type. Every top-level field of each manifest.json must be
in the manifest table, and "tool" must be "armbench". Exit 0 when all holds, 1 with one line per
finding otherwise.
"""
import fnmatch
import json
import os
import re
import sys

import pandas as pd

DTYPES = {"string": "object", "integer": "int64", "real": "float64", "boolean": "bool"}
UNITS = {"1": "mm", "2": "deg", "3": "deg", "4": "deg", "5": "deg", "6": "deg"}


def sections(text):
    """{heading: [(column, type, meaning)]} for every '## `pattern`' heading with a column table."""
    out, heading = {}, None
    for line in text.splitlines():
        if line.startswith("## "):
            heading = line[3:].strip()
            out[heading] = []
        elif heading and line.startswith("| `"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            out[heading].append((cells[0].strip("`"), cells[1], cells[-1]))
    return out


def patterns(heading):
    """File patterns (glob) a heading names: '`case<N>/metrics.csv`' -> 'case*/metrics.csv'."""
    return [re.sub(r"<[^>]+>", "*", p) for p in re.findall(r"`([^`]+)`", heading)]


def expand(column):
    if "<i>" in column:
        return [column.replace("<i>", i).replace("<u>", UNITS[i]) for i in sorted(UNITS)]
    if "<a>" in column:
        return [column.replace("<a>", a) for a in "XYZ"]
    return [column]


def expected_columns(rows, header):
    """The documented columns in file order (template rows interleaved per joint / axis)."""
    groups = []  # consecutive rows with the same template expand together: J1_ref, J1_meas, ... J2_ref
    for name, typ, meaning in rows:
        key = "<i>" if "<i>" in name else "<a>" if "<a>" in name else None
        optional = "Cartesian cases only" in meaning
        if groups and key and groups[-1][0] == key:
            groups[-1][1].append((name, typ, optional))
        else:
            groups.append((key, [(name, typ, optional)]))
    cols = []
    for key, members in groups:
        if key is None:
            cols += [(expand(n)[0], t) for n, t, _ in members]
            continue
        expanded = [[(c, t, o) for c in expand(n)] for n, t, o in members]
        interleaved = [x for per in zip(*expanded) for x in per]
        if all(o for _, _, o in interleaved) and not any(c in header for c, _, _ in interleaved):
            continue  # optional block absent (a joint-space case)
        cols += [(c, t) for c, t, _ in interleaved]
    return cols


def check_csv(path, rel, rows, findings):
    frame = pd.read_csv(path)
    want = expected_columns(rows, list(frame.columns))
    got = list(frame.columns)
    if got != [c for c, _ in want]:
        findings.append("%s: columns %s, DATA.md documents %s" % (rel, got, [c for c, _ in want]))
        return
    for col, typ in want:
        dtype = str(frame[col].dtype)
        if typ not in DTYPES:
            findings.append("%s: column %s has type '%s' in DATA.md (not one of %s)" % (rel, col, typ, list(DTYPES)))
        elif dtype != DTYPES[typ] and not (typ == "real" and dtype == "int64"):
            findings.append("%s: column %s is %s in pandas, DATA.md says %s (%s)" % (rel, col, dtype, typ, DTYPES[typ]))


def check_manifest(path, rel, rows, findings):
    with open(path) as f:
        manifest = json.load(f)
    documented = {name for name, _, _ in rows}
    for key in manifest:
        if key not in documented:
            findings.append("%s: field %s is not in DATA.md's manifest table" % (rel, key))
    if manifest.get("tool") != "armbench":
        findings.append("%s: tool is %r, not 'armbench'" % (rel, manifest.get("tool")))


def main(argv):
    results = argv[1]
    dictionary = argv[2] if len(argv) > 2 else os.path.join(results, "DATA.md")
    with open(dictionary) as f:
        secs = sections(f.read())
    findings, checked = [], 0
    for dirpath, _, files in os.walk(results):
        for name in sorted(files):
            if not (name.endswith(".csv") or name == "manifest.json"):
                continue
            path = os.path.join(dirpath, name)
            rel = os.path.relpath(path, results)
            match = [h for h in secs if any(fnmatch.fnmatch(rel, p) for p in patterns(h))]
            if not match:
                findings.append("%s: no section of DATA.md documents this file" % rel)
                continue
            heading = match[0]
            rows = secs[heading]
            if heading.startswith("`literal_ec_reading/"):  # same columns as the files it names
                base = {"metrics": "`case<N>/metrics.csv`", "paper_comparison": "`paper_comparison.csv`",
                        "claims": "`claims.csv`"}
                rows = secs[next(v for k, v in base.items() if k in name)]
            (check_manifest if name == "manifest.json" else check_csv)(path, rel, rows, findings)
            checked += 1
    for f in findings:
        print("FAIL: " + f)
    print("checked %d files of %s against %s: %d findings" % (checked, results, dictionary, len(findings)))
    return 1 if findings or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
