"""Rotary-balance and oscillatory aerodynamic data estimated from geometry by strip theory.

The airplane (:mod:`spinjsb.geometry`) is split into strips: wing and horizontal tail along the
span, vertical tail along its height, fuselage along its length.  For a rotary-balance condition
(alpha, beta, spin parameter lambda) the body turns at omega = Omega V_hat about the velocity
vector, Omega = 2 V lambda / b, and each strip moves through the air at

    u = V V_hat + omega x r        (body axes; the air velocity relative to the strip is -u)

Forces on each strip follow from its local velocity; they are summed into forces and moments
about the c.g. and made nondimensional with qbar = rho V^2 / 2, S, b (Cl, Cn) and cbar (Cm).
The estimate is V- and rho-independent: everything is computed at V = 1, rho = 1.

Section model (lifting surfaces)
--------------------------------
Local angle alpha_l = atan2(u.e_n, u.e_c) with e_c the strip's forward chord direction and e_n
its normal (down for wing and tail, right for the fin); the spanwise velocity component is
ignored (independence principle) and the in-plane dynamic pressure q_l = rho |u_inplane|^2 / 2
is used.

* attached flow (|alpha| below the section stall angle): lift coefficient a sin(alpha) cos(alpha)
  normal to the local velocity with the lifting-line slope a = 2 pi AR / (AR + 2), plus a
  section drag ``section_cd0``; centre of pressure at 25 % chord;
* separated flow (``section_model = "viterna"``, the default): the post-stall model of Viterna
  and Corrigan (NASA CP-2230, 1982), written as the normal force it implies.  Viterna's lift and
  drag from stall to 90 deg,

      CL = CDmax/2 sin(2 a) + A2 cos(a)^2 / sin(a),     CD = CDmax sin(a)^2 + B2 cos(a),
      A2 = (CLs - CDmax sin(as) cos(as)) sin(as) / cos(as)^2,
      B2 = (CDs - CDmax sin(as)^2) / cos(as),

  give the normal force  CN = CL cos a + CD sin a = CDmax sin a + A2 cos(a)^3 / sin a
  + B2 sin a cos a.  The stall point (as, CLs, CDs) is the section's own attached-flow model at
  its stall angle (CLs = a sin(as) cos(as), CDs = ``section_cd0``), so the normal force is
  continuous at stall.  CDmax is the strip's CN90 (below): Viterna's own aspect-ratio fit
  CDmax = 1.11 + 0.018 AR is a fit to the same finite-plate data (1.220 against 1.222 for the
  wing at AR 6.1; 1.17 against 1.19 for the tail), and using CN90 keeps CN(90 deg) equal to the
  flat-plate value that the crossflow damping derivatives use.  What changes against the plate's
  sin(a): a finite-aspect-ratio surface loses normal force to tip relief mostly near 90 deg, so
  between about 30 and 60 deg it keeps a much larger fraction of CN90 than sin(a) (Viterna:
  0.79 CN90 at 45 deg against 0.71, 0.76 at 30 deg against 0.50 for the wing), as measured on
  finite flat plates and stalled wings (Hoerner, *Fluid-Dynamic Lift*, 1975, ch. 3).  Beyond
  90 deg (flow from the trailing edge) the curve is mirrored, CN(a) = CN(180 deg - a), as for a
  plate; inside 180 deg - as (nearly reversed flow) it falls linearly to zero at 180 deg.
  Viterna's chordwise force, (A2 - B2) cos(a)^2, is NOT used: it is a by-product of matching the
  stall point, while post-stall section data show a resultant nearly normal to the chord
  (Hoerner); the separated strips carry no chordwise force, as before.
  ``section_model = "flat_plate"`` restores the earlier CN90 sin(alpha), CN90 from the plate's
  aspect ratio (normal flat plates, White, *Fluid Mechanics*, Table 7.3, after Hoerner);
* separated flow, both models: no chordwise force; centre of pressure 0.5 - 0.2 cos(alpha) of
  the chord from the leading edge (0.5 at 90 deg, 0.4 at 60 deg: the Fage and Johansen
  flat-plate measurements, as summarized by Hoerner, *Fluid-Dynamic Drag*, 1965, ch. 3);
* between stall and stall + ``stall_blend_deg`` the two are blended with a cos^2 weight.

Controls (elevator, rudder, ailerons) change the angle of the strips they lie on:
alpha + tau delta, with the thin-airfoil flap effectiveness tau (Glauert) in attached flow and
``control_effectiveness_stalled`` x (flap chord fraction) in separated flow.

Fuselage
--------
Crossflow drag on each station: force -rho/2 CDc d |u_c| u_c with u_c = (u_y, u_z) the
crossflow velocity and d the width projected on it.  Plus the explicit **pro-spin side force**
of the fuselage cross-section: at small crossflow angles eta = atan2(u_y, u_z) (flow from below),
sections with rounded bottom corners carry a side force in the direction of their own lateral
motion, the opposite of crossflow drag (Polhamus' measurements of rounded-corner sections at
supercritical Reynolds numbers; Bihrle and Barnhart, and Pamadi and Taylor, model it the same way
in their spin prediction).  Here the section side force coefficient is

    dCy = C_pro sin(pi eta / eta_end)  for |eta| < eta_end, 0 beyond,

per unit width, and C_pro (``fuselage_prospin_cy``) is the main calibration constant.  Over the
wing chord the fuselage carries no crossflow force (the wing strips run through the fuselage, as
the reference area does).  An axial drag coefficient ``fuselage_cd_axial`` on the frontal area
acts along body x.

Tail shielding (configuration four)
-----------------------------------
At high alpha the horizontal tail's wake covers the vertical tail above it.  The wake is taken
between two lines from the horizontal tail, in the plane of symmetry: from its leading edge at
alpha + ``wake_spread_deg`` and from its trailing edge at alpha - ``wake_spread_deg``, measured up
from the aft body axis.  At alpha = 45 deg with the default 15 deg spread these are the 60 deg and
30 deg lines of the classic spin-tunnel tail-design criterion (Neihouse, Klinar and Scher, NASA
TR R-57, 1960).  The fraction of each fin strip's chord in that region works at the dynamic
pressure ratio ``wake_q_ratio``.

Oscillatory derivatives
-----------------------
The fully separated ("crossflow") estimate of Tischler and Barlow: each element of the wing and
horizontal tail (strips split into ``n_chord`` chordwise elements) carries a normal force
rho/2 CN90 u_n |u_n| dA, the fuselage its crossflow drag; derivatives of Cl and Cm with respect to
p b/2V and q cbar/2V by central differences at (alpha, beta = 0, no rotation).  ``Cnr`` (vertical
tail crossflow rho/2 CN90 |u_c| u_y dA with the wake shielding, plus fuselage) only with
``include_nr_osc=True``; the other derivatives are zero, as in the study.

References
----------
Viterna, L. A., and Corrigan, R. D., "Fixed pitch rotor performance of large horizontal axis wind
turbines", DOE/NASA Workshop on Large Horizontal Axis Wind Turbines (Cleveland, 1981), NASA
CP-2230 (1982), pp. 69-85.
Hoerner, S. F., and Borst, H. V., *Fluid-Dynamic Lift*, 1975, ch. 3 (stalled wings and plates).
Tischler, M. B., and Barlow, J. B., "Dynamic analysis of the flat spin mode of a general aviation
aircraft", J. Aircraft (1982).
Pamadi, B. N., and Taylor, L. W., "Estimation of aerodynamic forces and moments on a steadily
spinning airplane", J. Aircraft 21 (1984).
Bihrle, W., and Barnhart, B., "Spin prediction techniques", J. Aircraft 20 (1983).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from pathlib import Path

import numpy as np

from .aerodata import COEFFS, make_database, write_database
from .aircraft import load_aircraft
from .errors import InputError
from .geometry import Geometry, load_geometry
from .paths import DEFAULT_AIRCRAFT, aircraft_dir

__all__ = [
    "EstimatorConstants", "CONSTANT_RANGES", "DEFAULT_CONSTANTS", "CALIBRATION_ALTITUDE_FT",
    "ALPHA_DEG", "LAMBDA", "BETA_DEG", "CONTROL_SETTINGS_DEG",
    "flat_plate_cn90", "separated_cn", "SECTION_MODELS", "rotary_coefficients", "oscillatory_derivatives",
    "estimate_database", "write_bundled", "provenance_text", "calibrate",
]

_D2R = math.pi / 180.0

#: Altitude of the calibration [ft]: the feasibility estimate's ISA altitude at which the strip
#: model's tail-dominated Cm matches the inertia pitching moment (AIRCRAFT-DATA.md notes).
CALIBRATION_ALTITUDE_FT = 6000.0

# Tabulation grid.  alpha every 2 deg over 0..90 plus 75 (asked for by the brief); lambda the
# study's -0.9..0.9 in 0.05; beta the study's +-10 deg in 5 deg steps.
ALPHA_DEG = tuple(sorted(set(float(a) for a in range(0, 91, 2)) | {75.0}))
LAMBDA = tuple(round(-0.9 + 0.05 * i, 2) for i in range(37))
BETA_DEG = (-10.0, -5.0, 0.0, 5.0, 10.0)
#: Control settings tabulated as increments [deg]: the limits of spinjsb.aircraft and one
#: intermediate point each (increments are interpolated linearly in deflection).
CONTROL_SETTINGS_DEG = {
    "elevator": (-25.0, -10.0, 15.0),
    "rudder": (-25.0, -10.0, 10.0, 25.0),
    "aileron": (-20.0, 20.0),
}


@dataclass(frozen=True)
class EstimatorConstants:
    """Physical constants of the strip estimate (see :data:`CONSTANT_RANGES` for the plausible
    range of each and where it comes from).

    Attributes
    ----------
    fuselage_prospin_cy : float
        C_pro, peak pro-spin side-force coefficient of a fuselage section at small crossflow
        angle [-, per unit width].  CALIBRATED (yaw balance).
    htail_factor : float
        Normal force of the horizontal tail in the airplane over that of the isolated plate:
        dynamic-pressure ratio times fuselage interference [-].  CALIBRATED (pitch balance).
    fuselage_cd_crossflow : float
        Section crossflow drag coefficient of the fuselage [-].
    prospin_end_deg : float
        Crossflow angle where the pro-spin side force ends [deg].
    wake_q_ratio : float
        Dynamic-pressure ratio in the horizontal tail's wake at the vertical tail [-].
    wake_spread_deg : float
        Half-angle of the horizontal tail's wake [deg].
    stall_blend_deg : float
        Width of the attached-to-separated blend above the section stall angle [deg].
    section_cd0 : float
        Section profile drag in attached flow [-].
    fuselage_cd_axial : float
        Fuselage axial drag coefficient on its frontal area [-].
    control_effectiveness_stalled : float
        Multiplier of the flap chord fraction giving the angle change of a stalled strip per
        unit flap deflection [-].
    section_model : {'viterna', 'flat_plate'}
        Separated-flow section normal force: Viterna and Corrigan (default) or CN90 sin(alpha).
    n_span, n_tail, n_fin, n_fuselage, n_chord : int
        Strips per wing semi-span, per horizontal-tail semi-span, on the fin, fuselage stations,
        and chordwise elements for the crossflow derivatives.
    """

    fuselage_prospin_cy: float = 0.6354
    htail_factor: float = 1.1691
    fuselage_cd_crossflow: float = 1.1
    prospin_end_deg: float = 40.0
    wake_q_ratio: float = 0.2
    wake_spread_deg: float = 15.0
    stall_blend_deg: float = 10.0
    section_cd0: float = 0.01
    fuselage_cd_axial: float = 0.1
    control_effectiveness_stalled: float = 1.0
    section_model: str = "viterna"
    n_span: int = 30
    n_tail: int = 12
    n_fin: int = 12
    n_fuselage: int = 40
    n_chord: int = 10


#: name -> (low, high, why) for each physical constant.
CONSTANT_RANGES = {
    "fuselage_prospin_cy": (0.2, 0.8, "CALIBRATED to the yaw balance (lambda = 0.60).  Rounded-corner "
                            "sections at supercritical Reynolds number show reversed (pro-spin) side-force "
                            "coefficients of a few tenths up to order one at small crossflow angles (Polhamus, "
                            "NASA TR R-29, 1959; used the same way by Bihrle and Barnhart); with this model "
                            "below about 0.35 the flat spin is gone (the equilibrium moves below alpha 55 deg)."),
    "htail_factor": (0.85, 1.25, "CALIBRATED to the pitch balance (alpha = 72.0 deg).  In a flat spin the "
                     "low horizontal tail is out of the wing's wake (it leaves upward): dynamic-pressure "
                     "ratio about 1.  Body-tail interference raises the normal force of a surface mounted "
                     "on a body (K_T(B) + K_B(T) of about 1.2 at the tail's body-width/span ratio 0.11 in "
                     "slender-body theory, Pitts, Nielsen and Kaattari, NACA Rep. 1307, 1957; the crossflow "
                     "accelerated round the tail cone); blockage by the fuselage lowers it."),
    "fuselage_cd_crossflow": (0.8, 1.2, "Crossflow drag of rounded rectangular sections (Hoerner, Fluid-Dynamic "
                              "Drag, ch. 3: about 1.2 for a circle at subcritical Re, less for rounded "
                              "corners); 1.1 as in the project's feasibility estimate."),
    "prospin_end_deg": (30.0, 60.0, "Crossflow angle range of the side-force reversal of rounded-corner "
                        "sections (Polhamus); not calibrated."),
    "wake_q_ratio": (0.0, 0.5, "Dynamic pressure behind a stalled plate is a small fraction of the free "
                     "stream; 0.2 assumed, not calibrated."),
    "wake_spread_deg": (10.0, 20.0, "15 deg reproduces the 60/30 deg wake lines of the spin-tunnel tail "
                        "criterion at alpha 45 deg (NASA TR R-57)."),
    "stall_blend_deg": (5.0, 15.0, "Post-stall drop of a thick cambered section spreads over about 10 deg."),
    "section_cd0": (0.006, 0.015, "Profile drag of NACA 6-series sections in the drag bucket (Abbott and "
                    "von Doenhoff)."),
    "fuselage_cd_axial": (0.05, 0.2, "Axial drag of a light-airplane fuselage with cowling and cabin on its "
                          "frontal area (Hoerner, ch. 13); only matters at low alpha."),
    "control_effectiveness_stalled": (0.5, 1.5, "A deflected flap on a stalled plate changes its projected "
                                      "angle by about the flap chord fraction times the deflection; "
                                      "assumed 1, not calibrated."),
}

DEFAULT_CONSTANTS = EstimatorConstants()


# --------------------------------------------------------------------------- section data
# Normal flat plates, drag coefficient against aspect ratio (White, Fluid Mechanics, Table 7.3,
# after Hoerner): AR 1 -> 1.18, 5 -> 1.20, 10 -> 1.30, 20 -> 1.50, infinite -> 2.0 (at AR 1000).
_CN90_AR = (1.0, 5.0, 10.0, 20.0, 1000.0)
_CN90_VAL = (1.18, 1.20, 1.30, 1.50, 2.0)


def flat_plate_cn90(aspect_ratio: float) -> float:
    """Normal-force coefficient of a flat plate normal to the flow [-] at ``aspect_ratio``
    (linear interpolation of White's Table 7.3; 1.18 below AR 1)."""
    return float(np.interp(aspect_ratio, _CN90_AR, _CN90_VAL))


SECTION_MODELS = ("viterna", "flat_plate")


def separated_cn(alpha, cn90, slope, stall, cd0, model: str = "viterna"):
    """Separated-flow section normal-force coefficient [-] (module docstring).

    Parameters
    ----------
    alpha : array_like   local angle of attack [rad], any value (wrapped to -pi..pi)
    cn90 : array_like    normal-force coefficient at 90 deg (Viterna's CDmax) [-]
    slope : array_like   attached lift slope [1/rad] (stall point CLs = slope sin(as) cos(as))
    stall : array_like   stall angle as [rad]
    cd0 : float          section drag at stall CDs [-]
    model : {'viterna', 'flat_plate'}

    Returns
    -------
    ndarray   CN, odd in alpha; CN(90 deg) = cn90.
    """
    a = np.asarray(alpha, dtype=float)
    if model == "flat_plate":
        return cn90 * np.sin(a)
    if model != "viterna":
        raise InputError(f"section_model {model!r}: choose one of {', '.join(SECTION_MODELS)}")
    a = np.angle(np.exp(1j * a))                     # wrap to -pi..pi
    t = np.abs(a)
    th = np.minimum(t, np.pi - t)                    # mirrored about 90 deg
    ss, cs = np.sin(stall), np.cos(stall)
    cls = slope * ss * cs
    a2 = (cls - cn90 * ss * cs) * ss / cs ** 2
    b2 = (cd0 - cn90 * ss * ss) / cs
    thc = np.maximum(th, stall)
    st, ct = np.sin(thc), np.cos(thc)
    cn = cn90 * st + a2 * ct ** 3 / st + b2 * st * ct
    cn_stall = cn90 * ss + a2 * cs ** 3 / ss + b2 * ss * cs
    cn = np.where(th >= stall, cn, cn_stall * th / stall)   # below stall only as a blend partner
    return np.sign(a) * cn


def _lift_slope(aspect_ratio: float) -> float:
    """Lifting-line lift-curve slope 2 pi AR / (AR + 2) [1/rad] (thin section, elliptic loading)."""
    return 2.0 * math.pi * aspect_ratio / (aspect_ratio + 2.0)


def _flap_tau(cf: float) -> float:
    """Thin-airfoil flap effectiveness d(alpha_0)/d(delta) of a plain flap of chord ratio cf."""
    if cf <= 0:
        return 0.0
    th = math.acos(2.0 * min(cf, 1.0) - 1.0)
    return 1.0 - (th - math.sin(th)) / math.pi


# --------------------------------------------------------------------------- strips
_CTRL_INDEX = {"elevator": 0, "rudder": 1, "aileron": 2}


@dataclass(frozen=True)
class _Strips:
    r_le: np.ndarray      # (N, 3) leading-edge point of the strip at its span centre [ft]
    e_c: np.ndarray       # (N, 3) forward chord direction
    e_n: np.ndarray       # (N, 3) normal
    chord: np.ndarray     # (N,)
    width: np.ndarray     # (N,) span width of the strip [ft]
    cn90: np.ndarray
    slope: np.ndarray     # attached lift slope [1/rad]
    stall: np.ndarray     # stall angle [rad]
    q_eff: np.ndarray     # static dynamic-pressure ratio
    ctrl: np.ndarray      # control index, -1 none
    ctrl_sign: np.ndarray
    tau_att: np.ndarray
    tau_st: np.ndarray
    fin: np.ndarray       # bool: shielded by the horizontal tail's wake
    surface: np.ndarray   # 0 wing, 1 horizontal tail, 2 vertical tail
    # fuselage stations
    f_r: np.ndarray       # (M, 3)
    f_w: np.ndarray
    f_h: np.ndarray
    f_dx: np.ndarray
    f_area: float
    # horizontal tail for the shielding
    ht_le_x: float
    ht_te_x: float
    ht_z: float
    has_ht: bool


def _mirror_pairs(right: dict) -> dict:
    """Right-wing strip arrays plus their exact mirror images (left wing)."""
    out = {}
    for k, v in right.items():
        v = np.asarray(v)
        if k in ("r_le", "e_n", "e_c"):
            m = v.copy()
            m[:, 1] = -m[:, 1]
            out[k] = np.concatenate([v, m])
        elif k == "ctrl_sign":
            out[k] = np.concatenate([v, v * right["_mirror_sign"]])
        elif k == "_mirror_sign":
            continue
        else:
            out[k] = np.concatenate([v, v])
    return out


def _surface(n, semi_span, c_root, c_tip, le_x, z, dihedral_rad, cn90, slope, stall_rad, q_eff,
             ctrl, ctrl_sign_right, mirror_sign, cf_of_eta, surface_id):
    """Strips of a symmetric surface (right half, then mirrored)."""
    eta = (np.arange(n) + 0.5) / n
    y = eta * semi_span
    dy = semi_span / n
    chord = c_root + (c_tip - c_root) * eta
    cd, sd = math.cos(dihedral_rad), math.sin(dihedral_rad)
    r_le = np.stack([np.full(n, le_x), y, z - y * math.tan(dihedral_rad)], axis=1)
    e_c = np.tile([1.0, 0.0, 0.0], (n, 1))
    e_n = np.tile([0.0, sd, cd], (n, 1))
    cf = np.array([cf_of_eta(e) for e in eta])
    has = cf > 0
    right = dict(
        r_le=r_le, e_c=e_c, e_n=e_n, chord=chord, width=np.full(n, dy / cd),
        cn90=np.full(n, cn90), slope=np.full(n, slope), stall=np.full(n, stall_rad),
        q_eff=np.full(n, q_eff), ctrl=np.where(has, ctrl, -1),
        ctrl_sign=np.where(has, ctrl_sign_right, 0.0),
        tau_att=np.array([_flap_tau(c) for c in cf]), tau_st=cf.copy(),
        fin=np.zeros(n, bool), surface=np.full(n, surface_id),
        _mirror_sign=mirror_sign,
    )
    return _mirror_pairs(right)


def _build_strips(geom: Geometry, k: EstimatorConstants) -> _Strips:
    w = geom.wing
    parts = []
    stall_w = w.stall_alpha_deg * _D2R
    ail = (lambda e: w.aileron_chord_fraction if w.aileron_inner_eta <= e <= w.aileron_outer_eta else 0.0)
    # Ailerons: a right-roll command (positive) puts the right aileron trailing edge UP, i.e. a
    # negative (trailing-edge-down positive) deflection on the right strips, positive on the left.
    parts.append(_surface(k.n_span, 0.5 * w.span_ft, w.root_chord_ft, w.tip_chord_ft, w.le_x_ft, w.z_ft,
                          w.dihedral_deg * _D2R, flat_plate_cn90(w.aspect_ratio), _lift_slope(w.aspect_ratio),
                          stall_w, 1.0, _CTRL_INDEX["aileron"], -1.0, -1.0, ail, 0))
    ht = geom.horizontal_tail
    if ht is not None:
        cf = ht.elevator_chord_fraction
        parts.append(_surface(k.n_tail, 0.5 * ht.span_ft, ht.root_chord_ft, ht.tip_chord_ft, ht.le_x_ft, ht.z_ft,
                              0.0, flat_plate_cn90(ht.aspect_ratio), _lift_slope(ht.aspect_ratio),
                              stall_w, k.htail_factor, _CTRL_INDEX["elevator"], 1.0, 1.0,
                              lambda e: cf, 1))
    vt = geom.vertical_tail
    if vt is not None:
        n = k.n_fin
        eta = (np.arange(n) + 0.5) / n
        chord = vt.root_chord_ft + (vt.tip_chord_ft - vt.root_chord_ft) * eta
        x_le = vt.root_le_x_ft + (vt.tip_le_x_ft - vt.root_le_x_ft) * eta
        z = vt.root_z_ft - vt.height_ft * eta
        cf = vt.rudder_chord_fraction
        # Rudder trailing edge right (positive) is a deflection toward +e_n (= +y): like a
        # trailing-edge-down flap on a surface whose normal is down.
        parts.append(dict(
            r_le=np.stack([x_le, np.zeros(n), z], axis=1), e_c=np.tile([1.0, 0.0, 0.0], (n, 1)),
            e_n=np.tile([0.0, 1.0, 0.0], (n, 1)), chord=chord, width=np.full(n, vt.height_ft / n),
            cn90=np.full(n, flat_plate_cn90(vt.aspect_ratio)), slope=np.full(n, _lift_slope(vt.aspect_ratio)),
            stall=np.full(n, stall_w), q_eff=np.ones(n),
            ctrl=np.full(n, _CTRL_INDEX["rudder"] if cf > 0 else -1), ctrl_sign=np.full(n, 1.0 if cf > 0 else 0.0),
            tau_att=np.full(n, _flap_tau(cf)), tau_st=np.full(n, cf), fin=np.ones(n, bool),
            surface=np.full(n, 2)))
    cat = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    cat["tau_st"] = cat["tau_st"] * k.control_effectiveness_stalled

    f = geom.fuselage
    if f is not None:
        xs = np.asarray(f.x_ft)[::-1]          # increasing
        m = k.n_fuselage
        edges = np.linspace(xs[0], xs[-1], m + 1)
        xm = 0.5 * (edges[:-1] + edges[1:])
        wm = np.interp(xm, xs, np.asarray(f.width_ft)[::-1])
        hm = np.interp(xm, xs, np.asarray(f.height_ft)[::-1])
        zm = np.interp(xm, xs, np.asarray(f.zc_ft)[::-1])
        dx = np.diff(edges)
        # Over the wing root chord the wing strips carry the crossflow (no double counting).
        w_te = w.le_x_ft - w.root_chord_ft
        lo = np.clip(edges[:-1], w_te, w.le_x_ft)
        hi = np.clip(edges[1:], w_te, w.le_x_ft)
        dx = dx - (hi - lo)
        f_r = np.stack([xm, np.zeros(m), zm], axis=1)
        f_area = f.frontal_area_ft2
    else:
        f_r, wm, hm, dx, f_area = np.zeros((0, 3)), np.zeros(0), np.zeros(0), np.zeros(0), 0.0
    return _Strips(
        **cat, f_r=f_r, f_w=wm, f_h=hm, f_dx=dx, f_area=f_area,
        ht_le_x=ht.le_x_ft if ht else 0.0, ht_te_x=(ht.le_x_ft - ht.root_chord_ft) if ht else 0.0,
        ht_z=ht.z_ft if ht else 0.0, has_ht=ht is not None)


def _shield_factor(s: _Strips, alpha, k: EstimatorConstants):
    """Dynamic-pressure factor (K, N) of every strip from the horizontal tail's wake (1 for
    strips that are not fin strips)."""
    K, N = alpha.shape[0], s.chord.shape[0]
    out = np.ones((K, N))
    if not s.has_ht or not s.fin.any():
        return out
    idx = np.nonzero(s.fin)[0]
    h = s.ht_z - s.r_le[idx, 2]                     # height above the tail [ft], > 0 above
    x_le = s.r_le[idx, 0]
    x_te = x_le - s.chord[idx]
    spread = k.wake_spread_deg * _D2R
    th_le = alpha[:, None] + spread
    th_te = alpha[:, None] - spread
    with np.errstate(divide="ignore", invalid="ignore"):
        x_fwd = s.ht_le_x - h[None, :] / np.tan(th_le)
        x_aft = np.where(th_te > 0, s.ht_te_x - h[None, :] / np.tan(np.maximum(th_te, 1e-12)), -np.inf)
    ov = np.minimum(x_le[None, :], x_fwd) - np.maximum(x_te[None, :], x_aft)
    frac = np.clip(ov / s.chord[idx][None, :], 0.0, 1.0)
    frac = np.where(h[None, :] > 0, frac, 0.0)
    out[:, idx] = 1.0 - (1.0 - k.wake_q_ratio) * frac
    return out


def _vhat(alpha, beta):
    ca, sa, cb, sb = np.cos(alpha), np.sin(alpha), np.cos(beta), np.sin(beta)
    return np.stack([ca * cb, sb, sa * cb], axis=-1)


def _strip_loads(s: _Strips, alpha, beta, omega, defl, k: EstimatorConstants):
    """Total force and moment (K, 3) at V = 1, rho = 1 of the rotary-balance strip model.

    alpha, beta (K,) [rad]; omega (K, 3) body angular velocity [rad per unit length, V = 1];
    defl (K, 3) elevator, rudder, aileron [rad]."""
    vh = _vhat(alpha, beta)
    r_mid = s.r_le - 0.5 * s.chord[:, None] * s.e_c
    u = vh[:, None, :] + np.cross(omega[:, None, :], r_mid[None, :, :])
    uc = np.einsum("knj,nj->kn", u, s.e_c)
    un = np.einsum("knj,nj->kn", u, s.e_n)
    al = np.arctan2(un, uc)
    q = 0.5 * (uc * uc + un * un)
    d = np.where(s.ctrl[None, :] >= 0, defl[:, np.maximum(s.ctrl, 0)] * s.ctrl_sign[None, :], 0.0)
    a_att = al + s.tau_att[None, :] * d
    a_st = al + s.tau_st[None, :] * d
    x = (np.abs(a_att) - s.stall[None, :]) / (k.stall_blend_deg * _D2R)
    wgt = np.where(x <= 0, 1.0, np.where(x >= 1, 0.0, np.cos(0.5 * np.pi * np.clip(x, 0, 1)) ** 2))
    cl = s.slope[None, :] * np.sin(a_att) * np.cos(a_att)
    ca_, sa_ = np.cos(al), np.sin(al)
    cn_sep = separated_cn(a_st, s.cn90[None, :], s.slope[None, :], s.stall[None, :], k.section_cd0,
                          k.section_model)
    cn = wgt * (cl * ca_ + k.section_cd0 * sa_) + (1.0 - wgt) * cn_sep
    ct = wgt * cl * sa_ - k.section_cd0 * ca_
    xcp = wgt * 0.25 + (1.0 - wgt) * (0.5 - 0.2 * ca_)
    qa = q * s.q_eff[None, :] * _shield_factor(s, alpha, k) * (s.chord * s.width)[None, :]
    F = qa[..., None] * (-cn[..., None] * s.e_n[None] + ct[..., None] * s.e_c[None])
    r_app = s.r_le[None] - (xcp * s.chord[None, :])[..., None] * s.e_c[None]
    force = F.sum(axis=1)
    moment = np.cross(r_app, F).sum(axis=1)

    if s.f_r.shape[0]:
        uf = vh[:, None, :] + np.cross(omega[:, None, :], s.f_r[None, :, :])
        uy, uz = uf[..., 1], uf[..., 2]
        vc = np.sqrt(uy * uy + uz * uz)
        eta = np.arctan2(uy, uz)
        dproj = s.f_w[None, :] * np.abs(np.cos(eta)) + s.f_h[None, :] * np.abs(np.sin(eta))
        drag = 0.5 * k.fuselage_cd_crossflow * dproj * s.f_dx[None, :] * vc
        end = k.prospin_end_deg * _D2R
        g = np.where(np.abs(eta) < end, np.sin(np.pi * eta / end), 0.0)
        fy = -drag * uy + 0.5 * vc * vc * k.fuselage_prospin_cy * g * s.f_w[None, :] * s.f_dx[None, :]
        fz = -drag * uz
        Ff = np.stack([np.zeros_like(fy), fy, fz], axis=-1)
        force = force + Ff.sum(axis=1)
        moment = moment + np.cross(np.broadcast_to(s.f_r[None], Ff.shape), Ff).sum(axis=1)
        ux = vh[:, 0]
        force[:, 0] += -0.5 * k.fuselage_cd_axial * s.f_area * ux * np.abs(ux)
    return force, moment


def _coefficients(force, moment, ref):
    S, b, c = ref
    qS = 0.5 * S
    return np.stack([force[:, 0] / qS, force[:, 1] / qS, force[:, 2] / qS,
                     moment[:, 0] / (qS * b), moment[:, 1] / (qS * c), moment[:, 2] / (qS * b)], axis=-1)


def _ref(reference):
    return float(reference.S), float(reference.b), float(reference.cbar)


def rotary_coefficients(geometry: Geometry, reference, alpha_deg, lambda_, beta_deg=0.0, *,
                        elevator_deg=0.0, rudder_deg=0.0, aileron_deg=0.0,
                        constants: EstimatorConstants = DEFAULT_CONSTANTS, _strips=None):
    """Strip estimate of the six rotary-balance coefficients.

    Parameters
    ----------
    geometry : Geometry
    reference : object with ``S`` [ft^2], ``b`` [ft], ``cbar`` [ft]  (e.g. AircraftData)
    alpha_deg, lambda_, beta_deg : array_like, broadcast together
        Angle of attack [deg], spin parameter Omega b / 2V [-] (Omega > 0 right spin), sideslip [deg].
    elevator_deg, rudder_deg, aileron_deg : array_like
        Deflections [deg] (spinjsb.aircraft conventions), broadcast with the above.
    constants : EstimatorConstants

    Returns
    -------
    ndarray, shape broadcast + (6,)
        CX, CY, CZ, Cl, Cm, Cn (body axes, moments about the c.g.).
    """
    arrs = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in
                                 (alpha_deg, lambda_, beta_deg, elevator_deg, rudder_deg, aileron_deg)))
    shape = arrs[0].shape
    a, lam, bt, de, dr, da = (x.ravel() for x in arrs)
    s = _strips if _strips is not None else _build_strips(geometry, constants)
    ref = _ref(reference)
    out = np.empty((a.size, 6))
    chunk = 1500
    for i in range(0, a.size, chunk):
        sl = slice(i, i + chunk)
        al, be = a[sl] * _D2R, bt[sl] * _D2R
        om = (2.0 * lam[sl] / ref[1])[:, None] * _vhat(al, be)
        defl = np.stack([de[sl], dr[sl], da[sl]], axis=1) * _D2R
        F, M = _strip_loads(s, al, be, om, defl, constants)
        out[sl] = _coefficients(F, M, ref)
    return out.reshape(shape + (6,))


