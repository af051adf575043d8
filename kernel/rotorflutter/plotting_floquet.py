"""Figures of the Floquet chapter: the local speed over the rotor disc, frozen snapshots around the azimuth, and
the Floquet growth rate against forward speed. Plain NumPy inputs; each function returns its figure."""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np


def disc_speed_map(mu: float, root_cutout: float = 0.0, speed_kt: float | None = None):
    """U_T/ΩR = r + μ sin ψ over the disc (flight upwards, ψ = 0 over the tail, advancing side right), with the
    reversed-flow circle r = −μ sin ψ (diameter μR, on the retreating side)."""
    r = np.linspace(max(root_cutout, 0.0), 1.0, 80)
    psi = np.linspace(0.0, 2 * np.pi, 241)
    R, P = np.meshgrid(r, psi)
    U = R + mu * np.sin(P)
    X, Y = R * np.sin(P), -R * np.cos(P)
    fig, ax = plt.subplots(figsize=(5.4, 4.6))
    lim = max(abs(U.min()), abs(U.max()))
    cs = ax.contourf(X, Y, U, levels=np.linspace(-lim, lim, 25), cmap="RdBu_r")
    t = np.linspace(np.pi, 2 * np.pi, 200)
    rc = -mu * np.sin(t)
    ax.plot(rc * np.sin(t), -rc * np.cos(t), "k--", lw=1.2, label="reversed flow inside: r < −μR sin ψ")
    ax.set_aspect("equal")
    ax.set_xlabel("lateral position / R (advancing side right)")
    ax.set_ylabel("position / R (flight direction up)")
    title = f"μ = {mu:.2f}" + ("" if speed_kt is None else f" ({speed_kt:.0f} kt)")
    ax.set_title(f"local tangential speed $U_T/\\Omega R$, {title}")
    fig.colorbar(cs, ax=ax, label="$U_T/\\Omega R$")
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    return fig


def sigma_around_azimuth(psi_deg, sigma, floquet_sigma: float, speed_kt: float):
    """The largest σ of the snapshot frozen at each azimuth, against the Floquet exponent of the same speed."""
    fig, ax = plt.subplots(figsize=(6.2, 3.6))
    ax.plot(psi_deg, sigma, "C0-", label="snapshot frozen at ψ: largest σ")
    ax.axhline(floquet_sigma, color="C3", lw=1.5, label="Floquet (around the azimuth): largest σ")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.axvline(90.0, color="0.5", ls=":", lw=1.0, label="ψ = 90° (the thesis' snapshot)")
    ax.set_xlim(0, 360)
    ax.set_xticks(range(0, 361, 45))
    ax.set_xlabel("azimuth ψ (deg)")
    ax.set_ylabel("σ (1/s)")
    ax.set_title(f"frozen snapshots around the rotor at {speed_kt:.0f} kt")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def sigma_against_speed(curves: dict, mach_limit_kt: float | None = None):
    """Floquet's largest σ (solid) and the ψ = 90° snapshot's (dashed) against forward speed; ``curves`` maps a
    label to (speeds kt, Floquet σ, snapshot σ); speeds beyond ``mach_limit_kt`` (the model's Mach range) shaded."""
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    if mach_limit_kt is not None:
        top = max(float(np.nanmax(v)) for v, _, _ in curves.values())
        if mach_limit_kt < top:
            ax.axvspan(mach_limit_kt, top, color="0.9", zorder=0, label="beyond the Mach range")
    for i, (label, (v, fl, sn)) in enumerate(curves.items()):
        ax.plot(v, fl, "-", color=f"C{i}", label=f"{label}: Floquet")
        ax.plot(v, sn, "--", color=f"C{i}", lw=1.0, label=f"{label}: snapshot ψ = 90°")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xlabel("forward speed (kt)")
    ax.set_ylabel("largest σ (1/s)")
    ax.set_yscale("symlog", linthresh=1.0)
    ax.set_title("least stable root: around the azimuth against the advancing-blade snapshot")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    return fig
