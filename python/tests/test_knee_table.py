"""One's own sampled knee flexion: ReferenceParams(table=(t, angle)) through the periodic spline.

The paper's own eq. (4) sampled every 5 ms walks to the paper's printed fixed point, and to eq. (4)'s
own fixed point within the error the spline leaves (reported; fourth order in the spacing); the same
table through the CLI gives the same numbers to the last bit.
"""
import math

import numpy as np
import pytest

import kneewalk as kw


def eq4_samples(n, Am=1.2, Tset=0.8, delta=0.2):
    t = np.linspace(0.0, Tset, n)
    phase = np.clip((t - delta) * math.pi / (Tset - delta), 0.0, math.pi)
    f = np.where(t >= delta, Am * np.sin(phase) ** 3, 0.0)
    f[-1] = 0.0
    return t, f


def test_sampled_eq4_walks_to_the_papers_fixed_point():
    eq4 = kw.fixed_point().state
    errors = {}
    for n in (41, 81, 161):
        g = kw.fixed_point(reference=kw.ReferenceParams(table=eq4_samples(n)))
        errors[n] = float(np.max(np.abs(g.state - eq4)))
    print("fixed-point error of the sampled eq. (4) against eq. (4):", errors)
    assert errors[41] / errors[81] > 8 and errors[81] / errors[161] > 8  # the spline's 4th order: 16
    g = kw.fixed_point(reference=kw.ReferenceParams(table=eq4_samples(161)))
    printed = kw.paper_fixed_point()
    assert np.all(np.abs(g.state[[0, 3, 4]] - printed) <= 5e-5)  # the printed resolution


def test_table_reference_defaults_and_record():
    t, f = eq4_samples(41)
    r = kw.ReferenceParams(table=(t, f))
    assert r.Tset == 0.8 and r.delta == 0.0
    assert np.array_equal(r.table[0], t) and np.array_equal(r.table[1], f)
    assert "table=<41 samples>" in repr(r)
    assert r == kw.ReferenceParams(table=np.column_stack([t, f]))  # rows work too
    assert r != kw.ReferenceParams()
    assert r.replace(table=None).table is None
    d = r.to_dict()
    assert list(d["table"][0]) == list(t)
    assert kw.ReferenceParams(**d) == r
    assert kw.fixed_point(reference=d).state.tolist() == kw.fixed_point(reference=r).state.tolist()


@pytest.mark.parametrize(
    "change, words",
    [
        (lambda t, f: (t, np.where(np.arange(t.size) == 7, 4.0, f)), "sample 7 (t = 0.14)"),
        (lambda t, f: (np.where(np.arange(t.size) == 12, t[11], t), f), "sample 12"),
        (lambda t, f: (t, np.where(np.arange(t.size) == 0, 0.1, f)), "sample 0 (t = 0): the knee starts the step locked"),
        (lambda t, f: (t[:3], f[:3]), "3 samples"),
    ],
)
def test_bad_tables_name_the_sample(change, words):
    with pytest.raises(ValueError, match=words.replace("(", r"\(").replace(")", r"\)")):
        kw.ReferenceParams(table=change(*eq4_samples(41)))


def test_a_tset_that_disagrees_with_the_table_is_refused():
    with pytest.raises(ValueError, match="Tset"):
        kw.ReferenceParams(table=eq4_samples(41), Tset=0.7)
    with pytest.raises(TypeError, match="table"):
        kw.ReferenceParams(table="knee.csv")


def test_the_cli_reads_the_same_table_to_the_last_bit(cli, tmp_path):
    t, f = eq4_samples(81)
    path = tmp_path / "knee.csv"
    path.write_text("t,angle\n" + "".join(f"{a!r},{b!r}\n" for a, b in zip(t, f)))
    ours = kw.fixed_point(reference=kw.ReferenceParams(table=(t, f))).to_dict()
    theirs = cli.json("fixed-point", "--json", "--knee-table", path)
    assert ours == theirs
