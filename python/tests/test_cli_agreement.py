"""Every study the module exposes gives the command line's numbers to the last bit.

Each test runs one study at a small size in Python and the same study through `kneewalk` (a
command, or `figure-data` with a reduced spec for the stages no command runs), then compares:
JSON objects with == (floats to the last bit; the run time `seconds` left out), dataset columns
with numpy.array_equal against the CLI's CSV (io::Dataset writes %.17g, which round-trips a
double exactly), and sidecars key by key (less the provenance the writer adds).
"""
import csv
import json
import math
import re

import numpy as np
import pytest

import kneewalk as kw

# The writer's own additions to a sidecar: where and by which build, not what was computed.
WRITER_KEYS = {"provenance", "data"}


def read_dataset(path):
    """{column: array} of a CLI dataset, numeric columns as float64 (empty cells NaN)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    out = {}
    for k, name in enumerate(rows[0]):
        cells = [r[k] for r in rows[1:]]
        try:
            out[name] = np.array([math.nan if c == "" else float(c) for c in cells])
        except ValueError:
            out[name] = np.array(cells, dtype=str)
    return out


def read_sidecar(path):
    meta = json.loads(open(str(path) + ".json").read())
    return {k: v for k, v in meta.items() if k not in WRITER_KEYS}


def assert_same_columns(py, cli):
    assert list(py) == list(cli), "the columns, in order"
    for name in cli:
        a, b = np.asarray(py[name]), cli[name]
        if b.dtype.kind == "U":
            assert [str(x) for x in a] == list(b), name
        else:
            assert np.array_equal(a.astype(float), b, equal_nan=True), name


def without_seconds(d):
    return {k: v for k, v in d.items() if k != "seconds"}


def test_fixed_point_plain_on_a_slope_and_controlled(cli):
    assert kw.fixed_point().to_dict() == cli.json("fixed-point", "--json")
    assert kw.fixed_point(slope=0.01).to_dict() == cli.json("fixed-point", "--slope", "0.01", "--json")
    py = kw.fixed_point(reference={"Am": 1.35}, scuffing="ignored", dfc_gain=2.0, dfc_state="dth1")
    assert py.to_dict() == cli.json("fixed-point", "--am", "1.35", "--scuffing", "ignored", "--dfc-gain", "2",
                                    "--dfc-state", "dth1", "--json")
    assert py.to_dict()["dfc"]["multiplier_moduli"][0] == abs(py.controlled_multipliers[0])


@pytest.mark.parametrize("extra, kwargs", [
    ([], {}),
    (["--terrain-sigma", "0.002", "--seed", "3"], {"terrain_sigma": 0.002, "seed": 3}),
    (["--slope", "0.01", "--dfc-gain", "1.5"], {"slope": 0.01, "dfc_gain": 1.5}),
])
def test_simulate(cli, tmp_path, extra, kwargs):
    out = tmp_path / "walk.csv"
    cli("simulate", "--steps", 2, "--rate", 40, *extra, "-o", out)
    assert_same_columns(kw.simulate(steps=2, rate=40, **kwargs), read_dataset(out))


def test_sweep(cli, tmp_path):
    out = tmp_path / "sweep.csv"
    args = ["sweep", "--param", "Am", "--from", "1.15", "--to", "1.25", "--step", "0.05", "--foot-radii", "0.5"]
    printed = cli.json(*args, "-o", out, "--json", "-q")
    py = kw.sweep("Am", 1.15, 1.25, 0.05, radii=[0.5])
    assert_same_columns(py.table, read_dataset(out))
    assert py.meta == read_sidecar(out)
    assert py.summary == printed["summary"]
    d = py.to_dict()
    assert d["meta"] == py.meta and list(d["table"]) == list(py.table)
    assert repr(py).startswith("SweepResult(Am from 1.15 to 1.25 by 0.05, 3 values x 1 radii")


@pytest.mark.parametrize("extra, kwargs", [
    ([], {}),  # the CLI's default scuffing is the module's
    (["--scuffing", "ignored", "--dfc-gain", "2"], {"scuffing": "ignored", "dfc_gain": 2.0}),
])
def test_basin(cli, tmp_path, extra, kwargs):
    out = tmp_path / "basin.csv"
    cli("basin", "a", "--res", 4, *extra, "-o", out, "-q")
    py = kw.basin("a", 4, **kwargs)
    del py["fixed_point"]
    assert_same_columns(py, read_dataset(out))


def test_basin_ball(cli):
    args = ["--directions", 4, "--march", 0.05, "--tolerance", 0.01, "--scuffing", "ignored"]
    py = kw.basin_ball(scuffing="ignored", directions=4, march=0.05, tolerance=0.01)
    assert without_seconds(py.to_dict()) == without_seconds(cli.json("basin-ball", *args, "--json", "-q"))
    assert py.radius == py.to_dict()["radius"] and py.study == "basin-ball"
    assert repr(py).startswith("StudyResult(basin-ball: radius ")


@pytest.mark.parametrize("args, kwargs", [
    (["--starts", 1, "--fix", "Tset", "--fix", "delta", "--pareto", "0.3"],
     {"starts": 1, "fix": ["Tset", "delta"], "pareto": [0.3]}),
    (["--family", "spline", "--starts", 2, "--seed", 3], {"family": "spline", "starts": 2, "seed": 3}),
])
def test_optimize(cli, args, kwargs):
    py = kw.optimize(**kwargs)
    printed = cli.json("optimize", *args, "--json", "-q")
    assert without_seconds(py.to_dict()) == without_seconds(printed)
    best = printed["best"]["SLSQP"] or printed["best"]["COBYLA"]
    assert py.specific_resistance == best["optimum"]["specific_resistance"]
    assert py.reference.Tset == best["optimum"]["Tset"]
    assert py.reference.shape == best["optimum"].get("shape", [])


def test_gsn_with_the_variance_check(cli):
    assert kw.gsn().to_dict() == cli.json("gsn", "--json")
    py = kw.gsn(check_sigma=0.0005, check_walks=2, check_steps=150, seed=3)
    assert py.to_dict() == cli.json("gsn", "--check-sigma", "0.0005", "--check-walks", 2, "--check-steps", 150,
                                    "--seed", 3, "--json")
    assert "variance_check" in py.to_dict()


@pytest.mark.parametrize("shard", [None, "1/2"])
def test_mfpt(cli, tmp_path, shard):
    out = tmp_path / "mfpt.csv"
    args = ["--sigma", "0.02", "--walks", 12, "--cap", 40, "--seed", 2] + (["--shard", shard] if shard else [])
    printed = cli.json("mfpt", *args, "-o", out, "--json", "-q")
    py = kw.mfpt(0.02, walks=12, cap=40, seed=2, shard=shard)
    assert without_seconds(py.to_dict()) == without_seconds(printed)
    assert_same_columns(py.tables["walks"], read_dataset(out))
    assert py.meta == read_sidecar(out)


def test_mfpt_markov_is_the_figure_stages_chain(cli, tmp_path):
    # No command prints the chain's estimate alone: the mfpt figure stage's rows carry it (its CI
    # profile: a 7^3 mesh, scuffing ignored as the spec says).
    cli("figure-data", "mfpt", "--ci", "-o", tmp_path, "-q")
    rows = read_dataset(tmp_path / "mfpt.csv")
    for i in (0, 1):  # R = 0.45 at both sigmas
        d = kw.mfpt_markov(rows["sigma"][i], params={"R": rows["R"][i]}, scuffing="ignored", res=7).to_dict()
        assert (d["lambda2"], d["from_gait"], d["qsd"]) == (
            rows["lambda2"][i], rows["markov_from_gait"][i], rows["markov_mfpt"][i])
    convergence = read_sidecar(tmp_path / "mfpt.csv")["markov_convergence"]
    d = kw.mfpt_markov(convergence["sigma"], params={"R": convergence["R"]}, scuffing="ignored", res=7).to_dict()
    assert without_seconds(d) == {"sigma": convergence["sigma"], **without_seconds(convergence["rows"][0])}


def test_mfpt_markov_threads_and_dict_parameters():
    a = kw.mfpt_markov(0.02, scuffing="ignored", res=5, threads=1)
    b = kw.mfpt_markov(0.02, reference=kw.ReferenceParams().to_dict(), scuffing="ignored", res=5, threads=2)
    assert without_seconds(a.to_dict()) == without_seconds(b.to_dict())
    d = a.to_dict()
    assert (d["res"], d["dims"], d["sigma"]) == (5, 3, 0.02)
    assert d["from_gait"] > 1 and d["qsd"] == pytest.approx(1 / (1 - d["lambda2"]), rel=1e-12)


def reduced_spec(root, tmp_path, rel, table, values):
    """The project's spec with some keys of one table replaced (for figure-data --spec)."""
    text = (root / rel).read_text()
    head, sep, rest = text.partition(f"\n[{table}]\n")
    body, nxt, tail = rest.partition("\n[")
    lines = [ln for ln in body.splitlines() if ln.split("=")[0].strip() not in values]
    lines += [f"{k} = {json.dumps(v)}" for k, v in values.items()]
    spec = tmp_path / (rel.split("/")[-1])
    spec.write_text(head + sep + "\n".join(lines) + "\n" + nxt + tail)
    return spec


