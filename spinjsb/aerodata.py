"""Aerodynamic data base: rotary-balance tables, control increments and oscillatory derivatives.

File format
-----------
One XML file whose tables are JSBSim ``<table>`` elements, so JSBSim itself can read the same
tables (the test-only native aircraft variant does exactly that)::

    <spin_aero_database name="..." version="1">
      <provenance> where the numbers come from (one paragraph) </provenance>
      <reference span_ft="24.46" chord_ft="4.0" area_ft2="98.11" cg_mac="0.255"/>
      <rotary>                                   <!-- neutral controls -->
        <coefficient name="CX"> <table> ...alpha, lambda, beta... </table> </coefficient>
        ... CY CZ Cl Cm Cn
      </rotary>
      <increment control="rudder" deflection_deg="25">   <!-- increment over neutral -->
        <coefficient name="CX"> <table> ...alpha, lambda [, beta]... </table> </coefficient>
        ...
      </increment>
      <oscillatory>
        <derivative name="Clp"> <table> ...alpha [, beta]... </table> </derivative>
        ...
      </oscillatory>
    </spin_aero_database>

Independent variables are named by the JSBSim properties they stand for, and their units are
those of the names: ``aero/alpha-deg`` (angle of attack [deg]), ``spin/lambda-ss`` (spin
parameter Omega_ss b / 2V [-]), ``aero/beta-deg`` (sideslip [deg]).

Coefficients are body-axis (CX forward, CY right, CZ down), moments about the c.g.; Cl and Cn
are referred to the span b, Cm to the chord cbar.  Oscillatory derivatives are per unit
nondimensional rate: p and r by b/2V, q by cbar/2V (``Clp`` = dCl/d(p b/2V), ``Cmq`` =
dCm/d(q cbar/2V), ``Cmp`` = dCm/d(p b/2V), ...).  Missing derivatives are zero.

Sideslip data (no control deflection) and control data (no sideslip) are combined by
superposition (METHOD.md section 2): C = C_rotary(alpha, lambda, beta) + sum over controls of
dC_control(alpha, lambda[, beta]) interpolated linearly in deflection between the tabulated
settings (deflection zero is implicitly a zero increment).

Lookups
-------
Tables are built once, at load, into flat Python lists for a multilinear lookup of all six
coefficients at once (about 10 us in the per-step loop; scipy's general interpolators cost
ten times that per call).  A lookup outside a table's range follows the caller's policy:
``"raise"`` (LookupRangeError naming the variable and value) or ``"clamp"`` (clamp to the edge
and count, per variable, in :attr:`AeroModel.clamp_counts`).  There is no silent clamp.
"""
from __future__ import annotations

import math
from bisect import bisect_right
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from lxml import etree

from ._io import write_bytes_atomic
from .errors import InputError, LookupRangeError

__all__ = [
    "COEFFS", "OSC_DERIVS", "CONTROLS", "ROTARY_AXES", "AXIS_PROPERTY",
    "Table", "AeroDatabase", "make_database", "load_database", "write_database",
    "AeroModel", "AERO_KINDS",
]

COEFFS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")
OSC_DERIVS = ("Clp", "Clq", "Clr", "Cmp", "Cmq", "Cmr", "Cnp", "Cnq", "Cnr")
CONTROLS = ("elevator", "rudder", "aileron")
ROTARY_AXES = ("alpha_deg", "lambda", "beta_deg")
AXIS_PROPERTY = {"alpha_deg": "aero/alpha-deg", "lambda": "spin/lambda-ss", "beta_deg": "aero/beta-deg"}
_PROPERTY_AXIS = {v: k for k, v in AXIS_PROPERTY.items()}
_LOOKUP_ORDER = ("row", "column", "table")
AERO_KINDS = ("rotary-oscillatory", "rotary")
_RAD2DEG = 180.0 / math.pi