# --------------------------------------------------------------------------- crossflow derivatives
def _crossflow_loads(s: _Strips, alpha, omega, k: EstimatorConstants, include_fin: bool):
    """Force and moment (K, 3) of the fully separated crossflow model at beta = 0, V = 1."""
    vh = _vhat(alpha, np.zeros_like(alpha))
    nc = k.n_chord
    frac = (np.arange(nc) + 0.5) / nc
    sel = (s.surface < 2) | (include_fin & (s.surface == 2))
    idx = np.nonzero(sel)[0]
    r = (s.r_le[idx, None, :] - (frac[None, :, None] * s.chord[idx, None, None]) * s.e_c[idx, None, :]).reshape(-1, 3)
    en = np.repeat(s.e_n[idx], nc, axis=0)
    dA = np.repeat(s.chord[idx] * s.width[idx] / nc, nc)
    cn90 = np.repeat(s.cn90[idx] * s.q_eff[idx], nc)
    isfin = np.repeat(s.surface[idx] == 2, nc)
    shield = np.repeat(_shield_factor(s, alpha, k)[:, idx], nc, axis=1)
    u = vh[:, None, :] + np.cross(omega[:, None, :], r[None])
    un = np.einsum("knj,nj->kn", u, en)
    # lifting surfaces: normal force ~ u_n |u_n|; fin: crossflow-plane speed |(u_y, u_z)| times u_y
    vcf = np.sqrt(u[..., 1] ** 2 + u[..., 2] ** 2)
    mag = np.where(isfin[None, :], vcf * un, np.abs(un) * un)
    F = (-0.5 * cn90 * dA)[None, :, None] * (mag * shield)[..., None] * en[None]
    force = F.sum(axis=1)
    moment = np.cross(np.broadcast_to(r[None], F.shape), F).sum(axis=1)
    if s.f_r.shape[0]:
        uf = vh[:, None, :] + np.cross(omega[:, None, :], s.f_r[None])
        uy, uz = uf[..., 1], uf[..., 2]
        vc = np.sqrt(uy * uy + uz * uz)
        eta = np.arctan2(uy, uz)
        dproj = s.f_w[None, :] * np.abs(np.cos(eta)) + s.f_h[None, :] * np.abs(np.sin(eta))
        drag = 0.5 * k.fuselage_cd_crossflow * dproj * s.f_dx[None, :] * vc
        Ff = np.stack([np.zeros_like(uy), -drag * uy, -drag * uz], axis=-1)
        force = force + Ff.sum(axis=1)
        moment = moment + np.cross(np.broadcast_to(s.f_r[None], Ff.shape), Ff).sum(axis=1)
    return force, moment


