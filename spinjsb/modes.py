"""Modes of the flat spin: eigen-analysis, naming, classical (literal) linearization, tables.

Naming (METHOD.md section 5)
----------------------------
Modes are named from their eigenvectors, never from their position in a list:

* each eigenvector is put in *angle-equivalent* components: an angle as it is, a rate divided
  by |lambda| (a rate of amplitude |lambda| theta belongs to an angle of amplitude theta), a
  velocity perturbation as the angle it turns the velocity by (6-DOF);
* its **yaw share** is the part of the squared norm in (r, chi) (6-DOF: r), its **pitch-roll
  share** the part in (p, q, alpha', phi) (6-DOF: p, q, alpha, beta, theta, phi -- beta
  because on the helix beta ~ phi sin alpha'; the airspeed change dV/V is the rest);
* C is the oscillatory mode with the largest yaw share; A and B are the two remaining modes
  with the largest pitch-roll share (oscillatory ones first), A the higher frequency; any other
  root is named by its kind and rank ('real-1', 'osc-1', ...).

Eigenvectors are normalized as in the study: the largest *angle* component is set to 1
(magnitude 1, phase 0) and every other component carries its magnitude and phase relative to it.

Classical linearization (METHOD.md section 6)
---------------------------------------------
The moment equations are linearized by hand in dimensional derivatives per unit inertia,
taken from the aerodynamic model by central differences *at constant body rates* (p, q, r),
alpha, beta and airspeed, and split into the part that comes through the rotary-balance
lookup (subscript RB, through lambda_ss = Omega_ss b/2V with Omega_ss = omega . V_hat) and the
part that comes through the oscillatory terms (osc, through p_osc = p - Omega_ss cos a cos b,
...).  This is the trap of section 6 made explicit: a change of alpha at fixed p, q, r moves
Omega_ss (so the RB lookup) and the oscillatory rates, and both are inside X_alpha here.
Derivatives of the rotary data *at constant spin rate* would not be the derivatives of the
model that JSBSim flies; they are not used.  The angle derivatives with respect to the spin
angles follow by the chain rule through the exact helix geometry
(X_phi = X_alpha d alpha/d phi + X_beta d beta/d phi, ...), the gyroscopic terms from
-omega x (J omega) and the kinematic rows from the exact analytic derivative of
``frames.spin_angle_rates``.  The literal 3-DOF matrix then equals the numerical one to
finite-difference accuracy (tests/test_modes.py shows it).

References
----------
M. B. Tischler and J. B. Barlow, "Dynamic Analysis of the Flat Spin Mode of a General Aviation
Aircraft", Journal of Aircraft (early 1980s): Tables 2-4 and Fig. 2 (layout of the tables and
the Argand diagrams here).
"""
from __future__ import annotations

import cmath
import math
from dataclasses import dataclass, field

import numpy as np

from . import frames as fr
from .errors import ConvergenceError, InputError
from .linearize import (DEFAULT_STEP, LinearModel, X3_NAMES, X3_UNITS, X6_NAMES, _x3_trim,
                        helical_state, linearize_3dof, linearize_6dof, step_study)

__all__ = [
    "Mode", "modes_of", "name_by_match", "normalize_eigenvector", "DimensionalDerivatives",
    "classical_derivatives", "classical_3dof", "ModalAnalysis", "analyze_modes",
    "format_modes_table", "format_coefficient_table", "format_eigenvector_table",
    "format_derivative_table", "format_modes_tables", "MODEL_NAMES", "PerturbationCheck", "perturbation_check",
    "fit_mode",
]

MODEL_NAMES = ("3dof-numerical", "3dof-classical", "2dof", "1dof", "double-pole", "6dof-numerical")

# groups of states used for naming, by model state names
_YAW = {"r", "chi"}
_ANGLES = {"alpha_p", "chi", "phi", "theta", "alpha", "beta"}


