#!/usr/bin/env python3
"""Fig. 13 from the kneewalk module: step period, speed and specific resistance against A_m.

Computes the study of paper/specs/fig13.toml with kneewalk.sweep, checks that every number
equals the dataset `make figures` wrote (figures/data/fig13.csv), and draws the figure with
matplotlib when it is installed (the check runs either way). From the repository root:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig13.py [--out fig13.png] [--no-plot]

Exit status: 0 when the numbers agree, 1 when they differ, 77 when the dataset is missing
(which CTest reports as skipped).
"""
import argparse
import csv
import sys
import tomllib

import numpy as np

import kneewalk as kw

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--spec", default="paper/specs/fig13.toml")
ap.add_argument("--data", default="figures/data/fig13.csv", help="the dataset to check against")
ap.add_argument("-o", "--out", default="fig13_python.png", help="the figure (PNG, PDF or SVG)")
ap.add_argument("--no-plot", action="store_true", help="only check the numbers")
ap.add_argument("-j", "--jobs", "--threads", dest="threads", type=int, default=0,
                help="worker threads (0: $KNEEWALK_THREADS, else all cores)")
args = ap.parse_args()

try:
    with open(args.data, newline="") as f:
        header, *rows = list(csv.reader(f))
except FileNotFoundError:
    print(f"fig13.py: {args.data} not found (run `make figures` first)", file=sys.stderr)
    sys.exit(77)

# The study as the spec states it.
with open(args.spec, "rb") as f:
    spec = tomllib.load(f)
s = spec["sweep"]
result = kw.sweep(s["param"], s["from"], s["to"], s.get("step", 0.01), radii=s["radii"],
                  params=kw.BipedParams(**spec.get("model", {})),
                  reference=kw.ReferenceParams(**spec.get("reference", {})),
                  scuffing=s.get("scuffing", "ends-step"), threads=args.threads)
table = result.table

# Every cell of the dataset, compared exactly: the file holds %.17g, which parses back to the doubles.
differs = [] if header == list(table) else [f"the columns ({header} against {list(table)})"]
for j, name in enumerate(header):
    if name not in table:
        continue
    cells, col = [r[j] for r in rows], table[name]
    if col.dtype.kind == "f":
        same = np.array_equal(col, [float(c) if c else np.nan for c in cells], equal_nan=True)
    else:
        same = col.tolist() == cells
    if not same:
        differs.append(name)
print(f"fig13.py: {len(rows)} rows x {len(header)} columns of {args.data}: "
      + ("identical" if not differs else "DIFFER in " + ", ".join(differs)))

if not args.no_plot:
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("fig13.py: matplotlib is not installed; no figure drawn")
    else:
        fig, axes = plt.subplots(1, 3, figsize=(170 / 25.4, 58 / 25.4), constrained_layout=True)
        walked = table["outcome"] == "walked"  # only convergent walking, as the paper shows
        for R, marker in zip(s["radii"], "osD"):
            rows_R = walked & (table["R"] == R)
            for ax, y, label in zip(axes, ("T", "V", "mu"), ("Step period [s]", "Walking speed [m/s]", "Specific resistance μ")):
                ax.plot(table["Am"][rows_R], table[y][rows_R], marker, mfc="none", ms=3, color="k", label=f"R = {R:.2f} m")
                ax.set(xlabel="$A_m$ [rad]", ylabel=label, xlim=(s["from"], s["to"]))
        axes[0].legend(fontsize="small")
        fig.savefig(args.out, dpi=200)
        print(f"fig13.py: drew {args.out}")

sys.exit(1 if differs else 0)