def oscillatory_derivatives(geometry: Geometry, reference, alpha_deg, *,
                            constants: EstimatorConstants = DEFAULT_CONSTANTS, include_nr_osc=False,
                            _strips=None) -> dict:
    """Crossflow (fully separated) estimates of the oscillatory damping derivatives.

    Parameters
    ----------
    geometry : Geometry
    reference : object with ``S``, ``b``, ``cbar``
    alpha_deg : array_like   angles of attack [deg] (beta = 0, no rotation)
    include_nr_osc : bool    also estimate Cnr (vertical tail and fuselage crossflow)

    Returns
    -------
    dict
        ``Clp`` = dCl/d(p b/2V), ``Cmq`` = dCm/d(q cbar/2V) [and ``Cnr`` = dCn/d(r b/2V)], each an
        array over ``alpha_deg``.  Central differences of a model quadratic in the rates, so
        exact to round-off.
    """
    a = np.atleast_1d(np.asarray(alpha_deg, dtype=float)) * _D2R
    s = _strips if _strips is not None else _build_strips(geometry, constants)
    S, b, c = _ref(reference)
    h = 1e-6                                 # nondimensional rate step (model quadratic in rates)
    out = {}
    for name, axis, length, ref_len, coef in (("Clp", 0, b, b, 3), ("Cmq", 1, c, c, 4), ("Cnr", 2, b, b, 5)):
        if name == "Cnr" and not include_nr_osc:
            continue
        vals = []
        for sign in (1.0, -1.0):
            om = np.zeros((a.size, 3))
            om[:, axis] = sign * h * 2.0 / length       # rate giving rate*length/(2V) = h at V = 1
            F, M = _crossflow_loads(s, a, om, constants, include_fin=(name == "Cnr"))
            vals.append(_coefficients(F, M, (S, b, c))[:, coef])
        out[name] = (vals[0] - vals[1]) / (2.0 * h)
    return out