# =========================================================================== modes
@dataclass(frozen=True)
class Mode:
    """One root (an oscillatory pair counts once) of a linear model.

    Attributes
    ----------
    name : str              'A', 'B', 'C' or 'real-1', 'osc-1', ...
    eigenvalue : complex    sigma + j omega [1/s], omega >= 0
    eigenvector : tuple of complex   normalized (largest angle component = 1), empty if none
    x_names : tuple of str
    yaw_share, pitch_roll_share : float   parts of the angle-equivalent squared norm
    """

    name: str
    eigenvalue: complex
    eigenvector: tuple = ()
    x_names: tuple = ()
    yaw_share: float = float("nan")
    pitch_roll_share: float = float("nan")

    @property
    def sigma(self) -> float:
        """Real part [1/s]."""
        return float(self.eigenvalue.real)

    @property
    def omega(self) -> float:
        """Damped frequency [rad/s] (0 for a real root)."""
        return float(abs(self.eigenvalue.imag))

    @property
    def omega_n(self) -> float:
        """Natural frequency |lambda| [rad/s]."""
        return float(abs(self.eigenvalue))

    @property
    def zeta(self) -> float:
        """Damping ratio -sigma/omega_n [-] (negative: unstable)."""
        wn = self.omega_n
        return -self.sigma / wn if wn > 0 else float("nan")

    @property
    def oscillatory(self) -> bool:
        return self.omega > 1e-9 * max(1.0, self.omega_n)

    @property
    def period(self) -> float:
        """2 pi / omega [s] (inf for a real root)."""
        return 2 * math.pi / self.omega if self.oscillatory else math.inf

    @property
    def t_half(self) -> float:
        """Time to half amplitude ln2/(-sigma) [s]; nan if not decaying."""
        return math.log(2) / -self.sigma if self.sigma < 0 else float("nan")

    @property
    def t_double(self) -> float:
        """Time to double amplitude ln2/sigma [s]; nan if not growing."""
        return math.log(2) / self.sigma if self.sigma > 0 else float("nan")

    def component(self, name: str) -> complex:
        """Normalized eigenvector component of a state."""
        return self.eigenvector[self.x_names.index(name)]

    def to_dict(self) -> dict:
        """The JSON layout of ``spinjsb modes --json``: mode, real, imag, zeta, omega_n."""
        return {"mode": self.name, "real": _num(self.sigma), "imag": _num(self.omega),
                "zeta": _num(self.zeta), "omega_n": _num(self.omega_n)}


def _num(x):
    x = float(x)
    return x if math.isfinite(x) else None


def normalize_eigenvector(vec, x_names, angle_names=None) -> np.ndarray:
    """Scale a complex eigenvector so its largest angle component is exactly 1.

    Parameters
    ----------
    vec : array_like of complex
    x_names : sequence of str
    angle_names : set of str, optional   which states are angles (default alpha_p, chi, phi,
        theta, alpha, beta: those present)

    Returns
    -------
    ndarray of complex   ``vec / vec[k]`` with k the angle of largest magnitude (if the model
    has no angle state, the largest component)
    """
    v = np.asarray(vec, dtype=complex)
    names = angle_names if angle_names is not None else _ANGLES
    idx = [i for i, n in enumerate(x_names) if n in names] or list(range(len(v)))
    k = max(idx, key=lambda i: abs(v[i]))
    if abs(v[k]) == 0:
        raise InputError("normalize_eigenvector: zero vector")
    return v / v[k]


def _angle_equivalent(vec, x_names, x_units, lam, model_meta):
    """Components of an eigenvector in angle-equivalent units (see the module docstring)."""
    mag = max(abs(lam), 1e-12)
    out = {}
    for c, n, u in zip(vec, x_names, x_units):
        if u == "rad/s":
            out[n] = c / mag
        elif u == "rad":
            out[n] = c
    if "u" in x_names and "w" in x_names:
        u0, v0, w0 = (model_meta.get("x0_uvw") or (1.0, 0.0, 0.0))
        du, dv, dw = (vec[x_names.index(k)] for k in ("u", "v", "w"))
        V = math.sqrt(u0 * u0 + v0 * v0 + w0 * w0)
        out["alpha"] = (u0 * dw - w0 * du) / (u0 * u0 + w0 * w0)
        out["beta"] = (dv - v0 * (u0 * du + v0 * dv + w0 * dw) / V ** 2) / math.hypot(u0, w0)
        out["V"] = (u0 * du + v0 * dv + w0 * dw) / V ** 2
    return out


