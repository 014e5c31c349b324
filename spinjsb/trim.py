"""Steady-spin trim of the full 6-DOF model (METHOD.md section 4, second row of Table 1).

Formulation
-----------
In a steady spin the body-axis states are constant and the heading turns at the spin rate
Omega about the vertical, so the spin is an equilibrium of the body-axis equations
``udot = vdot = wdot = pdot = qdot = rdot = 0`` at a fixed altitude.  The unknowns are

======  ============================================================  ======
alpha_p  spin-axis pitch angle (body x axis from the vertical)          rad
chi      wing-tilt angle                                                 rad
phi      spin-axis roll angle                                            rad
omega    spin rate about the vertical, positive for a right spin         rad/s
radius   spin radius, spin axis to c.g.                                  ft
vz       descent speed, positive down                                    ft/s
======  ============================================================  ======

(:mod:`spinjsb.frames`, psi_s = 0).  The body velocity is the helix velocity
``C_body_S (0, -omega R, vz)``, the body rates ``omega C_body_S[:, 2]`` and the JSBSim 3-2-1
attitude the conversion of the spin angles, all by :func:`spinjsb.frames.steady_spin_state`.
Airspeed, sideslip (through the helix) and the helix angle follow from the solution.

The six equations are JSBSim's own state derivative (:meth:`spinjsb.runtime.SpinSim.derivatives`,
never a copy of the equations), scaled into coefficient terms::

    r_X, r_Y, r_Z = m (udot, vdot, wdot) / (qbar S)
    r_L, r_M, r_N = (I @ omegadot) / (qbar S (b, cbar, b))

``I @ omegadot`` is the net moment about the c.g. (aerodynamic moment minus
``omega x I omega``) for a general inertia tensor, Ixz included.  Converged means
``max |r| < tol`` (default 1e-8).

Solver
------
Broyden's ("good") generalized secant method, the study's generalized secant iteration.  The
solver's unknowns (:data:`TRIM_UNKNOWNS`) are not the spin-axis angles themselves: at R = 0 the
direction "toward the spin axis" is undefined, a rotation about the vertical changes nothing
physical, and (alpha_p, chi, phi, R) would make the Jacobian singular exactly at the flat spin
with the axis through the c.g.  The solver therefore works in a gauge frame S0 with chi = 0:
unknowns ``(alpha_p0, phi0, omega, vx_S0, vy_S0, vz)``, the vertical in body axes through
(alpha_p0, phi0) and the horizontal velocity as two components, scaled by (1, 1, |omega0|,
|vz0|, |vz0|, |vz0|).  The spin-axis angles and R are recovered exactly at the end (x_S
perpendicular to the horizontal velocity); below a helix angle of 1e-9 rad the chi = 0 gauge
is kept.  The solver iterates to tol/100 where round-off allows.
The initial Jacobian is a forward finite difference at the start; steps are limited to 0.25
scaled units and backtracked until the residual norm decreases.  When the secant iteration
stalls the Jacobian is refreshed by finite differences once; if it still stalls, or runs out
of iterations, scipy's ``root(method="hybr")`` and then ``least_squares`` take over from the
best iterate on the same residual function.  Every evaluation is counted in ``nfev``.

A trim is marked ``success`` only if the residual is below ``tol`` *and* the point is a
physical spin: descending (vz > 0, V > 0), spinning in the direction of the start,
|chi| and |phi| below 90 deg, angle of attack within (0, 180) deg, and no lookup of the
aerodynamic data base clamped at the solution.  Otherwise the result carries the best
iterate, its residuals and a message beginning "did not converge".

The two aerodynamic models at a steady spin
-------------------------------------------
The rotary-balance model resolves the body rate into ``Omega_ss V_hat`` (``Omega_ss = omega .
V_hat``) and an oscillatory remainder ``omega - Omega_ss V_hat``.  In a steady spin
``omega = Omega z_S`` and ``V_hat`` leans from the vertical z_S by the helix angle gamma, so the
remainder has magnitude ``|Omega| sin(gamma)``: zero only when the spin axis passes through the
c.g. (R = 0).  Hence the rotary and the rotary-oscillatory models give *the same* trim only for
R = 0; for R > 0 they differ at first order in ``Omega sin(gamma)`` times the oscillatory
derivatives (mostly Cmq, since the remainder lies close to the body y axis when chi and phi are
small).  The tests check both statements.

Two spin parameters are reported:

* ``lambda_ss = Omega_ss b / 2V``: the rotary-balance spin parameter (rotation about the
  velocity vector), the independent variable of the data base; reported as ``lambda``.
* ``lambda_axis = Omega b / 2V``: the spin rate about the vertical spin axis;
  ``lambda_ss = lambda_axis cos(gamma)``.

Glide trim
----------
:func:`trim_glide` trims the straight, wings-level, power-off glide at a given airspeed and
altitude (unknowns alpha, flight-path angle, elevator command; equations udot = wdot = qdot = 0
from the same JSBSim state derivative): the start of the spin-entry script
(:func:`spinjsb.simulate.spin_entry_trim`) and the 1-g stall speed
(:func:`spinjsb.simulate.stall_speed`).

References
----------
M. B. Tischler and J. B. Barlow, "Dynamic Analysis of the Flat Spin Mode of a General Aviation
Aircraft", Journal of Aircraft (early 1980s): spin Euler angles, the equilibrium spin technique
and the iterative 6-DOF trim (Table 1; METHOD.md sections 3 and 4).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from .errors import ConvergenceError, InputError, LookupRangeError
from .frames import (R3, SteadySpinState, dcm_body_spin, euler321_from_dcm, spin_angles_from_dcm,
                     steady_spin_state)
from .icfile import write_ic_file
from .state import BodyState, Controls

__all__ = [
    "TRIM_UNKNOWNS", "TRIM_UNKNOWN_UNITS", "RESIDUAL_NAMES", "RESIDUAL_PHYS_NAMES",
    "RESIDUAL_PHYS_UNITS", "PUBLISHED_TABLE1", "StartPoint", "start_point", "rough_start",
    "SpinTrimProblem", "TrimResult", "trim_spin", "trim_spin_checked", "format_trim_table",
    "GLIDE_UNKNOWNS", "GLIDE_RESIDUAL_NAMES", "GlideTrim", "trim_glide",
]

TRIM_UNKNOWNS = ("alpha_p0", "phi0", "omega", "vx_s0", "vy_s0", "vz")
TRIM_UNKNOWN_UNITS = ("rad", "rad", "rad/s", "ft/s", "ft/s", "ft/s")
#: Residuals in coefficient terms: forces / (qbar S), moments / (qbar S b|cbar|b).
RESIDUAL_NAMES = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
RESIDUAL_PHYS_NAMES = ("udot", "vdot", "wdot", "pdot", "qdot", "rdot")
RESIDUAL_PHYS_UNITS = ("ft/s^2", "ft/s^2", "ft/s^2", "rad/s^2", "rad/s^2", "rad/s^2")

#: METHOD.md section 4 (Tischler and Barlow, Table 1).  phi of the graphical method is assumed.
PUBLISHED_TABLE1 = {
    "equilibrium spin technique (graphical)": {"alpha_deg": 72.0, "lambda": 0.60, "phi_deg": 0.0,
                                               "phi_note": "0 (assumed)"},
    "iterative 6-DOF trim": {"alpha_deg": 71.2, "lambda": 0.57, "phi_deg": 0.5,
                             "omega_rad_s": 4.67},
}

_STEP_MAX = 0.25          # largest Broyden step in scaled unknowns
_FD_STEP = 1e-6           # forward-difference step in scaled unknowns
_PENALTY = 1e3            # residual of a point outside the data (scipy fallbacks)


# --------------------------------------------------------------------------- start point
@dataclass(frozen=True)
class StartPoint:
    """A start for the trim.

    Attributes
    ----------
    alpha_p : float   spin-axis pitch angle [rad] (about alpha for a flat spin)
    omega : float     spin rate about the vertical [rad/s], positive right
    vz : float        descent speed [ft/s], positive down
    radius : float    spin radius [ft]
    chi, phi : float  spin-axis wing tilt and roll [rad]
    altitude_ft : float or None   altitude [ft] if the start carries one
    """

    alpha_p: float
    omega: float
    vz: float
    radius: float = 0.0
    chi: float = 0.0
    phi: float = 0.0
    altitude_ft: float | None = None

    def as_vector(self) -> np.ndarray:
        return np.array([self.alpha_p, self.chi, self.phi, self.omega, self.radius, self.vz], float)


def _pick(obj, names, default=None):
    for n in names:
        if isinstance(obj, dict):
            if n in obj and obj[n] is not None:
                return obj[n]
        elif getattr(obj, n, None) is not None:
            return getattr(obj, n)
    return default


def start_point(start, b: float | None = None) -> StartPoint:
    """Coerce a start (StartPoint, equilibrium-technique result or dict) into a StartPoint.

    Recognized names (attributes or keys), internal units unless suffixed:
    ``alpha_p``/``alpha`` [rad] or ``alpha_deg``; ``omega``/``Omega``/``omega_rad_s``
    [rad/s], or ``lambda``/``lambda_`` with ``V``/``v_fps`` and the span ``b``;
    ``vz``/``Vz``/``vz_fps`` [ft/s] (else from V and the radius); ``radius``/``R``/``radius_ft``
    [ft]; ``chi``, ``phi`` [rad] or ``chi_deg``, ``phi_deg``; ``altitude_ft``/``altitude``/``h``.
    An object with a ``to_start_point()`` method is asked for its own conversion.
    """
    if isinstance(start, StartPoint):
        return start
    if hasattr(start, "to_start_point"):
        return start_point(start.to_start_point(), b)
    if start is None:
        raise InputError("trim: a start point is needed (StartPoint, equilibrium result or dict)")

    def num(names, deg_names=(), default=None):
        v = _pick(start, names)
        if v is None and deg_names:
            d = _pick(start, deg_names)
            v = None if d is None else math.radians(float(d))
        return default if v is None else float(v)

    alpha = num(("alpha_p", "alpha"), ("alpha_p_deg", "alpha_deg"))
    if alpha is None:
        raise InputError("trim start: needs alpha_p, alpha [rad] or alpha_deg")
    V = num(("V", "v", "v_fps"))
    omega = num(("omega", "Omega", "omega_rad_s"))
    if omega is None:
        lam = num(("lambda_axis", "lambda", "lambda_", "lam"))
        if lam is None or V is None or b is None:
            raise InputError("trim start: needs omega [rad/s], or lambda with V and the span")
        omega = 2.0 * V * lam / b
    radius = num(("radius", "R", "radius_ft"), default=0.0)
    vz = num(("vz", "Vz", "vz_fps"))
    if vz is None:
        if V is None:
            raise InputError("trim start: needs vz [ft/s] or V [ft/s]")
        vz = math.sqrt(max(V * V - (omega * radius) ** 2, 0.0))
    chi = num(("chi",), ("chi_deg",), 0.0)
    phi = num(("phi",), ("phi_deg",), 0.0)
    h = num(("altitude_ft", "altitude", "h", "h_ft"))
    for nm, v in (("alpha", alpha), ("omega", omega), ("vz", vz), ("radius", radius)):
        if not math.isfinite(v):
            raise InputError(f"trim start: {nm} is not finite ({v})")
    return StartPoint(alpha, omega, vz, radius, chi, phi, h)


# --------------------------------------------------------------------------- problem
class SpinTrimProblem:
    """The residual function of the steady spin on one :class:`SpinSim`.

    Parameters
    ----------
    sim : spinjsb.runtime.SpinSim   with its aerodynamic model attached
    controls : Controls              held fixed
    altitude_ft : float              altitude of the trim [ft]
    psi_s : float                    heading of the spin frame [rad] (irrelevant physically)
    """

    def __init__(self, sim, controls: Controls, altitude_ft: float, psi_s: float = 0.0):
        if sim.aero is None:
            raise InputError("trim: the SpinSim has no aerodynamic model attached")
        ac = sim.aircraft
        self.sim = sim
        self.controls = controls
        self.h = float(altitude_ft)
        self.psi_s = float(psi_s)
        self.mass = ac.mass
        self.inertia = np.array([[ac.Ixx, 0.0, -ac.Ixz], [0.0, ac.Iyy, 0.0], [-ac.Ixz, 0.0, ac.Izz]])
        self.S, self.b, self.cbar = ac.S, ac.b, ac.cbar
        self.nfev = 0
        self.best = None      # (max |r|, x) over all evaluations inside the data
        self._qbar = sim.node("aero/qbar-psf")
        sim.set_controls(controls)

    # -- unknowns <-> states
    @staticmethod
    def unknowns_from_spin(alpha_p, chi, phi, omega, radius, vz) -> np.ndarray:
        """Solver unknowns (:data:`TRIM_UNKNOWNS`) of a helical spin given in spin-axis terms."""
        C = dcm_body_spin(alpha_p, chi, phi)
        zb = C[:, 2]                              # the downward vertical, body axes
        a0 = math.atan2(math.hypot(zb[1], zb[2]), zb[0])
        p0 = math.atan2(zb[1], zb[2])
        C0 = dcm_body_spin(a0, 0.0, p0)
        vS0 = C0.T @ (C @ np.array([0.0, -omega * radius, vz]))
        return np.array([a0, p0, omega, vS0[0], vS0[1], vS0[2]])

    @staticmethod
    def _gauge(y):
        a0, p0, om, vx, vy, vz = (float(v) for v in y)
        return dcm_body_spin(a0, 0.0, p0), om, vx, vy, vz

    def body_state_of_spin(self, s: SteadySpinState) -> BodyState:
        """JSBSim body state of a spin given in spin-axis terms."""
        return BodyState(s.u, s.v, s.w, s.p, s.q, s.r, s.phi_jsb, s.theta, s.psi, self.h)

    def body_state(self, y) -> BodyState:
        """JSBSim body state of unknowns ``y`` (in the chi = 0 gauge frame, psi_s = 0)."""
        C0, om, vx, vy, vz = self._gauge(y)
        u, v, w = (C0 @ np.array([vx, vy, vz])).tolist()
        p, q, r = (om * C0[:, 2]).tolist()
        psi, theta, phi = euler321_from_dcm(C0)
        return BodyState(u, v, w, p, q, r, phi, theta, _wrap(psi + self.psi_s), self.h)

    def spin_state(self, y) -> SteadySpinState:
        """The helical spin of unknowns ``y`` in spin-axis terms (x_S toward the spin axis).

        When the helix angle is below 1e-9 rad the direction toward the axis is undefined
        (R = 0: a rotation about the vertical changes nothing physical) and the chi = 0
        gauge is kept.
        """
        C0, om, vx, vy, vz = self._gauge(y)
        vh = math.hypot(vx, vy)
        if om == 0.0 or vh <= 1e-9 * math.hypot(vh, vz):
            a, chi, phi = float(y[0]), 0.0, float(y[1])
            radius = vh / abs(om) if om else 0.0
        else:
            omR = math.copysign(vh, om)          # (vx, vy) = omega R (sin d, -cos d)
            d = math.atan2(vx / omR, -vy / omR)
            a, chi, phi = spin_angles_from_dcm(C0 @ R3(d).T)
            radius = vh / abs(om)
        return steady_spin_state(a, chi, phi, om, radius, vz, self.psi_s)

    def evaluate_state(self, x: BodyState):
        """Residuals of a body state: (coef (6,), phys (6,)); see :meth:`evaluate`."""
        if not x.V > 1e-3:
            raise LookupRangeError(f"trim: airspeed {x.V:.3g} ft/s is not a flight condition")
        self.nfev += 1
        d = self.sim.derivatives(x)
        qS = self._qbar.get_double_value() * self.S
        phys = np.array([d.udot, d.vdot, d.wdot, d.pdot, d.qdot, d.rdot])
        mom = self.inertia @ phys[3:]
        coef = np.concatenate([self.mass * phys[:3] / qS,
                               mom / (qS * np.array([self.b, self.cbar, self.b]))])
        if not np.all(np.isfinite(coef)):
            raise LookupRangeError("trim: non-finite state derivative")
        return coef, phys

    def evaluate(self, y):
        """Residuals at unknowns ``y`` (see :data:`TRIM_UNKNOWNS`).

        Returns
        -------
        coef : ndarray (6,)   residuals in coefficient terms (:data:`RESIDUAL_NAMES`)
        phys : ndarray (6,)   udot, vdot, wdot [ft/s^2], pdot, qdot, rdot [rad/s^2]

        Raises
        ------
        LookupRangeError   the point lies outside the aerodynamic data (policy 'raise')
        """
        coef, phys = self.evaluate_state(self.body_state(y))
        m = float(np.max(np.abs(coef)))
        if self.best is None or m < self.best[0]:
            self.best = (m, np.array(y, float))
        return coef, phys


def _wrap(a):
    return math.remainder(a, 2.0 * math.pi)


# --------------------------------------------------------------------------- result
@dataclass(frozen=True)
class TrimResult:
    """A steady-spin trim point (internal units: ft, s, rad, lbf) and how it was found.

    Attributes
    ----------
    alpha_p, chi, phi : float      spin-axis Euler angles [rad] (METHOD.md section 3)
    psi, theta, phi_jsb : float    JSBSim 3-2-1 Euler angles [rad] (psi_s = 0)
    u, v, w : float                body velocity [ft/s]
    p, q, r : float                body rates [rad/s]
    alpha, beta : float            angle of attack and sideslip [rad]
    V : float                      airspeed [ft/s]
    omega : float                  spin rate about the vertical [rad/s]
    vz : float                     descent speed [ft/s], positive down
    radius : float                 spin radius [ft]
    gamma : float                  helix angle atan2(omega R, vz) [rad]
    lambda_ss : float              Omega_ss b/2V, Omega_ss = omega . V_hat (rotary balance)
    lambda_axis : float            Omega b/2V with the spin rate about the vertical axis
    omega_osc : float              |omega - Omega_ss V_hat| [rad/s], = |omega| sin(gamma)
    controls : Controls            normalized commands held
    altitude_ft : float            [ft]
    aero_kind, database : str      aerodynamic model kind and data base name
    residual_coef : tuple          six residuals in coefficient terms (RESIDUAL_NAMES)
    residual_phys : tuple          udot, vdot, wdot [ft/s^2], pdot, qdot, rdot [rad/s^2]
    residual : float               max |residual_coef|
    iterations, nfev : int         Broyden iterations, all residual evaluations
    solver : str                   which solvers ran ("broyden", "broyden+hybr", ...)
    success : bool
    message : str
    wall_s : float                 wall time of the trim [s]
    """

    alpha_p: float
    chi: float
    phi: float
    psi: float
    theta: float
    phi_jsb: float
    u: float
    v: float
    w: float
    p: float
    q: float
    r: float
    alpha: float
    beta: float
    V: float
    omega: float
    vz: float
    radius: float
    gamma: float
    lambda_ss: float
    lambda_axis: float
    omega_osc: float
    controls: Controls
    altitude_ft: float
    aero_kind: str
    database: str
    residual_coef: tuple
    residual_phys: tuple
    residual: float
    iterations: int
    nfev: int
    solver: str
    success: bool
    message: str
    wall_s: float = 0.0
    unknowns: tuple = field(default=(), repr=False)

    @property
    def lambda_(self) -> float:
        """The reported spin parameter, ``lambda_ss`` (rotary balance)."""
        return self.lambda_ss

    def to_body_state(self) -> BodyState:
        """The trim as a JSBSim body state (3-2-1 attitude, body velocity and rates)."""
        return BodyState(self.u, self.v, self.w, self.p, self.q, self.r,
                         self.phi_jsb, self.theta, self.psi, self.altitude_ft)

    def to_start_point(self) -> StartPoint:
        return StartPoint(self.alpha_p, self.omega, self.vz, self.radius, self.chi, self.phi,
                          self.altitude_ft)

    def to_dict(self) -> dict:
        """Plain JSON-ready dict (degrees where suffixed ``_deg``)."""
        d = math.degrees
        return {
            "method": "6dof", "aero": self.aero_kind, "database": self.database,
            "alpha_deg": d(self.alpha), "beta_deg": d(self.beta),
            "lambda": self.lambda_ss, "lambda_axis": self.lambda_axis,
            "phi_deg": d(self.phi), "chi_deg": d(self.chi), "alpha_p_deg": d(self.alpha_p),
            "psi_deg": d(self.psi), "theta_deg": d(self.theta), "phi_jsb_deg": d(self.phi_jsb),
            "omega_rad_s": self.omega, "v_fps": self.V, "vz_fps": self.vz,
            "radius_ft": self.radius, "gamma_deg": d(self.gamma), "omega_osc_rad_s": self.omega_osc,
            "u_fps": self.u, "v_body_fps": self.v, "w_fps": self.w,
            "p_rad_s": self.p, "q_rad_s": self.q, "r_rad_s": self.r,
            "altitude_ft": self.altitude_ft, "controls": self.controls.as_dict(),
            "residual": self.residual,
            "residuals_coef": dict(zip(RESIDUAL_NAMES, self.residual_coef)),
            "residuals_phys": {f"{n}_{'ft_s2' if i < 3 else 'rad_s2'}": v
                               for i, (n, v) in enumerate(zip(RESIDUAL_PHYS_NAMES, self.residual_phys))},
            "iterations": self.iterations, "nfev": self.nfev, "solver": self.solver,
            "wall_s": self.wall_s, "success": self.success, "message": self.message,
        }

    def write_ic(self, path, name: str = "spin_trim"):
        """Write the trim as a JSBSim version-2 initialization file (zero planet rotation)."""
        c = (f"spinjsb 6-DOF steady-spin trim: alpha {math.degrees(self.alpha):.4f} deg, "
             f"lambda {self.lambda_ss:.5f}, omega {self.omega:.5f} rad/s, "
             f"residual {self.residual:.2e}, success {self.success}")
        return write_ic_file(path, self.to_body_state(), name=name, comment=c)


# --------------------------------------------------------------------------- solver
class _Outside(Exception):
    pass


def _fd_jacobian(fun, z, f):
    J = np.empty((len(f), len(z)))
    for j in range(len(z)):
        h = _FD_STEP * max(1.0, abs(z[j]))
        zp = z.copy()
        zp[j] += h
        J[:, j] = (fun(zp) - f) / h
    return J


def _broyden(fun, z, f, J, tol, maxiter, log):
    """Broyden's good method with step limit and backtracking; returns (z, f, iterations, why)."""
    refreshed = False
    it = 0
    while it < maxiter:
        if np.max(np.abs(f)) < tol:
            return z, f, it, "converged"
        try:
            dz = -np.linalg.solve(J, f)
        except np.linalg.LinAlgError:
            dz = -np.linalg.lstsq(J, f, rcond=None)[0]
        big = np.max(np.abs(dz))
        if big > _STEP_MAX:
            dz *= _STEP_MAX / big
        n0 = np.linalg.norm(f)
        t, accepted = 1.0, False
        for _ in range(8):
            try:
                fn = fun(z + t * dz)
                if np.linalg.norm(fn) < (1.0 - 1e-4 * t) * n0:
                    accepted = True
                    break
            except _Outside:
                pass
            t *= 0.5
        it += 1
        if not accepted:
            if refreshed:
                return z, f, it, "stalled"
            log.append(f"iteration {it}: no decrease, Jacobian refreshed by finite differences")
            J = _fd_jacobian(fun, z, f)
            refreshed = True
            continue
        s = t * dz
        J = J + np.outer(fn - f - J @ s, s) / (s @ s)
        z, f = z + s, fn
        if t == 1.0:
            refreshed = False   # a full step: allow another refresh later
    if np.max(np.abs(f)) < tol:
        return z, f, it, "converged"
    return z, f, it, "iteration limit"