# --------------------------------------------------------------------------- data base
def estimate_database(geometry: Geometry | None = None, aircraft=None, constants: EstimatorConstants = DEFAULT_CONSTANTS,
                      include_nr_osc: bool = False, *, alpha_deg=ALPHA_DEG, lambda_=LAMBDA, beta_deg=BETA_DEG,
                      control_settings=None):
    """Estimate the full rotary-balance and oscillatory data base from geometry.

    Parameters
    ----------
    geometry : Geometry, optional    default: the bundled airplane's geometry file
    aircraft : AircraftData, optional   reference S, b, cbar; default: the bundled airplane
    constants : EstimatorConstants
    include_nr_osc : bool   add the estimated Cnr (default off, as in the study)
    alpha_deg, lambda_, beta_deg : sequence   tabulation grid [deg, -, deg]
    control_settings : dict, optional   control -> deflections [deg]; default CONTROL_SETTINGS_DEG

    Returns
    -------
    AeroDatabase
    """
    geometry = geometry if geometry is not None else load_geometry()
    aircraft = aircraft if aircraft is not None else load_aircraft()
    settings = CONTROL_SETTINGS_DEG if control_settings is None else control_settings
    s = _build_strips(geometry, constants)
    A, L, B = np.meshgrid(np.asarray(alpha_deg, float), np.asarray(lambda_, float), np.asarray(beta_deg, float),
                          indexing="ij")
    rot = rotary_coefficients(geometry, aircraft, A, L, B, constants=constants, _strips=s)
    rotary = {c: rot[..., i] for i, c in enumerate(COEFFS)}
    A2, L2 = np.meshgrid(np.asarray(alpha_deg, float), np.asarray(lambda_, float), indexing="ij")
    base = rotary_coefficients(geometry, aircraft, A2, L2, 0.0, constants=constants, _strips=s)
    increments = {}
    for ctl, defls in settings.items():
        if ctl not in _CTRL_INDEX:
            raise InputError(f"unknown control {ctl!r}")
        increments[ctl] = {}
        for d in defls:
            kw = {f"{ctl}_deg": d}
            val = rotary_coefficients(geometry, aircraft, A2, L2, 0.0, constants=constants, _strips=s, **kw)
            inc = val - base
            increments[ctl][float(d)] = {c: inc[..., i] for i, c in enumerate(COEFFS)}
    osc = oscillatory_derivatives(geometry, aircraft, alpha_deg, constants=constants,
                                  include_nr_osc=include_nr_osc, _strips=s)
    return make_database(
        name=f"{geometry.name} (strip-theory estimate)",
        provenance=_short_provenance(constants, include_nr_osc),
        alpha_deg=alpha_deg, lambda_=lambda_, beta_deg=beta_deg, rotary=rotary, increments=increments,
        osc_alpha_deg=alpha_deg, oscillatory=osc,
        reference={"span_ft": aircraft.b, "chord_ft": aircraft.cbar, "area_ft2": aircraft.S, "cg_mac": 0.255},
    )


