"""Benchmark of the 6-DOF steady-spin trim: wall time and residual evaluations.

Trims the bundled airplane (bundled data base, pro-spin controls, 6000 ft) from the
equilibrium spin technique's result, for both aerodynamic models, and prints wall time,
iterations and evaluations (target: under 1 s).  Without the bundled data base (or the
equilibrium module) it falls back to a rough start / the closed-form test aircraft, and says so.

    python benchmarks/bench_trim.py [--repeat N]
"""
from __future__ import annotations

import argparse
import math
import time

from spinjsb.aerodata import AeroModel, load_database
from spinjsb.paths import bundled_aero_data
from spinjsb.runtime import SpinSim
from spinjsb.state import Controls
from spinjsb.trim import format_trim_table, rough_start, trim_spin


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    path = bundled_aero_data()
    if not path.is_file():
        print(f"bundled data base {path} not found: nothing to benchmark")
        return 1
    db = load_database(path)
    eq = None
    try:
        from spinjsb.equilibrium import equilibrium_spin
        t0 = time.perf_counter()
        eq = equilibrium_spin(AeroModel(db, kind="rotary"))
        print(f"equilibrium spin technique: {time.perf_counter() - t0:.3f} s, success {eq.success}")
    except Exception as exc:  # noqa: BLE001 - benchmark the trim regardless
        print(f"equilibrium module unavailable ({exc}); rough start at alpha 72 deg, lambda 0.6")
    for kind in ("rotary-oscillatory", "rotary"):
        t0 = time.perf_counter()
        sim = SpinSim(AeroModel(db, kind=kind, policy="raise"))
        t_load = time.perf_counter() - t0
        start = eq if eq is not None and eq.success else rough_start(sim, 72.0, 0.60)
        best, res = math.inf, None
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            res = trim_spin(sim, Controls.pro_spin_right(), start, 6000.0)
            best = min(best, time.perf_counter() - t0)
        per_eval = best / max(res.nfev, 1) * 1e6
        print(f"[{kind}] JSBSim load {t_load:.3f} s; trim wall time {best:.4f} s (best of {args.repeat}), "
              f"{res.iterations} iterations, {res.nfev} evaluations ({per_eval:.0f} us each), "
              f"solver {res.solver}, success {res.success}, max residual {res.residual:.2e}")
        if not res.success:
            print(f"  {res.message}")
        print(format_trim_table(eq.to_dict() if eq is not None else None, res.to_dict(), reference=True))
        sim.close()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