@dataclass(frozen=True)
class Table:
    """A rectilinear table of one quantity.

    Attributes
    ----------
    axes : tuple of str      independent variables, from ``ROTARY_AXES``, in lookup order
    breakpoints : tuple of ndarray   strictly increasing breakpoints of each axis
    values : ndarray         shape ``tuple(len(b) for b in breakpoints)``
    """

    axes: tuple
    breakpoints: tuple
    values: np.ndarray

    def __post_init__(self):
        if len(self.axes) != len(self.breakpoints) or not 1 <= len(self.axes) <= 3:
            raise ValueError("Table: axes and breakpoints must have the same length 1..3")
        shape = tuple(len(b) for b in self.breakpoints)
        if np.shape(self.values) != shape:
            raise ValueError(f"Table: values shape {np.shape(self.values)} != breakpoints {shape}")


@dataclass(frozen=True)
class AeroDatabase:
    """The aerodynamic data base of one airplane (see the module docstring for the meaning).

    Attributes
    ----------
    name, provenance : str
    rotary : dict           coef -> Table on (alpha_deg, lambda, beta_deg), neutral controls
    increments : dict       control -> {deflection_deg: {coef: Table}}
    oscillatory : dict      derivative name -> Table on (alpha_deg[, beta_deg])
    reference : dict        span_ft, chord_ft, area_ft2, cg_mac of the data's reference
    source : str            file it was read from ('' if built in memory)
    """

    name: str
    provenance: str
    rotary: dict
    increments: dict = field(default_factory=dict)
    oscillatory: dict = field(default_factory=dict)
    reference: dict = field(default_factory=dict)
    source: str = ""

    def control_settings(self) -> dict:
        """control -> sorted tuple of tabulated deflections [deg] (0 included)."""
        return {c: tuple(sorted(set(d) | {0.0})) for c, d in self.increments.items()}


# --------------------------------------------------------------------------- building
def _grid_table(axes, bps, values, what):
    bps = tuple(np.asarray(b, dtype=float) for b in bps)
    for ax, b in zip(axes, bps):
        if b.ndim != 1 or len(b) < 2:
            raise InputError(f"{what}: axis {ax} needs at least 2 breakpoints")
        if not np.all(np.diff(b) > 0):
            raise InputError(f"{what}: breakpoints of {ax} are not strictly increasing")
        if not np.all(np.isfinite(b)):
            raise InputError(f"{what}: breakpoints of {ax} are not finite")
    v = np.asarray(values, dtype=float)
    shape = tuple(len(b) for b in bps)
    if v.shape != shape:
        raise InputError(f"{what}: table shape {v.shape} does not match its breakpoints {shape}")
    if not np.all(np.isfinite(v)):
        idx = tuple(int(i[0]) for i in np.nonzero(~np.isfinite(v)))
        at = ", ".join(f"{ax}={b[i]:g}" for ax, b, i in zip(axes, bps, idx))
        raise InputError(f"{what}: non-finite value at {at}")
    return Table(tuple(axes), bps, v)


