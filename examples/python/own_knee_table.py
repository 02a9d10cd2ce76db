"""Walking with a knee flexion of one's own, given as samples (t, angle).

The flexion here bends late and straightens quickly: f(t) = A sin^4(pi s), s = (t / T)^1.6, whose
peak comes at two thirds of T_set. The samples go through a periodic cubic spline (exact
derivatives, so the multipliers are exact); the table must start and end straight, and its last
time is T_set. The same table saved as CSV walks identically from the command line:
kneewalk fixed-point --knee-table knee.csv

    python3 examples/python/own_knee_table.py [--out DIR]
"""
import argparse
import math
import pathlib

import numpy as np

import kneewalk as kw

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default=".", help="folder for knee.csv")
out = pathlib.Path(parser.parse_args().out)
out.mkdir(parents=True, exist_ok=True)

T, A = 0.8, 1.2
t = np.linspace(0.0, T, 81)
angle = A * np.sin(math.pi * (t / T) ** 1.6) ** 4
angle[-1] = 0.0

own = kw.ReferenceParams(table=(t, angle))
gait = kw.fixed_point(reference=own)
paper = kw.fixed_point()
print("own flexion:", gait)
assert gait.stable, "this flexion is expected to walk stably"
print(f"  specific resistance {gait.descriptors.specific_resistance:.4f} "
      f"(the paper's eq. (4): {paper.descriptors.specific_resistance:.4f})")

csv = out / "knee.csv"
csv.write_text("t,angle\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t, angle)))
print(f"  samples written to {csv}; the CLI: kneewalk fixed-point --knee-table {csv}")
