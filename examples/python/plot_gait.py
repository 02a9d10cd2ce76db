"""A figure drawn with matplotlib from the arrays kneewalk returns: the joint angles and the
knee flexion of the paper's gait over four steps, and the flexion of eq. (4) against a sampled
one of one's own.

    python3 examples/python/plot_gait.py [--out DIR]   (writes DIR/gait.png)
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import kneewalk as kw

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default=".", help="folder for gait.png")
out = pathlib.Path(parser.parse_args().out)
out.mkdir(parents=True, exist_ok=True)

walk = kw.simulate(steps=4, rate=200)  # {column: NumPy array}
fig, (angles, knee) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
for name, label in [("theta1", r"$\theta_1$"), ("theta2", r"$\theta_2$"), ("theta3", r"$\theta_3$")]:
    angles.plot(walk["t"], walk[name], label=label)
angles.set_ylabel("angle [rad]")
angles.legend(loc="upper right")
knee.plot(walk["t"], walk["knee_angle"], color="k")
knee.set_ylabel("knee flexion [rad]")
knee.set_xlabel("t [s]")
fig.suptitle("The paper's gait (A_m = 1.2 rad, T_set = 0.8 s, delta = 0.2 s)")
fig.tight_layout()
path = out / "gait.png"
fig.savefig(path, dpi=120)
print(f"{path}: {len(walk['t'])} samples over {np.ptp(walk['t']):.2f} s")