def trim_spin(sim, controls: Controls | dict | None = None, start=None,
              altitude_ft: float | None = None, *, tol: float = 1e-8, maxiter: int = 60,
              fallback: bool = True, psi_s: float = 0.0) -> TrimResult:
    """Steady-spin trim of the 6-DOF JSBSim model.

    Parameters
    ----------
    sim : spinjsb.runtime.SpinSim
        JSBSim instance with the aerodynamic model (its ``aero.kind`` picks the model).
    controls : Controls or dict, optional
        Normalized commands held in the spin; default ``Controls.pro_spin_right()``.
    start : StartPoint, equilibrium-technique result or dict
        Start of the iteration (see :func:`start_point`).
    altitude_ft : float, optional
        Altitude [ft]; default the start's altitude, else 6000 ft.
    tol : float
        Convergence threshold on max |residual| in coefficient terms.
    maxiter : int
        Broyden iterations before the fallback.
    fallback : bool
        Use scipy's hybr and least_squares when the secant iteration stalls.
    psi_s : float
        Heading of the spin frame [rad]; only moves the JSBSim psi.

    Returns
    -------
    TrimResult
        ``success`` False (with the best iterate, its residuals and a message beginning
        "did not converge") if no physical steady spin was found.  Never raises for a
        failed iteration; :func:`trim_spin_checked` raises ConvergenceError instead.
    """
    t0 = time.perf_counter()
    if controls is None:
        controls = Controls.pro_spin_right()
    elif isinstance(controls, dict):
        controls = Controls(**controls)
    sp = start_point(start, sim.aircraft.b)
    h = float(altitude_ft if altitude_ft is not None else (sp.altitude_ft if sp.altitude_ft is not None else 6000.0))
    if not (math.isfinite(tol) and tol > 0):
        raise InputError(f"trim: tol must be positive, got {tol}")
    prob = SpinTrimProblem(sim, controls, h, psi_s)
    x0 = prob.unknowns_from_spin(sp.alpha_p, sp.chi, sp.phi, sp.omega, sp.radius, sp.vz)
    om_s = max(abs(sp.omega), 1e-3)
    vz_s = max(abs(sp.vz), 1.0)
    scale = np.array([1.0, 1.0, om_s, vz_s, vz_s, vz_s])
    sign0 = math.copysign(1.0, sp.omega) if sp.omega != 0 else 0.0
    log: list[str] = []

    def fun(z):
        try:
            return prob.evaluate(z * scale)[0]
        except LookupRangeError as exc:
            log.append(str(exc))
            raise _Outside(str(exc)) from None

    solver = "broyden"
    iterations = 0
    why = ""
    z0 = x0 / scale
    try:
        f0 = fun(z0)
    except _Outside as exc:
        why = f"the start point is outside the data ({exc})"
    else:
        J0 = _fd_jacobian_safe(fun, z0, f0)
        if J0 is None:
            why = "the start point is on the edge of the data (finite differences leave it)"
        else:
            # iterate to tol/100 where round-off allows: the state then carries more digits
            z, f, iterations, why = _broyden(fun, z0, f0, J0, 1e-2 * tol, maxiter, log)
            if prob.best is not None and prob.best[0] < tol:
                why = "converged"
        if why != "converged" and fallback and prob.best is not None:
            status, used = _fallback(fun, prob, scale, tol, log)
            solver = "+".join(["broyden"] + used)
            why = f"{why}, then {status}"
    if prob.best is None:
        return _failed_without_point(sim, prob, sp, h, controls, why, iterations, t0)
    x = prob.best[1]
    clamps0 = sum(getattr(sim.aero, "clamp_counts", {}).values())
    s = prob.spin_state(x)
    try:
        coef, phys = prob.evaluate_state(prob.body_state_of_spin(s))
    except LookupRangeError as exc:   # cannot happen: best points were evaluated inside
        return _failed_without_point(sim, prob, sp, h, controls, str(exc), iterations, t0)
    clamped = sum(getattr(sim.aero, "clamp_counts", {}).values()) - clamps0
    res = float(np.max(np.abs(coef)))
    problems = []
    if not res < tol:
        problems.append(f"max residual {res:.3g} >= {tol:g} in coefficient terms ({why})")
    if not (s.vz > 0 and s.V > 0):
        problems.append(f"not descending (vz = {s.vz:.4g} ft/s)")
    if sign0 and math.copysign(1.0, s.omega) != sign0 or abs(s.omega) < 1e-6:
        problems.append(f"spin rate {s.omega:.4g} rad/s has lost the start's direction")
    if abs(s.chi) >= math.pi / 2 or abs(s.phi) >= math.pi / 2:
        problems.append(f"|chi| or |phi| beyond 90 deg (chi {math.degrees(s.chi):.1f}, "
                        f"phi {math.degrees(s.phi):.1f} deg)")
    if not 0.0 < s.alpha < math.pi:
        problems.append(f"angle of attack {math.degrees(s.alpha):.1f} deg outside (0, 180) deg")
    if clamped:
        problems.append("the aerodynamic lookup clamped at the solution (outside the data)")
    success = not problems
    if success:
        msg = (f"converged: max residual {res:.2e} < {tol:g} (coefficient terms) after "
               f"{iterations} iterations, {prob.nfev} evaluations ({solver})")
    else:
        msg = "did not converge to a steady spin: " + "; ".join(problems) + \
              f"; best iterate alpha {math.degrees(s.alpha):.3f} deg, omega {s.omega:.4g} rad/s, " \
              f"vz {s.vz:.4g} ft/s after {iterations} iterations, {prob.nfev} evaluations"
    return _make_result(sim, prob, s, coef, phys, res, iterations, solver, success, msg, t0, x)