def modes_of(model: LinearModel, names: dict | None = None) -> tuple:
    """The modes of a linear model, named from their eigenvectors.

    Parameters
    ----------
    model : LinearModel
    names : dict, optional   override of the naming: {'A': index of eigenvalue, ...}; for tests

    Returns
    -------
    tuple of Mode, named ones first in the order A, B, C, then the others
    """
    ev, V = np.linalg.eig(model.A)
    scale = max(1.0, float(np.max(np.abs(ev)))) if ev.size else 1.0
    meta = dict(model.meta)
    if "u" in model.x_names:
        meta["x0_uvw"] = tuple(model.x0[model.index(k)] for k in ("u", "v", "w"))
    cand = []
    used = np.zeros(ev.size, dtype=bool)
    for i in np.argsort(-ev.imag):
        if used[i]:
            continue
        lam = ev[i]
        used[i] = True
        if abs(lam.imag) > 1e-9 * scale:
            # mark the conjugate
            j = min((k for k in range(ev.size) if not used[k]), key=lambda k: abs(ev[k] - lam.conjugate()),
                    default=None)
            if j is not None:
                used[j] = True
            lam = complex(lam.real, abs(lam.imag))
            vec = V[:, i] if ev[i].imag > 0 else V[:, i].conj()
        else:
            lam = complex(lam.real, 0.0)
            vec = V[:, i].real.astype(complex)
        ae = _angle_equivalent(vec, model.x_names, model.x_units, lam, meta)
        tot = sum(abs(c) ** 2 for k, c in ae.items()) or 1.0
        if "u" in model.x_names:      # 6-DOF: attitude in 3-2-1 angles, air data derived
            # beta counts as pitch-roll: on the helix beta ~ phi sin(alpha') (METHOD.md s. 3)
            yaw_set, pr_set = {"r"}, {"p", "q", "alpha", "beta", "theta", "phi"}
        else:
            yaw_set, pr_set = _YAW, {"p", "q", "alpha_p", "phi"}
        ys = sum(abs(c) ** 2 for k, c in ae.items() if k in yaw_set) / tot
        ps = sum(abs(c) ** 2 for k, c in ae.items() if k in pr_set) / tot
        cand.append([lam, normalize_eigenvector(vec, model.x_names), ys, ps])
    named = {}
    if names is not None:
        for nm, i in names.items():
            named[nm] = i
    else:
        osc = [i for i, c in enumerate(cand) if abs(c[0].imag) > 1e-9 * scale]
        has_yaw = any(n in model.x_names for n in ("r", "chi"))
        has_pr = any(n in model.x_names for n in ("p", "q"))
        if has_yaw and osc:
            ic = max(osc, key=lambda i: cand[i][2])
            if cand[ic][2] > cand[ic][3] or not has_pr:
                named["C"] = ic
        if has_pr:
            rest = [i for i in range(len(cand)) if i not in named.values()]
            rest.sort(key=lambda i: (abs(cand[i][0].imag) > 1e-9 * scale, cand[i][3]), reverse=True)
            ab = [i for i in rest[:2] if cand[i][3] >= cand[i][2]]
            ab.sort(key=lambda i: -abs(cand[i][0].imag))
            for nm, i in zip(("A", "B"), ab):
                named[nm] = i
    out = []
    for nm in ("A", "B", "C"):
        if nm in named:
            lam, vec, ys, ps = cand[named[nm]]
            out.append(Mode(nm, lam, tuple(vec), tuple(model.x_names), float(ys), float(ps)))
    others = [i for i in range(len(cand)) if i not in named.values()]
    others.sort(key=lambda i: -abs(cand[i][0]))
    count = {"real": 0, "osc": 0}
    for i in others:
        lam, vec, ys, ps = cand[i]
        kind = "osc" if abs(lam.imag) > 1e-9 * scale else "real"
        count[kind] += 1
        out.append(Mode(f"{kind}-{count[kind]}", lam, tuple(vec), tuple(model.x_names), float(ys), float(ps)))
    return tuple(out)


def _air_coordinates(model: LinearModel, mode: Mode, geometry=None) -> np.ndarray:
    """A mode's eigenvector in coordinates both the 3-DOF and the 6-DOF model have:
    (p, q, r) / |lambda|, alpha, beta [rad]."""
    v = np.asarray(mode.eigenvector)
    lam = max(mode.omega_n, 1e-12)
    n = model.x_names
    rates = [v[n.index(k)] / lam for k in ("p", "q", "r")]
    if "u" in n:
        u0, v0, w0 = (model.x0[n.index(k)] for k in ("u", "v", "w"))
        du, dv, dw = (v[n.index(k)] for k in ("u", "v", "w"))
        V = math.sqrt(u0 * u0 + v0 * v0 + w0 * w0)
        da = (u0 * dw - w0 * du) / (u0 * u0 + w0 * w0)
        db = (dv - v0 * (u0 * du + v0 * dv + w0 * dw) / V ** 2) / math.hypot(u0, w0)
    else:
        ang = np.array([v[n.index(k)] for k in ("alpha_p", "chi", "phi")])
        da, db = geometry @ ang
    return np.array(rates + [da, db], dtype=complex)


def name_by_match(modes, model: LinearModel, ref_modes, ref_model: LinearModel, geometry,
                  min_mac: float = 0.5) -> tuple:
    """Rename the modes of ``model`` after the reference model's named modes (A, B, C) whose
    eigenvectors they match best, by the modal assurance criterion
    MAC = |v1^H v2|^2 / (|v1|^2 |v2|^2) in the shared coordinates (p, q, r)/|lambda|,
    alpha, beta (greedy, best pair first; a MAC below ``min_mac`` leaves a mode unnamed).
    Used for the 6-DOF model, whose extra translational roots lie among A and B in frequency.
    """
    refs = [m for m in ref_modes if m.name in ("A", "B", "C")]
    X = [_air_coordinates(model, m) for m in modes]
    R = [_air_coordinates(ref_model, m, geometry) for m in refs]
    pairs = []
    for i, x in enumerate(X):
        for j, y in enumerate(R):
            if not modes[i].oscillatory and refs[j].oscillatory:
                continue
            mac = abs(np.vdot(x, y)) ** 2 / (np.vdot(x, x).real * np.vdot(y, y).real + 1e-300)
            pairs.append((mac, i, j))
    pairs.sort(reverse=True)
    names, used_i, used_j = {}, set(), set()
    for mac, i, j in pairs:
        if i in used_i or j in used_j or mac < min_mac:
            continue
        names[i] = refs[j].name
        used_i.add(i)
        used_j.add(j)
    from dataclasses import replace
    out = [replace(m, name=names[i]) for i, m in enumerate(modes) if i in names]
    out.sort(key=lambda m: m.name)
    rest = [m for i, m in enumerate(modes) if i not in names]
    count = {"real": 0, "osc": 0}
    for m in sorted(rest, key=lambda m: -m.omega_n):
        kind = "osc" if m.oscillatory else "real"
        count[kind] += 1
        out.append(replace(m, name=f"{kind}-{count[kind]}"))
    return tuple(out)