def _short_provenance(k: EstimatorConstants, include_nr_osc: bool) -> str:
    return ("ESTIMATED FROM GEOMETRY by strip theory (spinjsb.estimate), not wind-tunnel data: "
            + ("post-stall section normal force of Viterna and Corrigan (NASA CP-2230, 1982; CDmax = flat-plate "
               "CN90) on wing and tails, " if k.section_model == "viterna" else
               "stalled flat-plate normal force CN90 sin(alpha) on wing and tails, ")
            + "fuselage crossflow drag "
            f"(CDc {k.fuselage_cd_crossflow:g}) plus a pro-spin fuselage side force "
            f"(C_pro {k.fuselage_prospin_cy:g}, calibrated), horizontal-tail efficiency "
            f"{k.htail_factor:g} (calibrated), vertical tail shielded by the horizontal tail's wake "
            f"(q ratio {k.wake_q_ratio:g}); calibrated only to the published equilibrium-spin result "
            f"alpha 72.0 deg, lambda 0.60 (Tischler and Barlow) at ISA {CALIBRATION_ALTITUDE_FT:g} ft. "
            "Oscillatory Clp, Cmq by the fully separated crossflow method"
            + ("; Cnr estimated (vertical tail and fuselage crossflow)." if include_nr_osc else
               "; other derivatives zero as in the study.")
            + " Geometry: aircraft/lowwing_t4/geometry.xml; see PROVENANCE.md.")