def _fd_jacobian_safe(fun, z, f):
    try:
        return _fd_jacobian(fun, z, f)
    except _Outside:
        try:   # backward differences at an upper edge
            J = np.empty((len(f), len(z)))
            for j in range(len(z)):
                hh = _FD_STEP * max(1.0, abs(z[j]))
                zm = z.copy()
                zm[j] -= hh
                J[:, j] = (f - fun(zm)) / hh
            return J
        except _Outside:
            return None


def _fallback(fun, prob, scale, tol, log):
    """scipy's hybr, then least_squares, from the best iterate; returns (status, solvers used)."""
    from scipy.optimize import least_squares, root

    def pen(z):
        try:
            return fun(z)
        except _Outside:
            return np.full(6, _PENALTY)

    zb = prob.best[1] / scale
    log.append("fallback: hybr")
    try:
        root(pen, zb, method="hybr", options={"xtol": 1e-14, "maxfev": 300})
    except Exception as exc:  # noqa: BLE001 - a fallback must not turn into a traceback
        log.append(f"hybr failed: {exc}")
    if prob.best[0] < tol:
        return "converged", ["hybr"]
    log.append("fallback: least_squares")
    try:
        least_squares(pen, prob.best[1] / scale, method="trf", xtol=1e-15, ftol=1e-15,
                      gtol=1e-15, max_nfev=300)
    except Exception as exc:  # noqa: BLE001
        log.append(f"least_squares failed: {exc}")
    return ("converged" if prob.best[0] < tol else "stalled in the fallback solvers"), ["hybr", "least_squares"]


