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
    assert kw.ReferenceParams(Am=1.3).as_dict() == {"Am": 1.3, "Tset": 0.8, "delta": 0.2}


def test_fields_are_the_cli_flags(cli):
    # One field table names each parameter: the module's keywords are the CLI's model flags.
    flags = set(re.findall(r"--(\w+)", cli("fixed-point", "--help").stdout))
    for cls in (kw.BipedParams, kw.ReferenceParams):
        assert set(cls().as_dict()) <= flags


def test_immutable_hashable_picklable_and_repr_round_trips():
    p = kw.BipedParams(a2=0.45, a3=0.55, r2=0.225, r3=0.275)
    with pytest.raises(AttributeError):
        p.R = 0.4
    assert pickle.loads(pickle.dumps(p)) == p
    assert hash(p) == hash(kw.BipedParams(**p.as_dict()))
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
        (lambda: kw.BipedParams(a2=0.5), "l"),  # l must equal a2 + a3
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
