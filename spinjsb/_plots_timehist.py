"""The study's seven-panel time-history figure (METHOD.md section 8): alpha, beta, total
angular velocity, descent speed, p, q, r against time, in degrees, deg/s and ft/s, with the
histories of several runs (the two aerodynamic models) overlaid.  PNG written atomically
(temporary file in the same folder, then rename); matplotlib's Agg backend, no display.
"""
from __future__ import annotations

import math
from pathlib import Path
from ._io import save_figure

__all__ = ["plot_time_histories", "PANELS"]

#: (channel, axis label, factor from internal units)
PANELS = (
    ("alpha", "alpha, deg", 180 / math.pi),
    ("beta", "beta, deg", 180 / math.pi),
    ("omega_total", "|omega|, deg/s", 180 / math.pi),
    ("vz", "Vz, ft/s", 1.0),
    ("p", "p, deg/s", 180 / math.pi),
    ("q", "q, deg/s", 180 / math.pi),
    ("r", "r, deg/s", 180 / math.pi),
)

_STYLE = {"rotary-oscillatory": dict(color="C0", ls="-"), "rotary": dict(color="C3", ls="--")}


def plot_time_histories(histories: dict, path, title: str | None = None) -> Path:
    """Draw the seven-panel figure.

    Parameters
    ----------
    histories : dict
        label -> TimeHistory (internal units); the labels 'rotary-oscillatory' and 'rotary'
        get the study's solid and dashed lines.
    path : path      PNG to write (atomically)
    title : str, optional

    Returns
    -------
    Path of the PNG.
    """
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    path = Path(path)
    fig = Figure(figsize=(8.5, 11.0))
    axes = fig.subplots(len(PANELS), 1, sharex=True)
    for ax, (name, label, f) in zip(axes, PANELS):
        for i, (lab, th) in enumerate(histories.items()):
            if name not in th:
                continue
            st = _STYLE.get(lab, dict(color=f"C{i + 1}", ls="-"))
            ax.plot(th.time, th[name] * f, lw=1.0, label=lab, **st)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
    axes[-1].set_xlabel("time, s")
    axes[0].legend(loc="best", fontsize=8)
    first = next(iter(histories.values()), None)
    pert = first.meta.get("perturb_alpha_deg") if first is not None else None
    fig.suptitle(title or ("6-DOF time history from the trim" + (f", alpha perturbation {pert:g} deg"
                                                                 if pert is not None else "")))
    fig.tight_layout()
    save_figure(fig, path, dpi=110)
    return path
