"""The telescopic biped and the double pendulum, as their figures compute them."""
import json

import numpy as np
import pytest

import kneewalk as kw


@pytest.fixture(scope="module")
def telescopic(root):
    p, r, start = kw.telescopic_spec(str(root / "paper/specs/fig04.toml"))
    return p, r, kw.telescopic_fixed_point(start, p, r)


def test_telescopic_gait_is_a_stable_fixed_point_that_walks(telescopic):
    p, r, g = telescopic
    assert g.stable and g.step_period > r.Tset
    assert np.allclose(np.sort_complex(np.linalg.eigvals(g.jacobian)), np.sort_complex(g.multipliers), atol=1e-12)
    traj = kw.telescopic_simulate(g.section, steps=3, rate=1000.0, params=p, reference=r)
    # Periodic: the same post-impact state opens every step.
    first = [np.argmax(traj["step"] == k) for k in range(3)]
    assert np.allclose(traj["theta1"][first[1]], traj["theta1"][first[2]], atol=1e-3)
    assert traj["b2"].min() == pytest.approx(p.b1 - r.Am, abs=1e-4)


def test_telescopic_gait_equals_fig04s(telescopic, cli, tmp_path):
    cli("figure-data", "fig04", "-q", "-o", tmp_path)
    m = json.loads((tmp_path / "fig04.csv.json").read_text())
    _, _, g = telescopic
    assert g.section.tolist() == m["fixed_point"]
    assert g.step_period == m["period"]


def test_double_pendulum_pumps_energy_and_shares_one_buffer(root):
    d = kw.double_pendulum()
    assert d["energy_end"] > d["energy_start"]
    # The columns are strided views of the one buffer of samples the simulator filled.
    assert d["t"].base is d["energy"].base and not d["t"].flags.owndata
    assert d["t"].strides == d["energy"].strides == (8 * 8,)
    assert np.allclose(np.diff(d["t"]), 0.002)
    meta = root / "figures/data/fig06.csv.json"
    if meta.exists():  # Fig. 6's parameters are the defaults
        m = json.loads(meta.read_text())
        assert (d["energy_start"], d["energy_end"]) == (m["energy_start"], m["energy_end"])
