"""Unconstrained 6-DOF time histories on JSBSim (METHOD.md section 8), their numerical checks,
and the bundled run scripts.

* :func:`simulate` flies the full nonlinear airplane from a trim (or any state) with an
  angle-of-attack perturbation, with either aerodynamic model, and returns the log.
* :func:`step_halving` repeats it at dt, dt/2, dt/4 and reports, per channel, the largest
  difference between successive step sizes and the observed order: the evidence that the 10 s
  history is converged.
* :func:`check_reference` integrates the same equations and the same aerodynamic model with
  scipy (:mod:`spinjsb.reference`) and reports the differences from JSBSim's history.
* :func:`run_script` runs a JSBSim run script from ``scripts_xml/`` with the Python
  aerodynamics attached; :func:`write_flat_spin_ic_files` writes the steady-spin scripts'
  initialization files from a trim (their names keep the study's "flat spin"; the header
  says which kind of spin the trim is, :func:`spin_kind`).
* The spin entry starts from the power-off glide trim (:func:`spinjsb.trim.trim_glide`) at
  1.3 times the 1-g stall speed (:func:`stall_speed`: the glide whose trim alpha is the wing's
  estimated stall) at 8000 ft (:data:`SPIN_ENTRY`, :func:`spin_entry_trim`,
  :func:`write_spin_entry_ic`).

Integrators and step: JSBSim's Adams-Bashforth 4 for the rates and the translational
position, Buss's second-order Lie-group method for the attitude quaternion, dt = 1/120 s
(:data:`spinjsb.runtime.DEFAULT_INTEGRATORS`).  JSBSim has no Runge-Kutta scheme; AB4 is the
fixed-step fourth-order scheme of the study's kind.

Logging: the runs log from Python (every step, the channels of
:data:`spinjsb.runtime.LOG_CHANNELS`, written by :func:`spinjsb.timehistory.write_csv` with units
in the header).  ``scripts_xml/output_spin.xml`` is a JSBSim output directive with the same
properties, for JSBSim's own CSV writer: :func:`run_script` attaches it with
``set_output_directive`` when asked for ``jsbsim_csv`` (the run-script schema does not allow
an ``<output>`` element inside ``<runscript>``).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

from .aerodata import AERO_KINDS, AeroModel, load_database
from .aircraft import PRO_SPIN_RIGHT
from .errors import InputError
from .icfile import write_ic_file
from .paths import DEFAULT_AIRCRAFT, aircraft_dir, bundled_aero_data, scripts_dir
from .runtime import DEFAULT_DT, LOG_CHANNELS, SpinSim
from .scripts import parse_script
from .state import BodyState
from .timehistory import TimeHistory

__all__ = ["perturbed_state", "as_body_state", "aero_model", "simulate", "simulate_both",
           "StepHalving", "step_halving", "ReferenceCheck", "check_reference", "run_script", "trim_for", "simulate_from_trim",
           "write_flat_spin_ic_files", "write_spin_entry_ic", "spin_entry_state",
           "spin_entry_trim", "stall_speed", "stall_alpha_deg", "SPIN_ENTRY", "flat_spin_start", "IC_FILES", "CHECK_CHANNELS", "STEP_TOLERANCE",
           "REFERENCE_TOLERANCE", "PERTURB_ALPHA_DEG", "bounded_oscillation", "spin_kind",
           "FLAT_SPIN_ALPHA_DEG"]

#: The study's kind of excitation: a few degrees of angle of attack.
PERTURB_ALPHA_DEG = 5.0

#: Channels compared in the step-halving study and the reference check.
CHECK_CHANNELS = ("alpha", "beta", "p", "q", "r", "omega_total", "vz", "v", "phi", "theta")

#: Convergence tolerance of the 10 s history at the production step, per channel kind
#: (internal units).  A tenth of what a plot or a flight-test comparison can resolve: 0.01 deg
#: in angles, 0.01 deg/s in rates, 0.01 ft/s in speeds.
STEP_TOLERANCE = {"angle": math.radians(0.01), "rate": math.radians(0.01), "speed": 0.01}

#: Tolerance of the JSBSim-versus-reference agreement over 10 s (internal units): the step
#: tolerance plus the flat-Earth and gravity-model allowance of :mod:`spinjsb.reference`
#: (below 1e-4 of g acting for 10 s: about 0.03 ft/s in speed; its effect on angles through
#: qbar is far smaller).  Agreement to these bands shows the two integrate the same equations.
REFERENCE_TOLERANCE = {"angle": math.radians(0.05), "rate": math.radians(0.05), "speed": 0.05}

#: Initialization files of the flat-spin scripts (in the aircraft folder).
IC_FILES = {"trim": "init_flat_spin_trim.xml", "perturbed": "init_flat_spin_perturbed.xml"}

_KIND = {"alpha": "angle", "beta": "angle", "phi": "angle", "theta": "angle", "psi": "angle",
         "p": "rate", "q": "rate", "r": "rate", "omega_total": "rate", "omega_spin": "rate",
         "vz": "speed", "v": "speed"}


# ---------------------------------------------------------------------------- helpers
def as_body_state(trim_or_state) -> BodyState:
    """A :class:`BodyState` from a trim result (anything with ``to_body_state()``) or a state."""
    if isinstance(trim_or_state, BodyState):
        return trim_or_state
    to = getattr(trim_or_state, "to_body_state", None)
    if to is None:
        raise InputError(f"need a BodyState or a trim result, got {type(trim_or_state).__name__}")
    return to()


def perturbed_state(x: BodyState, perturb_alpha_deg: float) -> BodyState:
    """The state with the angle of attack changed by ``perturb_alpha_deg`` [deg] at constant
    airspeed, sideslip, body rates and attitude (the body velocity turned about body y)."""
    V, beta = x.V, x.beta
    a = x.alpha + math.radians(perturb_alpha_deg)
    cb = math.cos(beta)
    return x.replace(u=V * cb * math.cos(a), v=V * math.sin(beta), w=V * cb * math.sin(a))


def aero_model(kind, db=None, policy: str = "clamp") -> AeroModel:
    """An :class:`AeroModel` of ``kind`` ('rotary-oscillatory' or 'rotary') on data base ``db``
    (an AeroDatabase or a path; default the bundled one).  An AeroModel passes through."""
    if isinstance(kind, AeroModel):
        return kind
    if not isinstance(kind, str) or kind not in AERO_KINDS:
        shown = kind if isinstance(kind, str) else type(kind).__name__
        raise InputError(f"unknown aerodynamic model {shown!r} (choose {' or '.join(AERO_KINDS)})")
    if db is None:
        db = bundled_aero_data()
    if isinstance(db, (str, Path)):
        db = load_database(db)
    return AeroModel(db, kind=kind, policy=policy)


def _controls(controls):
    if controls is None:
        return dict(PRO_SPIN_RIGHT)
    return controls.as_dict() if hasattr(controls, "as_dict") else dict(controls)


# ---------------------------------------------------------------------------- simulate
def simulate(trim_or_state, aero_model_kind="rotary-oscillatory", duration: float = 10.0,
             perturb_alpha_deg: float = PERTURB_ALPHA_DEG, dt: float = DEFAULT_DT, db=None,
             controls=None, policy: str = "clamp", integrators=None, channels=None, every: int = 1,
             output=None, progress=None, aircraft_file=None) -> TimeHistory:
    """Fly the 6-DOF airplane from a trim with an angle-of-attack perturbation.

    Parameters
    ----------
    trim_or_state : TrimResult or BodyState
        Start point (a trim's ``to_body_state()``), before the perturbation.
    aero_model_kind : {'rotary-oscillatory', 'rotary'} or AeroModel
    duration : float            [s]
    perturb_alpha_deg : float   angle-of-attack perturbation at constant V, beta [deg]
    dt : float                  JSBSim step [s]
    db : AeroDatabase or path, optional   data base (default the bundled one)
    controls : Controls or dict, optional  normalized commands (default pro-spin right)
    policy : {'clamp', 'raise'}  out-of-table policy; clamps are counted in ``meta["lookup_clamps"]``
    integrators : dict, optional   JSBSim integrator settings (default AB4 / Buss2)
    channels, every, output, progress : as in :meth:`spinjsb.runtime.SpinSim.fly`
    aircraft_file : path, optional   JSBSim aircraft NAME/NAME.xml (default the bundled one)

    Returns
    -------
    TimeHistory   internal units; meta adds ``perturb_alpha_deg``, ``initial_state``,
                  ``controls``, ``aero_kind``, ``dt_s``, ``integrators``
    """
    aero = aero_model(aero_model_kind, db, policy)
    x0 = perturbed_state(as_body_state(trim_or_state), perturb_alpha_deg)
    ctl = _controls(controls)
    with SpinSim.for_aircraft_file(aero, aircraft_file, dt=dt, integrators=integrators) as sim:
        sim.initialize(x0, ctl)
        th = sim.fly(duration, channels=channels, every=every, progress=progress)
    th = TimeHistory(th.time, dict(th.channels), source=f"spinjsb simulate ({aero.kind})",
                     meta={**th.meta, "perturb_alpha_deg": float(perturb_alpha_deg),
                           "initial_state": dict(zip(("u", "v", "w", "p", "q", "r", "phi", "theta",
                                                      "psi", "h"), x0.as_tuple())),
                           "controls": ctl, "aero_kind": aero.kind})
    if output is not None:
        from .timehistory import write_csv
        write_csv(th, output)
    return th


def trim_for(model, controls=None, altitude_ft: float = 6000.0, aircraft_file=None):
    """The 6-DOF steady-spin trim of ``model`` (:func:`spinjsb.trim.solve_spin`); raises
    ConvergenceError if the equilibrium technique or the trim fails."""
    from .errors import ConvergenceError
    from .trim import solve_spin

    eq, tr, sim = solve_spin(model, controls, altitude_ft, aircraft_file=aircraft_file)
    sim.close()
    if tr is None:
        raise ConvergenceError(f"equilibrium spin technique (the trim's start) failed: {eq.message}", eq)
    if not tr.success:
        raise ConvergenceError(tr.message, tr)
    return tr


def simulate_from_trim(model, controls=None, duration: float = 10.0,
                       perturb_alpha_deg: float = PERTURB_ALPHA_DEG, altitude_ft: float = 6000.0,
                       dt: float = DEFAULT_DT, png=None, progress=None, trim=None,
                       aircraft_file=None) -> TimeHistory:
    """Trim ``model`` (an AeroModel) and fly the perturbed history from the trim
    (:func:`simulate`); with ``png`` also draw the seven-panel figure with BOTH aerodynamic
    models flown from that trim, as the study's Fig. 3 (the returned history is ``model``'s).
    ``trim`` skips the trim.  The trim is in ``meta["trim"]`` (its ``to_dict()``)."""
    tr = trim if trim is not None else trim_for(model, controls, altitude_ft, aircraft_file=aircraft_file)
    th = simulate(tr, model, duration=duration, perturb_alpha_deg=perturb_alpha_deg, dt=dt,
                  controls=controls, progress=progress, aircraft_file=aircraft_file)
    th = TimeHistory(th.time, dict(th.channels), th.source,
                     {**th.meta, "trim": tr.to_dict() if hasattr(tr, "to_dict") else None})
    if png is not None:
        from ._plots_timehist import plot_time_histories
        other = "rotary" if model.kind == "rotary-oscillatory" else "rotary-oscillatory"
        th2 = simulate(tr, AeroModel(model.db, kind=other, policy=model.policy), duration=duration,
                       perturb_alpha_deg=perturb_alpha_deg, dt=dt, controls=controls,
                       aircraft_file=aircraft_file)
        pair = {model.kind: th, other: th2}
        plot_time_histories({k: pair[k] for k in AERO_KINDS}, png,
                            title=f"6-DOF time histories from the trim of the {model.kind} model, "
                                  f"alpha perturbation {perturb_alpha_deg:g} deg")
    return th


def simulate_both(trim_or_state, **kw) -> dict:
    """:func:`simulate` with both aerodynamic models: {kind: TimeHistory}."""
    return {k: simulate(trim_or_state, k, **kw) for k in AERO_KINDS}


def bounded_oscillation(th: TimeHistory, t_end: float = 6.0) -> dict:
    """Peak-to-peak excursions over [0, t_end] and over the last 2 s before t_end, in deg and
    deg/s, of alpha, beta, p and q: the growth ratio late/early says whether the pitch-roll
    motion grows (ratio > 1) or decays."""
    out = {}
    w = th.window(th.t0, min(t_end, th.t1))
    for n in ("alpha", "beta", "p", "q"):
        if n not in w:
            continue
        x = np.degrees(w[n])
        t = w.time
        early = x[t <= t[0] + 2.0]
        late = x[t >= t[-1] - 2.0]
        out[n] = {"pp_first_2s": float(np.ptp(early)), "pp_last_2s": float(np.ptp(late)),
                  "growth": float(np.ptp(late) / max(np.ptp(early), 1e-12))}
    return out


# ---------------------------------------------------------------------------- step halving
@dataclass(frozen=True)
class StepHalving:
    """Result of a step-halving study.

    Attributes
    ----------
    dts : tuple             steps [s], each half the one before
    max_diff : dict         channel -> tuple of max |x(dt_i) - x(dt_(i+1))| over the run
                            (internal units), one per successive pair
    order : dict            channel -> observed order log2(d_0 / d_1) (nan if undefined)
    tolerance : dict        channel -> tolerance of the production-step error (internal units)
    error_estimate : dict   channel -> error estimate of the dt_0 history, max |x(dt_0) - x(dt_last)|
    success : bool          every error estimate within its tolerance
    message : str
    histories : tuple       the TimeHistory of each step
    """

    dts: tuple
    max_diff: dict
    order: dict
    tolerance: dict
    error_estimate: dict
    success: bool
    message: str
    histories: tuple = field(default=(), repr=False)

    def table(self) -> str:
        """Human-readable table in deg, deg/s, ft/s."""
        head = f"{'channel':<12}{'unit':>6}" + "".join(
            f"{'dt/' + str(2 ** i) + '-dt/' + str(2 ** (i + 1)):>16}" for i in range(len(self.dts) - 1)) + \
            f"{'order':>8}{'error':>12}{'tol':>10}"
        rows = [head]
        for n, d in self.max_diff.items():
            k = _KIND.get(n, "speed")
            f = 1.0 if k == "speed" else 180 / math.pi
            u = {"angle": "deg", "rate": "deg/s"}.get(k, "ft/s")
            rows.append(f"{n:<12}{u:>6}" + "".join(f"{x * f:>16.3e}" for x in d)
                        + f"{self.order[n]:>8.2f}{self.error_estimate[n] * f:>12.3e}"
                        + f"{self.tolerance[n] * f:>10.2g}")
        return "\n".join(rows)


def step_halving(trim_or_state, aero_model_kind="rotary-oscillatory", duration: float = 10.0,
                 dt: float = DEFAULT_DT, levels: int = 3, tolerance: dict | None = None,
                 channels=CHECK_CHANNELS, **kw) -> StepHalving:
    """Fly the same history at dt, dt/2, ... (``levels`` steps) and compare on dt's time base.

    The histories are compared at the common sample times (every sample of the coarsest run);
    the error estimate of the dt history is its largest difference from the finest one.

    Parameters
    ----------
    tolerance : dict, optional   kind ('angle', 'rate', 'speed') -> tolerance; default
                                 :data:`STEP_TOLERANCE`
    kw : passed to :func:`simulate` (perturb_alpha_deg, db, controls, ...)
    """
    if levels < 2:
        raise InputError("step_halving needs at least 2 levels")
    tol_k = {**STEP_TOLERANCE, **(tolerance or {})}
    dts = tuple(dt / 2 ** i for i in range(levels))
    hs = []
    for i, d in enumerate(dts):
        hs.append(simulate(trim_or_state, aero_model_kind, duration=duration, dt=d,
                           channels=channels, every=2 ** i, **kw))
    n = min(len(h) for h in hs)
    for h in hs[1:]:
        if not np.allclose(h.time[:n], hs[0].time[:n], atol=1e-9):
            raise RuntimeError("step_halving: sample times do not line up")
    max_diff, order, err, tol = {}, {}, {}, {}
    for c in channels:
        d = tuple(float(np.max(np.abs(hs[i][c][:n] - hs[i + 1][c][:n]))) for i in range(levels - 1))
        max_diff[c] = d
        order[c] = math.log2(d[0] / d[1]) if len(d) > 1 and d[1] > 0 and d[0] > 0 else float("nan")
        err[c] = float(np.max(np.abs(hs[0][c][:n] - hs[-1][c][:n])))
        tol[c] = tol_k[_KIND.get(c, "speed")]
    bad = [c for c in channels if not err[c] <= tol[c]]
    msg = ("converged: every channel of the dt = %.5g s history within tolerance" % dt if not bad
           else "not converged in: " + ", ".join(bad))
    return StepHalving(dts, max_diff, order, tol, err, not bad, msg, tuple(hs))


# ---------------------------------------------------------------------------- reference check
@dataclass(frozen=True)
class ReferenceCheck:
    """JSBSim history against the scipy reference.

    Attributes
    ----------
    max_diff : dict        channel -> max |JSBSim - reference| (internal units)
    at_time : dict         channel -> time of that maximum [s]
    tolerance : dict       channel -> tolerance (internal units)
    success : bool
    message : str
    gravity : dict         g0 [ft/s^2], r0 [ft] read from JSBSim at the start
    jsbsim, reference : TimeHistory
    """

    max_diff: dict
    at_time: dict
    tolerance: dict
    success: bool
    message: str
    gravity: dict
    jsbsim: TimeHistory = field(repr=False)
    reference: TimeHistory = field(repr=False)

    def table(self) -> str:
        rows = [f"{'channel':<12}{'unit':>6}{'max diff':>12}{'at t [s]':>10}{'tol':>10}"]
        for n, d in self.max_diff.items():
            k = _KIND.get(n, "speed")
            f = 1.0 if k == "speed" else 180 / math.pi
            u = {"angle": "deg", "rate": "deg/s"}.get(k, "ft/s")
            rows.append(f"{n:<12}{u:>6}{d * f:>12.3e}{self.at_time[n]:>10.3f}{self.tolerance[n] * f:>10.2g}")
        return "\n".join(rows)


def check_reference(trim_or_state, aero_model_kind="rotary-oscillatory", duration: float = 10.0,
                    perturb_alpha_deg: float = PERTURB_ALPHA_DEG, dt: float = DEFAULT_DT, db=None,
                    controls=None, policy: str = "clamp", tolerance: dict | None = None,
                    channels=CHECK_CHANNELS, jsbsim_history: TimeHistory | None = None,
                    rtol: float = 1e-10, atol: float = 1e-10, aircraft_file=None) -> ReferenceCheck:
    """Integrate the same start, equations and aerodynamic model with scipy and compare.

    Gravity: JSBSim's value at the start point (``accelerations/gravity-ft_sec2``) and the
    start radius (``position/radius-to-vehicle-ft``) are read from a JSBSim instance set to
    the start state; the reference varies it with the inverse square of the radius.  The
    mass is JSBSim's (``inertia/mass-slugs``).

    Parameters
    ----------
    jsbsim_history : TimeHistory, optional   a :func:`simulate` result to check (else flown here)
    tolerance : dict, optional   kind -> tolerance (default :data:`REFERENCE_TOLERANCE`)
    """
    from .reference import ReferenceModel, integrate_reference

    aero = aero_model(aero_model_kind, db, policy)
    ctl = _controls(controls)
    x0 = perturbed_state(as_body_state(trim_or_state), perturb_alpha_deg)
    with SpinSim.for_aircraft_file(aero, aircraft_file, dt=dt) as sim:
        sim.initialize(x0, ctl)
        g0, r0, mass = (sim.get("accelerations/gravity-ft_sec2"), sim.get("position/radius-to-vehicle-ft"),
                        sim.get("inertia/mass-slugs"))
        aircraft = sim.aircraft
        th = jsbsim_history
        if th is None:
            th = sim.fly(duration, channels=channels)
    ref_aero = AeroModel(aero.db, kind=aero.kind, policy=aero.policy, b=aero.b, cbar=aero.cbar)
    model = ReferenceModel(ref_aero, aircraft, ctl, g0=g0, r0=r0, h0=x0.h, mass=mass)
    ref = integrate_reference(model, x0, th.t1 - th.t0, t_eval=th.time - th.t0, rtol=rtol, atol=atol)
    tol_k = {**REFERENCE_TOLERANCE, **(tolerance or {})}
    md, at, tol = {}, {}, {}
    for c in channels:
        e = np.abs(th[c] - ref[c])
        i = int(np.argmax(e))
        md[c], at[c], tol[c] = float(e[i]), float(th.time[i]), tol_k[_KIND.get(c, "speed")]
    bad = [c for c in channels if not md[c] <= tol[c]]
    msg = "JSBSim and the reference agree within tolerance" if not bad else \
        "JSBSim and the reference differ beyond tolerance in: " + ", ".join(bad)
    return ReferenceCheck(md, at, tol, not bad, msg, {"g0": g0, "r0": r0, "mass": mass}, th, ref)


# ---------------------------------------------------------------------------- scripts
_T0_COND = re.compile(r"^\s*simulation/sim-time-sec\s+(ge|>=|gt|>)\s+0(\.0*)?\s*$")


def _initial_commands(script_path) -> dict:
    """Control commands a script sets at t = 0 without a ramp (``action`` FG_STEP or none).

    JSBSim runs script events inside ``run()``, after the initial condition, so the first
    step would be propagated with the derivatives of neutral controls; applying these
    commands before the initial condition removes that one-step lag.
    """
    root = etree.parse(str(script_path)).getroot()
    out = {}
    for ev in root.iter("event"):
        cond = ev.findtext("condition") or ""
        if not _T0_COND.match(cond) or ev.get("persistent") == "true":
            continue
        for st in ev.iter("set"):
            name = (st.get("name") or "").strip()
            m = re.fullmatch(r"fcs/(aileron|elevator|rudder)-cmd-norm", name)
            if m and st.get("value") is not None and st.get("action", "FG_STEP") == "FG_STEP" \
                    and st.get("type", "FG_VALUE") == "FG_VALUE":
                out[m.group(1)] = float(st.get("value"))
    return out


def run_script(name, aero="rotary-oscillatory", output=None, end=None, db=None, policy: str = "clamp",
               channels=None, every: int = 1, progress=None, jsbsim_csv=None) -> TimeHistory:
    """Run a JSBSim run script with the Python aerodynamics attached each step.

    Parameters
    ----------
    name : str or path   a bundled script (``spin_entry``) or a script file
    aero : AeroModel or kind   the aerodynamic model (kind: on ``db``, default bundled data)
    output : path, optional    CSV log (units in the header), written atomically
    end : float, optional      stop time [s] (default the script's end)
    jsbsim_csv : path, optional   also let JSBSim write its own CSV through
                               ``scripts_xml/output_spin.xml``
    channels, every, progress : as in :meth:`spinjsb.runtime.SpinSim.fly`

    Raises
    ------
    InputError   for a missing script, or one naming a property the aircraft does not have
                 (refused before anything runs).
    """
    import shutil
    import tempfile

    info = parse_script(name)
    model = aero_model(aero, db, policy)
    tmp = tempfile.TemporaryDirectory(prefix="spinjsb-script-")
    try:
        th = _run_script_in(info, model, Path(tmp.name), output, end, channels, every, progress,
                            jsbsim_csv is not None)
        if jsbsim_csv is not None:
            # JSBSim writes output relative to its root folder; the FDM is gone (files closed)
            shutil.copyfile(Path(tmp.name) / "jsbsim_log.csv", jsbsim_csv)
    finally:
        tmp.cleanup()
    return th


def _run_script_in(info, model, workdir, output, end, channels, every, progress, jsbsim_log):
    with SpinSim(model, script=info.path, workdir=workdir) as sim:
        cmds = _initial_commands(info.path)
        ic = aircraft_dir() / info.aircraft / (info.initialize if info.initialize.endswith(".xml")
                                               else info.initialize + ".xml")
        if cmds:
            sim.initialize_from_file(ic, cmds)
        if jsbsim_log:
            # JSBSim opens output files in run_ic(), and a second run_ic() after the directive
            # fails to reopen them: attach it after the initialization, then one run_ic() (with
            # the coefficients of x0 already written, so the multistep history stays consistent).
            tree = etree.parse(str(scripts_dir() / "output_spin.xml"))
            tree.getroot().set("name", "jsbsim_log.csv")
            od = sim.workdir / "output_directive.xml"
            tree.write(str(od))
            if not sim.fdm.set_output_directive(str(od)):
                raise InputError(f"{od}: JSBSim could not read the output directive")
            sim.fdm.run_ic()
        th = sim.run_script(end=end, output=output, channels=channels, every=every, progress=progress)
    return th


#: Angle of attack [deg] above which a spin is called flat (below: steep), the convention the
#: reports and tests use.
FLAT_SPIN_ALPHA_DEG = 60.0


def spin_kind(alpha_rad: float) -> str:
    """'flat' for an angle of attack at or above :data:`FLAT_SPIN_ALPHA_DEG`, else 'steep'."""
    return "flat" if math.degrees(alpha_rad) >= FLAT_SPIN_ALPHA_DEG else "steep"


def write_flat_spin_ic_files(trim_or_state, folder=None, perturb_alpha_deg: float = PERTURB_ALPHA_DEG,
                             note: str = "") -> dict:
    """Write the flat-spin scripts' initialization files (version 2, planet rotation 0).

    ``init_flat_spin_trim.xml`` holds the trim itself (start of the recovery script);
    ``init_flat_spin_perturbed.xml`` the trim with ``perturb_alpha_deg`` added to alpha.
    The file names keep the study's scenario names; the header comment says which kind of
    spin the state is (:func:`spin_kind`), with its alpha.

    Returns {key: path}.
    """
    x = as_body_state(trim_or_state)
    folder = Path(folder) if folder is not None else aircraft_dir() / DEFAULT_AIRCRAFT
    src = note or "spinjsb.simulate.write_flat_spin_ic_files"
    kind = (f"a {spin_kind(x.alpha)} spin at alpha {math.degrees(x.alpha):.1f} deg (the file name keeps the "
            "study's flat-spin scenario name)")
    return {
        "trim": write_ic_file(folder / IC_FILES["trim"], x, name="flat_spin_trim",
                              comment=f"steady spin, {kind}: {src}"),
        "perturbed": write_ic_file(folder / IC_FILES["perturbed"], perturbed_state(x, perturb_alpha_deg),
                                   name="flat_spin_perturbed",
                                   comment=f"alpha + {perturb_alpha_deg:g} deg from the steady spin, {kind}: {src}"),
    }


#: The spin-entry scenario (``scripts_xml/spin_entry.xml``): a straight, wings-level, power-off
#: glide trimmed (:func:`spinjsb.trim.trim_glide`) at ``speed_ratio`` times the stall speed at
#: ``h_ft``, heading north.  The stall speed is the glide speed whose trim angle of attack is
#: the wing's estimated section stall (``stall_alpha_deg`` of ``aircraft/lowwing_t4/geometry.xml``).
SPIN_ENTRY = {"h_ft": 8000.0, "speed_ratio": 1.3}


def stall_alpha_deg(aircraft: str = DEFAULT_AIRCRAFT) -> float:
    """The wing's estimated stall angle of attack [deg] (``geometry.xml``, the one the
    aerodynamic estimate uses)."""
    from .geometry import load_geometry
    return float(load_geometry(aircraft).wing.stall_alpha_deg)


def stall_speed(sim, altitude_ft: float, alpha_stall_deg: float | None = None, controls=None,
                bracket=(60.0, 200.0)):
    """The 1-g (trimmed glide) stall speed: the airspeed at which the glide trim of
    :func:`spinjsb.trim.trim_glide` has the angle of attack ``alpha_stall_deg`` (default the
    wing's, :func:`stall_alpha_deg`).

    The trim alpha falls with speed on the attached-flow branch; the speed is bracketed by
    stepping down from ``bracket[1]`` in 10 ft/s (bisecting where the glide no longer trims)
    and found with brentq.  Returns ``(V_fps, GlideTrim)``; raises ConvergenceError if no glide trim
    reaches that angle of attack.
    """
    from scipy.optimize import brentq

    from .errors import ConvergenceError
    from .trim import trim_glide

    a_s = math.radians(stall_alpha_deg if alpha_stall_deg is not None else stall_alpha_deg())
    cache = {}

    def da(V):
        if V not in cache:
            cache[V] = trim_glide(sim, V, altitude_ft, controls)
        g = cache[V]
        return (g.alpha - a_s) if g.success else float("nan")

    lo, hi = float(bracket[0]), float(bracket[1])
    if not da(hi) < 0:
        raise ConvergenceError(f"stall speed: the glide trim at {hi:g} ft/s is not below the stall "
                               f"angle ({cache[hi].message})", cache[hi])
    # a bracket [V1, V2] with the trim alpha above the stall angle at V1, below at V2: step down
    # from hi; where the trim fails (slower than the slowest glide), bisect towards V2
    V2, V1 = hi, None
    while V2 > lo:
        Vn = max(lo, V2 - 10.0)
        f = da(Vn)
        while not math.isfinite(f) and V2 - Vn > 1e-6:
            Vn = 0.5 * (Vn + V2)
            f = da(Vn)
        if not math.isfinite(f):
            break
        if f > 0:
            V1 = Vn
            break
        V2 = Vn
    if V1 is None:
        raise ConvergenceError(f"stall speed: no trimmed glide between {lo:g} and {hi:g} ft/s reaches "
                               f"alpha {math.degrees(a_s):g} deg (slowest {V2:.2f} ft/s at "
                               f"{math.degrees(cache[V2].alpha):.3f} deg)", cache[V2])
    lo, hi = V1, V2
    V = brentq(da, lo, hi, xtol=1e-10, rtol=1e-14)
    return V, trim_glide(sim, V, altitude_ft, controls)


def spin_entry_trim(db=None, policy: str = "clamp"):
    """The spin entry's start: the glide trim at ``SPIN_ENTRY['speed_ratio']`` times the stall
    speed (:func:`stall_speed`) at ``SPIN_ENTRY['h_ft']``, on the data base (default the
    bundled one).  Returns ``(GlideTrim, stall_speed_fps)``; raises ConvergenceError if the
    glide does not trim."""
    from .errors import ConvergenceError
    from .trim import trim_glide

    h = SPIN_ENTRY["h_ft"]
    with SpinSim(aero_model("rotary-oscillatory", db, policy)) as sim:
        vs, _ = stall_speed(sim, h)
        g = trim_glide(sim, SPIN_ENTRY["speed_ratio"] * vs, h)
    if not g.success:
        raise ConvergenceError(f"spin entry: {g.message}", g)
    return g, vs


def spin_entry_state(db=None) -> BodyState:
    """The spin-entry start (:func:`spin_entry_trim`) as a body state."""
    return spin_entry_trim(db)[0].to_body_state()


def write_spin_entry_ic(folder=None, db=None) -> Path:
    """Write ``init_spin_entry.xml`` (the spin-entry script's start, :func:`spin_entry_trim`)
    into the aircraft folder (or ``folder``).  The script's elevator command at t = 0 must be
    the trim's ``elevator`` (a test checks it)."""
    folder = Path(folder) if folder is not None else aircraft_dir() / DEFAULT_AIRCRAFT
    g, vs = spin_entry_trim(db)
    d = math.degrees
    return write_ic_file(
        folder / "init_spin_entry.xml", g.to_body_state(), name="spin_entry",
        comment=(f"spin entry: power-off glide trim (spinjsb.trim.trim_glide) of the bundled estimate at "
                 f"{SPIN_ENTRY['h_ft']:g} ft, V {g.V:.2f} ft/s = {SPIN_ENTRY['speed_ratio']:g} x the "
                 f"1-g stall speed {vs:.2f} ft/s (trim alpha = wing stall {stall_alpha_deg():g} deg); "
                 f"alpha {d(g.alpha):.3f} deg, flight path {d(g.gamma):.3f} deg, elevator command "
                 f"{g.elevator:.6f}, residual {g.residual:.1e}; spinjsb.simulate.write_spin_entry_ic"))


def flat_spin_start(db=None, altitude_ft: float = 6000.0):
    """The start of the flat-spin scripts: the 6-DOF trim of the rotary-oscillatory model on
    the data base (default the bundled one) with pro-spin controls.

    Returns ``(state, note)``.  If the trim does not converge, the state is its best iterate
    and the note says so with the residual (the initialization files then carry the note).
    """
    from .errors import ConvergenceError
    model = aero_model("rotary-oscillatory", db, "clamp")
    try:
        tr = trim_for(model, altitude_ft=altitude_ft)
        note = (f"the 6-DOF steady-spin trim (pro-spin controls, rotary-oscillatory model, {altitude_ft:g} ft) "
                f"of the data base '{model.db.name}': alpha {math.degrees(tr.alpha):.2f} deg, lambda "
                f"{tr.lambda_ss:.3f}, Omega {tr.omega:.3f} rad/s, V {tr.V:.1f} ft/s, residual {tr.residual:.1e}")
    except ConvergenceError as exc:
        tr = exc.result
        if not hasattr(tr, "to_body_state"):
            raise
        note = f"NOT a converged trim: best iterate of the 6-DOF trim, residual {tr.residual:.2e}"
    return tr.to_body_state(), note + "; spinjsb.simulate.write_flat_spin_ic_files"


_ = LOG_CHANNELS  # the channel list the logs use (documented above)