def _make_result(sim, prob, s, coef, phys, res, iterations, solver, success, msg, t0, x):
    om_ss = s.p * math.cos(s.alpha) * math.cos(s.beta) + s.q * math.sin(s.beta) + \
        s.r * math.sin(s.alpha) * math.cos(s.beta)
    vh = (math.cos(s.alpha) * math.cos(s.beta), math.sin(s.beta), math.sin(s.alpha) * math.cos(s.beta))
    osc = math.sqrt(sum((w - om_ss * e) ** 2 for w, e in zip((s.p, s.q, s.r), vh)))
    b = sim.aircraft.b
    aero = sim.aero
    return TrimResult(
        alpha_p=s.alpha_p, chi=s.chi, phi=s.phi, psi=s.psi, theta=s.theta, phi_jsb=s.phi_jsb,
        u=s.u, v=s.v, w=s.w, p=s.p, q=s.q, r=s.r, alpha=s.alpha, beta=s.beta, V=s.V,
        omega=s.omega, vz=s.vz, radius=s.radius, gamma=s.gamma,
        lambda_ss=om_ss * b / (2.0 * s.V), lambda_axis=s.omega * b / (2.0 * s.V), omega_osc=osc,
        controls=prob.controls, altitude_ft=prob.h, aero_kind=getattr(aero, "kind", "?"),
        database=getattr(getattr(aero, "db", None), "name", "?"),
        residual_coef=tuple(float(c) for c in coef), residual_phys=tuple(float(c) for c in phys),
        residual=res, iterations=int(iterations), nfev=prob.nfev, solver=solver, success=success,
        message=msg, wall_s=time.perf_counter() - t0, unknowns=tuple(float(v) for v in x))