def make_database(*, name, provenance, alpha_deg, lambda_, beta_deg, rotary,
                  increments=None, osc_alpha_deg=None, oscillatory=None, reference=None):
    """Build an :class:`AeroDatabase` from arrays.

    Parameters
    ----------
    alpha_deg, lambda_, beta_deg : array_like   rotary-table breakpoints [deg, -, deg]
    rotary : dict   coef -> array (n_alpha, n_lambda, n_beta), neutral controls
    increments : dict, optional
        control -> {deflection_deg: {coef: array (n_alpha, n_lambda)}} on the same alpha and
        lambda breakpoints (an array (n_alpha, n_lambda, n_beta) adds beta dependence).
    osc_alpha_deg : array_like, optional   breakpoints of the oscillatory derivatives [deg]
    oscillatory : dict, optional   derivative -> array (n_osc_alpha,); missing ones are zero
    reference : dict, optional     span_ft, chord_ft, area_ft2, cg_mac
    """
    rot = {}
    for c in COEFFS:
        if c not in rotary:
            raise InputError(f"{name}: rotary data lacks coefficient {c}")
        rot[c] = _grid_table(ROTARY_AXES, (alpha_deg, lambda_, beta_deg), rotary[c], f"{name}: rotary {c}")
    inc = {}
    for ctl, settings in (increments or {}).items():
        if ctl not in CONTROLS:
            raise InputError(f"{name}: unknown control {ctl!r} (known: {', '.join(CONTROLS)})")
        inc[ctl] = {}
        for defl, coefs in settings.items():
            defl = float(defl)
            if defl == 0.0:
                raise InputError(f"{name}: {ctl} increment at 0 deg (zero is implicit)")
            inc[ctl][defl] = {}
            for c in COEFFS:
                if c not in coefs:
                    raise InputError(f"{name}: {ctl} {defl:g} deg increment lacks coefficient {c}")
                arr = np.asarray(coefs[c], dtype=float)
                axes = ROTARY_AXES[: arr.ndim]
                bps = (alpha_deg, lambda_, beta_deg)[: arr.ndim]
                inc[ctl][defl][c] = _grid_table(axes, bps, arr, f"{name}: {ctl} {defl:g} deg {c}")
    osc = {}
    for d, arr in (oscillatory or {}).items():
        if d not in OSC_DERIVS:
            raise InputError(f"{name}: unknown oscillatory derivative {d!r}")
        arr = np.asarray(arr, dtype=float)
        if arr.ndim == 1:
            osc[d] = _grid_table(("alpha_deg",), (osc_alpha_deg,), arr, f"{name}: oscillatory {d}")
        else:
            osc[d] = _grid_table(("alpha_deg", "beta_deg"), (osc_alpha_deg, beta_deg), arr,
                                 f"{name}: oscillatory {d}")
    return AeroDatabase(name=name, provenance=provenance, rotary=rot, increments=inc,
                        oscillatory=osc, reference=dict(reference or {}))


# --------------------------------------------------------------------------- XML I/O
def _fmt(x: float) -> str:
    return f"{x:.6g}"


def _table_element(t: Table) -> etree._Element:
    el = etree.Element("table")
    for ax, look in zip(t.axes, _LOOKUP_ORDER):
        iv = etree.SubElement(el, "independentVar", lookup=look)
        iv.text = AXIS_PROPERTY[ax]
    v = t.values

    def block(v2):  # 1-D or 2-D text block
        if v2.ndim == 1:
            rows = [f"{_fmt(a):>8} {_fmt(x):>12}" for a, x in zip(t.breakpoints[0], v2)]
        else:
            head = " " * 9 + " ".join(f"{_fmt(c):>11}" for c in t.breakpoints[1])
            rows = [head] + [f"{_fmt(a):>8} " + " ".join(f"{_fmt(x):>11}" for x in row)
                             for a, row in zip(t.breakpoints[0], v2)]
        return "\n" + "\n".join(rows) + "\n"

    if v.ndim < 3:
        td = etree.SubElement(el, "tableData")
        td.text = block(v)
    else:
        for k, bp in enumerate(t.breakpoints[2]):
            td = etree.SubElement(el, "tableData", breakPoint=_fmt(bp))
            td.text = block(v[:, :, k])
    return el


def write_database(db: AeroDatabase, path) -> Path:
    """Write ``db`` as XML, atomically (temporary file in the same folder, then rename)."""
    path = Path(path)
    root = etree.Element("spin_aero_database", name=db.name, version="1")
    prov = etree.SubElement(root, "provenance")
    prov.text = db.provenance
    if db.reference:
        etree.SubElement(root, "reference", {k: _fmt(float(v)) for k, v in db.reference.items()})
    rot = etree.SubElement(root, "rotary")
    for c in COEFFS:
        ce = etree.SubElement(rot, "coefficient", name=c)
        ce.append(_table_element(db.rotary[c]))
    for ctl in CONTROLS:
        for defl in sorted(db.increments.get(ctl, {})):
            ie = etree.SubElement(root, "increment", control=ctl, deflection_deg=_fmt(defl))
            for c in COEFFS:
                ce = etree.SubElement(ie, "coefficient", name=c)
                ce.append(_table_element(db.increments[ctl][defl][c]))
    if db.oscillatory:
        oe = etree.SubElement(root, "oscillatory")
        for d in OSC_DERIVS:
            if d in db.oscillatory:
                de = etree.SubElement(oe, "derivative", name=d)
                de.append(_table_element(db.oscillatory[d]))
    etree.indent(root, space="  ")
    data = etree.tostring(root, xml_declaration=True, encoding="utf-8", pretty_print=True)
    write_bytes_atomic(path, data)
    return path


