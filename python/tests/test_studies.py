"""Sweeps and basins from Python: the CLI's datasets, and independent of the thread count."""
import csv

import numpy as np
import pytest

import kneewalk as kw


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_table_equals_csv(table, path):
    header, rows = read_table(path)
    assert list(table) == header
    for j, name in enumerate(header):
        col = table[name]
        cells = [r[j] for r in rows]
        if col.dtype.kind == "f":  # %.17g in the file: parsing gives the same doubles
            expected = np.array([float(c) if c else np.nan for c in cells])
            assert np.array_equal(col, expected, equal_nan=True), name
        else:
            assert col.tolist() == cells, name


@pytest.fixture(scope="module")
def basin_1_thread():
    return kw.basin("b", res=5, scuffing="ignored", threads=1)


def test_basin_with_2_threads_is_identical_to_1(basin_1_thread):
    two = kw.basin("b", res=5, scuffing="ignored", threads=2)
    assert list(two) == list(basin_1_thread)
    for name, col in basin_1_thread.items():
        assert np.array_equal(np.asarray(two[name]), np.asarray(col)), name
    assert set(basin_1_thread["class"]) > {"basin"}  # the slice crosses the basin's edge


def test_basin_equals_the_cli_dataset(cli, tmp_path, basin_1_thread):
    out = tmp_path / "basin.csv"
    cli("basin", "b", "--res", "5", "-j", "1", "--scuffing", "ignored", "-o", out)
    table = {k: v for k, v in basin_1_thread.items() if k != "fixed_point"}
    assert_table_equals_csv(table, out)


def test_basin_points_reads_any_layout_and_classifies_as_the_grid(basin_1_thread):
    pts = np.column_stack([basin_1_thread[c] for c in ("theta1", "dtheta1", "dtheta2")])
    got = kw.basin_points(pts, scuffing="ignored", threads=2)
    labels = [str(kw.BasinClass(c)) for c in got["class"]]
    assert labels == basin_1_thread["class"].tolist()
    assert got["steps"].tolist() == basin_1_thread["steps"].astype(int).tolist()
    # A strided view and a Fortran-ordered copy are read in place, with the same result.
    fortran = np.asfortranarray(pts)
    wide = np.zeros((len(pts), 6))
    wide[:, ::2] = pts
    for view in (fortran, wide[:, ::2]):
        assert not view.flags.c_contiguous
        assert np.array_equal(kw.basin_points(view, scuffing="ignored", threads=1)["class"], got["class"])
    with pytest.raises(ValueError, match="points"):
        kw.basin_points(np.zeros((3, 2)))


def test_sweep_equals_the_cli_dataset(cli, tmp_path):
    out = tmp_path / "sweep.csv"
    cli("sweep", "--param", "delta", "--from", "0.19", "--to", "0.21", "--step", "0.01", "--foot-radii", "0.5",
        "--scuffing", "ignored", "-j", "2", "-q", "-o", out)
    r = kw.sweep("delta", 0.19, 0.21, 0.01, radii=[0.5], scuffing="ignored", threads=1)
    assert_table_equals_csv(r.table, out)
    assert np.allclose(r.grid, [0.19, 0.20, 0.21])
    assert r.summary[0]["R"] == 0.5
    assert r["outcome"].tolist() == r.table["outcome"].tolist()
