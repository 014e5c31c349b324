"""The main job: the whole study from one data base, as ``report.md`` + ``results.json`` + PNGs.

:func:`build_report` runs, for the chosen aerodynamic data base: the equilibrium spin technique
and the 6-DOF trim (the study's Table 1), the modal analysis for both aerodynamic models
(Table 2, the polynomial coefficients with their literal approximations and the eigenvectors,
Tables 3 and 4; Argand diagrams, Fig. 2; s-plane plots), the perturbed 6-DOF time histories
(Fig. 3), the rotary-data and equilibrium figures, and the derivative sensitivity ranking; then
it states each of the study's five conclusions and whether the project's numbers support it.

Every number in ``report.md`` is printed from ``results.json`` through :class:`_Numbers`,
which formats a value and keeps it, so the two agree number for number (a test re-reads
both).  The report is written to a temporary folder beside ``--out`` and moved into place at
the end: an interrupted run leaves no half-written report.
"""
from __future__ import annotations

import json
import math
import shutil
import sys
import tempfile
import time
from pathlib import Path

from ._io import write_text_atomic
from .errors import InputError

__all__ = ["build_report", "run_report", "validate_out_dir", "load_reference_file",
           "default_reference_file", "AERO_KINDS_REPORT"]

AERO_KINDS_REPORT = ("rotary-oscillatory", "rotary")
_ORDER = ("A", "B", "C")


def default_reference_file() -> Path:
    """The study's published Table 1 (shipped with the package)."""
    return Path(__file__).resolve().parent / "published_study.json"


def load_reference_file(path) -> dict:
    """Read and check a reference file (JSON with an object ``table1`` of published rows)."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: reference file does not exist")
    try:
        data = json.loads(p.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        where = f"line {exc.lineno}: {exc.msg}" if isinstance(exc, json.JSONDecodeError) else str(exc)
        raise InputError(f"{p}: malformed JSON at {where}") from None
    if not isinstance(data, dict):
        raise InputError(f"{p}: a reference file holds one JSON object")
    t1 = data.get("table1")
    if not isinstance(t1, dict) or not t1:
        raise InputError(f"{p}: missing object 'table1' (rows of published steady spins)")
    for row, vals in t1.items():
        if not isinstance(vals, dict):
            raise InputError(f"{p}: table1 row {row!r} is not an object")
        for k, v in vals.items():
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise InputError(f"{p}: table1 row {row!r}, field {k!r}: {v!r} is not a number")
    return data


def validate_out_dir(out) -> Path:
    """The output folder must be new (or empty) and its parent writable; checked before work."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"{out}: exists and is not a folder")
    if out.is_dir() and any(out.iterdir()):
        raise InputError(f"{out}: folder is not empty (choose a new folder for the report)")
    parent = out.resolve().parent
    if not parent.is_dir():
        raise InputError(f"{parent}: parent folder of --out does not exist")
    try:
        probe = tempfile.mkdtemp(prefix=f".{out.name}.probe-", dir=str(parent))
        Path(probe).rmdir()
    except OSError as exc:
        raise InputError(f"{parent}: cannot write there ({exc.strerror or exc})") from None
    return out


# ------------------------------------------------------------------------------ helpers
class _Numbers:
    """Format numbers for the report from the results dictionary, and only from it."""

    def __init__(self, results: dict):
        self.r = results

    def get(self, *keys):
        v = self.r
        for k in keys:
            if v is None:
                return None
            v = v[k] if isinstance(v, dict) else v[int(k)]
        return v

    def f(self, fmt: str, *keys) -> str:
        v = self.get(*keys)
        if v is None or (isinstance(v, float) and not math.isfinite(v)):
            return "-"
        return format(v, fmt)


def _clean(obj):
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, complex):
        return [_clean(obj.real), _clean(obj.imag)]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        try:
            return _clean(obj.item())
        except (TypeError, ValueError):
            pass
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, Path):
        return str(obj)
    return obj


class _Progress:
    def __init__(self, total: int, stream=None):
        self.total, self.k, self.t0 = total, 0, time.perf_counter()
        self.stream = stream if stream is not None else sys.stderr
        self.last = self.t0

    def __call__(self, what: str):
        now = time.perf_counter()
        self.k += 1
        print(f"[{self.k}/{self.total}] {what} (t = {now - self.t0:5.1f} s)", file=self.stream, flush=True)
        self.last = now

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0