def _failed_without_point(sim, prob, sp, h, controls, why, iterations, t0):
    s = steady_spin_state(sp.alpha_p, sp.chi, sp.phi, sp.omega, sp.radius, sp.vz, prob.psi_s)
    nan6 = (float("nan"),) * 6
    x = prob.unknowns_from_spin(sp.alpha_p, sp.chi, sp.phi, sp.omega, sp.radius, sp.vz)
    msg = f"did not converge: {why}; no evaluation inside the data (start returned)"
    return _make_result(sim, prob, s, nan6, nan6, float("nan"), iterations, "broyden", False, msg,
                        t0, x)


def trim_spin_checked(sim, controls=None, start=None, altitude_ft=None, **kw) -> TrimResult:
    """:func:`trim_spin` that raises ``ConvergenceError(message, result)`` on failure."""
    res = trim_spin(sim, controls, start, altitude_ft, **kw)
    if not res.success:
        raise ConvergenceError(res.message, res)
    return res


# --------------------------------------------------------------------------- rough start
def rough_start(sim, alpha_deg: float, lambda_: float, controls: Controls | None = None,
                altitude_ft: float = 6000.0) -> StartPoint:
    """A start from the rotary data at a guessed (alpha, lambda), without spinjsb.equilibrium.

    The vertical force balance ``W = qbar S (-CZ sin a - CX cos a)`` gives V, then
    ``Omega = 2 V lambda / b``, the radius from the horizontal balance and Vz ~ V.  A helper
    for benchmarks and for running before the equilibrium module exists.
    """
    controls = controls or Controls.pro_spin_right()
    ac = sim.aircraft
    sim.set_controls(controls)
    a = math.radians(alpha_deg)
    d = sim.derivatives(BodyState(100 * math.cos(a), 0.0, 100 * math.sin(a), 0, 0, 0, 0.0, 0.0, 0.0,
                                  altitude_ft))
    rho = sim.get("atmosphere/rho-slugs_ft3")
    de = sim.get("fcs/elevator-pos-rad")
    dr = sim.get("fcs/rudder-pos-rad")
    da = sim.get("fcs/left-aileron-pos-rad")
    del d
    C = sim.aero.rotary(alpha_deg, lambda_, 0.0, math.degrees(de), math.degrees(dr), math.degrees(da))
    cx, cz = C[0], C[2]
    cv = -cz * math.sin(a) - cx * math.cos(a)     # upward force coefficient
    ch = -cz * math.cos(a) + cx * math.sin(a)     # toward the axis
    if not cv > 0:
        raise InputError(f"rough start: no upward aerodynamic force at alpha {alpha_deg} deg")
    V = math.sqrt(ac.weight / (0.5 * rho * ac.S * cv))
    om = 2.0 * V * lambda_ / ac.b
    R = max(0.0, (0.5 * rho * V * V * ac.S * ch) / (ac.mass * om * om)) if om else 0.0
    return StartPoint(a, om, math.sqrt(max(V * V - (om * R) ** 2, 1.0)), R, 0.0, 0.0, altitude_ft)


