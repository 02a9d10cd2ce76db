#!/usr/bin/env python3
"""Compares two directories written by scripts/record-outputs.sh, file by file.

CSV and other files must be byte-identical. JSON files must be equal once the fields that are
wall-clock or provenance rather than results are dropped ("seconds", "commit", "dirty", "date",
and every *.timing.json file). Prints one line per file that differs and exits 1 if any does.
"""
import json
import pathlib
import sys

VOLATILE = {"seconds", "commit", "dirty", "date", "built", "timing"}


def scrub(node):
    if isinstance(node, dict):
        return {k: scrub(v) for k, v in node.items() if k not in VOLATILE}
    if isinstance(node, list):
        return [scrub(v) for v in node]
    return node


def main(before: pathlib.Path, after: pathlib.Path) -> int:
    names = {p.relative_to(before) for p in before.rglob("*") if p.is_file()}
    names |= {p.relative_to(after) for p in after.rglob("*") if p.is_file()}
    differ = 0
    for name in sorted(names):
        a, b = before / name, after / name
        if name.name.endswith(".timing.json"):
            continue
        if not a.exists() or not b.exists():
            print(f"{name}: only in {'after' if not a.exists() else 'before'}")
            differ += 1
        elif name.suffix == ".json":
            if scrub(json.loads(a.read_text())) != scrub(json.loads(b.read_text())):
                print(f"{name}: JSON differs")
                differ += 1
        elif a.read_bytes() != b.read_bytes():
            print(f"{name}: bytes differ")
            differ += 1
    print(f"{len(names)} files compared, {differ} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: compare-outputs.py BEFORE_DIR AFTER_DIR")
    sys.exit(main(pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])))