def _parse_numbers(text, where):
    out = []
    for line_no, line in enumerate((text or "").strip().splitlines(), 1):
        if not line.strip():
            continue
        try:
            out.append([float(x) for x in line.split()])
        except ValueError:
            raise InputError(f"{where}, line {line_no}: not a number in {line.strip()!r}") from None
    return out


def _parse_table(el, where):
    if el is None:
        raise InputError(f"{where}: missing <table>")
    ivs = el.findall("independentVar")
    axes = []
    for look in _LOOKUP_ORDER[: len(ivs)]:
        iv = [i for i in ivs if i.get("lookup", "row") == look]
        if len(iv) != 1:
            raise InputError(f"{where}: needs exactly one independentVar lookup=\"{look}\"")
        prop = (iv[0].text or "").strip()
        if prop not in _PROPERTY_AXIS:
            raise InputError(f"{where}: unknown independent variable {prop!r} "
                             f"(known: {', '.join(_PROPERTY_AXIS)})")
        axes.append(_PROPERTY_AXIS[prop])
    if not 1 <= len(axes) <= 3:
        raise InputError(f"{where}: a table needs 1 to 3 independent variables")
    tds = el.findall("tableData")
    if not tds:
        raise InputError(f"{where}: missing <tableData>")

    def block(td, w):
        rows = _parse_numbers(td.text, w)
        if len(axes) == 1:
            if any(len(r) != 2 for r in rows):
                raise InputError(f"{w}: a 1-D table needs two numbers per line")
            a = np.array(rows)
            return (a[:, 0],), a[:, 1]
        cols = rows[0]
        for i, r in enumerate(rows[1:], 2):
            if len(r) != len(cols) + 1:
                raise InputError(f"{w}, line {i}: {len(r) - 1} values, expected {len(cols)} (one per column breakpoint)")
        a = np.array(rows[1:])
        return (a[:, 0], np.array(cols)), a[:, 1:]

    if len(axes) < 3:
        if len(tds) != 1:
            raise InputError(f"{where}: a {len(axes)}-D table has exactly one <tableData>")
        bps, vals = block(tds[0], where)
    else:
        slabs, bp3, first = [], [], None
        for td in tds:
            if td.get("breakPoint") is None:
                raise InputError(f"{where}: a 3-D <tableData> needs a breakPoint attribute")
            try:
                bp3.append(float(td.get("breakPoint")))
            except ValueError:
                raise InputError(f"{where}: breakPoint {td.get('breakPoint')!r} is not a number") from None
            w = f"{where} (breakPoint {td.get('breakPoint')})"
            bps2, vals2 = block(td, w)
            if first is None:
                first = bps2
            elif not (np.array_equal(first[0], bps2[0]) and np.array_equal(first[1], bps2[1])):
                raise InputError(f"{w}: row/column breakpoints differ from the first tableData")
            slabs.append(vals2)
        bps = (first[0], first[1], np.array(bp3))
        vals = np.stack(slabs, axis=-1)
    return _grid_table(axes, bps, vals, where)