def _section_lines(k: EstimatorConstants) -> list:
    if k.section_model == "flat_plate":
        return [
            "  the flat-plate normal force CN90 sin(alpha_local) (CN90 from aspect ratio, White Table 7.3",
            "  after Hoerner), no chordwise force (`section_model = \"flat_plate\"`).",
        ]
    return [
        "  the post-stall section model of Viterna and Corrigan (L. A. Viterna and R. D. Corrigan,",
        "  \"Fixed pitch rotor performance of large horizontal axis wind turbines\", NASA CP-2230, 1982)",
        "  as the normal force it implies, CN = CDmax sin a + A2 cos(a)^3 / sin a + B2 sin a cos a with",
        "  A2 = (CLs - CDmax sin as cos as) sin as / cos(as)^2 and B2 = (CDs - CDmax sin(as)^2) / cos as;",
        "  the stall point is the attached model's own (as 16 deg, CLs = a sin as cos as with the",
        "  lifting-line slope, CDs = `section_cd0`), so CN is continuous at stall; mirrored about 90 deg",
        "  beyond it (flow from the trailing edge); no chordwise force (post-stall resultants are",
        "  nearly normal to the chord, Hoerner). CDmax is the flat-plate CN90 from aspect ratio (White",
        "  Table 7.3 after Hoerner): Viterna's own fit 1.11 + 0.018 AR is a fit to the same plate data",
        "  (1.220 against 1.222 for the wing), and CN90 keeps CN(90 deg) equal to the value the",
        "  crossflow damping derivatives use (`section_model = \"viterna\"`, the default).",
    ]


