"""Parameter objects: keyword construction, immutability, and ValueError naming the parameter."""
import math
import pickle
import re

import pytest

import kneewalk as kw


def test_keyword_construction_keeps_the_other_defaults():
    p = kw.BipedParams(R=0.45)
    assert p.R == 0.45
    assert p.replace(R=0.5) == kw.BipedParams()
    assert kw.ReferenceParams(Am=1.3).to_dict() == {"Am": 1.3, "Tset": 0.8, "delta": 0.2}


def test_fields_are_the_cli_flags(cli):
    # One field table names each parameter: the module's keywords are the CLI's model flags.
    flags = set(re.findall(r"--(\w+)", cli("fixed-point", "--help").stdout))
    for cls in (kw.BipedParams, kw.ReferenceParams):
        assert set(cls().to_dict()) <= flags


def test_immutable_hashable_picklable_and_repr_round_trips():
    p = kw.BipedParams(a2=0.45, a3=0.55, r2=0.225, r3=0.275)
    with pytest.raises(AttributeError):
        p.R = 0.4
    assert pickle.loads(pickle.dumps(p)) == p
    assert hash(p) == hash(kw.BipedParams(**p.to_dict()))
    assert eval(repr(p), {"BipedParams": kw.BipedParams}) == p


def test_derived_stance_leg_follows_the_segments():
    p = kw.BipedParams()
    assert p.m1 == p.m2 + p.m3
    assert p.total_mass == 2 * p.m1 + p.mH
    q = p.with_thigh_length(0.45)
    assert (q.a2, q.r2) == (0.45, 0.225)
    assert math.isclose(q.a3, 0.55) and math.isclose(q.r3, q.a3 / 2)


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: kw.BipedParams(m2=-1.0), "m2"),
        (lambda: kw.BipedParams(g=math.nan), "g"),
        (lambda: kw.BipedParams(a2=0.5, l=1.0), "l"),  # l must equal a2 + a3
        (lambda: kw.BipedParams(R=1.5), "R"),
        (lambda: kw.BipedParams().replace(r3=0.7), "r3"),
        (lambda: kw.ReferenceParams(delta=0.9), "delta"),
        (lambda: kw.ReferenceParams(Am=math.inf), "Am"),
        (lambda: kw.TelescopicParams(b1=2.0), "b1"),
        (lambda: kw.TelescopicReference(Tset=0.0), "Tset"),
        (lambda: kw.simulate(steps=0), "steps"),
        (lambda: kw.simulate(rate=-1.0), "rate"),
        (lambda: kw.fixed_point(settle=-1), "settle"),
        (lambda: kw.basin("a", res=5, threads=-2), "threads"),
        (lambda: kw.basin("a", res=5, capture_tol=2.0), "capture_tol"),
        (lambda: kw.sweep("Am", 1.0, 1.1, step=0.0), "step"),
        (lambda: kw.telescopic_fixed_point([0, 0, 0], reference=kw.TelescopicReference(Am=0.7)), "Am"),
    ],
)
def test_bad_values_raise_value_error_naming_the_parameter(make, name):
    with pytest.raises(ValueError, match=rf"\b{name} = "):
        make()


def test_the_words_are_the_clis(cli):
    with pytest.raises(ValueError) as e:
        kw.ReferenceParams(delta=0.8)
    p = cli("fixed-point", "--delta", "0.8", check=False)
    assert p.returncode == 2
    assert p.stderr.strip() == f"kneewalk: {e.value}"


def test_unknown_keywords_and_non_numbers_are_type_errors():
    with pytest.raises(TypeError, match="m9"):
        kw.BipedParams(m9=1.0)
    with pytest.raises(TypeError, match="R must be a number"):
        kw.BipedParams(R="0.5")
    with pytest.raises(TypeError):
        kw.BipedParams(R=True)


def test_l_is_derived_from_the_segments_unless_given():
    p = kw.BipedParams(a2=0.5)
    assert (p.a2, p.a3, p.l) == (0.5, 0.6, 0.5 + 0.6)
    assert kw.BipedParams(a3=0.5).l == 0.4 + 0.5
    assert kw.BipedParams().replace(a2=0.45).l == 0.45 + 0.6
    assert kw.BipedParams(a2=0.45, a3=0.55, l=1.0).l == 1.0


def test_reference_shape_is_the_bezier_flexion():
    r = kw.ReferenceParams(Tset=0.8, delta=0.0, shape=[0.3, 1.0, 0.5])
    assert r.shape == [0.3, 1.0, 0.5]
    assert r.to_dict() == {"Am": 1.2, "Tset": 0.8, "delta": 0.0, "shape": [0.3, 1.0, 0.5]}
    assert repr(r) == "ReferenceParams(Am=1.2, Tset=0.8, delta=0.0, shape=[0.3, 1.0, 0.5])"
    assert eval(repr(r), {"ReferenceParams": kw.ReferenceParams}) == r
    assert pickle.loads(pickle.dumps(r)) == r and hash(r) != hash(kw.ReferenceParams(delta=0.0))
    assert kw.ReferenceParams().shape == [] and "shape" not in kw.ReferenceParams().to_dict()
    assert kw.ReferenceParams(shape=[0.5]).delta == 0.0  # an own flexion starts at t = 0, as --knee-bezier
    with pytest.raises(ValueError, match=r"\bdelta = 0.2: must be 0 with a Bezier flexion"):
        kw.ReferenceParams(shape=[0.5], delta=0.2)
    with pytest.raises(ValueError, match=r"\bshape = 4: must hold ordinates in \[-pi, pi\]"):
        kw.ReferenceParams(delta=0.0, shape=[4.0])
    with pytest.raises(TypeError, match="shape must be a sequence"):
        kw.ReferenceParams(delta=0.0, shape=1.0)


def test_params_as_plain_dicts(cli, root):
    assert kw.fixed_point(params={"R": 0.45}).to_dict() == kw.fixed_point(params=kw.BipedParams(R=0.45)).to_dict()
    assert kw.fixed_point(params={"R": 0.45}, reference={"Am": 1.25}).to_dict() == \
        cli.json("fixed-point", "--foot-radius", "0.45", "--am", "1.25", "--json")
    # The CLI's range errors, one line naming the parameter; unknown names as Python's own.
    with pytest.raises(ValueError, match=r"^invalid parameter R = 1.5: ") as e:
        kw.fixed_point(params={"R": 1.5})
    assert "\n" not in str(e.value)
    with pytest.raises(ValueError, match=r"\bdelta = "):
        kw.basin("a", 3, reference={"delta": 0.9})
    with pytest.raises(TypeError, match="unexpected keyword argument 'radius'"):
        kw.simulate(params={"radius": 0.5})
    with pytest.raises(ValueError, match=r"\bslope = 0.7"):
        kw.fixed_point(slope=0.7)
    with pytest.raises(ValueError, match="dfc_state = 'x'"):
        kw.fixed_point(dfc_gain=1.0, dfc_state="x")
    t = kw.telescopic_spec(str(root / "paper/specs/fig04.toml"))
    assert kw.telescopic_fixed_point(t[2], params=t[0].to_dict(), reference=t[1].to_dict()).section.tolist() == \
        kw.telescopic_fixed_point(t[2], params=t[0], reference=t[1]).section.tolist()


def test_descriptors_and_results_have_one_to_dict():
    g = kw.fixed_point()
    assert g.descriptors.to_dict()["step_period"] == g.descriptors.step_period
    assert not any(hasattr(o, "as_dict") for o in (kw.BipedParams(), kw.ReferenceParams(), g.descriptors))
