"""Benchmark: every model of the modal analysis (3-DOF numerical with its step study,
classical, 2-DOF, 1-DOF, double pole, 6-DOF) for both aerodynamic models.  Target < 2 s.

Uses the bundled airplane and data base trimmed with spinjsb.trim (trim time reported apart:
it is not part of the modal analysis).  Where that trim does not converge, the analytic flat
spin of tests/test_linearize.py stands in, so the figure is always for all models.
Run: ``python benchmarks/bench_modes.py``.
"""
from __future__ import annotations

import math
import sys
import time
from pathlib import Path

from spinjsb.aerodata import AERO_KINDS, AeroModel, load_database
from spinjsb.modes import analyze_modes, format_modes_table
from spinjsb.paths import bundled_aero_data
from spinjsb.runtime import SpinSim
from spinjsb.state import Controls


def bundled_case(kind):
    from spinjsb.equilibrium import equilibrium_spin
    from spinjsb.trim import trim_spin

    model = AeroModel(load_database(bundled_aero_data()), kind=kind)
    ctl = Controls.pro_spin_right()
    sim = SpinSim(model)
    ac = sim.aircraft
    eq = equilibrium_spin(model, controls_deg={c: math.degrees(ac.deflection_rad(c, v))
                                               for c, v in ctl.as_dict().items()})
    tr = trim_spin(sim, ctl, start=eq)
    return sim, tr


def analytic(kind):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
    from test_linearize import analytic_case
    return analytic_case(kind)


def main():
    total = 0.0
    for kind in AERO_KINDS:
        t0 = time.perf_counter()
        try:
            sim, tr = bundled_case(kind)
            label = "bundled lowwing_t4"
        except Exception as exc:  # noqa: BLE001 - a benchmark reports and goes on
            tr, label = None, f"bundled case unavailable ({exc})"
        if tr is None or not tr.success:
            print(f"{kind}: {label if tr is None else 'bundled trim failed: ' + tr.message}")
            sim, tr = analytic(kind)
            label = "analytic flat spin (tests)"
        t1 = time.perf_counter()
        an = analyze_modes(sim, tr)
        t2 = time.perf_counter()
        total += t2 - t1
        print(f"--- {kind}, {label}")
        print(format_modes_table(an).split("\n\n")[0])
        print(f"{kind}: trim {t1 - t0:.3f} s, all modal models {t2 - t1:.3f} s")
    print(f"all modal models, both aerodynamic models: {total:.3f} s (target < 2 s)")


if __name__ == "__main__":
    main()