def _mode_dict(m):
    d = m.to_dict()
    d.update({"t_half_s": m.t_half, "t_double_s": m.t_double, "period_s": m.period,
              "eigenvector": {n: [abs(c), math.degrees(math.atan2(c.imag, c.real))]
                              for n, c in zip(m.x_names, m.eigenvector)} if m.eigenvector else {}})
    return d


def _modes_by_name(an, model):
    return {m.name: m for m in an.modes.get(model, ())}


# ------------------------------------------------------------------------------ the work
def build_report(out, aero_data=None, reference=None, stream=None, aircraft_file=None) -> dict:
    """Run the study and write ``out/report.md``, ``out/results.json`` and the figures.

    Parameters
    ----------
    out : path        a new (or empty) folder
    aero_data : path  data base (default: the bundled estimate)
    reference : path  published values (JSON; default: the study's Table 1 shipped here)
    stream : file     where progress goes (default stderr)
    aircraft_file : path  JSBSim aircraft NAME/NAME.xml (default: the bundled airplane)

    Returns
    -------
    dict  the results (what ``results.json`` holds)
    """
    out = validate_out_dir(out)
    ref_path = Path(reference) if reference else default_reference_file()
    ref = load_reference_file(ref_path)
    from .aerodata import load_database
    from .paths import bundled_aero_data
    db_path = Path(aero_data) if aero_data else bundled_aero_data()
    db = load_database(db_path)            # bad input fails here, before any work
    from .aircraft import load_aircraft
    from .paths import aircraft_file as bundled_aircraft_file
    ac_path = Path(aircraft_file) if aircraft_file else bundled_aircraft_file()
    load_aircraft(ac_path)                 # and so does a bad aircraft file

    prog = _Progress(total=9, stream=stream)
    parent = out.resolve().parent
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-", dir=str(parent)))
    try:
        results = _run(db, db_path, ref, ref_path, tmp, prog, bundled=(aero_data is None), ac_path=ac_path)
        results["timing"] = {"total_s": prog.elapsed()}
        _write_report(results, tmp)
        if out.exists():
            out.rmdir()                     # empty, checked above
        tmp.replace(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    print(f"report written to {out}/report.md in {results['timing']['total_s']:.1f} s "
          f"(target: under 30 s on a 2-core machine)", file=stream if stream is not None else sys.stderr)
    return results


def _run(db, db_path, ref, ref_path, tmp: Path, prog: _Progress, bundled: bool, ac_path: Path) -> dict:
    import numpy as np

    from . import __version__
    from ._plots_aero import plot_equilibrium, plot_rotary_coefficients
    from ._plots_modes import plot_argand, plot_s_plane
    from ._plots_timehist import plot_time_histories
    from .aerodata import AeroModel
    from .modes import analyze_modes
    from .runtime import DEFAULT_DT, DEFAULT_INTEGRATORS, JSBSIM_VERSION
    from .sensitivity import eigen_sensitivities
    from .simulate import (_KIND, FLAT_SPIN_ALPHA_DEG, PERTURB_ALPHA_DEG, bounded_oscillation,
                           check_reference, simulate, step_halving)
    from .state import Controls
    from .trim import solve_spin

    controls = Controls.pro_spin_right()
    altitude = 6000.0
    res = {
        "meta": {"spinjsb": __version__, "jsbsim": JSBSIM_VERSION, "aircraft": ac_path.stem,
                 "aircraft_file": str(ac_path),
                 "data_base": {"name": db.name, "path": str(db_path), "bundled": bundled,
                               "provenance": db.provenance},
                 "reference_file": str(ref_path), "altitude_ft": altitude,
                 "controls": controls.as_dict(), "dt_s": DEFAULT_DT,
                 "flat_spin_alpha_deg": FLAT_SPIN_ALPHA_DEG,
                 "integrators": DEFAULT_INTEGRATORS},
        "reference": ref,
        "figures": {},
    }
    # 1. rotary data figures
    prog("rotary-balance data figures")
    m_rot = AeroModel(db, kind="rotary", policy="clamp")
    plot_rotary_coefficients(m_rot, tmp / "rotary_neutral.png", title="Rotary-balance coefficients, neutral controls")
    plot_rotary_coefficients(m_rot, tmp / "rotary_prospin.png", elevator_deg=-25.0, rudder_deg=25.0,
                             title="Rotary-balance coefficients, pro-spin controls (elevator -25, rudder +25 deg)")
    res["figures"]["rotary"] = ["rotary_neutral.png", "rotary_prospin.png"]

    # 2. steady spins for both aerodynamic models
    trims, sims, eq = {}, {}, None
    res["table1"] = {}
    for kind in AERO_KINDS_REPORT:
        prog(f"equilibrium technique and 6-DOF trim ({kind})")
        model = AeroModel(db, kind=kind, policy="raise")
        e, tr, sim = solve_spin(model, controls, altitude_ft=altitude, aircraft_file=ac_path)
        if eq is None:
            eq = e
            res["table1"]["equilibrium"] = e.to_dict()
            if e.success:
                # what the technique leaves unbalanced: the rolling moment and the side force
                c = m_rot.rotary(e.to_dict()["alpha_deg"], e.to_dict()["lambda"], 0.0, elevator_deg=-25.0,
                                 rudder_deg=25.0)
                res["table1"]["equilibrium_unbalanced"] = {"Cl": c[3], "CY": c[1]}
            plot_equilibrium(e, tmp / "equilibrium.png")
            res["figures"]["equilibrium"] = "equilibrium.png"
        res["table1"][f"6dof {kind}"] = tr.to_dict() if tr is not None else {
            "success": False, "message": "no start: the equilibrium technique failed"}
        trims[kind], sims[kind] = tr, sim

    # 3. modes
    res["modes"], analyses = {}, {}
    for kind in AERO_KINDS_REPORT:
        prog(f"modal analysis ({kind})")
        tr = trims[kind]
        if tr is None or not tr.success:
            res["modes"][kind] = {"success": False,
                                  "message": "no modal analysis: there is no converged steady spin to linearize about"}
            continue
        an = analyze_modes(sims[kind], tr)
        analyses[kind] = an
        d = an.to_dict()
        d["success"] = True
        d["modes_full"] = {k: [_mode_dict(m) for m in ms] for k, ms in an.modes.items()}
        d["quartic"] = {"matrix": {k: getattr(an.quartic, k) for k in ("a3", "a2", "a1", "a0")},
                        "literal": {k: getattr(an.quartic_literal, k) for k in ("a3", "a2", "a1", "a0")}}
        d["yaw_1dof"] = {"k": an.yaw.k, "k_phase_deg": an.yaw.k_phase_deg, "stable": an.yaw.stable}
        d["derivatives"] = dict(an.derivatives.values)
        d["step_study_spread"] = float(an.step_study.spread) if hasattr(an.step_study, "spread") else None
        res["modes"][kind] = d
        plot_argand(an.modes["3dof-numerical"], tmp / f"argand_{kind}.png",
                    title=f"Eigenvectors of the 3-DOF numerical model, {kind}")
        plot_s_plane(an, tmp / f"s_plane_{kind}.png", title=f"Roots of all models, {kind}")
        res["figures"][f"argand_{kind}"] = f"argand_{kind}.png"
        res["figures"][f"s_plane_{kind}"] = f"s_plane_{kind}.png"

    # 4. time histories
    prog("perturbed 6-DOF time histories (both models)")
    res["time_histories"] = {}
    start = trims.get("rotary-oscillatory")
    if start is not None and start.success:
        ths = {}
        for kind in AERO_KINDS_REPORT:
            th = simulate(start, kind, duration=10.0, perturb_alpha_deg=PERTURB_ALPHA_DEG, db=db,
                          aircraft_file=ac_path)
            ths[kind] = th
            b = bounded_oscillation(th, t_end=6.0)
            res["time_histories"][kind] = {
                "start": "trim of the rotary-oscillatory model", "perturb_alpha_deg": PERTURB_ALPHA_DEG,
                "duration_s": float(th.time[-1] - th.time[0]),
                "growth_6s": b,
                "alpha_deg_range": [float(np.degrees(np.min(th["alpha"]))), float(np.degrees(np.max(th["alpha"])))],
                "omega_spin_rad_s_final": float(th["omega_spin"][-1]),
                "vz_fps_final": float(th["vz"][-1]),
                "lookup_clamps": th.meta.get("lookup_clamps") or {}}
        plot_time_histories(ths, tmp / "time_histories.png")
        res["figures"]["time_histories"] = "time_histories.png"
        # numerical checks of the rotary-oscillatory history: step halving and the scipy reference
        sh = step_halving(start, "rotary-oscillatory", duration=10.0, db=db, aircraft_file=ac_path)
        rc = check_reference(start, "rotary-oscillatory", duration=10.0, db=db, aircraft_file=ac_path)
        disp = {"angle": (math.degrees(1.0), "deg"), "rate": (math.degrees(1.0), "deg/s"), "speed": (1.0, "ft/s")}
        res["numerics"] = {
            "step_halving": {"dt_s": list(sh.dts), "success": sh.success, "channels": {
                ch: {"unit": disp[_KIND[ch]][1], "error": sh.error_estimate[ch] * disp[_KIND[ch]][0],
                     "order": sh.order[ch], "tolerance": sh.tolerance[ch] * disp[_KIND[ch]][0]}
                for ch in sh.error_estimate if ch in _KIND}},
            "reference": {"success": rc.success, "method": "scipy solve_ivp DOP853, rtol = atol = 1e-10",
                          "channels": {ch: {"unit": disp[_KIND[ch]][1], "max_diff": rc.max_diff[ch] * disp[_KIND[ch]][0],
                                            "tolerance": rc.tolerance[ch] * disp[_KIND[ch]][0]}
                                       for ch in rc.max_diff if ch in _KIND}}}
    else:
        res["time_histories"] = {"success": False, "message": "no time histories from the trim: the 6-DOF trim did not converge"}

    # 5. sensitivities
    prog("derivative sensitivity ranking")
    res["sensitivity"] = {}
    for kind, an in analyses.items():
        s = eigen_sensitivities(an.derivatives, an.modes["3dof-classical"])
        res["sensitivity"][kind] = s.to_dict(top=6)

    # 6. conclusions
    prog("the study's conclusions against the project's numbers")
    res["conclusions"] = _conclusions(res)
    prog("writing report.md and results.json")
    return _clean(res)


# ------------------------------------------------------------------------------ conclusions
def _conclusions(res) -> list:
    out = []
    eq = res["table1"].get("equilibrium", {})
    tr = res["table1"].get("6dof rotary-oscillatory", {})
    # 1
    if eq.get("success") and tr.get("success"):
        da = tr["alpha_deg"] - eq["alpha_deg"]
        dl = tr["lambda"] - eq["lambda"]
        ok = abs(da) <= 1.5 and abs(dl) <= 0.03
        ub = res["table1"].get("equilibrium_unbalanced", {})
        out.append({"n": 1, "claim": "The equilibrium spin technique locates the steady spin well; the 6-DOF trim confirms it.",
                    "supported": ok, "numbers": {"d_alpha_deg": da, "d_lambda": dl,
                                                 "Cl left unbalanced at the equilibrium point": ub.get("Cl"),
                                                 "CY left unbalanced": ub.get("CY")},
                    "criterion": "6-DOF trim within 1.5 deg and 0.03 of the equilibrium result (the band of the project's trim issue)",
                    "why": None if ok else
                    "The technique balances only pitch and yaw (with the resultant force along body z); with this data "
                    "base the rolling moment it leaves unbalanced needs a wing tilt and sideslip whose effect on the "
                    "yawing moment moves the exact spin away from its point. This is a property of the data base "
                    "(for the bundled estimate: an estimate, not the study's measurements)."})
    else:
        out.append({"n": 1, "claim": "The equilibrium spin technique locates the steady spin well; the 6-DOF trim confirms it.",
                    "supported": False, "numbers": {},
                    "criterion": "a converged 6-DOF trim near the equilibrium result",
                    "why": tr.get("message", "the equilibrium technique failed")})
    ro = res["modes"].get("rotary-oscillatory", {})
    rr = res["modes"].get("rotary", {})
    # 2
    if ro.get("success"):
        names = {m["mode"]: m for m in ro["models"]["3dof-numerical"]}
        have = all(n in names and (names[n]["imag"] or 0) > 0 for n in _ORDER)
        out.append({"n": 2, "claim": "Three modes about the flat spin: A and B pitch-roll, C yaw.",
                    "supported": have, "numbers": {n: names.get(n) for n in _ORDER},
                    "criterion": "three oscillatory modes named from their eigenvectors in the 3-DOF numerical model"})
    else:
        out.append({"n": 2, "claim": "Three modes about the flat spin: A and B pitch-roll, C yaw.",
                    "supported": None, "numbers": {}, "criterion": "needs a trim", "why": ro.get("message")})
    # 3
    if ro.get("success"):
        ref = {m["mode"]: complex(m["real"], m["imag"]) for m in ro["models"]["3dof-numerical"]}
        errs = {}
        for model, names in (("2dof", ("A", "B")), ("1dof", ("C",))):
            for m in ro["models"][model]:
                if m["mode"] in names and m["mode"] in ref and m["imag"] is not None:
                    z = complex(m["real"], m["imag"])
                    errs[f"{model} {m['mode']}"] = abs(z - ref[m["mode"]]) / abs(ref[m["mode"]])
        ok = bool(errs) and max(errs.values()) <= 0.10 and len(errs) == 3
        out.append({"n": 3, "claim": "The reduced-order models approximate the 3-DOF results well and give explicit stability criteria.",
                    "supported": ok, "numbers": errs,
                    "criterion": "each reduced-order root within 10 % of |lambda| of the matching 3-DOF root (the project's own threshold)"})
    else:
        out.append({"n": 3, "claim": "The reduced-order models approximate the 3-DOF results well.",
                    "supported": None, "numbers": {}, "criterion": "needs a trim", "why": ro.get("message")})
    # 4
    if ro.get("success") and rr.get("success"):
        sro = {m["mode"]: m["real"] for m in ro["models"]["3dof-numerical"]}
        srr = {m["mode"]: m["real"] for m in rr["models"]["3dof-numerical"]}
        stable_ro = all(sro.get(n, 1) < 0 for n in ("A", "B"))
        unstable_rr = any(srr.get(n, -1) > 0 for n in ("A", "B"))
        out.append({"n": 4, "claim": "Oscillatory derivatives are needed to model a stable flat spin.",
                    "supported": stable_ro and unstable_rr,
                    "numbers": {"sigma_rotary_oscillatory": sro, "sigma_rotary": srr,
                                "a3_rotary_oscillatory": ro["routh"]["a3"], "a3_rotary": rr["routh"]["a3"]},
                    "criterion": "modes A and B stable with the oscillatory derivatives, one of them unstable without"})
    else:
        out.append({"n": 4, "claim": "Oscillatory derivatives are needed to model a stable flat spin.",
                    "supported": None, "numbers": {}, "criterion": "needs trims of both models",
                    "why": (ro.get("message") or rr.get("message"))})
    # 5
    th = res.get("time_histories", {})
    out.append({"n": 5, "claim": "6-DOF time histories with rotary data plus estimated oscillatory derivatives match flight data in the steady-spin period.",
                "supported": None,
                "numbers": {f"growth of the alpha oscillation over 6 s, {k}": v["growth_6s"]["alpha"]["growth"]
                            for k, v in th.items() if isinstance(v, dict) and "growth_6s" in v},
                "criterion": "needs flight-test time histories of the airplane",
                "why": "no flight data of this airplane is available to the project; `spinjsb compare` is ready for them. "
                       "What the project can say is in the time-history section: whether the motion stays bounded."})
    return out


# ------------------------------------------------------------------------------ writing
def _verdict(v) -> str:
    return {True: "supported", False: "not supported", None: "cannot be tested here"}[v]


def _write_report(res: dict, folder: Path) -> None:
    write_text_atomic(folder / "results.json", json.dumps(res, indent=1, allow_nan=False))
    N = _Numbers(res)
    L = []
    w = L.append
    meta = res["meta"]
    if meta["aircraft"] == "lowwing_t4":
        w("# Flat-spin analysis of the NASA low-wing general-aviation airplane (tail configuration four)\n")
    else:
        w(f"# Spin analysis of the aircraft '{meta['aircraft']}' ({meta['aircraft_file']})\n")
    if meta["data_base"]["bundled"]:
        w("> **The aerodynamic data base of this report is ESTIMATED FROM GEOMETRY** (strip theory, "
          "`aircraft/lowwing_t4/aero/PROVENANCE.md`), **not the study's wind-tunnel rotary-balance data.** "
          "To run the same report on measured data: `spinjsb report --out DIR --aero-data PATH` with "
          "tables in the format of `spinjsb/aerodata.py`.\n")
    else:
        w(f"> Aerodynamic data base: `{meta['data_base']['path']}` (user-supplied). Provenance: "
          f"{meta['data_base']['provenance']}\n")
    w(f"Reproduction of Tischler and Barlow, *Dynamic Analysis of the Flat Spin Mode of a General Aviation "
      f"Aircraft*, on JSBSim {meta['jsbsim']} with spinjsb {meta['spinjsb']}. Controls held pro-spin "
      f"(ailerons neutral, elevator full up, rudder full right), right spin, ISA {N.f('.0f', 'meta', 'altitude_ft')} ft. "
      f"Data base `{meta['data_base']['name']}`. Published values from `{Path(meta['reference_file']).name}`.\n")

    # Table 1
    w("## 1. Steady spin (the study's Table 1)\n")
    w("| method | alpha, deg | lambda | phi, deg | chi, deg | beta, deg | V, ft/s | Omega, rad/s | Vz, ft/s | R, ft | converged |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    rows = [("equilibrium spin technique", "equilibrium")] + [
        (f"iterative 6-DOF trim, {k}", f"6dof {k}") for k in AERO_KINDS_REPORT]
    for label, key in rows:
        t = res["table1"].get(key, {})
        w(f"| {label} | {N.f('.1f', 'table1', key, 'alpha_deg') if 'alpha_deg' in t else '-'} | "
          f"{N.f('.3f', 'table1', key, 'lambda') if 'lambda' in t else '-'} | "
          f"{N.f('.2f', 'table1', key, 'phi_deg') if 'phi_deg' in t else '-'} | "
          f"{N.f('.2f', 'table1', key, 'chi_deg') if 'chi_deg' in t else '-'} | "
          f"{N.f('.2f', 'table1', key, 'beta_deg') if 'beta_deg' in t else '-'} | "
          f"{N.f('.1f', 'table1', key, 'v_fps') if 'v_fps' in t else '-'} | "
          f"{N.f('.3f', 'table1', key, 'omega_rad_s') if 'omega_rad_s' in t else '-'} | "
          f"{N.f('.1f', 'table1', key, 'vz_fps') if 'vz_fps' in t else '-'} | "
          f"{N.f('.2f', 'table1', key, 'radius_ft') if 'radius_ft' in t else '-'} | "
          f"{'yes' if t.get('success') else 'NO'} |")
    for label, vals in res["reference"]["table1"].items():
        cells = [N.f(fmt, "reference", "table1", label, k) if k in vals else "-"
                 for k, fmt in (("alpha_deg", ".1f"), ("lambda", ".2f"), ("phi_deg", ".1f"), ("chi_deg", ".1f"),
                                ("beta_deg", ".1f"), ("v_fps", ".1f"), ("omega_rad_s", ".2f"), ("vz_fps", ".1f"),
                                ("radius_ft", ".2f"))]
        w(f"| published: {label} | " + " | ".join(cells) + " | - |")
    w("")
    for key in ("6dof rotary-oscillatory", "6dof rotary"):
        t = res["table1"].get(key, {})
        if not t.get("success"):
            w(f"*{key}:* {t.get('message', 'failed')}\n")
        elif t.get("alpha_deg", 90.0) < res["meta"]["flat_spin_alpha_deg"]:
            w(f"*{key}:* the exact steady spin of this data base is a **steep** spin (alpha "
              f"{N.f('.1f', 'table1', key, 'alpha_deg')} deg, below the {N.f('g', 'meta', 'flat_spin_alpha_deg')} deg "
              f"taken here as the start of flat spins); the analyses below are about it.\n")
    w("![equilibrium](equilibrium.png)\n")
    w("Rotary-balance coefficients of the data base against the spin parameter:\n")
    w("![rotary, neutral](rotary_neutral.png)\n![rotary, pro-spin](rotary_prospin.png)\n")

    # Table 2
    w("## 2. Modes about the steady spin (the study's Table 2)\n")
    for kind in AERO_KINDS_REPORT:
        mo = res["modes"].get(kind, {})
        w(f"### {kind}\n")
        if not mo.get("success"):
            w(f"{mo.get('message')}\n")
            continue
        w("Root sigma +- j omega [1/s], damping ratio zeta, natural frequency omega_n [rad/s], "
          "time to half (t1/2) or double (t2) amplitude [s].\n")
        w("| model | mode A | mode B | mode C |")
        w("|---|---|---|---|")
        for model in ("3dof-numerical", "3dof-classical", "2dof", "1dof", "double-pole", "6dof-numerical"):
            full = mo["modes_full"].get(model, [])
            cells = []
            for name in _ORDER:
                # the double-pole approximation is one root standing for A and B together
                want = "A/B" if model == "double-pole" and name in ("A", "B") else name
                idx = next((i for i, m in enumerate(full) if m["mode"] == want), None)
                if idx is None:
                    cells.append("-")
                    continue
                if want == "A/B" and name == "B":
                    cells.append("(one double pole for A and B)")
                    continue
                m = full[idx]
                th = (f"t1/2 {N.f('.2f', 'modes', kind, 'modes_full', model, idx, 't_half_s')}"
                      if m.get("t_half_s") is not None else
                      f"t2 {N.f('.2f', 'modes', kind, 'modes_full', model, idx, 't_double_s')}"
                      if m.get("t_double_s") is not None else "")
                cells.append(f"{N.f('+.3f', 'modes', kind, 'modes_full', model, idx, 'real')} +- j"
                             f"{N.f('.3f', 'modes', kind, 'modes_full', model, idx, 'imag')}; zeta "
                             f"{N.f('.3f', 'modes', kind, 'modes_full', model, idx, 'zeta')}; wn "
                             f"{N.f('.3f', 'modes', kind, 'modes_full', model, idx, 'omega_n')}; {th}")
            w(f"| {model} | " + " | ".join(cells) + " |")
        extra = [m for m in mo["modes_full"].get("6dof-numerical", []) if m["mode"] not in _ORDER]
        if extra:
            w("\nOther roots of the 6-DOF model (the c.g. path is free there): " + ", ".join(
                f"{m['mode']}: {m['real']:+.3f} +- j{m['imag']:.3f}" for m in extra) + ".")
        w("")
        # Table 3
        w("Characteristic polynomial of the 2-DOF pitch-roll model, s^4 + a3 s^3 + a2 s^2 + a1 s + a0 "
          "(the study's Table 3): from its matrix and from the literal approximations of METHOD section 7.\n")
        w("| coefficient | from the matrix | literal approximation | order of magnitude |")
        w("|---|---|---|---|")
        for c in ("a3", "a2", "a1", "a0"):
            v = N.get("modes", kind, "quartic", "matrix", c)
            oom = f"1e{int(math.floor(math.log10(abs(v))))}" if v else "0"
            w(f"| {c} | {N.f('.4g', 'modes', kind, 'quartic', 'matrix', c)} | "
              f"{N.f('.4g', 'modes', kind, 'quartic', 'literal', c)} | {oom} |")
        w(f"\nRouth: discriminant a3 a2 a1 - a1^2 - a3^2 a0 = {N.f('.4g', 'modes', kind, 'routh', 'discriminant')}; "
          f"{'stable' if mo['routh']['stable'] else 'UNSTABLE'} "
          f"(a0 {N.f('.4g', 'modes', kind, 'routh', 'a0')}, a1 {N.f('.4g', 'modes', kind, 'routh', 'a1')}, "
          f"a2 {N.f('.4g', 'modes', kind, 'routh', 'a2')}, a3 {N.f('.4g', 'modes', kind, 'routh', 'a3')}). "
          f"1-DOF yaw model: k = phi/chi = {N.f('.3f', 'modes', kind, 'yaw_1dof', 'k')}, taken from "
          + ("mode C's eigenvector" if any(m["mode"] == "C" for m in mo["modes_full"]["3dof-numerical"]) else
             "the real 3-DOF root with the largest yaw share: the 3-DOF model has no oscillatory yaw mode C "
             "at this trim, so the 1-DOF model's oscillation has no 3-DOF counterpart")
          + ".\n")
        # Table 4: eigenvectors
        w("Normalized eigenvectors of the 3-DOF numerical model (the study's Table 4: magnitude, phase in deg; "
          "largest angle = 1):\n")
        full = mo["modes_full"]["3dof-numerical"]
        names = [n for n in _ORDER if any(m["mode"] == n for m in full)]
        states = list(next(iter(full))["eigenvector"].keys()) if full else []
        w("| state | " + " | ".join(f"mode {n}" for n in names) + " |")
        w("|---|" + "---|" * len(names))
        for s in states:
            cells = []
            for n in names:
                idx = next(i for i, m in enumerate(full) if m["mode"] == n)
                cells.append(f"{N.f('.3f', 'modes', kind, 'modes_full', '3dof-numerical', idx, 'eigenvector', s, 0)} /"
                             f" {N.f('+.0f', 'modes', kind, 'modes_full', '3dof-numerical', idx, 'eigenvector', s, 1)}")
            w(f"| {s} | " + " | ".join(cells) + " |")
        w(f"\n![Argand diagrams, {kind}](argand_{kind}.png)\n![s-plane, {kind}](s_plane_{kind}.png)\n")

    # time histories
    w("## 3. Perturbed 6-DOF time histories (the study's Fig. 3)\n")
    th = res["time_histories"]
    if "rotary-oscillatory" in th:
        w(f"From the trim of the rotary-oscillatory model with an angle-of-attack perturbation of "
          f"{N.f('g', 'time_histories', 'rotary-oscillatory', 'perturb_alpha_deg')} deg, 10 s, both models, "
          f"JSBSim with AB4 rates and Buss-2 attitude at dt = {N.f('.5f', 'meta', 'dt_s')} s.\n")
        w("| model | alpha range, deg | growth of alpha p-p (last 2 s / first 2 s of 6 s) | growth of p | growth of q | final spin rate, rad/s | final Vz, ft/s | lookups clamped at the data's edge |")
        w("|---|---|---|---|---|---|---|---|")
        for kind in AERO_KINDS_REPORT:
            w(f"| {kind} | {N.f('.1f', 'time_histories', kind, 'alpha_deg_range', 0)} .. "
              f"{N.f('.1f', 'time_histories', kind, 'alpha_deg_range', 1)} | "
              f"{N.f('.2f', 'time_histories', kind, 'growth_6s', 'alpha', 'growth')} | "
              f"{N.f('.2f', 'time_histories', kind, 'growth_6s', 'p', 'growth')} | "
              f"{N.f('.2f', 'time_histories', kind, 'growth_6s', 'q', 'growth')} | "
              f"{N.f('.3f', 'time_histories', kind, 'omega_spin_rad_s_final')} | "
              f"{N.f('.1f', 'time_histories', kind, 'vz_fps_final')} | "
              f"{', '.join(f'{k} {v}' for k, v in res['time_histories'][kind]['lookup_clamps'].items()) or 'none'} |")
        w("\n![time histories](time_histories.png)\n")
        nu = res.get("numerics")
        if nu:
            w(f"Numerical checks of the rotary-oscillatory history. Step halving (dt, dt/2, dt/4): error "
              f"estimate of the dt history = max |x(dt) - x(dt/4)| over 10 s, observed order "
              f"log2 of the ratio of successive differences; and the same equations and aerodynamic model "
              f"integrated independently in plain Python ({nu['reference']['method']}).\n")
            w("| channel | unit | step-halving error | observed order | tolerance | max difference to the scipy reference | tolerance |")
            w("|---|---|---|---|---|---|---|")
            for ch, v in nu["step_halving"]["channels"].items():
                r = nu["reference"]["channels"].get(ch, {})
                w(f"| {ch} | {v['unit']} | {N.f('.2e', 'numerics', 'step_halving', 'channels', ch, 'error')} | "
                  f"{N.f('.2f', 'numerics', 'step_halving', 'channels', ch, 'order')} | "
                  f"{N.f('g', 'numerics', 'step_halving', 'channels', ch, 'tolerance')} | "
                  + (f"{N.f('.2e', 'numerics', 'reference', 'channels', ch, 'max_diff')} | "
                     f"{N.f('g', 'numerics', 'reference', 'channels', ch, 'tolerance')} |" if r else "- | - |"))
            w(f"\nConverged to the stated tolerance: {'yes' if nu['step_halving']['success'] else 'NO'}; "
              f"JSBSim and the reference agree within it: {'yes' if nu['reference']['success'] else 'NO'}.\n")
    else:
        w(f"{th.get('message')}\n")

    # sensitivity
    w("## 4. Which derivatives govern each mode\n")
    if not res["sensitivity"]:
        w("No sensitivities: there is no modal analysis.\n")
    for kind, s in res["sensitivity"].items():
        w(f"### {kind}\n")
        w("Change of each mode's damping (sigma, 1/s) when a dimensional derivative of the classical 3-DOF "
          "model goes from its value to zero (first-order eigenvalue sensitivity times the value); largest first.\n")
        w("| mode | derivatives ranked by effect on sigma |")
        w("|---|---|")
        for mode, lst in s.get("damping", {}).items():
            items = []
            for i, e in enumerate(lst):
                nm = e.get("name") or e.get("derivative") or "?"
                items.append(f"{nm} {N.f('+.3f', 'sensitivity', kind, 'damping', mode, i, 'effect_sigma')}")
            w(f"| {mode} | " + ", ".join(items) + " |")
        w("")

    # conclusions
    w("## 5. The study's conclusions against the project's numbers\n")
    for i, c in enumerate(res["conclusions"]):
        nums = "; ".join(f"{k} = {_short(v)}" for k, v in c["numbers"].items()) if c["numbers"] else ""
        w(f"{c['n']}. *{c['claim']}* — **{_verdict(c['supported'])}**. Criterion: {c['criterion']}."
          + (f" Numbers: {nums}." if nums else "") + (f" {c['why']}" if c.get("why") else ""))
    w("")
    w(f"---\nWhole report: {N.f('.1f', 'timing', 'total_s')} s. Every number above is in `results.json`.\n")
    write_text_atomic(folder / "report.md", "\n".join(L) + "\n")


def _short(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_short(x)}" for k, x in v.items()) + "}"
    return str(v)


def run_report(args) -> int:
    """Command-line entry (``spinjsb report``)."""
    build_report(args.out, aero_data=args.aero_data, reference=args.reference,
                 aircraft_file=getattr(args, "aircraft", None))
    return 0
