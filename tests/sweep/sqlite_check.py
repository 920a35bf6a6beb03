#!/usr/bin/python3
"""table.sqlite holds exactly table.csv's rows (src/sweep/sweep_sqlite.hpp), typed, and its points
table the point manifests' status and overrides; other directories' databases give the same
query results. Usage: sqlite_check.py DIR [OTHER_DIR...]; exit 0 when every check holds."""
import csv
import json
import os
import sqlite3
import sys


def query(db, sql):
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as c:
        return c.execute(sql).fetchall()


def as_csv_text(value, declared, text):
    """The CSV field `text` read as the column's SQL type, to compare with what SQLite returns."""
    if text == "":
        return None
    if declared == "INTEGER":
        return {"true": 1, "false": 0}.get(text, None) if text in ("true", "false") else int(text)
    if declared == "REAL":
        try:
            return float(text)
        except ValueError:
            return text
    return text


def check_dir(d):
    db = os.path.join(d, "table.sqlite")
    with open(os.path.join(d, "table.csv"), newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    info = query(db, "PRAGMA table_info(tidy)")
    assert [c[1] for c in info] == header, (header, info)
    types = {c[1]: c[2] for c in info}
    for name, want in (("point", "INTEGER"), ("cycle", "INTEGER"), ("reported", "INTEGER"), ("case", "TEXT"),
                       ("rms_error", "REAL"), ("max_abs_error", "REAL"), ("status", "TEXT")):
        assert types[name] == want, (name, types[name])
    got = query(db, "SELECT * FROM tidy ORDER BY rowid")
    assert len(got) == len(body), (len(got), len(body))
    for i, (g, r) in enumerate(zip(got, body)):
        want = tuple(as_csv_text(v, types[h], t) for h, t, v in zip(header, r, g))
        assert g == want, f"row {i + 1}: {g} != {want}"
    points = json.load(open(os.path.join(d, "manifest.json")))["points"]
    stored = query(db, "SELECT point, status, overrides FROM points ORDER BY point")
    assert [p[0] for p in stored] == list(range(points)), stored
    for p, status, overrides in stored:
        f = os.path.join(d, "points", f"p{p:06d}.json")
        if os.path.exists(f):
            m = json.load(open(f))
            assert (status, json.loads(overrides)) == (m["status"], m["overrides"]), (p, status, overrides)
            assert m["overrides"], f"point {p} lists its overrides"
        else:
            assert (status, overrides) == ("missing", None), (p, status, overrides)
    return len(got)


def main():
    dirs = sys.argv[1:]
    n = check_dir(dirs[0])
    ref = [query(os.path.join(dirs[0], "table.sqlite"), f"SELECT * FROM {t} ORDER BY rowid") for t in ("tidy", "points")]
    for d in dirs[1:]:
        check_dir(d)
        other = [query(os.path.join(d, "table.sqlite"), f"SELECT * FROM {t} ORDER BY rowid") for t in ("tidy", "points")]
        assert other == ref, f"{d}: other query results than {dirs[0]}"
    print(f"table.sqlite: {n} rows = table.csv's, typed; points table matches; {len(dirs)} database(s) agree")


if __name__ == "__main__":
    main()
