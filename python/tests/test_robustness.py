"""Hostile but fair calls: each is refused with an exception naming the culprit, never a crash or
a hang; a long call stops at Ctrl-C."""
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import kneewalk as kw


def test_every_outcome_of_the_library_is_in_the_enum():
    # The members are built from the library's labels: each reads back as its own label, and
    # they run 0, 1, ... without a gap, the last the integrator's work bound.
    assert [int(o) for o in kw.Outcome] == list(range(len(kw.Outcome)))
    for o in kw.Outcome:
        assert str(o) == o.name.lower().replace("_", "-")
    assert str(kw.Outcome.INTEGRATION_STALLED) == "integration-stalled"


@pytest.mark.parametrize(
    "init, outcome",
    [([math.nan, 1.1, 0.93], kw.Outcome.INTEGRATION_STALLED), ([1e300, 1.1, 0.93], kw.Outcome.STEPPED_BACK)],
)
def test_a_state_the_integrator_cannot_follow_is_a_walk_error(init, outcome):
    with pytest.raises(kw.WalkError) as e:
        kw.simulate(steps=1, init=init)
    assert e.value.outcome == outcome


def test_vanishing_masses_are_a_walk_error():
    with pytest.raises(kw.WalkError) as e:
        kw.simulate(steps=1, params=kw.BipedParams(m2=1e-300, m3=1e-300, mH=1e-300))
    assert e.value.outcome == kw.Outcome.INTEGRATION_STALLED


@pytest.mark.parametrize("value", ["abc", "-1", "2x", "0", "99999"])
def test_a_bad_kneewalk_threads_is_a_value_error_naming_it(monkeypatch, value):
    monkeypatch.setenv("KNEEWALK_THREADS", value)
    with pytest.raises(ValueError, match=f"KNEEWALK_THREADS={value}: expected a whole number"):
        kw.basin_points(np.zeros((1, 3)), max_steps=1)


def test_basin_points_has_the_basins_limit_on_points():
    many = np.broadcast_to(np.zeros(3), (20_000_001, 3))  # a view: no memory behind the rows
    with pytest.raises(ValueError, match="points: 2e\\+07 rows, over the limit of 2e\\+07"):
        kw.basin_points(many)


def test_ctrl_c_stops_a_long_basin_within_a_second():
    sent = []

    def interrupt():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    # 601^2 points take some 15 s uninterrupted on two cores: long enough to be interrupted on
    # any machine, while a working Ctrl-C keeps the test near half a second.
    timer = threading.Timer(0.5, interrupt)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            kw.basin("a", res=601)
    finally:
        timer.cancel()
    assert sent, "the basin ended before the signal was sent"
    assert time.monotonic() - sent[0] < 1.0


def test_a_field_the_study_refuses_is_named_by_its_keyword():
    # The study names its config field "to"; Python's keyword for it is stop.
    with pytest.raises(ValueError, match=r"^stop = 0\.4 is below from = 0\.5$"):
        kw.speed_radius(0.5, 0.4, 0.01)


def test_the_rough_ground_studies_name_their_keywords():
    # The studies word their refusals with config fields, which Python names by its keywords.
    with pytest.raises(ValueError, match=r"^variance check: check_steps 50: must exceed the 100-step burn-in$"):
        kw.gsn(check_sigma=0.001, check_steps=50)
    with pytest.raises(ValueError, match=r"^variance check: check_walks 1000000 x check_steps 10000000 = 1e\+13 steps"):
        kw.gsn(check_sigma=0.01, check_walks=1_000_000, check_steps=10_000_000)
    with pytest.raises(ValueError, match=r"^walks 1000000000: about 200 GB of walk records"):
        kw.mfpt(0.01, walks=1_000_000_000)