# =========================================================================== classical model
_AXES = ("L", "M", "N")
_VARS = ("alpha", "beta", "p", "q", "r")
_SPIN_ANGLES = ("alpha_p", "chi", "phi")


@dataclass(frozen=True)
class DimensionalDerivatives:
    """Dimensional stability derivatives per unit inertia about a steady spin.

    ``values`` maps names to numbers [1/s for rate derivatives, 1/s^2 for angle ones]:

    * ``'L_p_RB'``, ``'L_p_osc'``: rotary-balance and oscillatory parts of (1/Ix) dL/dp at
      constant alpha, beta, V, q, r (with Ixz != 0: primed, the rows of J^-1);
    * ``'L_p_I'``: gyroscopic part, from -omega x (J omega); only for p, q, r;
    * ``'L_alpha_RB'``, ``'L_beta_osc'``, ...: alpha and beta at constant body rates;
    * spin angles: ``'L_phi_RB'`` = L_alpha_RB d alpha/d phi + L_beta_RB d beta/d phi, ...;
    * totals without suffix: ``'L_p'`` = RB + osc + I, ``'M_phi'`` = RB + osc.

    ``geometry`` holds d(alpha, beta)/d(alpha_p, chi, phi) (2x3), ``kinematics`` the 3x6
    Jacobian of the spin-angle rates, ``trim_rates`` (p, q, r) at trim [rad/s].
    """

    values: dict
    geometry: np.ndarray
    kinematics: np.ndarray
    trim_rates: tuple
    qbar: float
    step: float
    aero_kind: str | None = None

    def __getitem__(self, k):
        return self.values[k]

    def parameters(self) -> tuple:
        """Names of the independent pieces the literal 3-DOF matrix is linear in."""
        out = []
        for X in _AXES:
            for y in _VARS:
                out += [f"{X}_{y}_RB", f"{X}_{y}_osc"]
            for y in ("p", "q", "r"):
                out.append(f"{X}_{y}_I")
        return tuple(out)


def _inertia(ac):
    return np.array([[ac.Ixx, 0.0, -ac.Ixz], [0.0, ac.Iyy, 0.0], [-ac.Ixz, 0.0, ac.Izz]])


def _skew(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def geometry_partials(alpha_p, chi, phi, omega, radius, vz):
    """d(alpha, beta)/d(alpha_p, chi, phi) on the helix (exact, analytic).

    With ``C = R1(phi) R3(chi) R2(alpha_p - pi/2)`` and ``v_b = C (0, -Omega R, Vz)``:
    dC/dphi = -[e1 x] C, dC/dchi = -[(R1 e3) x] C, dC/dalpha_p = -[(R1 R3 e2) x] C.

    Returns
    -------
    ndarray (2, 3)  rows alpha, beta; columns alpha_p, chi, phi [rad/rad]
    """
    C = fr.dcm_body_spin(alpha_p, chi, phi)
    vS = np.array([0.0, -omega * radius, vz])
    vb = C @ vS
    R1, R3 = fr.R1(phi), fr.R3(chi)
    axes = (R1 @ R3 @ np.array([0.0, 1.0, 0.0]), R1 @ np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0]))
    u, v, w = vb
    V = float(np.linalg.norm(vb))
    G = np.empty((2, 3))
    for j, e in enumerate(axes):
        du, dv, dw = -_skew(e) @ vb
        G[0, j] = (u * dw - w * du) / (u * u + w * w)
        G[1, j] = (dv - v * (u * du + v * dv + w * dw) / V ** 2) / math.hypot(u, w)
    return G


def kinematics_jacobian(alpha_p, chi, phi, omega, p, q, r):
    """Exact Jacobian of ``frames.spin_angle_rates`` with respect to (p, q, r, alpha_p, chi, phi).

    Returns
    -------
    ndarray (3, 6)  rows alpha_p_dot, chi_dot, phi_dot
    """
    ca, sa = math.cos(alpha_p), math.sin(alpha_p)
    cc, sc = math.cos(chi), math.sin(chi)
    cp, sp = math.cos(phi), math.sin(phi)
    zx, zy, zz = cc * ca, -cp * sc * ca + sp * sa, sp * sc * ca + cp * sa
    # d z / d (alpha_p, chi, phi)
    dzx = (-cc * sa, -sc * ca, 0.0)
    dzy = (cp * sc * sa + sp * ca, -cp * cc * ca, sp * sc * ca + cp * sa)
    dzz = (-sp * sc * sa + cp * ca, sp * cc * ca, cp * sc * ca - sp * sa)
    pr, qr, rr = p - omega * zx, q - omega * zy, r - omega * zz
    A = (qr * cp - rr * sp) / cc
    J = np.zeros((3, 6))
    # rates
    J[0, 1], J[0, 2] = cp / cc, -sp / cc
    J[1, 1], J[1, 2] = sp, cp
    J[2, 0] = 1.0
    J[2, 1], J[2, 2] = -sc * cp / cc, sc * sp / cc
    for k in range(3):
        dq, dr, dp = -omega * dzy[k], -omega * dzz[k], -omega * dzx[k]
        dA = (dq * cp - dr * sp) / cc
        dC = dq * sp + dr * cp
        if k == 2:   # phi
            dA += (-qr * sp - rr * cp) / cc
            dC += qr * cp - rr * sp
        if k == 1:   # chi
            dA += A * sc / cc
        dP = dp - dA * sc - (A * cc if k == 1 else 0.0)
        J[0, 3 + k], J[1, 3 + k], J[2, 3 + k] = dA, dC, dP
    return J