@pytest.mark.parametrize("stage, param, start, stop, step", [
    ("orbit_am", "Am", 1.28, 1.34, 0.03),
    ("orbit_delta", "delta", 0.2, 0.3, 0.05),
])
def test_orbit(cli, root, tmp_path, stage, param, start, stop, step):
    values = {"from": start, "to": stop, "step": step, "radii": [0.5], "transient": 20, "record": 8}
    spec = reduced_spec(root, tmp_path, f"paper/extra/{stage}.toml", "bifurcation", values)
    cli("figure-data", stage, "--spec", spec, "-o", tmp_path, "-q")
    py = kw.orbit(param, start, stop, step, radii=[0.5], transient=20, record=8)
    assert_same_columns(py.tables["orbit"], read_dataset(tmp_path / f"{stage}.csv"))
    assert_same_columns(py.tables["branches"], read_dataset(tmp_path / f"{stage}_branches.csv"))
    assert py.meta == read_sidecar(tmp_path / f"{stage}.csv")
    assert py.to_dict() == {"tables": py.tables, "meta": py.meta}


def test_dfc_region(cli, root, tmp_path):
    values = {"Am_from": 1.2, "Am_to": 1.3, "Am_step": 0.05, "K_from": -2.0, "K_to": 4.0, "K_samples": 4}
    spec = reduced_spec(root, tmp_path, "paper/extra/dfc_region.toml", "dfc", values)
    cli("figure-data", "dfc_region", "--spec", spec, "-o", tmp_path, "-q")
    py = kw.dfc_region(params={"R": 0.5}, dfc_gain=2.0, am_from=1.2, am_to=1.3, am_step=0.05, k_from=-2.0,
                       k_to=4.0, k_samples=4)
    assert_same_columns(py.tables["dfc_region"], read_dataset(tmp_path / "dfc_region.csv"))
    assert py.meta == read_sidecar(tmp_path / "dfc_region.csv")


