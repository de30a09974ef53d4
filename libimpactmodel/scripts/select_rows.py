#!/usr/bin/env python3
"""Copies the rows of one dimension (and status ok) of an sph-batch outcome table to a folder
of their own, for a table that is committed and fitted on its own (data/outcomes/).

    /usr/bin/python3 libimpactmodel/scripts/select_rows.py runs/default-impacts \
        data/outcomes/default_impacts_2d --dimension 2 --description "..."

Reads SRC/outcomes.json and SRC/outcomes.csv, writes DST/outcomes.json and DST/outcomes.csv
with the same header lines and columns; the JSON's description is replaced when one is given
(say which rows were kept). Rows whose status is not ok (pending, failed, invalid) are left
out: a committed table holds what was measured.
"""
import argparse
import csv
import io
import json
import pathlib
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("src", type=pathlib.Path)
    ap.add_argument("dst", type=pathlib.Path)
    ap.add_argument("--dimension", type=int, choices=(2, 3), required=True)
    ap.add_argument("--description", default=None)
    a = ap.parse_args()

    doc = json.loads((a.src / "outcomes.json").read_text())
    keep = [c for c in doc["cases"] if c.get("dimension") == a.dimension and c.get("status") == "ok"]
    if not keep:
        sys.exit(f"select_rows: no ok rows of dimension {a.dimension} in {a.src}/outcomes.json")
    names = {c["case"] for c in keep}
    doc["cases"] = keep
    if a.description:
        doc["description"] = a.description

    lines = (a.src / "outcomes.csv").read_text().splitlines(keepends=True)
    comments = [l for l in lines if l.startswith("#")]
    body = [l for l in lines if not l.startswith("#")]
    reader = csv.DictReader(io.StringIO("".join(body)))
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=reader.fieldnames, lineterminator="\n")
    writer.writeheader()
    rows = [r for r in reader if r["case"] in names]
    writer.writerows(rows)
    if len(rows) != len(keep):
        sys.exit(f"select_rows: the CSV holds {len(rows)} of the {len(keep)} rows the JSON keeps")

    a.dst.mkdir(parents=True, exist_ok=True)
    (a.dst / "outcomes.json").write_text(json.dumps(doc, indent=1) + "\n")
    (a.dst / "outcomes.csv").write_text("".join(comments) + out.getvalue())
    print(f"select_rows: {len(keep)} rows of dimension {a.dimension} -> {a.dst}")


if __name__ == "__main__":
    main()