def classical_derivatives(aero, aircraft, trim, qbar: float, step: float = DEFAULT_STEP) -> DimensionalDerivatives:
    """Dimensional derivatives of the aerodynamic model about ``trim`` (see the module doc).

    Parameters
    ----------
    aero : AeroModel        the model the analysis uses (its ``kind`` decides osc on/off)
    aircraft : AircraftData S, b, cbar, inertias, control limits
    trim : TrimLike         alpha_p, chi, phi, omega, radius, vz, controls
    qbar : float            dynamic pressure at the trim [lbf/ft^2]
    step : float            central-difference step [rad, rad/s]
    """
    ap, chi, phi = trim.alpha_p, trim.chi, trim.phi
    om = trim.omega
    u, v, w = fr.helix_body_velocity(ap, chi, phi, om, trim.radius, trim.vz)
    V, alpha, beta = fr.alpha_beta_from_body_velocity(u, v, w)
    p, q, r = fr.spin_body_rates(ap, chi, phi, om)
    ctl = trim.controls
    de = aircraft.deflection_rad("elevator", ctl.elevator)
    dr = aircraft.deflection_rad("rudder", ctl.rudder)
    da = aircraft.deflection_rad("aileron", ctl.aileron)
    D = 180.0 / math.pi
    b = aero.b

    def parts(y):
        a_, b_, p_, q_, r_ = y
        tot = aero.coefficients(a_, b_, V, p_, q_, r_, de, dr, da)[3:]
        ca, sa, cb, sb = math.cos(a_), math.sin(a_), math.cos(b_), math.sin(b_)
        oss = p_ * ca * cb + q_ * sb + r_ * sa * cb
        rb = aero.rotary(a_ * D, oss * b / (2 * V), b_ * D, de * D, dr * D, da * D)[3:]
        return np.array(rb), np.array(tot) - np.array(rb)

    dim = qbar * aircraft.S * np.array([aircraft.b, aircraft.cbar, aircraft.b])
    Jinv = np.linalg.inv(_inertia(aircraft))
    y0 = np.array([alpha, beta, p, q, r])
    vals = {}
    dRB, dOS = np.zeros((3, 5)), np.zeros((3, 5))
    for j, yn in enumerate(_VARS):
        yp, ym = y0.copy(), y0.copy()
        yp[j] += step
        ym[j] -= step
        rp, op = parts(yp)
        rm, om_ = parts(ym)
        dRB[:, j] = Jinv @ (dim * (rp - rm) / (2 * step))
        dOS[:, j] = Jinv @ (dim * (op - om_) / (2 * step))
    wv = np.array([p, q, r])
    J = _inertia(aircraft)
    dG = Jinv @ (-_skew(wv) @ J + _skew(J @ wv))   # d(-w x Jw)/dw
    G = geometry_partials(ap, chi, phi, om, trim.radius, trim.vz)
    for i, X in enumerate(_AXES):
        for j, yn in enumerate(_VARS):
            vals[f"{X}_{yn}_RB"] = float(dRB[i, j])
            vals[f"{X}_{yn}_osc"] = float(dOS[i, j])
        for j, yn in enumerate(("p", "q", "r")):
            vals[f"{X}_{yn}_I"] = float(dG[i, j])
            vals[f"{X}_{yn}"] = float(dRB[i, 2 + j] + dOS[i, 2 + j] + dG[i, j])
        for yn in ("alpha", "beta"):
            vals[f"{X}_{yn}"] = vals[f"{X}_{yn}_RB"] + vals[f"{X}_{yn}_osc"]
        for k, sn in enumerate(_SPIN_ANGLES):
            for part, d in (("RB", dRB), ("osc", dOS)):
                vals[f"{X}_{sn}_{part}"] = float(d[i, 0] * G[0, k] + d[i, 1] * G[1, k])
            vals[f"{X}_{sn}"] = vals[f"{X}_{sn}_RB"] + vals[f"{X}_{sn}_osc"]
    # the study's names for the gyroscopic terms
    vals["L_qI"] = vals["L_q_I"]
    vals["M_pI"] = vals["M_p_I"]
    K = kinematics_jacobian(ap, chi, phi, om, p, q, r)
    return DimensionalDerivatives(vals, G, K, (p, q, r), float(qbar), float(step), getattr(aero, "kind", None))


