"""Command line: ``spinjsb SUBCOMMAND``.

Thin by design: it parses arguments, calls the package's public functions and writes files.
Errors a user can cause print one line ``spinjsb: error: ...`` and exit with 2 (bad input)
or 1 (a solver that did not converge); no traceback.
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from .errors import ConvergenceError, InputError, LookupRangeError, SpinJSBError

__all__ = ["main"]

AERO_KINDS = ("rotary-oscillatory", "rotary")


def _err(msg: str, code: int) -> int:
    print(f"spinjsb: error: {msg}", file=sys.stderr)
    return code


def _progress(label):
    """A one-line terminal progress indicator (stderr, so --json stays clean)."""
    if not sys.stderr.isatty():
        return None

    def cb(frac):
        n = int(frac * 30)
        print(f"\r{label} [{'#' * n}{'.' * (30 - n)}] {frac * 100:5.1f} %", end="", file=sys.stderr, flush=True)
        if frac >= 1.0:
            print(file=sys.stderr)
    return cb


def _db_path(args):
    from .paths import bundled_aero_data
    p = Path(args.aero_data) if getattr(args, "aero_data", None) else bundled_aero_data()
    if not p.is_file():
        raise InputError(f"{p}: aerodynamic data file does not exist")
    return p


def _model(args, kind=None, policy="raise"):
    from .aerodata import AeroModel, load_database
    db = load_database(_db_path(args))
    return AeroModel(db, kind=kind or args.aero, policy=policy)


def _controls(args):
    from .state import Controls
    c = Controls.pro_spin_right()
    d = c.as_dict()
    for item in getattr(args, "controls", None) or []:
        if "=" not in item:
            raise InputError(f"--controls {item!r}: expected NAME=VALUE (normalized command)")
        k, v = item.split("=", 1)
        if k not in d:
            raise InputError(f"--controls {item!r}: unknown control {k!r} (known: {', '.join(d)})")
        try:
            d[k] = float(v)
        except ValueError:
            raise InputError(f"--controls {item!r}: {v!r} is not a number") from None
        if not -1.0 <= d[k] <= 1.0:
            raise InputError(f"--controls {item!r}: normalized command outside -1..1")
    return Controls(**d)


def _print_json(obj):
    print(json.dumps(obj, indent=2, allow_nan=False, default=_json_default))


def _json_default(o):
    import numpy as np
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serializable: {type(o).__name__}")


def _clean(obj):
    """NaN/inf -> None so the JSON is standard."""
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


# ---------------------------------------------------------------------------- commands
def _solve(args):
    """Equilibrium technique and 6-DOF trim for the chosen data base, model and controls."""
    from .trim import solve_spin
    model = _model(args)
    eq, tr, sim = solve_spin(model, _controls(args), altitude_ft=args.altitude_ft, aircraft_file=args.aircraft)
    return model, eq, tr, sim


def _require_trim(eq, tr, what):
    if tr is None:
        raise ConvergenceError(f"no steady spin for {what}: the equilibrium spin technique found none: {eq.message}")
    if not tr.success:
        raise ConvergenceError(f"no steady spin for {what}: {tr.message}")


def cmd_trim(args):
    if args.reference:
        ref = _load_reference(args.reference)      # fail on a bad file before any work
    else:
        ref = None
    if args.method == "equilibrium":
        from .aircraft import load_aircraft
        from .equilibrium import equilibrium_spin
        model = _model(args)
        ac = load_aircraft(args.aircraft) if args.aircraft else load_aircraft()
        ctl = _controls(args)
        cdeg = ac.deflections_deg(ctl)
        eq = equilibrium_spin(model, ac, altitude_ft=args.altitude_ft, controls_deg=cdeg)
        d = eq.to_dict()
        if args.json:
            _print_json(_clean(d))
        else:
            from .trim import format_trim_table
            print(format_trim_table(d, None, reference=ref["table1"] if ref else None))
        if not eq.success:
            return _err(f"no equilibrium spin: {eq.message}", 1)
        return 0
    from .trim import format_trim_table
    model, eq, tr, sim = _solve(args)
    if tr is None:
        if args.json:
            _print_json(_clean({"method": "6dof", "aero": model.kind, "success": False,
                                "message": f"equilibrium technique found no start: {eq.message}"}))
        return _err(f"the 6-DOF trim needs the equilibrium technique's result as its start, and it failed: {eq.message}", 1)
    d = tr.to_dict()
    if args.json:
        _print_json(_clean(d))
    else:
        ref = ref or _load_reference(default_reference_file())
        print(format_trim_table(eq.to_dict(), d, reference=ref["table1"]))
    if args.ic_out and tr.success:
        tr.write_ic(args.ic_out)
    if not tr.success:
        return _err(tr.message, 1)
    return 0


def _load_reference(path):
    from .report import load_reference_file
    return load_reference_file(path)


def default_reference_file() -> Path:
    from .report import default_reference_file as f
    return f()


def cmd_modes(args):
    from .modes import analyze_modes, format_modes_tables
    model, eq, tr, sim = _solve(args)
    _require_trim(eq, tr, "the modal analysis")
    res = analyze_modes(sim, tr)
    if args.json:
        _print_json(_clean(res.to_dict()))
    else:
        print(format_modes_tables(res))
    return 0


def cmd_sensitivity(args):
    from .sensitivity import format_sensitivity, mode_sensitivities
    model, eq, tr, sim = _solve(args)
    _require_trim(eq, tr, "the sensitivity analysis")
    res = mode_sensitivities(sim, tr)
    if args.json:
        _print_json(_clean(res.to_dict()))
    else:
        print(format_sensitivity(res))
    return 0


def _check_out(path, what="output"):
    out = Path(path)
    if out.exists() and out.is_dir():
        raise InputError(f"{out}: is a folder; give a file name for the {what}")
    if not out.parent.is_dir():
        raise InputError(f"{out.parent}: {what} folder does not exist")
    return out


def cmd_simulate(args):
    out = _check_out(args.out, "CSV log")
    png = _check_out(args.png, "figure") if args.png else None
    model = _model(args, policy="clamp")
    controls = _controls(args)
    if args.ic:
        from .runtime import SpinSim
        sim = SpinSim.for_aircraft_file(model, args.aircraft, dt=args.dt)
        sim.initialize_from_file(args.ic, controls)
        th = sim.fly(args.duration, progress=_progress("simulate"))
        if png is not None:
            from ._plots_timehist import plot_time_histories
            plot_time_histories({args.aero: th}, png)
    else:
        from .simulate import simulate_from_trim
        th = simulate_from_trim(model, controls=controls, duration=args.duration,
                                perturb_alpha_deg=args.perturb_alpha_deg, altitude_ft=args.altitude_ft,
                                dt=args.dt, png=png, progress=_progress("simulate"),
                                aircraft_file=args.aircraft)
    from .timehistory import write_csv
    write_csv(th, out)
    clamps = th.meta.get("lookup_clamps") or {}
    print(f"wrote {out}" + (f" and {png}" if png else "")
          + f": {len(th.time)} rows over {th.time[-1] - th.time[0]:.2f} s, model {args.aero}, dt {th.meta.get('dt_s', 0):.5f} s"
          + (f"; table lookups clamped at the data's edge: {clamps}" if clamps else ""))
    return 0


def cmd_run_script(args):
    from .simulate import run_script
    if args.aircraft:
        raise InputError("run-script: the aircraft is the one the script names in <use aircraft=...> "
                         "(looked up in the package's aircraft folder, or under SPINJSB_ROOT); drop --aircraft")
    model = _model(args, policy="clamp")
    out = _check_out(args.out if args.out else f"{Path(args.script).stem}.csv", "CSV log")
    jcsv = _check_out(args.jsbsim_csv, "JSBSim log") if args.jsbsim_csv else None
    th = run_script(args.script, model, output=out, end=args.end, jsbsim_csv=jcsv,
                    progress=_progress(f"run {Path(args.script).stem}"))
    clamps = th.meta.get("lookup_clamps") or {}
    print(f"wrote {out}" + (f" and {jcsv}" if jcsv else "") + f": {len(th.time)} rows, "
          f"{th.time[-1] - th.time[0]:.2f} s, model {args.aero}"
          + (f"; table lookups clamped at the data's edge: {clamps}" if clamps else ""))
    return 0


def cmd_compare(args):
    from .compare import compare, parse_tolerance, plot_comparison
    from .timehistory import read_csv
    sim = read_csv(args.sim)
    flight = read_csv(args.flight)
    tols = dict(parse_tolerance(t) for t in (args.tolerance or []))
    window = tuple(args.window) if args.window else None
    chans = args.channels.split(",") if args.channels else None
    cmp_ = compare(sim, flight, channels=chans, window=window, offset=args.offset,
                   align_channel=args.align_channel, tolerances=tols or None)
    if args.plot:
        plot_comparison(cmp_, args.plot)
    if args.json:
        _print_json(_clean(cmp_.to_dict()))
    else:
        print(cmp_.table())
    return 0


def cmd_estimate_aero(args):
    from .estimate import write_bundled
    out = Path(args.out) if args.out else None
    written = write_bundled(out) if out is not None else write_bundled()
    for p in (written if isinstance(written, (list, tuple)) else [written]):
        print(f"wrote {p}")
    return 0


def cmd_report(args):
    from .report import run_report
    return run_report(args)


# ---------------------------------------------------------------------------- parser
def _common(p, aero=True):
    p.add_argument("--aero-data", metavar="PATH",
                   help="aerodynamic data base XML (default: the bundled estimate from geometry)")
    p.add_argument("--aircraft", metavar="FILE",
                   help="JSBSim aircraft file NAME/NAME.xml (default: the bundled lowwing_t4)")
    if aero:
        p.add_argument("--aero", choices=AERO_KINDS, default="rotary-oscillatory",
                       help="aerodynamic model (default rotary-oscillatory)")
    p.add_argument("--controls", nargs="*", metavar="NAME=VALUE",
                   help="normalized commands, default the pro-spin setting aileron=0 elevator=-1 rudder=1")
    p.add_argument("--altitude-ft", type=float, default=6000.0,
                   help="ISA altitude of the spin [ft] (default 6000, the bundled estimate's calibration altitude)")


def build_parser():
    ap = argparse.ArgumentParser(prog="spinjsb", description="Flat-spin analysis on JSBSim "
                                 "(NASA low-wing GA airplane, tail 4; bundled aerodynamics ESTIMATED FROM GEOMETRY)")
    sub = ap.add_subparsers(dest="cmd", required=True, metavar="SUBCOMMAND")

    p = sub.add_parser("trim", help="steady spin: equilibrium technique or 6-DOF trim")
    _common(p)
    p.add_argument("--method", choices=("6dof", "equilibrium"), default="6dof")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.add_argument("--reference", metavar="FILE", help="published values (JSON) for the table")
    p.add_argument("--ic-out", metavar="FILE", help="write the trim as a JSBSim version-2 initialization file")
    p.set_defaults(func=cmd_trim)

    p = sub.add_parser("modes", help="modal analysis about the trimmed spin")
    _common(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_modes)

    p = sub.add_parser("sensitivity", help="which derivatives govern each mode")
    _common(p)
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_sensitivity)

    p = sub.add_parser("simulate", help="perturbed 6-DOF time history from the trim")
    _common(p)
    p.add_argument("--duration", type=float, default=10.0, help="[s] (default 10)")
    p.add_argument("--perturb-alpha-deg", type=float, default=5.0, help="alpha perturbation [deg] (default 5)")
    p.add_argument("--ic", default=None, metavar="FILE",
                   help="start from a JSBSim initialization file instead of the trim (no perturbation added)")
    p.add_argument("--dt", type=float, default=1.0 / 120.0, help="integration step [s] (default 1/120)")
    p.add_argument("--out", default="spin.csv", help="CSV log (default spin.csv)")
    p.add_argument("--png", default=None, help="seven-panel figure (PNG)")
    p.set_defaults(func=cmd_simulate)

    p = sub.add_parser("run-script", help="run a JSBSim script with the Python aerodynamics attached")
    _common(p)
    p.add_argument("script", help="bundled script name or path to a script XML")
    p.add_argument("--end", type=float, default=None, help="stop time [s] (default: the script's)")
    p.add_argument("--out", default=None, help="CSV log (default NAME.csv)")
    p.add_argument("--jsbsim-csv", default=None, metavar="FILE",
                   help="also JSBSim's own CSV through the output directive scripts_xml/output_spin.xml")
    p.set_defaults(func=cmd_run_script)

    p = sub.add_parser("compare", help="compare a simulation log with a flight-test time history")
    p.add_argument("sim", help="simulation CSV")
    p.add_argument("flight", help="flight-test CSV (units in the header)")
    p.add_argument("--channels", default=None, help="comma-separated channels (default: all common)")
    p.add_argument("--window", nargs=2, type=float, metavar=("T0", "T1"), help="steady-spin window [s]")
    p.add_argument("--offset", type=float, default=None, help="time offset added to the flight [s] (default: cross-correlation)")
    p.add_argument("--align-channel", default="r")
    p.add_argument("--tolerance", action="append", metavar="NAME=BAND", help="e.g. alpha=3deg,15%%")
    p.add_argument("--plot", default=None, help="overlay figure (PNG)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("estimate-aero", help="regenerate the bundled aerodynamic data base from geometry")
    p.add_argument("--out", default=None, help="output folder (default: the bundled aero/ folder)")
    p.set_defaults(func=cmd_estimate_aero)

    p = sub.add_parser("report", help="reproduce the study: tables, figures, report.md, results.json")
    p.add_argument("--out", required=True, help="output folder (created; must not hold a report already)")
    p.add_argument("--aero-data", metavar="PATH", help="aerodynamic data base (default: the bundled estimate)")
    p.add_argument("--reference", metavar="FILE", help="published values (JSON; default: the bundled study values)")
    p.add_argument("--aircraft", metavar="FILE", help="JSBSim aircraft file NAME/NAME.xml (default: the bundled lowwing_t4)")
    p.set_defaults(func=cmd_report)
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except ConvergenceError as exc:
        return _err(str(exc), 1)
    except (InputError, LookupRangeError) as exc:
        return _err(str(exc), 2)
    except SpinJSBError as exc:
        return _err(str(exc), 2)
    except ValueError as exc:     # TimeHistoryError / CompareError are ValueErrors
        return _err(str(exc).splitlines()[0] if str(exc) else type(exc).__name__, 2)
    except OSError as exc:
        return _err(f"{exc.filename or ''}: {exc.strerror or exc}", 2)
    except KeyboardInterrupt:
        return _err("interrupted", 130)


if __name__ == "__main__":
    sys.exit(main())