# --------------------------------------------------------------------------- table
_COLS = (("alpha, deg", ("alpha_deg",), "{:.1f}"), ("lambda", ("lambda", "lambda_"), "{:.3f}"),
         ("phi, deg", ("phi_deg",), "{:.2f}"), ("V, ft/s", ("v_fps", "V_fps", "v"), "{:.1f}"),
         ("Omega, rad/s", ("omega_rad_s", "omega"), "{:.3f}"), ("Vz, ft/s", ("vz_fps", "vz"), "{:.1f}"),
         ("R, ft", ("radius_ft", "radius", "R"), "{:.2f}"))


def format_trim_table(equilibrium_dict: dict | None, trim_dict: dict | None, reference=None) -> str:
    """The study's Table 1 layout: one row per method, equilibrium technique and 6-DOF trim.

    Parameters
    ----------
    equilibrium_dict, trim_dict : dict or None
        ``to_dict()`` of the equilibrium-technique result and of :class:`TrimResult`; keys
        ``alpha_deg``, ``lambda``, ``phi_deg``, ``v_fps``, ``omega_rad_s``, ``vz_fps``,
        ``radius_ft`` (missing ones print as "-").
    reference : None, True or dict
        ``True`` adds the published rows (:data:`PUBLISHED_TABLE1`, METHOD.md section 4);
        a dict {row label: {column key: value}} adds those rows instead.

    Returns
    -------
    str   fixed-width table, a failure note under a trim that did not converge
    """
    rows = []
    if equilibrium_dict is not None:
        rows.append(("equilibrium spin technique", equilibrium_dict))
    if trim_dict is not None:
        rows.append((f"iterative 6-DOF trim ({trim_dict.get('aero', '?')})", trim_dict))
    ref = PUBLISHED_TABLE1 if reference is True else (reference or {})
    for label, vals in ref.items():
        rows.append((f"published: {label}", vals))
    wl = max([len("method")] + [len(r[0]) for r in rows])
    head = "method".ljust(wl) + "".join(f"  {c[0]:>12}" for c in _COLS)
    out = [head, "-" * len(head)]
    for label, vals in rows:
        cells = []
        for name, keys, fmt in _COLS:
            v = _pick(vals, keys)
            if name.startswith("phi") and "phi_note" in vals:
                cells.append(vals["phi_note"])
            elif v is None or (isinstance(v, float) and not math.isfinite(v)):
                cells.append("-")
            else:
                cells.append(fmt.format(float(v)))
        out.append(label.ljust(wl) + "".join(f"  {c:>12}" for c in cells))
    if trim_dict is not None:
        if trim_dict.get("success") is False:
            out.append(f"6-DOF trim: {trim_dict.get('message', 'did not converge')}")
        elif "residual" in trim_dict:
            out.append(f"6-DOF trim: max residual {trim_dict['residual']:.1e} (coefficient terms), "
                       f"{trim_dict.get('iterations', '?')} iterations, {trim_dict.get('nfev', '?')} evaluations; "
                       "lambda = Omega_ss b/2V (rotary balance)")
    return "\n".join(out)