def _history_lines(k: EstimatorConstants) -> list:
    if k.section_model != "viterna":
        return []
    return [
        "## History of the section model",
        "",
        "1. First estimate: separated-flow normal force of a flat plate, CN90 sin(alpha_local), with",
        "   the same two calibrated constants (fuselage_prospin_cy 0.6344, htail_factor 1.165 gave the",
        "   graphical point alpha 72.0 deg, lambda 0.60). The full 6-DOF trim had no steady spin: it",
        "   stalled near alpha 67 deg, lambda 0.50, beta -7 deg, chi 11 deg with Cl and Cn residuals",
        "   of about 0.007. At the graphical point the rotary rolling moment was Cl = -0.039 (left",
        "   wing +0.136, right wing -0.174): roll damping of the p = Omega cos(alpha) part of the",
        "   rotation, which the inertia moment (Iy - Iz) q r can balance only with wing tilt and",
        "   sideslip that upset the yaw balance.",
        "2. The section model was changed on physical grounds, not to move the 6-DOF trim. In the flat",
        "   spin the advancing (left) wing's strips work at alpha_local 43..72 deg, the retreating",
        "   wing's at 72..101 deg. sin(alpha) makes a surface lose 29 % of its 90-deg normal force at",
        "   45 deg and 50 % at 30 deg, while stalled sections and finite plates keep a much flatter",
        "   normal force between about 30 and 90 deg (the tip relief that lowers CN90 from about 2 in",
        "   two dimensions to 1.2 at AR 6 acts mostly near 90 deg). The Viterna-Corrigan model, the",
        "   standard post-stall extrapolation, gives 0.79 CN90 at 45 deg and 0.76 at 30 deg. The",
        "   plate therefore over-predicted the difference between the two wings' normal forces, i.e.",
        "   the wing's roll damping in the spin (dCl/dlambda at alpha 72 deg, lambda 0.6: -0.076 with",
        "   the plate, -0.025 with Viterna; Cl there -0.039 -> -0.028).",
        "3. The calibration was redone with `calibrate()` against the graphical point only (alpha",
        "   72.0 deg, lambda 0.60, ISA 6000 ft): fuselage_prospin_cy 0.6344 -> "
        f"{k.fuselage_prospin_cy:g}, htail_factor",
        f"   1.165 -> {k.htail_factor:g}, both inside their ranges. htail_factor still has to exceed",
        "   1.05 (Viterna's normal force at 60..85 deg is slightly below the plate's), so its range",
        "   stays 0.85 .. 1.25. The 6-DOF trim was not a target, and nothing was adjusted after it.",
        "4. Result at the time of the change: the 6-DOF trim now converges (residual about 1e-14), but",
        "   to a steep spin, alpha 46.9 deg, lambda 0.375, beta -8 deg, chi 6.7 deg, R 2.1 ft, not to the",
        "   flat spin near the graphical point. What is left in the estimate: the rotary Cl is still",
        "   anti-spin (-0.028 at the graphical point), and the fuselage pro-spin side force gives",
        "   Cn_beta of about +0.002 per deg, so the sideslip of the helix and of the wing tilt that the",
        "   roll balance needs takes yawing moment away; lambda and with it the pitch-balance alpha",
        "   fall along a continuous branch of solutions to the steep spin. (Diagnosis only, not applied:",
        "   with Cl raised by 0.028 in the trim equations the trim sits at alpha 67 deg; with the",
        "   fuselage's Cn_beta also removed, at alpha 71 deg, lambda 0.59.)",
        "",
    ]


