"""Reference frames for spinning flight: Euler sequences, the spin frame and helix geometry.

Frames
------
NED
    Local earth frame: x north, y east, z down.  Treated as inertial (flat, non-rotating
    Earth: Earth rate, 7.3e-5 rad/s, is negligible against spin rates of several rad/s).
Body
    x forward, y out of the right wing, z down; origin at the c.g.
Spin frame S
    z_S vertical, down; x_S horizontal, pointing from the c.g. toward the spin axis;
    y_S = z_S x x_S.  Its heading psi_s (angle of x_S from north, about the NED z axis)
    grows at the spin rate Omega, positive for a right spin (clockwise seen from above):
    ``C_S_ned = R3(psi_s)``.

Matrices
--------
Every matrix here is a **frame rotation** (a direction cosine matrix, DCM), not a vector
rotation: ``C_ba`` maps the components of a fixed vector from frame a to frame b,
``v_b = C_ba @ v_a``, and ``C_ab = C_ba.T``.  The elementary frame rotations are the
standard aerospace ones, e.g. ``R3(psi) = [[c, s, 0], [-s, c, 0], [0, 0, 1]]``.
Their kinematics: ``dC_ba/dt = -[w x] C_ba`` with ``w`` the angular velocity of frame b
relative to frame a, in b components.

Angle sequences
---------------
JSBSim 3-2-1 (psi, theta, phi)
    ``C_body_ned = R1(phi) @ R2(theta) @ R3(psi)``.  Ranges psi in (-pi, pi],
    theta in [-pi/2, pi/2], phi in (-pi, pi].  Singular (gimbal lock) at theta = +-pi/2.
Spin sequence (alpha_p, chi, phi), Tischler and Barlow
    Relative to S: pitch through ``theta_s = alpha_p - pi/2`` (nose down by 90 deg - alpha_p),
    then yaw chi about the new body z axis (nose clockwise, the wing-tilt angle), then roll
    phi about body x (right wing down): ``C_body_S = R1(phi) @ R3(chi) @ R2(alpha_p - pi/2)``.
    alpha_p (alpha') is the angle between the body x axis and the vertical.  Principal ranges
    alpha_p in (-pi/2, 3pi/2], chi in [-pi/2, pi/2], phi in (-pi, pi]; the spin region is
    alpha_p in [0, pi] with small chi and phi.  Singular at chi = +-pi/2, where the pitch and
    the roll turn about the same axis.

Gimbal lock policy (both sequences): the extraction is exact as a *set* of angles everywhere
-- the last angle is fitted to what the first two leave, so DCM -> angles -> DCM reproduces
the matrix to round-off even a hair away from the singularity, where the individual angles
are ill-conditioned.  Only when the singular cosine is below ``GIMBAL_LOCK_TOL`` (1e-13,
i.e. at the singular attitude up to round-off) is the last angle set to exactly 0 and all of
the combined rotation put in the first angle (psi, or alpha_p).  A wider band would break
exactness: at cos(theta) = 1e-9 the roll angle still changes the matrix by ~1e-9 phi.

Helix
-----
In a steady spin the c.g. moves on a helix about the vertical spin axis: radius R, spin rate
Omega, descent speed Vz (> 0 down).  The c.g. sits at ``-R x_S`` from the axis, so its velocity
is ``Omega z_S x (-R x_S) + Vz z_S``, in S components ``(0, -Omega R, Vz)``.  The helix angle,
the angle of the flight path from the vertical, is ``gamma = atan2(Omega R, Vz)``; the study
writes ``atan(Omega R / V)`` with V the total speed, i.e. ``atan(sin gamma)``, which is
``gamma - gamma**3 / 2 + ...``: the two agree beyond first order (to 3e-4 rad at
gamma = 5 deg), and the flat-spin radius makes gamma small anyway.

References
----------
M. B. Tischler and J. B. Barlow, "Dynamic Analysis of the Flat Spin Mode of a General
Aviation Aircraft", Journal of Aircraft (early 1980s): the spin Euler sequence and the
first-order constrained sideslip ``beta = -chi cos alpha' + phi sin alpha' - gamma``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "GIMBAL_LOCK_TOL",
    "R1",
    "R2",
    "R3",
    "dcm_from_euler321",
    "euler321_from_dcm",
    "dcm_spin_ned",
    "dcm_body_spin",
    "spin_angles_from_dcm",
    "euler321_from_spin",
    "spin_from_euler321",
    "helix_angle",
    "helix_velocity_ned",
    "helix_body_velocity",
    "spin_body_rates",
    "spin_angle_rates",
    "alpha_beta_from_body_velocity",
    "velocity_unit_vector",
    "sideslip_small_angle",
    "SteadySpinState",
    "steady_spin_state",
]

GIMBAL_LOCK_TOL = 1e-13
"""Below this value of the singular cosine (cos theta, or cos chi) the last angle is set to 0."""

_PI = math.pi
_TWO_PI = 2.0 * math.pi


def _wrap_pi(a: float) -> float:
    """Wrap an angle [rad] into (-pi, pi]."""
    if a > _PI or a <= -_PI:
        a = math.remainder(a, _TWO_PI)
        if a <= -_PI:
            a += _TWO_PI
    return a


# --------------------------------------------------------------------- elementary rotations
def R1(a: float) -> np.ndarray:
    """Elementary frame rotation about axis 1 (x).

    Parameters
    ----------
    a : float
        Rotation angle [rad], positive right-handed about x.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``[[1, 0, 0], [0, c, s], [0, -s, c]]``: maps components in the old frame to
        components in the frame rotated by ``a`` (a frame rotation, not a vector rotation).
    """
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def R2(a: float) -> np.ndarray:
    """Elementary frame rotation about axis 2 (y).

    Parameters
    ----------
    a : float
        Rotation angle [rad], positive right-handed about y (nose up for a pitch).

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``[[c, 0, -s], [0, 1, 0], [s, 0, c]]`` (frame rotation).
    """
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])


def R3(a: float) -> np.ndarray:
    """Elementary frame rotation about axis 3 (z).

    Parameters
    ----------
    a : float
        Rotation angle [rad], positive right-handed about z (nose right for a yaw).

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``[[c, s, 0], [-s, c, 0], [0, 0, 1]]`` (frame rotation).  ``R3(pi/2) @ (1, 0, 0)``
        is ``(0, -1, 0)``: after turning the frame 90 deg right, north lies to the left.
    """
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


# --------------------------------------------------------------------- JSBSim 3-2-1 angles
def dcm_from_euler321(psi: float, theta: float, phi: float) -> np.ndarray:
    """Body-from-NED DCM of JSBSim's 3-2-1 Euler angles.

    Parameters
    ----------
    psi : float
        Heading (yaw about NED z, first rotation) [rad].
    theta : float
        Pitch attitude (about the intermediate y axis, second rotation) [rad].
    phi : float
        Bank (about body x, third rotation) [rad].

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``C_body_ned = R1(phi) @ R2(theta) @ R3(psi)``, a frame rotation:
        ``v_body = C_body_ned @ v_ned``.
    """
    cps, sps = math.cos(psi), math.sin(psi)
    cth, sth = math.cos(theta), math.sin(theta)
    cph, sph = math.cos(phi), math.sin(phi)
    return np.array([
        [cth * cps, cth * sps, -sth],
        [sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth],
        [cph * sth * cps + sph * sps, cph * sth * sps - sph * cps, cph * cth],
    ])


def _fit_r1(c1, c2, m1, m2) -> float:
    """Angle of the R1 rotation best fitting ``C @ M.T`` from rows 1, 2 of C and M.

    With ``X = C @ M.T`` ideally equal to ``R1(a)``, ``a = atan2(X12 - X21, X11 + X22)``:
    the least-squares (orthogonal Procrustes) angle, exact when X is an exact R1.
    """
    x11 = c1[0] * m1[0] + c1[1] * m1[1] + c1[2] * m1[2]
    x12 = c1[0] * m2[0] + c1[1] * m2[1] + c1[2] * m2[2]
    x21 = c2[0] * m1[0] + c2[1] * m1[1] + c2[2] * m1[2]
    x22 = c2[0] * m2[0] + c2[1] * m2[1] + c2[2] * m2[2]
    return _wrap_pi(math.atan2(x12 - x21, x11 + x22))


def euler321_from_dcm(C) -> tuple[float, float, float]:
    """JSBSim 3-2-1 Euler angles of a body-from-NED DCM.

    Parameters
    ----------
    C : array_like, shape (3, 3)
        ``C_body_ned`` (frame rotation, ``v_body = C @ v_ned``).

    Returns
    -------
    psi : float
        Heading [rad], in (-pi, pi].
    theta : float
        Pitch attitude [rad], in [-pi/2, pi/2].
    phi : float
        Bank [rad], in (-pi, pi].

    Notes
    -----
    theta comes from ``atan2(-C02, hypot(C00, C01))`` (accurate to round-off even at
    +-90 deg), psi from the first row, and phi is then fitted to ``C (R2(theta) R3(psi))^T``,
    so the round trip to the matrix is exact to round-off arbitrarily close to gimbal lock.
    At gimbal lock (``cos theta < GIMBAL_LOCK_TOL``) phi is set to 0 and the combined angle
    (psi - phi at theta = +90 deg, psi + phi at -90 deg) is returned in psi.
    """
    C = np.asarray(C, dtype=float)
    (c00, c01, c02), c1, c2 = C.tolist()
    cth = math.hypot(c00, c01)
    theta = math.atan2(-c02, cth)
    if cth < GIMBAL_LOCK_TOL:
        # With phi = 0, row 1 of R1 R2 R3 is (-sin psi, cos psi, 0) for any theta.
        return _wrap_pi(math.atan2(-c1[0], c1[1])), theta, 0.0
    psi = _wrap_pi(math.atan2(c01, c00))
    cps, sps = math.cos(psi), math.sin(psi)
    sth, cth = math.sin(theta), math.cos(theta)
    # rows 1 and 2 of R2(theta) @ R3(psi)
    phi = _fit_r1(c1, c2, (-sps, cps, 0.0), (sth * cps, sth * sps, cth))
    return psi, theta, phi


# --------------------------------------------------------------------- spin sequence
def dcm_spin_ned(psi_s: float) -> np.ndarray:
    """Spin-frame-from-NED DCM.

    Parameters
    ----------
    psi_s : float
        Heading of x_S (horizontal, c.g. toward the spin axis) from north [rad].

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``C_S_ned = R3(psi_s)`` (frame rotation, ``v_S = C_S_ned @ v_ned``).
    """
    return R3(psi_s)


def dcm_body_spin(alpha_p: float, chi: float, phi: float) -> np.ndarray:
    """Body-from-spin-frame DCM of the spin Euler sequence (alpha_p, chi, phi).

    Parameters
    ----------
    alpha_p : float
        alpha', angle of the body x axis from the vertical [rad]; first rotation, a pitch
        through ``alpha_p - pi/2`` about y_S.
    chi : float
        Wing-tilt angle [rad]; second rotation, about the intermediate (body) z axis,
        positive nose clockwise.
    phi : float
        Roll angle [rad]; third rotation, about body x, positive right wing down.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``C_body_S = R1(phi) @ R3(chi) @ R2(alpha_p - pi/2)`` (frame rotation,
        ``v_body = C_body_S @ v_S``).  With chi = phi = 0 its last column, the downward
        vertical in body axes, is ``(cos alpha_p, 0, sin alpha_p)``.
    """
    ca, sa = math.cos(alpha_p), math.sin(alpha_p)   # sin(theta_s) = -ca, cos(theta_s) = sa
    cc, sc = math.cos(chi), math.sin(chi)
    cp, sp = math.cos(phi), math.sin(phi)
    return np.array([
        [cc * sa, sc, cc * ca],
        [-cp * sc * sa - sp * ca, cp * cc, -cp * sc * ca + sp * sa],
        [sp * sc * sa - cp * ca, -sp * cc, sp * sc * ca + cp * sa],
    ])


def _wrap_alpha_p(a: float) -> float:
    """Wrap alpha_p [rad] into its principal range (-pi/2, 3pi/2]."""
    a = _wrap_pi(a)
    if a <= -0.5 * _PI:
        a += _TWO_PI
    return a


def spin_angles_from_dcm(C_body_S) -> tuple[float, float, float]:
    """Spin Euler angles (alpha_p, chi, phi) of a body-from-spin-frame DCM.

    A 2-3-1 extraction of ``C_body_S = R1(phi) @ R3(chi) @ R2(alpha_p - pi/2)``.

    Parameters
    ----------
    C_body_S : array_like, shape (3, 3)
        Body-from-S frame rotation, ``v_body = C_body_S @ v_S``.

    Returns
    -------
    alpha_p : float
        Angle of body x from the vertical [rad], in (-pi/2, 3pi/2].
    chi : float
        Wing-tilt angle [rad], in [-pi/2, pi/2].
    phi : float
        Roll angle [rad], in (-pi, pi].

    Notes
    -----
    chi = ``atan2(C01, hypot(C00, C02))``, alpha_p from the first row, phi fitted to what
    they leave, so the round trip to the matrix is exact to round-off.  At chi = +-pi/2
    (``cos chi < GIMBAL_LOCK_TOL``) the pitch and roll axes coincide: phi is set to 0 and
    the combined rotation is returned in alpha_p.  The angle *rates* are singular there
    (see `spin_angle_rates`), but the spin region keeps |chi| small.
    """
    C = np.asarray(C_body_S, dtype=float)
    (c00, c01, c02), c1, c2 = C.tolist()
    cc = math.hypot(c00, c02)
    chi = math.atan2(c01, cc)
    if cc < GIMBAL_LOCK_TOL:
        # With phi = 0, row 2 of the product is (-cos alpha_p, 0, sin alpha_p) for any chi.
        return _wrap_alpha_p(math.atan2(c2[2], -c2[0])), chi, 0.0
    alpha_p = _wrap_alpha_p(math.atan2(c00, c02))
    ca, sa = math.cos(alpha_p), math.sin(alpha_p)
    sc, cc = math.sin(chi), math.cos(chi)
    # rows 1 and 2 of R3(chi) @ R2(alpha_p - pi/2)
    phi = _fit_r1(c1, c2, (-sc * sa, cc, -sc * ca), (-ca, 0.0, sa))
    return alpha_p, chi, phi


def euler321_from_spin(alpha_p: float, chi: float, phi: float,
                       psi_s: float) -> tuple[float, float, float]:
    """JSBSim 3-2-1 Euler angles of an attitude given in spin angles.

    Parameters
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad] (see `dcm_body_spin`).
    psi_s : float
        Heading of the spin frame's x_S axis from north [rad].

    Returns
    -------
    psi, theta, phi_jsb : float
        3-2-1 angles [rad] of ``C_body_ned = C_body_S @ R3(psi_s)``, ranges as in
        `euler321_from_dcm`.

    Notes
    -----
    ``R1 R2 R3(psi') @ R3(psi_s) = R1 R2 R3(psi' + psi_s)``, so the angles of ``C_body_S``
    are taken and psi_s is added to the heading: cheaper than the product, and exact.
    """
    psi, theta, phi_jsb = euler321_from_dcm(dcm_body_spin(alpha_p, chi, phi))
    return _wrap_pi(psi + psi_s), theta, phi_jsb


def spin_from_euler321(psi: float, theta: float, phi: float,
                       psi_s: float) -> tuple[float, float, float]:
    """Spin Euler angles of an attitude given in JSBSim 3-2-1 angles.

    Parameters
    ----------
    psi, theta, phi : float
        JSBSim 3-2-1 Euler angles of the body relative to NED [rad].
    psi_s : float
        Heading of the spin frame's x_S axis from north [rad]; independent information
        (where the spin axis lies), not contained in the attitude.

    Returns
    -------
    alpha_p, chi, phi : float
        Spin Euler angles [rad] of ``C_body_S = C_body_ned @ R3(psi_s).T``, ranges as in
        `spin_angles_from_dcm`.
    """
    # C_body_ned @ R3(-psi_s) = R1(phi) R2(theta) R3(psi - psi_s)
    return spin_angles_from_dcm(dcm_from_euler321(psi - psi_s, theta, phi))


# --------------------------------------------------------------------- helix kinematics
def helix_angle(omega: float, radius: float, vz: float) -> float:
    """Helix angle of the c.g. path.

    Parameters
    ----------
    omega : float
        Spin rate about the vertical [rad/s], positive for a right spin.
    radius : float
        Spin radius, spin axis to c.g. [ft].
    vz : float
        Descent speed [ft/s], positive down.

    Returns
    -------
    float
        ``gamma = atan2(omega * radius, vz)`` [rad], the angle of the flight path from the
        vertical, signed with omega; equal to ``asin(omega R / V)`` with V the total speed.
        The study's ``atan(omega R / V)`` is ``gamma - gamma**3 / 2 + ...``.
    """
    return math.atan2(omega * radius, vz)


def helix_velocity_ned(omega: float, radius: float, vz: float, psi_s: float) -> np.ndarray:
    """NED velocity of a c.g. on the spin helix.

    Parameters
    ----------
    omega : float
        Spin rate about the vertical [rad/s], positive for a right spin.
    radius : float
        Spin radius [ft].
    vz : float
        Descent speed [ft/s], positive down.
    psi_s : float
        Heading of x_S (c.g. toward the axis) from north [rad].

    Returns
    -------
    numpy.ndarray, shape (3,)
        ``(v_north, v_east, v_down)`` [ft/s] = ``R3(psi_s).T @ (0, -omega R, vz)``.
    """
    w = omega * radius
    return np.array([w * math.sin(psi_s), -w * math.cos(psi_s), float(vz)])


def helix_body_velocity(alpha_p: float, chi: float, phi: float, omega: float,
                        radius: float, vz: float) -> tuple[float, float, float]:
    """Body-axis velocity of a c.g. on the spin helix (independent of psi_s).

    Parameters
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad].
    omega : float
        Spin rate [rad/s].
    radius : float
        Spin radius [ft].
    vz : float
        Descent speed [ft/s], positive down.

    Returns
    -------
    u, v, w : float
        Body components [ft/s] of ``C_body_S @ (0, -omega R, vz)``.
    """
    C = dcm_body_spin(alpha_p, chi, phi)
    vy = -omega * radius
    return (float(C[0, 1] * vy + C[0, 2] * vz),
            float(C[1, 1] * vy + C[1, 2] * vz),
            float(C[2, 1] * vy + C[2, 2] * vz))


def _rate_columns(alpha_p, chi, phi):
    """``C_body_S[:, 2]`` (the vertical in body axes) and the cosines/sines of chi and phi."""
    ca, sa = math.cos(alpha_p), math.sin(alpha_p)
    cc, sc = math.cos(chi), math.sin(chi)
    cp, sp = math.cos(phi), math.sin(phi)
    z_s = (cc * ca, -cp * sc * ca + sp * sa, sp * sc * ca + cp * sa)   # C_body_S[:, 2]
    return z_s, (cc, sc), (cp, sp)


def spin_body_rates(alpha_p: float, chi: float, phi: float, omega: float,
                    alpha_p_dot: float = 0.0, chi_dot: float = 0.0,
                    phi_dot: float = 0.0) -> tuple[float, float, float]:
    """Body angular velocity from the spin rate and the spin-angle rates.

    Parameters
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad].
    omega : float
        Spin rate of frame S about the vertical [rad/s] (``d psi_s / dt``).
    alpha_p_dot, chi_dot, phi_dot : float, optional
        Rates of the spin angles relative to the rotating frame S [rad/s].

    Returns
    -------
    p, q, r : float
        Body angular velocity relative to NED, body axes [rad/s]:
        ``C_body_S @ (0, 0, omega) + phi_dot e1 + chi_dot R1(phi) e3
        + alpha_p_dot R1(phi) R3(chi) e2``, i.e.

        p = omega cos(chi) cos(alpha_p) + alpha_p_dot sin(chi) + phi_dot
        q = omega (sin(phi) sin(alpha_p) - cos(phi) sin(chi) cos(alpha_p))
            + alpha_p_dot cos(phi) cos(chi) + chi_dot sin(phi)
        r = omega (cos(phi) sin(alpha_p) + sin(phi) sin(chi) cos(alpha_p))
            - alpha_p_dot sin(phi) cos(chi) + chi_dot cos(phi)

        With chi = phi = 0 and no angle rates: ``omega (cos alpha_p, 0, sin alpha_p)``.
    """
    (zx, zy, zz), (cc, sc), (cp, sp) = _rate_columns(alpha_p, chi, phi)
    p = omega * zx + alpha_p_dot * sc + phi_dot
    q = omega * zy + alpha_p_dot * cp * cc + chi_dot * sp
    r = omega * zz - alpha_p_dot * sp * cc + chi_dot * cp
    return p, q, r


def spin_angle_rates(alpha_p: float, chi: float, phi: float, omega: float,
                     p: float, q: float, r: float) -> tuple[float, float, float]:
    """Spin-angle rates from the body rates: the exact inverse of `spin_body_rates`.

    Parameters
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad].
    omega : float
        Spin rate of frame S about the vertical [rad/s].
    p, q, r : float
        Body angular velocity relative to NED, body axes [rad/s].

    Returns
    -------
    alpha_p_dot, chi_dot, phi_dot : float
        Rates of the spin angles relative to S [rad/s].  With the rate of the body relative
        to S, ``(p', q', r') = (p, q, r) - omega C_body_S[:, 2]``:

        alpha_p_dot = (q' cos(phi) - r' sin(phi)) / cos(chi)
        chi_dot     = q' sin(phi) + r' cos(phi)
        phi_dot     = p' - alpha_p_dot sin(chi)

        Smooth (analytic) wherever cos(chi) != 0.

    Raises
    ------
    ValueError
        At the sequence's singularity, ``|cos chi| < GIMBAL_LOCK_TOL`` (chi = +-90 deg).
    """
    (zx, zy, zz), (cc, sc), (cp, sp) = _rate_columns(alpha_p, chi, phi)
    if abs(cc) < GIMBAL_LOCK_TOL:
        raise ValueError("spin_angle_rates: singular at chi = +-90 deg (pitch and roll axes coincide)")
    pr, qr, rr = p - omega * zx, q - omega * zy, r - omega * zz
    alpha_p_dot = (qr * cp - rr * sp) / cc
    chi_dot = qr * sp + rr * cp
    phi_dot = pr - alpha_p_dot * sc
    return alpha_p_dot, chi_dot, phi_dot


# --------------------------------------------------------------------- air data
def alpha_beta_from_body_velocity(u: float, v: float, w: float) -> tuple[float, float, float]:
    """Airspeed, angle of attack and sideslip from body-axis velocity (JSBSim definitions).

    Parameters
    ----------
    u, v, w : float
        Body-axis velocity relative to the air [ft/s].

    Returns
    -------
    V : float
        Airspeed [ft/s].
    alpha : float
        ``atan2(w, u)`` [rad], in (-pi, pi]; 0 if u = w = 0.
    beta : float
        ``asin(v / V)`` [rad], in [-pi/2, pi/2], computed as ``atan2(v, hypot(u, w))``
        (the same angle, accurate near +-90 deg); 0 if V = 0.
    """
    uw = math.hypot(u, w)
    V = math.hypot(uw, v)
    alpha = math.atan2(w, u) if uw > 0.0 else 0.0
    beta = math.atan2(v, uw) if V > 0.0 else 0.0
    return V, alpha, beta


def velocity_unit_vector(alpha: float, beta: float) -> tuple[float, float, float]:
    """Unit vector along the velocity, body axes.

    Parameters
    ----------
    alpha, beta : float
        Angle of attack and sideslip [rad] (JSBSim definitions).

    Returns
    -------
    tuple of float
        ``(cos alpha cos beta, sin beta, sin alpha cos beta)`` [-].
    """
    cb = math.cos(beta)
    return math.cos(alpha) * cb, math.sin(beta), math.sin(alpha) * cb


def sideslip_small_angle(alpha_p: float, chi: float, phi: float, gamma: float) -> float:
    """First-order sideslip of constrained helical motion (a check, not the model).

    Parameters
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad].
    gamma : float
        Helix angle [rad] (see `helix_angle`).

    Returns
    -------
    float
        ``beta = -chi cos(alpha_p) + phi sin(alpha_p) - gamma`` [rad].

    Notes
    -----
    With the helix velocity ``V (0, -sin gamma, cos gamma)`` in S, the exact sideslip is
    ``sin beta = -cos(phi) cos(chi) sin(gamma)
    + cos(gamma) (sin(phi) sin(alpha_p) - cos(phi) sin(chi) cos(alpha_p))``, which has no
    second-order terms in (chi, phi, gamma): this formula is exact to second order and its
    error is of third order.  Replacing gamma by the study's ``atan(Omega R / V)`` changes
    it at third order too.

    References
    ----------
    Tischler and Barlow, Journal of Aircraft (METHOD.md section 3).
    """
    return -chi * math.cos(alpha_p) + phi * math.sin(alpha_p) - gamma


# --------------------------------------------------------------------- steady spin state
@dataclass(frozen=True)
class SteadySpinState:
    """Complete state of a steady (or instantaneous helical) spin point.

    Attributes
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad].
    omega : float
        Spin rate about the vertical [rad/s].
    radius : float
        Spin radius [ft].
    vz : float
        Descent speed [ft/s], positive down.
    psi_s : float
        Heading of x_S from north [rad].
    u, v, w : float
        Body-axis velocity [ft/s] (no wind: relative to air and ground alike).
    p, q, r : float
        Body angular velocity relative to NED [rad/s].
    psi, theta, phi_jsb : float
        JSBSim 3-2-1 Euler angles [rad].
    V, alpha, beta : float
        Airspeed [ft/s], angle of attack and sideslip [rad].
    gamma : float
        Helix angle ``atan2(omega radius, vz)`` [rad].
    """

    alpha_p: float
    chi: float
    phi: float
    omega: float
    radius: float
    vz: float
    psi_s: float
    u: float
    v: float
    w: float
    p: float
    q: float
    r: float
    psi: float
    theta: float
    phi_jsb: float
    V: float
    alpha: float
    beta: float
    gamma: float

    def ic_properties(self) -> dict[str, float]:
        """JSBSim initial-condition property values of this state.

        Returns
        -------
        dict
            ``ic/u-fps``, ``ic/v-fps``, ``ic/w-fps`` [ft/s], ``ic/p-rad_sec``,
            ``ic/q-rad_sec``, ``ic/r-rad_sec`` [rad/s], ``ic/phi-rad``, ``ic/theta-rad``,
            ``ic/psi-true-rad`` [rad].  Plain numbers only: the runtime module (the one that
            imports jsbsim) sets them and owns any correction for JSBSim's rate reference.
        """
        return {
            "ic/u-fps": self.u, "ic/v-fps": self.v, "ic/w-fps": self.w,
            "ic/p-rad_sec": self.p, "ic/q-rad_sec": self.q, "ic/r-rad_sec": self.r,
            "ic/phi-rad": self.phi_jsb, "ic/theta-rad": self.theta, "ic/psi-true-rad": self.psi,
        }


def steady_spin_state(alpha_p: float, chi: float, phi: float, omega: float, radius: float,
                      vz: float, psi_s: float = 0.0) -> SteadySpinState:
    """State of a steady helical spin: body velocity and rates, 3-2-1 attitude, air data.

    Parameters
    ----------
    alpha_p, chi, phi : float
        Spin Euler angles [rad] (constant in a steady spin).
    omega : float
        Spin rate about the vertical [rad/s], positive for a right spin.
    radius : float
        Spin radius [ft].
    vz : float
        Descent speed [ft/s], positive down.
    psi_s : float, optional
        Heading of x_S (c.g. toward the spin axis) from north [rad]; default 0.

    Returns
    -------
    SteadySpinState
        With the angle rates zero: ``(p, q, r) = omega C_body_S[:, 2]``,
        ``(u, v, w) = C_body_S @ (0, -omega radius, vz)``.
    """
    u, v, w = helix_body_velocity(alpha_p, chi, phi, omega, radius, vz)
    p, q, r = spin_body_rates(alpha_p, chi, phi, omega)
    psi, theta, phi_jsb = euler321_from_spin(alpha_p, chi, phi, psi_s)
    V, alpha, beta = alpha_beta_from_body_velocity(u, v, w)
    return SteadySpinState(
        alpha_p=float(alpha_p), chi=float(chi), phi=float(phi), omega=float(omega),
        radius=float(radius), vz=float(vz), psi_s=float(psi_s),
        u=u, v=v, w=w, p=p, q=q, r=r, psi=psi, theta=theta, phi_jsb=phi_jsb,
        V=V, alpha=alpha, beta=beta, gamma=helix_angle(omega, radius, vz),
    )
