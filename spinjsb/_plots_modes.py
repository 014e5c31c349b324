"""Figures of the modal analysis: Argand (time-vector) diagrams of the eigenvectors (the
study's Fig. 2) and the roots of all models on one s-plane per aerodynamic model.

matplotlib with the Agg back end (no display); each PNG is written to a temporary file in
the target folder and renamed, so a reader never sees a half-written figure.
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

__all__ = ["plot_argand", "plot_s_plane"]

_MARKERS = {"3dof-numerical": ("o", 9), "3dof-classical": ("x", 9), "2dof": ("s", 7), "1dof": ("^", 8),
            "double-pole": ("D", 7), "6dof-numerical": ("+", 11)}


def _figure(*a, **k):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt, plt.figure(*a, **k)


def _save(fig, path) -> Path:
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp.png")
    try:
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def plot_argand(modes, path, title: str = "") -> Path:
    """Argand diagram of each named mode's normalized eigenvector.

    Angles are drawn as they are (largest = 1); rates divided by the mode's natural frequency,
    so a rate arrow of the same length as an angle arrow is the rate that angle's oscillation
    would have (p/wn, q/wn, r/wn).
    """
    modes = [m for m in modes if m.eigenvector and m.name in ("A", "B", "C")]
    plt, fig = _figure(figsize=(4.2 * max(1, len(modes)), 4.4))
    for k, m in enumerate(modes, 1):
        ax = fig.add_subplot(1, len(modes), k)
        wn = max(m.omega_n, 1e-12)
        for n, c in zip(m.x_names, m.eigenvector):
            z = c / wn if n in ("p", "q", "r") else c
            lab = f"{n}/wn" if n in ("p", "q", "r") else n
            ax.annotate("", xy=(z.real, z.imag), xytext=(0, 0),
                        arrowprops=dict(arrowstyle="->", lw=1.4))
            ax.text(z.real, z.imag, f" {lab}", fontsize=9)
        lim = 1.15 * max(1.0, max(abs(c / wn if n in ("p", "q", "r") else c)
                                  for n, c in zip(m.x_names, m.eigenvector)))
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.axhline(0, color="0.7", lw=0.6)
        ax.axvline(0, color="0.7", lw=0.6)
        ax.set_title(f"mode {m.name}: {m.sigma:+.3f} ± {m.omega:.3f}j")
        ax.set_xlabel("real")
        if k == 1:
            ax.set_ylabel("imaginary")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    out = _save(fig, path)
    plt.close(fig)
    return out


def plot_s_plane(analysis, path, title: str = "") -> Path:
    """Roots of every model of one :class:`~spinjsb.modes.ModalAnalysis` on one s-plane."""
    plt, fig = _figure(figsize=(7.0, 5.5))
    ax = fig.add_subplot(1, 1, 1)
    for name, ms in analysis.modes.items():
        mk, sz = _MARKERS.get(name, ("*", 8))
        pts = []
        for m in ms:
            pts.append(m.eigenvalue)
            if m.oscillatory:
                pts.append(m.eigenvalue.conjugate())
        pts = np.array(pts)
        ax.plot(pts.real, pts.imag, mk, ms=sz, mfc="none" if mk not in ("x", "+") else None,
                label=name, linestyle="none")
        for m in ms:
            if m.name in ("A", "B", "C", "A/B"):
                ax.annotate(m.name, (m.sigma, m.omega), textcoords="offset points", xytext=(5, 5), fontsize=8)
    ax.axvline(0, color="k", lw=0.8)
    ax.axhline(0, color="0.7", lw=0.6)
    ax.set_xlabel("real part sigma [1/s]")
    ax.set_ylabel("imaginary part omega [rad/s]")
    ax.set_title(title or f"roots about the steady spin ({analysis.aero_kind})")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = _save(fig, path)
    plt.close(fig)
    return out