def load_database(path) -> AeroDatabase:
    """Read a data base file (format in the module docstring).

    Raises
    ------
    InputError
        One line naming the file (and table) and what is wrong: missing file, malformed XML,
        a missing coefficient, a table of the wrong shape, a non-number, NaN, an unknown
        control or derivative, control tables on a grid other than the rotary one.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: aerodynamic data file does not exist")
    try:
        root = etree.parse(str(path)).getroot()
    except (etree.XMLSyntaxError, OSError) as exc:
        raise InputError(f"{path}: malformed XML: {str(exc).splitlines()[0]}") from None
    if root.tag != "spin_aero_database":
        raise InputError(f"{path}: root element is <{root.tag}>, expected <spin_aero_database>")
    name = root.get("name", path.stem)
    prov = (root.findtext("provenance") or "").strip()
    if not prov:
        raise InputError(f"{path}: missing <provenance> (say where the numbers come from)")
    ref = {}
    re_ = root.find("reference")
    if re_ is not None:
        for k, v in re_.attrib.items():
            try:
                ref[k] = float(v)
            except ValueError:
                raise InputError(f"{path}: <reference {k}={v!r}> is not a number") from None
    rot_el = root.find("rotary")
    if rot_el is None:
        raise InputError(f"{path}: missing <rotary>")

    def coefs(parent, where):
        out = {}
        for ce in parent.findall("coefficient"):
            c = ce.get("name")
            if c not in COEFFS:
                raise InputError(f"{where}: unknown coefficient {c!r} (known: {', '.join(COEFFS)})")
            out[c] = _parse_table(ce.find("table"), f"{where} {c}")
        missing = [c for c in COEFFS if c not in out]
        if missing:
            raise InputError(f"{where}: missing coefficient(s) {', '.join(missing)}")
        return out

    rot = coefs(rot_el, f"{path}: rotary")
    grid = rot["CX"].breakpoints
    for c, t in rot.items():
        if t.axes != ROTARY_AXES:
            raise InputError(f"{path}: rotary {c} must be on (alpha, lambda, beta), got {t.axes}")
        if any(not np.array_equal(a, b) for a, b in zip(t.breakpoints, grid)):
            raise InputError(f"{path}: rotary {c} is on a different grid from rotary CX")
    inc = {}
    for ie in root.findall("increment"):
        ctl = ie.get("control")
        if ctl not in CONTROLS:
            raise InputError(f"{path}: unknown control {ctl!r} in <increment> (known: {', '.join(CONTROLS)})")
        try:
            defl = float(ie.get("deflection_deg"))
        except (TypeError, ValueError):
            raise InputError(f"{path}: <increment control={ctl!r}> needs a numeric deflection_deg") from None
        if defl == 0.0 or defl in inc.get(ctl, {}):
            raise InputError(f"{path}: {ctl} increment at {defl:g} deg is zero or repeated")
        where = f"{path}: {ctl} {defl:g} deg"
        tabs = coefs(ie, where)
        for c, t in tabs.items():
            if t.axes != ROTARY_AXES[: len(t.axes)] or len(t.axes) < 2:
                raise InputError(f"{where} {c}: increments are on (alpha, lambda[, beta])")
            if any(not np.array_equal(a, b) for a, b in zip(t.breakpoints, grid)):
                raise InputError(f"{where} {c}: increment grid differs from the rotary grid")
        inc.setdefault(ctl, {})[defl] = tabs
    osc = {}
    oe = root.find("oscillatory")
    if oe is not None:
        for de in oe.findall("derivative"):
            d = de.get("name")
            if d not in OSC_DERIVS:
                raise InputError(f"{path}: unknown oscillatory derivative {d!r} (known: {', '.join(OSC_DERIVS)})")
            t = _parse_table(de.find("table"), f"{path}: oscillatory {d}")
            if t.axes not in (("alpha_deg",), ("alpha_deg", "beta_deg")):
                raise InputError(f"{path}: oscillatory {d} must be on alpha or (alpha, beta)")
            osc[d] = t
    return AeroDatabase(name=name, provenance=prov, rotary=rot, increments=inc,
                        oscillatory=osc, reference=ref, source=str(path))


# --------------------------------------------------------------------------- fast lookup
class _Axis:
    """Breakpoints of one axis with the out-of-range policy applied at lookup."""

    __slots__ = ("name", "bp", "n", "lo", "hi", "eps")

    def __init__(self, name, bp):
        self.name = name
        self.bp = [float(x) for x in bp]
        self.n = len(self.bp)
        self.lo, self.hi = self.bp[0], self.bp[-1]
        # Values beyond an edge by round-off (a deflection limit converted rad -> deg) are
        # on the edge, not out of range: 1e-9 of the axis span.
        self.eps = 1e-9 * (self.hi - self.lo)


class _Grid:
    """All tables of a group on one grid, looked up together: returns a list of values."""

    def __init__(self, tables: list[Table]):
        t0 = tables[0]
        self.axes = [_Axis(a, b) for a, b in zip(t0.axes, t0.breakpoints)]
        self.ndim = len(self.axes)
        self.m = len(tables)
        stacked = np.stack([t.values for t in tables], axis=-1)  # (..., m)
        self.strides = []
        s = self.m
        for ax in reversed(self.axes):
            self.strides.insert(0, s)
            s *= ax.n
        self.flat = stacked.ravel().tolist()


class AeroModel:
    """Rotary-balance plus oscillatory aerodynamic model (METHOD.md section 2).

    Parameters
    ----------
    db : AeroDatabase
    kind : {'rotary-oscillatory', 'rotary'}
        'rotary' switches the oscillatory terms off (pure rotary balance).
    policy : {'raise', 'clamp'}
        What a lookup outside a table's range does; 'clamp' counts each clamp per variable
        in :attr:`clamp_counts`.
    b, cbar : float, optional
        Span and chord [ft] for the nondimensional rates; default from ``db.reference``.

    Notes
    -----
    At each evaluation: Omega_ss = omega . V_hat with V_hat = (cos a cos b, sin b, sin a cos b);
    rotary lookup at (alpha, beta, lambda_ss = Omega_ss b / 2V) plus control increments; the
    remainder (p, q, r) - Omega_ss V_hat carries the oscillatory derivatives.
    """

    def __init__(self, db: AeroDatabase, kind: str = "rotary-oscillatory", policy: str = "raise",
                 b: float | None = None, cbar: float | None = None):
        if kind not in AERO_KINDS:
            raise InputError(f"unknown aerodynamic model {kind!r} (choose {' or '.join(AERO_KINDS)})")
        if policy not in ("raise", "clamp"):
            raise InputError(f"unknown lookup policy {policy!r} (choose raise or clamp)")
        self.db = db
        self.kind = kind
        self.policy = policy
        self.b = float(b if b is not None else db.reference.get("span_ft", float("nan")))
        self.cbar = float(cbar if cbar is not None else db.reference.get("chord_ft", float("nan")))
        if not (self.b > 0 and self.cbar > 0):
            raise InputError(f"{db.source or db.name}: reference span_ft and chord_ft are needed (or pass b, cbar)")
        self.clamp_counts: dict[str, int] = {}
        #: quasi-steady spin rate omega . V_hat of the last :meth:`coefficients` call [rad/s]
        self.omega_ss = 0.0
        self._rot = _Grid([db.rotary[c] for c in COEFFS])
        self._inc = {}
        for ctl, settings in db.increments.items():
            # breakpoints in deflection: the tabulated settings plus the implicit zero
            pts = sorted(set(settings) | {0.0})
            grids = [None if d == 0.0 else _Grid([settings[d][c] for c in COEFFS]) for d in pts]
            self._inc[ctl] = (pts, grids, pts[0], pts[-1])
        self._osc = None
        if kind == "rotary-oscillatory" and db.oscillatory:
            # all derivatives on one grid if they share it; otherwise one grid each
            names = [d for d in OSC_DERIVS if d in db.oscillatory]
            self._osc = [(names_i, _Grid([db.oscillatory[d] for d in names_i]))
                         for names_i in self._group_by_grid(names)]
            # hot path: each derivative as (coefficient index, rate index) -> Cl/Cm/Cn x p/q/r
            self._osc_terms = [(g, [(3 + "lmn".index(d[1]), "pqr".index(d[2])) for d in names_i])
                               for names_i, g in self._osc]

    def _group_by_grid(self, names):
        groups = []
        for d in names:
            t = self.db.oscillatory[d]
            for g in groups:
                t0 = self.db.oscillatory[g[0]]
                if t.axes == t0.axes and all(np.array_equal(a, b) for a, b in zip(t.breakpoints, t0.breakpoints)):
                    g.append(d)
                    break
            else:
                groups.append([d])
        return groups

    # -- lookup core
    def _locate(self, ax: _Axis, x: float):
        bp = ax.bp
        if x < ax.lo - ax.eps or x > ax.hi + ax.eps or x != x:
            if self.policy == "raise" or x != x:
                raise LookupRangeError(
                    f"{self.db.source or self.db.name}: {ax.name} = {x:.6g} outside the data range "
                    f"[{ax.lo:g}, {ax.hi:g}]")
            self.clamp_counts[ax.name] = self.clamp_counts.get(ax.name, 0) + 1
            x = ax.lo if x < ax.lo else ax.hi
        elif x < ax.lo or x > ax.hi:  # round-off beyond an edge: the edge value, not a clamp
            x = ax.lo if x < ax.lo else ax.hi
        i = bisect_right(bp, x) - 1
        if i >= ax.n - 1:
            i = ax.n - 2
        x0 = bp[i]
        return i, (x - x0) / (bp[i + 1] - x0)

    def _lookup(self, g: _Grid, xs) -> list:
        m, flat, st = g.m, g.flat, g.strides
        if g.ndim == 3:
            i, fi = self._locate(g.axes[0], xs[0])
            j, fj = self._locate(g.axes[1], xs[1])
            k, fk = self._locate(g.axes[2], xs[2])
            s0, s1 = st[0], st[1]
            o = i * s0 + j * s1 + k * m
            gi, gj, gk = 1.0 - fi, 1.0 - fj, 1.0 - fk
            w0, w1, w2, w3 = gi * gj * gk, gi * gj * fk, gi * fj * gk, gi * fj * fk
            w4, w5, w6, w7 = fi * gj * gk, fi * gj * fk, fi * fj * gk, fi * fj * fk
            o1, o2, o3 = o + m, o + s1, o + s1 + m
            o4, o5, o6, o7 = o + s0, o + s0 + m, o + s0 + s1, o + s0 + s1 + m
            return [w0 * flat[o + c] + w1 * flat[o1 + c] + w2 * flat[o2 + c] + w3 * flat[o3 + c]
                    + w4 * flat[o4 + c] + w5 * flat[o5 + c] + w6 * flat[o6 + c] + w7 * flat[o7 + c]
                    for c in range(m)]
        if g.ndim == 2:
            i, fi = self._locate(g.axes[0], xs[0])
            j, fj = self._locate(g.axes[1], xs[1])
            s0 = st[0]
            o = i * s0 + j * m
            gi, gj = 1.0 - fi, 1.0 - fj
            w0, w1, w2, w3 = gi * gj, gi * fj, fi * gj, fi * fj
            o1, o2, o3 = o + m, o + s0, o + s0 + m
            return [w0 * flat[o + c] + w1 * flat[o1 + c] + w2 * flat[o2 + c] + w3 * flat[o3 + c]
                    for c in range(m)]
        i, fi = self._locate(g.axes[0], xs[0])
        base = i * m
        return [(1 - fi) * flat[base + c] + fi * flat[base + m + c] for c in range(m)]

    def _control(self, ctl, defl_deg, xs, out):
        pts, grids, lo, hi = self._inc[ctl]
        # round-off beyond a tabulated setting (limits converted rad -> deg) is the setting
        if defl_deg > hi or defl_deg < lo:
            edge = hi if defl_deg > hi else lo
            if abs(defl_deg - edge) > 1e-9 * abs(edge):
                if self.policy == "raise" or edge == 0.0:
                    raise LookupRangeError(
                        f"{self.db.source or self.db.name}: {ctl} = {defl_deg:.4g} deg outside the "
                        f"tabulated settings ({lo:g}..{hi:g} deg)")
                self.clamp_counts[ctl] = self.clamp_counts.get(ctl, 0) + 1
            defl_deg = edge
        k = bisect_right(pts, defl_deg) - 1
        if k >= len(pts) - 1:
            k = len(pts) - 2
        d0, d1 = pts[k], pts[k + 1]
        f = (defl_deg - d0) / (d1 - d0)
        for g, w in ((grids[k], 1.0 - f), (grids[k + 1], f)):
            if g is None or w == 0.0:
                continue
            vals = self._lookup(g, xs[: g.ndim])
            for c in range(6):
                out[c] += w * vals[c]

    # -- public
    def rotary(self, alpha_deg, lambda_, beta_deg, elevator_deg=0.0, rudder_deg=0.0, aileron_deg=0.0):
        """Rotary-balance coefficients (CX, CY, CZ, Cl, Cm, Cn) with control increments.

        Parameters
        ----------
        alpha_deg : float  angle of attack [deg]
        lambda_ : float    spin parameter Omega b / 2V [-]
        beta_deg : float   sideslip [deg]
        elevator_deg, rudder_deg, aileron_deg : float   deflections [deg] (aircraft conventions)
        """
        xs = (alpha_deg, lambda_, beta_deg)
        out = self._lookup(self._rot, xs)
        for ctl, d in (("elevator", elevator_deg), ("rudder", rudder_deg), ("aileron", aileron_deg)):
            if d:
                if ctl not in self._inc:
                    raise LookupRangeError(
                        f"{self.db.source or self.db.name}: no {ctl} data, but {ctl} = {d:.4g} deg requested")
                self._control(ctl, d, xs, out)
        return tuple(out)

    def oscillatory_derivatives(self, alpha_deg, beta_deg=0.0) -> dict:
        """The oscillatory derivatives at (alpha, beta) [per nondimensional rate]; zeros for
        the pure rotary model and for derivatives the data base lacks."""
        out = dict.fromkeys(OSC_DERIVS, 0.0)
        if self._osc:
            for names, g in self._osc:
                vals = self._lookup(g, (alpha_deg, beta_deg)[: g.ndim])
                out.update(zip(names, vals))
        return out

    def coefficients(self, alpha, beta, V, p, q, r, elevator=0.0, rudder=0.0, aileron=0.0):
        """The six body-axis coefficients at an instantaneous state.

        Parameters
        ----------
        alpha, beta : float   angle of attack and sideslip [rad]
        V : float             airspeed [ft/s], > 0
        p, q, r : float       body rates [rad/s]
        elevator, rudder, aileron : float   surface deflections [rad]

        Returns
        -------
        tuple of float  (CX, CY, CZ, Cl, Cm, Cn)
        """
        ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
        vx, vy, vz = ca * cb, sb, sa * cb
        om = p * vx + q * vy + r * vz
        self.omega_ss = om          # read by the runtime for its spin/omega-ss property
        kb = self.b / (2.0 * V)
        a_deg, b_deg = alpha * _RAD2DEG, beta * _RAD2DEG
        xs = (a_deg, om * kb, b_deg)
        out = self._lookup(self._rot, xs)
        for ctl, d in (("elevator", elevator), ("rudder", rudder), ("aileron", aileron)):
            if d:
                if ctl not in self._inc:
                    raise LookupRangeError(
                        f"{self.db.source or self.db.name}: no {ctl} data, but {ctl} = {d * _RAD2DEG:.4g} deg requested")
                self._control(ctl, d * _RAD2DEG, xs, out)
        if self._osc:
            rates = ((p - om * vx) * kb, (q - om * vy) * self.cbar / (2.0 * V), (r - om * vz) * kb)
            for g, terms in self._osc_terms:
                vals = self._lookup(g, (a_deg, b_deg)[: g.ndim])
                for v, (ci, ri) in zip(vals, terms):
                    out[ci] += v * rates[ri]
        return tuple(out)

    @staticmethod
    def resolve(alpha, beta, p, q, r):
        """Split body rates into the quasi-steady spin and the oscillatory remainder.

        Returns
        -------
        (Omega_ss, (p_ss, q_ss, r_ss), (p_osc, q_osc, r_osc))   [rad/s]
        """
        ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
        v = (ca * cb, sb, sa * cb)
        om = p * v[0] + q * v[1] + r * v[2]
        ss = tuple(om * x for x in v)
        return om, ss, (p - ss[0], q - ss[1], r - ss[2])