def literal_matrix(d: DimensionalDerivatives, values: dict | None = None) -> np.ndarray:
    """The 3-DOF state matrix assembled from the derivative pieces (linear in them).

    ``values`` overrides ``d.values`` (the sensitivity analysis perturbs one piece at a time).
    """
    v = d.values if values is None else values
    A = np.zeros((6, 6))
    for i, X in enumerate(_AXES):
        for j, yn in enumerate(("p", "q", "r")):
            A[i, j] = v[f"{X}_{yn}_RB"] + v[f"{X}_{yn}_osc"] + v[f"{X}_{yn}_I"]
        for k in range(3):
            A[i, 3 + k] = sum((v[f"{X}_{yn}_RB"] + v[f"{X}_{yn}_osc"]) * d.geometry[m, k]
                              for m, yn in enumerate(("alpha", "beta")))
    A[3:, :] = d.kinematics
    return A


def classical_3dof(d: DimensionalDerivatives, x0=None) -> LinearModel:
    """The literal 3-DOF model (METHOD.md section 6), states as :func:`linearize_3dof`."""
    A = literal_matrix(d)
    x0 = np.zeros(6) if x0 is None else x0
    return LinearModel(A, X3_NAMES, X3_UNITS, x0, np.zeros(6), "literal", float("nan"), "3dof-classical",
                       {"derivative_step": d.step, "aero_kind": d.aero_kind})


# =========================================================================== the whole analysis
@dataclass(frozen=True)
class ModalAnalysis:
    """Everything ``spinjsb modes`` reports for one trim and one aerodynamic model.

    Attributes
    ----------
    trim : the trim point (TrimResult or any TrimLike with ``to_dict``)
    models : dict   model name -> LinearModel (the 2-DOF and 1-DOF included)
    modes : dict    model name (:data:`MODEL_NAMES`) -> tuple of Mode
    derivatives : DimensionalDerivatives
    quartic : spinjsb.reduced.Quartic         from the 2-DOF matrix
    quartic_literal : spinjsb.reduced.Quartic from the study's literal approximations
    routh : spinjsb.reduced.Routh             of the 2-DOF matrix's quartic
    yaw : spinjsb.reduced.YawModel
    step_study : StepStudy of the 3-DOF numerical linearization
    aero_kind : str
    """

    trim: object
    models: dict
    modes: dict
    derivatives: DimensionalDerivatives
    quartic: object
    quartic_literal: object
    routh: object
    yaw: object
    step_study: object
    aero_kind: str | None = None

    def mode(self, model: str, name: str) -> Mode:
        for m in self.modes[model]:
            if m.name == name:
                return m
        raise KeyError(f"{model} has no mode {name}")

    def to_dict(self) -> dict:
        """The JSON object of ``spinjsb modes --json``."""
        td = self.trim.to_dict() if hasattr(self.trim, "to_dict") else {}
        return {"trim": td,
                "models": {k: [m.to_dict() for m in self.modes[k]] for k in MODEL_NAMES},
                "routh": self.routh.to_dict()}


def analyze_modes(sim, trim, *, step: float = DEFAULT_STEP, study_steps=(1e-3, 1e-4, 1e-5, 1e-6),
                  aircraft=None) -> ModalAnalysis:
    """All the models of METHOD.md sections 5-7 and the 6-DOF check about one trim.

    Parameters
    ----------
    sim : SpinSim, or a callable returning one   with the analysis' aerodynamic model
    trim : TrimLike   a converged trim (``success`` true), for that aerodynamic model
    step : float      central-difference step of the numerical and classical models
    study_steps : sequence of float   steps of the 3-DOF step study (empty: none)
    aircraft : AircraftData, optional  default ``sim.aircraft``

    Raises
    ------
    ConvergenceError  if the trim did not converge (its own message)
    """
    from . import reduced as rd

    if not getattr(trim, "success", True):
        raise ConvergenceError(f"no modes: the trim failed: {getattr(trim, 'message', '')}".rstrip(": "), trim)
    if callable(sim) and not hasattr(sim, "derivatives"):
        sim = sim()
    ac = aircraft or sim.aircraft
    m3 = linearize_3dof(sim, trim, step)
    m6 = linearize_6dof(sim, trim, step)
    sim.derivatives(helical_state(trim, _x3_trim(trim)), trim.controls)
    qbar = sim.get("aero/qbar-psf")
    d = classical_derivatives(sim.aero, ac, trim, qbar, step)
    mc = classical_3dof(d, m3.x0)
    m2 = rd.pitch_roll_2dof(m3)
    quart = rd.quartic_from_matrix(m2.A)
    quart_lit = rd.quartic_literal(d)
    routh = rd.routh(quart)
    modes3 = modes_of(m3)
    yaw = rd.yaw_1dof(d, modes3)
    study = (step_study(lambda h: linearize_3dof(sim, trim, h), tuple(study_steps), step)
             if study_steps else None)
    modes = {
        "3dof-numerical": modes3,
        "3dof-classical": modes_of(mc),
        "2dof": modes_of(m2),
        "1dof": modes_of(yaw.model),
        "double-pole": (Mode("A/B", rd.double_pole(quart)),),
        "6dof-numerical": name_by_match(modes_of(m6), m6, modes3, m3, d.geometry),
    }
    return ModalAnalysis(trim, {"3dof-numerical": m3, "3dof-classical": mc, "2dof": m2, "1dof": yaw.model,
                                "6dof-numerical": m6},
                         modes, d, quart, quart_lit, routh, yaw, study, getattr(sim.aero, "kind", None))


