"""Tests of spinjsb.simulate (perturbed histories, step halving, initialization files) and of
the seven-panel figure.  Case: the analytic spin data base of spinjsb.reference."""
import math
from pathlib import Path

import numpy as np
import pytest

from spinjsb import simulate as S
from spinjsb._plots_timehist import plot_time_histories
from spinjsb.paths import aircraft_dir, bundled_aero_data
from spinjsb.reference import analytic_database, analytic_spin_state
from spinjsb.runtime import SpinSim
from spinjsb.aerodata import AeroModel


@pytest.fixture(scope="module")
def db():
    return analytic_database()


@pytest.fixture(scope="module")
def both(db):
    return S.simulate_both(analytic_spin_state(), db=db, perturb_alpha_deg=5.0)


def test_perturbed_state_changes_alpha_only():
    x = analytic_spin_state().replace(v=7.0)
    y = S.perturbed_state(x, 5.0)
    assert y.alpha - x.alpha == pytest.approx(math.radians(5.0), abs=1e-12)
    assert y.V == pytest.approx(x.V, rel=1e-14) and y.beta == pytest.approx(x.beta, abs=1e-14)
    assert (y.p, y.q, y.r, y.theta) == (x.p, x.q, x.r, x.theta)


def test_simulate_meta_and_start(both):
    for kind, th in both.items():
        assert th.meta["aero_kind"] == kind
        assert th.meta["perturb_alpha_deg"] == 5.0
        assert th.meta["dt_s"] == pytest.approx(1 / 120)
        assert th.t1 == pytest.approx(10.0, abs=1e-9) and len(th) == 1201
        # the logged start is the perturbed state
        assert th["alpha"][0] == pytest.approx(math.radians(75.0), abs=1e-9)
        assert not th.meta["lookup_clamps"]


def test_oscillatory_damping_is_what_bounds_the_analytic_spin(both):
    """A property of the analytic data base (not of the airplane): with its Clp, Cmq the
    pitch-roll oscillation decays over 6 s, without them it grows.  Shows the model switch
    reaches the dynamics; the airplane's answer is the bundled data's."""
    ro = S.bounded_oscillation(both["rotary-oscillatory"])
    r = S.bounded_oscillation(both["rotary"])
    assert ro["alpha"]["growth"] < 0.5 and ro["q"]["growth"] < 0.8
    assert r["alpha"]["growth"] > 1.0 and r["p"]["growth"] > 1.0


def test_step_halving_converges(db):
    """dt, dt/2, dt/4.  The error estimate of the production step (1/120 s) must be within
    STEP_TOLERANCE (0.01 deg, deg/s, ft/s).  The observed order is 2, not 4: JSBSim's Buss2
    attitude integrator is second order (and the multistep start from a constant derivative
    history is first order for one step); a fourth-order scheme would show 16x per halving."""
    sh = S.step_halving(analytic_spin_state(), "rotary-oscillatory", db=db, perturb_alpha_deg=5.0)
    assert sh.success, sh.table()
    assert 1.7 < sh.order["alpha"] < 3.5 and 1.7 < sh.order["q"] < 3.5, sh.table()
    for c, d in sh.max_diff.items():
        assert d[1] < d[0], (c, sh.table())


def test_plot_writes_png_atomically(both, tmp_path):
    p = plot_time_histories(both, tmp_path / "spin.png")
    assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert [f.name for f in tmp_path.iterdir()] == ["spin.png"]


class _FakeTrim:
    def __init__(self, x):
        self.x = x

    def to_body_state(self):
        return self.x

    def to_dict(self):
        return {"alpha_deg": math.degrees(self.x.alpha)}


def test_simulate_from_trim_with_given_trim(db, tmp_path):
    m = AeroModel(db, "rotary-oscillatory", policy="clamp")
    th = S.simulate_from_trim(m, duration=1.0, trim=_FakeTrim(analytic_spin_state()), png=tmp_path / "f.png")
    assert th.meta["trim"]["alpha_deg"] == pytest.approx(70.0)
    assert (tmp_path / "f.png").is_file()


def test_ic_files_round_trip(tmp_path):
    x = analytic_spin_state()
    files = S.write_flat_spin_ic_files(x, tmp_path, note="test")
    with SpinSim(None) as sim:
        sim.initialize_from_file(files["perturbed"])
        y = sim.state()
    xp = S.perturbed_state(x, S.PERTURB_ALPHA_DEG)
    for a, b in zip(y.as_tuple(), xp.as_tuple()):
        assert a == pytest.approx(b, abs=1e-8)
    assert "planet_rotation_rate" in files["trim"].read_text()


@pytest.mark.skipif(not bundled_aero_data().is_file(), reason="bundled data base not written yet")
def test_committed_spin_entry_ic_equals_generated(tmp_path):
    """init_spin_entry.xml is the glide trim at 1.3 x the 1-g stall speed (spin_entry_trim)."""
    S.write_spin_entry_ic(tmp_path)
    name = "init_spin_entry.xml"
    assert (tmp_path / name).read_text() == (aircraft_dir() / "lowwing_t4" / name).read_text()
    g, vs = S.spin_entry_trim()
    with SpinSim(None) as sim:
        sim.initialize_from_file(tmp_path / name)
        y = sim.state()
    assert y.V == pytest.approx(S.SPIN_ENTRY["speed_ratio"] * vs, rel=1e-12)
    assert y.alpha == pytest.approx(g.alpha, abs=1e-12) and y.h == pytest.approx(S.SPIN_ENTRY["h_ft"])


@pytest.mark.slow
@pytest.mark.skipif(not bundled_aero_data().is_file(), reason="bundled data base not written yet")
def test_committed_flat_spin_ic_equal_generated(tmp_path):
    x, note = S.flat_spin_start()
    assert "NOT a converged trim" not in note
    S.write_flat_spin_ic_files(x, tmp_path, note=note)
    for name in S.IC_FILES.values():
        text = (aircraft_dir() / "lowwing_t4" / name).read_text()
        assert (tmp_path / name).read_text() == text, name
        # the header says what the state is: the 6-DOF trim, and which kind of spin
        head = text.splitlines()[1]
        assert "6-DOF steady-spin trim" in head and f"a {S.spin_kind(x.alpha)} spin at alpha" in head


def test_spin_kind():
    assert S.spin_kind(math.radians(70.0)) == "flat" and S.spin_kind(math.radians(46.9)) == "steep"
