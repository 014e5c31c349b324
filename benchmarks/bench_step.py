"""Steps per second of the injected (Python aerodynamics, lag-free) loop against the same
tables written natively in JSBSim XML.

Run: python benchmarks/bench_step.py [--db PATH] [--seconds 20]
Uses the bundled data base if present (full 3-D rotary tables of six coefficients, rudder
and elevator increments, oscillatory derivatives), flying the pro-spin controls.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from spinjsb.aerodata import AeroModel, load_database
from spinjsb.native import write_native_aircraft
from spinjsb.paths import aircraft_dir, bundled_aero_data
from spinjsb.runtime import SpinSim
from spinjsb.state import BodyState, Controls


def rate(sim, x, ctl, seconds):
    sim.initialize(x, ctl)
    n = int(seconds / sim.dt)
    t = time.perf_counter()
    for _ in range(n):
        sim.step()
    el = time.perf_counter() - t
    return n / el, el / n * 1e6


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--db", default=None)
    ap.add_argument("--seconds", type=float, default=20.0, help="simulated time per run [s]")
    a = ap.parse_args(argv)
    path = Path(a.db) if a.db else bundled_aero_data()
    if not path.is_file():
        sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
        from conftest import analytic_database
        db = analytic_database(alpha_step=2.0, lam_step=0.05)
        label = "analytic test tables (bundled data base not found)"
    else:
        db = load_database(path)
        label = str(path)
    x = BodyState(25.0, 1.0, 75.0, 1.4, 0.2, 4.4, 0.05, -0.3, 1.0, 6000.0)
    ctl = Controls.pro_spin_right()
    with tempfile.TemporaryDirectory() as d:
        write_native_aircraft(db, aircraft_dir() / "lowwing_t4", d, "lowwing_t4_native")
        inj = SpinSim(AeroModel(db, policy="clamp"))
        nat = SpinSim(None, aircraft="lowwing_t4_native", aircraft_path=d)
        r_inj, us_inj = rate(inj, x, ctl, a.seconds)
        r_nat, us_nat = rate(nat, x, ctl, a.seconds)
    g = db.rotary["CX"].breakpoints
    print(f"data base: {label}")
    print(f"rotary grid: {len(g[0])} alpha x {len(g[1])} lambda x {len(g[2])} beta, 6 coefficients")
    print(f"injected (Python, lag-free): {r_inj:10.0f} steps/s  ({us_inj:5.1f} us/step)")
    print(f"native JSBSim XML          : {r_nat:10.0f} steps/s  ({us_nat:5.1f} us/step)")
    print(f"ratio injected/native      : {r_inj / r_nat:10.2f}")
    print(f"targets: >= 20000 steps/s -> {'met' if r_inj >= 20000 else 'NOT met'}; "
          f">= 0.5 of native -> {'met' if r_inj >= 0.5 * r_nat else 'NOT met'}")


if __name__ == "__main__":
    main()