def test_dfc_compare(cli, root, tmp_path):
    spec = reduced_spec(root, tmp_path, "paper/extra/dfc_compare.toml", "dfc", {"steps": 12})
    cli("figure-data", "dfc_compare", "--spec", spec, "-o", tmp_path, "-q")
    py = kw.dfc_compare(reference={"Am": 1.35}, dfc_gain=2.0, steps=12)
    assert_same_columns(py.tables["dfc_compare"], read_dataset(tmp_path / "dfc_compare.csv"))
    assert py.meta == read_sidecar(tmp_path / "dfc_compare.csv")
    assert re.match(r"StudyResult\(dfc_compare: Am=1.35, K=2 on th1, 12 steps", repr(py))


def test_dfc_basin(cli, root, tmp_path):
    spec = reduced_spec(root, tmp_path, "paper/extra/dfc_basin.toml", "basin", {"res": 7})
    cli("figure-data", "dfc_basin", "--spec", spec, "-o", tmp_path, "-q")
    py = kw.dfc_basin(res=7, max_period=8)
    assert_same_columns(py.tables["dfc_basin"], read_dataset(tmp_path / "dfc_basin.csv"))
    assert py.meta == {k: v for k, v in read_sidecar(tmp_path / "dfc_basin.csv").items() if k != "figure"}


def test_speed_radius(cli, root, tmp_path):
    spec = reduced_spec(root, tmp_path, "paper/extra/speed_radius.toml", "speed_radius",
                        {"from": 0.4, "to": 0.6, "step": 0.05})
    cli("figure-data", "speed_radius", "--spec", spec, "-o", tmp_path, "-q")
    py = kw.speed_radius(0.4, 0.6, 0.05)
    assert_same_columns(py.tables["speed_radius"], read_dataset(tmp_path / "speed_radius.csv"))
    assert py.meta == read_sidecar(tmp_path / "speed_radius.csv")
    # The paper's radius is the paper's gait: its speed is fixed-point's, to the bit.
    assert py["speed"][2] == kw.fixed_point().descriptors.speed
    assert re.match(r"StudyResult\(speed_radius: 5 radii from 0.4 to 0.6 m, 4 with a gait", repr(py))


def test_results_do_not_depend_on_the_thread_count():
    one = kw.basin_ball(directions=3, march=0.1, tolerance=0.02, threads=1).to_dict()
    two = kw.basin_ball(directions=3, march=0.1, tolerance=0.02, threads=2).to_dict()
    assert without_seconds(one) == without_seconds(two)
    one, two = (kw.mfpt(0.02, walks=6, cap=30, threads=n) for n in (1, 2))
    assert_same_columns(one.tables["walks"], two.tables["walks"])
    assert without_seconds(one.to_dict()) == without_seconds(two.to_dict())
