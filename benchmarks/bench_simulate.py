"""Wall time of a 10 s perturbed history (target under 1 s), of the 30 s recovery script and
of the 75 s spin-entry script (deceleration to the stall, then the spin).

Run: python benchmarks/bench_simulate.py [--db PATH]   (default: the bundled data base if it
exists, else the analytic verification data base of spinjsb.reference).
"""
import argparse
import time

from spinjsb.paths import bundled_aero_data
from spinjsb.reference import analytic_database, analytic_spin_state
from spinjsb.scripts import parse_script
from spinjsb.simulate import run_script, simulate


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--db", default=None)
    a = ap.parse_args()
    db = a.db or (bundled_aero_data() if bundled_aero_data().is_file() else analytic_database())
    name = db if isinstance(db, str) else getattr(db, "name", str(db))
    x = analytic_spin_state()
    for kind in ("rotary-oscillatory", "rotary"):
        t = time.perf_counter()
        th = simulate(x, kind, db=db, duration=10.0)
        w = time.perf_counter() - t
        print(f"10 s history ({kind}, {len(th)} samples, dt {th.meta['dt_s']:.5f} s): {w:.3f} s wall"
              f"  [{'OK' if w < 1.0 else 'OVER'} target 1 s]  data: {name}")
    t = time.perf_counter()
    th = run_script("spin_recovery", "rotary-oscillatory", db=db)
    print(f"30 s script spin_recovery ({len(th)} samples): {time.perf_counter() - t:.3f} s wall")
    t = time.perf_counter()
    th = run_script("spin_entry", "rotary-oscillatory", db=db)
    print(f"{parse_script('spin_entry').end:g} s script spin_entry ({len(th)} samples): "
          f"{time.perf_counter() - t:.3f} s wall")


if __name__ == "__main__":
    main()