def provenance_text(constants: EstimatorConstants = DEFAULT_CONSTANTS, geometry: Geometry | None = None) -> str:
    """The PROVENANCE.md text that goes beside the bundled data base."""
    from .equilibrium import equilibrium_spin  # local: equilibrium does not import estimate
    k = constants
    lines = [
        "# Provenance of aero_database.xml",
        "",
        "Written by `spinjsb.estimate.write_bundled()` (command line: `spinjsb estimate-aero`). Do not edit by",
        "hand: a test regenerates the file and compares it with the committed copy.",
        "",
        "## What it is",
        "",
        "The rotary-balance tables (CX, CY, CZ, Cl, Cm, Cn over alpha 0..90 deg, lambda -0.9..0.9,",
        "beta -10..10 deg, neutral controls), control increments (elevator, rudder, aileron, at beta 0)",
        "and oscillatory derivatives of the NASA low-wing research airplane, tail configuration four,",
        "c.g. at 25.5 % m.a.c. They are **estimated from geometry by strip theory**. They are NOT the",
        "study's rotary-balance measurements, which are not available here. A user who owns measured",
        "data writes them in the same format and passes that file instead.",
        "",
        "Axes and units: body axes (CX forward, CY right, CZ down), moments about the c.g.; Cl and Cn on",
        "the span b = 24.46 ft, Cm on the chord 4.00 ft, area 98.11 ft^2 (NASA TM-86309, Table I).",
        "alpha and beta in degrees, lambda = Omega b / 2V. Oscillatory derivatives per unit p b/2V,",
        "q cbar/2V, r b/2V.",
        "",
        "## Method (spinjsb/estimate.py, module docstring, has the details)",
        "",
        "* Geometry: `aircraft/lowwing_t4/geometry.xml`; each dimension gives its source or how it",
        "  was estimated. The tail geometry of configuration four is estimated (not published here).",
        "* Strips: the body turns at Omega about the velocity vector (rotary balance); each strip",
        "  moves at V V_hat + omega x r. Wing and tails: attached lift below stall; after stall",
    ] + _section_lines(k) + [
        "  Fuselage: crossflow drag plus an explicit pro-spin side force of its rounded",
        "  cross-section at small crossflow angles. Vertical tail: dynamic pressure reduced in the",
        "  horizontal tail's wake (lines at alpha +- 15 deg from the tail's edges; the 60/30 deg lines of",
        "  the spin-tunnel criterion at alpha 45 deg). Controls: angle changes of the strips they lie on.",
        "* Oscillatory derivatives: fully separated crossflow estimates of Clp and Cmq (normal force",
        "  proportional to the square of the local normal velocity). Cnr and the cross terms are zero",
        "  (as in the study); `estimate_database(..., include_nr_osc=True)` adds an estimated Cnr.",
        "",
        "## Constants",
        "",
        "| constant | value | plausible range | source / why |",
        "|---|---|---|---|",
    ]
    for f in fields(EstimatorConstants):
        if f.name in CONSTANT_RANGES:
            lo, hi, why = CONSTANT_RANGES[f.name]
            lines.append(f"| `{f.name}` | {getattr(k, f.name):g} | {lo:g} .. {hi:g} | {why} |")
    lines += [
        "",
        f"Discretization: {k.n_span} strips per wing semi-span, {k.n_tail} per horizontal-tail semi-span,",
        f"{k.n_fin} on the fin, {k.n_fuselage} fuselage stations, {k.n_chord} chordwise elements (crossflow",
        "derivatives).",
        "",
        "## Calibration",
        "",
        "Only two constants are calibrated, `fuselage_prospin_cy` (sets the yaw balance, hence",
        "lambda) and `htail_factor` (sets the pitch balance, hence alpha), and only against the",
        "published equilibrium-spin-technique result of Tischler and Barlow: alpha 72.0 deg,",
        f"lambda 0.60 (pro-spin controls: elevator full up, rudder full right, ailerons neutral), at ISA",
        f"{CALIBRATION_ALTITUDE_FT:g} ft (the study's test altitude is not available; {CALIBRATION_ALTITUDE_FT:g} ft is where the",
        "feasibility estimate's tail-dominated Cm meets the inertia moment). `spinjsb.estimate.calibrate()`",
        "reproduces the values. Nothing else in the study is a target.",
        "",
    ]
    try:
        from .aerodata import AeroModel
        db = estimate_database(geometry, constants=constants)
        r = equilibrium_spin(AeroModel(db, kind="rotary"), altitude_ft=CALIBRATION_ALTITUDE_FT)
        if r.success:
            lines += [
                "Equilibrium spin technique on this data base (spinjsb.equilibrium):",
                "",
                f"alpha {r.alpha_deg:.2f} deg, lambda {r.lambda_:.3f}, V {r.v_fps:.1f} ft/s, Omega {r.omega_rad_s:.2f} rad/s,",
                f"Vz {r.vz_fps:.1f} ft/s, R {r.radius_ft:.2f} ft at {r.altitude_ft:g} ft ISA.",
                "",
            ]
        else:
            lines += [f"Equilibrium spin technique on this data base: {r.message}", ""]
    except Exception as exc:  # noqa: BLE001 - the provenance must still be writable
        lines += [f"(equilibrium not evaluated: {exc})", ""]
    lines += _history_lines(k)
    lines += [
        "## Known limitations",
        "",
        "* Strip theory ignores interference between components (except the tail shielding), the",
        "  spanwise flow on the wing, and Reynolds-number effects other than the pro-spin side force.",
        "* Control deflections act only as strip-angle changes; that probably understates control",
        "  power at flat-spin angles.",
        "* At low alpha the attached-flow model is rough; the crossflow damping derivatives vanish at",
        "  alpha = 0 (they are meant for separated flow).",
        "",
    ]
    return "\n".join(lines)


def write_bundled(out_dir=None, *, constants: EstimatorConstants = DEFAULT_CONSTANTS,
                  geometry: Geometry | None = None, aircraft=None) -> tuple:
    """Write ``aero_database.xml`` and ``PROVENANCE.md`` into ``out_dir``.

    Parameters
    ----------
    out_dir : path, optional   default ``aircraft/lowwing_t4/aero`` of the package
    constants, geometry, aircraft : as for :func:`estimate_database`

    Returns
    -------
    (Path, Path)   the data base file and the provenance file
    """
    out = Path(out_dir) if out_dir is not None else aircraft_dir() / DEFAULT_AIRCRAFT / "aero"
    out.mkdir(parents=True, exist_ok=True)
    db = estimate_database(geometry, aircraft, constants)
    p_db = write_database(db, out / "aero_database.xml")
    text = provenance_text(constants, geometry)
    p_md = out / "PROVENANCE.md"
    tmp = out / ".PROVENANCE.md.tmp"
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(p_md)
    return p_db, p_md


def calibrate(target_alpha_deg: float = 72.0, target_lambda: float = 0.60, *,
              altitude_ft: float = CALIBRATION_ALTITUDE_FT, start: EstimatorConstants = DEFAULT_CONSTANTS,
              geometry: Geometry | None = None, aircraft=None):
    """Find ``fuselage_prospin_cy`` and ``htail_factor`` that put the equilibrium spin at the
    target (Newton iteration with finite-difference Jacobian on the full data base).

    Returns
    -------
    (EstimatorConstants, EquilibriumResult)
    """
    from .aerodata import AeroModel
    from .equilibrium import equilibrium_spin
    geometry = geometry if geometry is not None else load_geometry()
    aircraft = aircraft if aircraft is not None else load_aircraft()
    settings = {"elevator": (-25.0,), "rudder": (25.0,)}

    def resid(x):
        k = replace(start, fuselage_prospin_cy=float(x[0]), htail_factor=float(x[1]))
        db = estimate_database(geometry, aircraft, k, beta_deg=(-5.0, 0.0, 5.0), control_settings=settings)
        r = equilibrium_spin(AeroModel(db, kind="rotary"), aircraft, altitude_ft=altitude_ft)
        if not r.success:
            return None, r
        return np.array([r.alpha_deg - target_alpha_deg, (r.lambda_ - target_lambda) * 50.0]), r

    x = np.array([start.fuselage_prospin_cy, start.htail_factor])
    for _ in range(12):
        f, r = resid(x)
        if f is None:
            raise InputError(f"calibration: no equilibrium at {x}: {r.message}")
        if np.max(np.abs(f)) < 0.01:
            break
        J = np.empty((2, 2))
        for j, hstep in enumerate((1e-3, 1e-3)):
            xp = x.copy()
            xp[j] += hstep
            fp, _ = resid(xp)
            J[:, j] = (fp - f) / hstep
        x = x - np.linalg.solve(J, f)
    k = replace(start, fuselage_prospin_cy=round(float(x[0]), 4), htail_factor=round(float(x[1]), 4))
    return k, resid([k.fuselage_prospin_cy, k.htail_factor])[1]