def solve_spin(model, controls=None, altitude_ft: float = 6000.0, aircraft_file=None):
    """The study's two steady spins of one data base: the equilibrium spin technique, then the
    6-DOF trim started from it (METHOD.md section 4).

    Parameters
    ----------
    model : AeroModel
    controls : Controls or dict, optional   normalized commands (default pro-spin, right spin)
    altitude_ft : float   ISA altitude [ft]
    aircraft_file : path, optional   JSBSim aircraft ``NAME/NAME.xml`` (default the bundled one)

    Returns
    -------
    (EquilibriumResult, TrimResult or None, SpinSim)
        The trim is None when the equilibrium technique found no equilibrium to start from.
        Neither failure raises: check ``success`` (the command line exits 1).
    """
    from .equilibrium import equilibrium_spin
    from .runtime import SpinSim

    ctl = controls if controls is not None else Controls.pro_spin_right()
    if isinstance(ctl, dict):
        ctl = Controls(**ctl)
    sim = SpinSim.for_aircraft_file(model, aircraft_file)
    ac = sim.aircraft
    cdeg = ac.deflections_deg(ctl)
    eq = equilibrium_spin(model, ac, altitude_ft=altitude_ft, controls_deg=cdeg)
    if not eq.success:
        return eq, None, sim
    tr = trim_spin(sim, ctl, start=eq, altitude_ft=altitude_ft)
    return eq, tr, sim


# --------------------------------------------------------------------------- glide trim
#: Unknowns of :func:`trim_glide`: angle of attack [rad], flight-path angle [rad] (positive up),
#: elevator command [-1..1].
GLIDE_UNKNOWNS = ("alpha", "gamma", "elevator")
#: Equations of :func:`trim_glide` in coefficient terms: m udot / (qbar S), m wdot / (qbar S),
#: Iyy qdot / (qbar S cbar).
GLIDE_RESIDUAL_NAMES = ("CX", "CZ", "Cm")
_GLIDE_BOUNDS = (np.radians([-20.0, -85.0]).tolist() + [-1.0],
                 np.radians([90.0, 85.0]).tolist() + [1.0])


@dataclass(frozen=True)
class GlideTrim:
    """A straight, wings-level, power-off glide (internal units: ft, s, rad).

    Attributes
    ----------
    success : bool
    alpha : float          angle of attack [rad]
    gamma : float          flight-path angle [rad], negative descending
    theta : float          pitch attitude alpha + gamma [rad]
    elevator : float       elevator command [-1..1] (negative up)
    elevator_rad : float   elevator deflection JSBSim's FCS gives for it [rad]
    V : float              airspeed [ft/s] (given)
    altitude_ft : float    [ft]
    controls : Controls    the commands of the trim (aileron, rudder held, elevator solved)
    residual_coef : tuple  (CX, CZ, Cm) residuals in coefficient terms (GLIDE_RESIDUAL_NAMES)
    residual_phys : tuple  udot, wdot [ft/s^2], qdot [rad/s^2]
    residual : float       max |residual_coef|
    load_factor : float    normal load factor: aerodynamic force along -z body over the
                           weight, -CZ qbar S / W (cos theta in an exact glide)
    nfev : int             evaluations of JSBSim's state derivative
    message : str
    """

    success: bool
    alpha: float
    gamma: float
    theta: float
    elevator: float
    elevator_rad: float
    V: float
    altitude_ft: float
    controls: Controls
    residual_coef: tuple
    residual_phys: tuple
    residual: float
    load_factor: float
    nfev: int
    message: str

    @property
    def vz(self) -> float:
        """Descent speed [ft/s], positive down."""
        return -self.V * math.sin(self.gamma)

    def to_body_state(self) -> BodyState:
        """The glide as a JSBSim body state (heading north, no rotation)."""
        return _glide_state(self.V, self.alpha, self.gamma, self.altitude_ft)

    def to_dict(self) -> dict:
        d = math.degrees
        return {"method": "glide", "success": self.success, "alpha_deg": d(self.alpha),
                "gamma_deg": d(self.gamma), "theta_deg": d(self.theta),
                "elevator_cmd": self.elevator, "elevator_deg": d(self.elevator_rad),
                "v_fps": self.V, "vz_fps": self.vz, "altitude_ft": self.altitude_ft,
                "controls": self.controls.as_dict(), "residual": self.residual,
                "residuals_coef": dict(zip(GLIDE_RESIDUAL_NAMES, self.residual_coef)),
                "residuals_phys": dict(zip(("udot_ft_s2", "wdot_ft_s2", "qdot_rad_s2"),
                                           self.residual_phys)),
                "load_factor": self.load_factor, "nfev": self.nfev, "message": self.message}


def _glide_state(V, alpha, gamma, h) -> BodyState:
    return BodyState(V * math.cos(alpha), 0.0, V * math.sin(alpha), 0.0, 0.0, 0.0,
                     0.0, alpha + gamma, 0.0, h)