# =========================================================================== tables
def _root(m: Mode | None) -> str:
    if m is None:
        return "-"
    if m.oscillatory:
        return f"{m.sigma:+.3f} ± {m.omega:.3f}j"
    return f"{m.sigma:+.3f}"


def format_modes_table(an: ModalAnalysis) -> str:
    """Roots of every model, laid out as the study's Table 2 (rows models, columns A, B, C),
    followed by damping ratio, natural frequency and time to half/double amplitude."""
    head = f"{'model':<16}" + "".join(f"{'mode ' + n:>24}" for n in ("A", "B", "C"))
    lines = [f"Modes about the steady spin ({an.aero_kind}); roots sigma ± j omega [1/s]", head]
    sub = []
    for k in MODEL_NAMES:
        ms = {m.name: m for m in an.modes[k]}
        if k == "double-pole":
            ms = {"A": ms["A/B"], "B": ms["A/B"]}
        lines.append(f"{k:<16}" + "".join(f"{_root(ms.get(n)):>24}" for n in ("A", "B", "C")))
        for n in ("A", "B", "C"):
            m = ms.get(n)
            if m is not None and (k != "double-pole" or n == "A"):
                th = (f"t1/2 {m.t_half:6.2f} s" if m.sigma < 0 else f"t2 {m.t_double:6.2f} s")
                sub.append(f"  {k:<16} {n if k != 'double-pole' else 'A/B':<4} zeta {m.zeta:+.3f}  "
                           f"omega_n {m.omega_n:6.3f} rad/s  period {m.period:6.2f} s  {th}")
        extra = [m for m in an.modes[k] if m.name not in ("A", "B", "C", "A/B")]
        for m in extra:
            sub.append(f"  {k:<16} {m.name:<7} root {_root(m)}")
    return "\n".join(lines + ["", "damping ratio, natural frequency, time to half (t1/2) or double (t2):"] + sub)


def _oom(x: float) -> str:
    return "0" if x == 0 or not math.isfinite(x) else f"1e{int(math.floor(math.log10(abs(x)))):+d}"


def format_coefficient_table(an: ModalAnalysis) -> str:
    """The quartic's coefficients term by term with orders of magnitude (the study's Table 3),
    the same coefficients from the 2-DOF matrix, and the Routh test."""
    ql, qm = an.quartic_literal, an.quartic
    lines = [f"2-DOF pitch-roll quartic s^4 + a3 s^3 + a2 s^2 + a1 s + a0 ({an.aero_kind})",
             f"{'coefficient / term':<38}{'value':>12}{'order':>8}"]
    for c in ("a3", "a2", "a1", "a0"):
        lines.append(f"{c + ' (literal)':<38}{getattr(ql, c):>12.4g}{_oom(getattr(ql, c)):>8}")
        for t, v in ql.terms[c]:
            lines.append(f"   {t:<35}{v:>12.4g}{_oom(v):>8}")
        lines.append(f"{c + ' (from the 2-DOF matrix)':<38}{getattr(qm, c):>12.4g}{_oom(getattr(qm, c)):>8}")
    r = an.routh
    lines.append(f"{'discriminant a3 a2 a1 - a1^2 - a3^2 a0':<38}{r.discriminant:>12.4g}{_oom(r.discriminant):>8}")
    lines.append(f"Routh: {'stable' if r.stable else 'UNSTABLE'}" + ("" if r.stable else f" ({'; '.join(r.failed)})"))
    y = an.yaw
    lines.append(f"1-DOF yaw: k = phi/chi = {y.k:.4g} (mode C, phase {y.k_phase_deg:+.1f} deg); "
                 f"(N_r)_RB {y.Nr_RB:.4g}, N_r,osc {y.Nr_osc:.4g} 1/s; criterion "
                 f"{'met' if y.stable else 'NOT met'}")
    return "\n".join(lines)


def format_eigenvector_table(modes, title: str = "") -> str:
    """Normalized eigenvectors: magnitude and phase [deg] of each state (the study's Table 4
    / Fig. 2 in numbers)."""
    modes = [m for m in modes if m.eigenvector]
    if not modes:
        return ""
    names = modes[0].x_names
    lines = [title or "Normalized eigenvectors (largest angle = 1): magnitude, phase [deg]",
             f"{'state':<10}" + "".join(f"{m.name:>22}" for m in modes)]
    for i, n in enumerate(names):
        lines.append(f"{n:<10}" + "".join(
            f"{abs(m.eigenvector[i]):>12.4f} {math.degrees(cmath.phase(m.eigenvector[i])):>+8.1f}" for m in modes))
    return "\n".join(lines)


def format_derivative_table(d: DimensionalDerivatives) -> str:
    """The dimensional derivatives by axis and variable: RB, osc, gyroscopic and total."""
    lines = [f"Dimensional derivatives per unit inertia ({d.aero_kind}); rates [1/s], angles [1/s^2]",
             f"{'derivative':<14}{'RB':>12}{'osc':>12}{'gyro':>12}{'total':>12}"]
    for X in _AXES:
        for y in _VARS + _SPIN_ANGLES:
            v = d.values
            g = v.get(f"{X}_{y}_I", 0.0)
            lines.append(f"{X + '_' + y:<14}{v[f'{X}_{y}_RB']:>12.4g}{v[f'{X}_{y}_osc']:>12.4g}"
                         f"{g:>12.4g}{v[f'{X}_{y}']:>12.4g}")
    return "\n".join(lines)


# =========================================================================== JSBSim check
@dataclass(frozen=True)
class PerturbationCheck:
    """A mode's eigenvector flown in JSBSim and the root fitted to the response.

    Attributes
    ----------
    mode : Mode            the predicted mode (3-DOF)
    fitted : complex       sigma + j omega fitted to JSBSim's (p, q, r) [1/s]
    residual : float       rms misfit of the fit relative to the response's rms [-]
    amplitude : float      initial largest angle perturbation [rad]
    duration : float       [s]
    history : TimeHistory
    """

    mode: Mode
    fitted: complex
    residual: float
    amplitude: float
    duration: float
    history: object = None


def fit_mode(t, Y, guesses) -> tuple:
    """Fit y_k(t) = Re(c_k e^(lambda t)) + d_k + e_k t to channels Y (n_t, n_ch), common lambda.

    The offset and the drift absorb the slow roots the unconstrained flight also excites
    (the 6-DOF model has real roots of a few tenths 1/s, seconds against the mode's period).

    For a given lambda the model is linear in (Re c, Im c, d): variable projection, a 2-D
    nonlinear search over (sigma, omega) from each guess; returns (lambda, relative residual).
    """
    from scipy.optimize import least_squares

    t = np.asarray(t, dtype=float)
    Y = np.asarray(Y, dtype=float)
    if Y.ndim == 1:
        Y = Y[:, None]
    Ys = Y / (np.std(Y, axis=0) + 1e-300)

    def resid(x):
        s, w = x
        e = np.exp(s * t)
        B = np.column_stack([e * np.cos(w * t), e * np.sin(w * t), np.ones_like(t), t])
        coef, *_ = np.linalg.lstsq(B, Ys, rcond=None)
        return (B @ coef - Ys).ravel()

    best = None
    for g in guesses:
        sol = least_squares(resid, [g.real, abs(g.imag)], x_scale=[1.0, 1.0])
        if best is None or sol.cost < best.cost:
            best = sol
    rel = math.sqrt(2 * best.cost / Ys.size)
    return complex(best.x[0], best.x[1]), rel


def perturbation_check(sim, trim, mode: Mode, amplitude: float = math.radians(0.5),
                       duration: float | None = None, channels=("p", "q", "r")) -> PerturbationCheck:
    """Fly a small perturbation along a 3-DOF mode's eigenvector in JSBSim and fit its root.

    The initial state is ``x_trim + amplitude * Re(v)`` (v normalized, largest angle 1) on the
    trim helix; JSBSim then flies it unconstrained (6-DOF).  The fit is free: it starts from
    the predicted root and from it scaled by 0.7 and 1.3 and keeps the best.

    Parameters
    ----------
    duration : float, optional   default two periods of the mode (at least 2 s)
    """
    if tuple(mode.x_names) != X3_NAMES:
        raise InputError("perturbation_check: needs a mode of the 3-DOF model")
    x0 = _x3_trim(trim)
    dx = amplitude * np.real(np.asarray(mode.eigenvector))
    T = duration if duration is not None else max(2.0, 2 * mode.period if mode.oscillatory else 2.0)
    sim.initialize(helical_state(trim, x0 + dx), trim.controls)
    th = sim.fly(T, channels=tuple(channels))
    Y = np.column_stack([np.asarray(th[c]) for c in channels])
    lam = mode.eigenvalue
    fitted, rel = fit_mode(th.time, Y, [lam, 0.7 * lam, 1.3 * lam])
    return PerturbationCheck(mode, fitted, rel, float(amplitude), float(T), th)


def format_modes_tables(an: ModalAnalysis) -> str:
    """Everything ``spinjsb modes`` prints without ``--json``: the roots (Table 2 layout), the
    quartic coefficients with orders of magnitude (Table 3), the 3-DOF eigenvectors (Table 4),
    the step study and the dimensional derivatives."""
    parts = [format_modes_table(an), "", format_coefficient_table(an), "",
             format_eigenvector_table(an.modes["3dof-numerical"],
                                      "3-DOF normalized eigenvectors (largest angle = 1): magnitude, phase [deg]")]
    if an.step_study is not None:
        parts += ["", an.step_study.table()]
    parts += ["", format_derivative_table(an.derivatives)]
    return "\n".join(parts)