def trim_glide(sim, V_fps: float, altitude_ft: float, controls: Controls | dict | None = None, *,
               start=None, tol: float = 1e-10, maxiter: int = 40) -> GlideTrim:
    """Straight, wings-level, power-off glide at airspeed ``V_fps`` and ``altitude_ft``.

    Unknowns alpha, flight-path angle gamma and the elevator command; equations
    ``udot = wdot = qdot = 0`` from JSBSim's own state derivative
    (:meth:`spinjsb.runtime.SpinSim.derivatives`) at beta = 0, p = q = r = 0, phi = 0,
    theta = alpha + gamma, in coefficient terms (:data:`GLIDE_RESIDUAL_NAMES`).  vdot, pdot
    and rdot are not solved: they vanish by symmetry when the data base is symmetric and
    aileron and rudder are neutral.

    Solver: Newton's method on a forward-difference Jacobian with the elevator command kept
    in -1..1 and backtracking, then scipy's bounded ``least_squares`` from the best point if
    Newton stalls.  ``success`` only if max |residual| < ``tol`` with the elevator command
    inside -1..1 and no lookup clamped; otherwise the best point and a message.

    Parameters
    ----------
    sim : SpinSim         with its aerodynamic model attached
    V_fps : float         airspeed [ft/s]
    altitude_ft : float   [ft]
    controls : Controls or dict, optional   aileron and rudder held (default neutral); its
                          elevator is the iteration's start
    start : (alpha, gamma) [rad], optional   start of the iteration (default: coarse scans,
                          the alpha whose normal force balances the weight in level flight and
                          the elevator command nearest to pitch balance there; gamma -3 deg)
    tol : float           convergence threshold, coefficient terms

    Returns
    -------
    GlideTrim   never raises for a failed iteration (``success`` False and a message);
                InputError for a bad argument or a start outside the aerodynamic data.
    """
    if sim.aero is None:
        raise InputError("trim_glide: the SpinSim has no aerodynamic model attached")
    if not (math.isfinite(V_fps) and V_fps > 0):
        raise InputError(f"trim_glide: airspeed must be positive, got {V_fps}")
    if controls is None:
        controls = Controls()
    elif isinstance(controls, dict):
        controls = Controls(**controls)
    ac = sim.aircraft
    h = float(altitude_ft)
    qbar = sim.node("aero/qbar-psf")
    nfev = [0]
    clamps = lambda: sum(getattr(sim.aero, "clamp_counts", {}).values())  # noqa: E731

    def evaluate(z):
        a, g, e = (float(v) for v in z)
        nfev[0] += 1
        d = sim.derivatives(_glide_state(V_fps, a, g, h),
                            Controls(controls.aileron, min(1.0, max(-1.0, e)), controls.rudder))
        qS = qbar.get_double_value() * ac.S
        phys = np.array([d.udot, d.wdot, d.qdot])
        coef = np.array([ac.mass * d.udot / qS, ac.mass * d.wdot / qS,
                         ac.Iyy * d.qdot / (qS * ac.cbar)])
        return coef, phys, d

    def safe(z):
        """Residuals, or None outside the aerodynamic data (policy 'raise')."""
        try:
            return evaluate(z)[0]
        except LookupRangeError:
            return None

    def size(f):
        return math.inf if f is None else float(np.max(np.abs(f)))

    lo, hi = np.array(_GLIDE_BOUNDS[0]), np.array(_GLIDE_BOUNDS[1])
    if start is None:
        # coarse scans: the alpha whose normal force balances the weight in level flight,
        # then the elevator command that comes closest to balancing the pitching moment there
        e_s = controls.elevator
        a0 = min((math.radians(a_deg) for a_deg in range(0, 25)),
                 key=lambda a: abs(f[1]) if (f := safe((a, 0.0, e_s))) is not None else math.inf)
        e0 = min(np.linspace(-1.0, 1.0, 21),
                 key=lambda e: abs(f[2]) if (f := safe((a0, 0.0, e))) is not None else math.inf)
        z = np.array([a0, math.radians(-3.0), float(e0)])
    else:
        z = np.array([float(start[0]), float(start[1]), controls.elevator])
    z = np.clip(z, lo, hi)
    f = safe(z)
    if f is None:
        raise InputError(f"trim_glide: the start (alpha {math.degrees(z[0]):.3g} deg, elevator "
                         f"{z[2]:.3g}) is outside the aerodynamic data")
    best = [size(f), z.copy()]
    why = "iteration limit"
    for _ in range(maxiter):
        if best[0] < tol:
            why = "converged"
            break
        J = np.empty((3, 3))
        ok = True
        for j in range(3):
            for hstep in ((1e-7, -1e-7) if z[j] + 1e-7 <= hi[j] else (-1e-7,)):
                zp = z.copy()
                zp[j] += hstep
                fp = safe(zp)
                if fp is not None:
                    J[:, j] = (fp - f) / hstep
                    break
            else:
                ok = False
        if not ok:
            why = "on the edge of the aerodynamic data"
            break
        try:
            dz = -np.linalg.solve(J, f)
        except np.linalg.LinAlgError:
            dz = -np.linalg.lstsq(J, f, rcond=None)[0]
        big = np.max(np.abs(dz[:2]))
        if big > 0.2:
            dz *= 0.2 / big
        n0, t = np.linalg.norm(f), 1.0
        for _k in range(10):
            zn = np.clip(z + t * dz, lo, hi)
            fn = safe(zn)
            if fn is not None and np.linalg.norm(fn) < n0:
                break
            t *= 0.5
        else:
            why = "Newton stalled"
            break
        z, f = zn, fn
        if size(f) < best[0]:
            best = [size(f), z.copy()]
    if best[0] >= tol:
        from scipy.optimize import least_squares

        def pen(y):
            fy = safe(y)
            return np.full(3, 1e3) if fy is None else fy
        try:
            sol = least_squares(pen, best[1], bounds=(lo, hi), method="trf",
                                xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=200)
            m = size(safe(sol.x))
            if m < best[0]:
                best = [m, np.array(sol.x, float)]
        except Exception as exc:  # noqa: BLE001 - report, never a traceback from a fallback
            why += f"; least_squares failed: {exc}"
    z = best[1]
    c0 = clamps()
    coef, phys, d = evaluate(z)
    clamped = clamps() - c0
    a, g, e = (float(v) for v in z)
    res = float(np.max(np.abs(coef)))
    de = sim.get("fcs/elevator-pos-rad")
    nz = -d.coefficients[2] * qbar.get_double_value() * ac.S / ac.weight if d.coefficients else float("nan")
    problems = []
    if not res < tol:
        problems.append(f"max residual {res:.3g} >= {tol:g} (coefficient terms; {why})")
    if abs(e) >= 1.0 - 1e-12 and not res < tol:
        problems.append(f"the elevator is at full travel ({e:+.0f}): the glide at {V_fps:g} ft/s "
                        "needs more than the elevator has")
    if clamped:
        problems.append("the aerodynamic lookup clamped at the solution (outside the data)")
    success = not problems
    msg = (f"converged: max residual {res:.2e} < {tol:g}, {nfev[0]} evaluations" if success
           else "did not converge to a glide: " + "; ".join(problems))
    return GlideTrim(success=success, alpha=a, gamma=g, theta=a + g, elevator=e, elevator_rad=de,
                     V=float(V_fps), altitude_ft=h,
                     controls=Controls(controls.aileron, e, controls.rudder),
                     residual_coef=tuple(float(c) for c in coef),
                     residual_phys=tuple(float(c) for c in phys), residual=res,
                     load_factor=float(nz), nfev=nfev[0], message=msg)
