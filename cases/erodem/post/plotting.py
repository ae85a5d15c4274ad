"""Figures of the post-processing (matplotlib, Agg backend: no display needed).

Every figure states its quantities with SI units on the axes; the paper's three extrados wear
zones (docs/model.md finding 1: 30-40, 100-110, 170-180 deg) are shaded on 180-degree bends for
orientation, and the peaks found by erodem.post.peaks are marked.
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The paper's wear zones on the extrados of the U-bend, deg (docs/model.md, finding 1).
PAPER_ZONES_DEG = ((30.0, 40.0), (100.0, 110.0), (170.0, 180.0))
_DPI = 120


def _shade_zones(ax, bend_angle_deg):
    if abs(bend_angle_deg - 180.0) > 1e-6:
        return
    for k, (lo, hi) in enumerate(PAPER_ZONES_DEG, start=1):
        ax.axvspan(lo, hi, color="0.88", zorder=0)
        ax.text(0.5 * (lo + hi), 0.01, f"paper\nzone {k}", transform=ax.get_xaxis_transform(),
                ha="center", va="bottom", fontsize=7, color="0.35")


def _mass_axis(ax, rho):
    if rho is not None and np.isfinite(rho):
        sec = ax.secondary_yaxis("right", functions=(lambda r: r * rho, lambda m: m / rho))
        sec.set_ylabel("mass-loss rate (kg m$^{-2}$ s$^{-1}$)")


def _curve(ax, x, c, label, color=None, style="-", scale=1.0):
    y = c.rate * scale
    line, = ax.plot(x, y, style, drawstyle="steps-mid", label=label, color=color, lw=1.4)
    if c.rate_sem is not None:
        e = c.rate_sem * scale
        ax.fill_between(x, y - e, y + e, step="mid", alpha=0.25,
                        color=line.get_color(), lw=0,
                        label=f"{label}: ±1 s.e. ({c.n_windows} sub-windows)")
    return line


def plot_wear_curve(prof, peaks, bend_angle_deg, path, title="", scale=1.0,
                    ylabel="penetration rate (m/s)", mass_axis=True):
    """Extrados and whole-wall penetration rate (times scale) against bend angle, peaks marked."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    _shade_zones(ax, bend_angle_deg)
    x = prof.extrados.mid
    _curve(ax, x, prof.extrados, f"extrados, |phi| <= {0.5 * prof.band_deg:g} deg", "C3",
           scale=scale)
    _curve(ax, x, prof.wall, "whole circumference", "C0", "--", scale=scale)
    for pk in peaks:
        ax.plot(pk.x, pk.value * scale, "kv", ms=7)
        ax.annotate(f"#{pk.rank}: {pk.x:.1f} deg", (pk.x, pk.value * scale), xytext=(0, 8),
                    textcoords="offset points", ha="center", fontsize=8)
    ax.set_xlim(0.0, bend_angle_deg)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("bend angle theta (deg), 0 = bend inlet")
    ax.set_ylabel(ylabel)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    if mass_axis:
        _mass_axis(ax, prof.wall_density)
    ax.set_title(title or f"wear rate along the bend ({prof.bin_deg:g}-deg bins)", fontsize=10)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_along_pipe(prof, bend_angle_deg, path, title=""):
    """Inlet leg | bend | outlet leg, whole circumference and extrados, one y scale."""
    fig, axes = plt.subplots(1, 3, figsize=(11, 4), sharey=True,
                             gridspec_kw={"width_ratios": [1, 1.6, 1]})
    for ax, c, ce, xl in ((axes[0], prof.inlet, prof.inlet_extrados,
                           "inlet leg: position before bend start (m)"),
                          (axes[1], prof.wall, prof.extrados, "bend angle theta (deg)"),
                          (axes[2], prof.outlet, prof.outlet_extrados,
                           "outlet leg: position after bend end (m)")):
        _curve(ax, ce.mid, ce, "extrados", "C3")
        _curve(ax, c.mid, c, "whole circumference", "C0", "--")
        ax.set_xlabel(xl, fontsize=9)
        ax.set_xlim(c.edges[0], c.edges[-1])
        ax.grid(alpha=0.3)
    _shade_zones(axes[1], bend_angle_deg)
    axes[0].set_ylim(bottom=0.0)
    axes[0].set_ylabel("penetration rate (m/s)")
    axes[0].ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    handles, labels = axes[1].get_legend_handles_labels()
    fig.suptitle(title or "wear rate along the pipe", fontsize=10)
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=4)
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_wall_map(prof, path, title=""):
    """Unrolled bend wall: bend angle x circumferential angle, colour = penetration rate."""
    fig, ax = plt.subplots(figsize=(9, 4.5))
    data = np.ma.masked_invalid(prof.map_rate.T)
    cmap = plt.get_cmap("inferno").copy()
    cmap.set_bad("0.75")
    mesh = ax.pcolormesh(prof.map_theta_edges, prof.map_phi_edges, data, cmap=cmap,
                         shading="flat", vmin=0.0)
    cb = fig.colorbar(mesh, ax=ax, pad=0.02)
    cb.set_label("penetration rate (m/s)")
    cb.formatter.set_powerlimits((-2, 3))
    cb.update_ticks()
    for y in (-0.5 * prof.band_deg, 0.5 * prof.band_deg):
        ax.axhline(y, color="c", lw=0.8, ls="--")
    ax.text(prof.map_theta_edges[-1], 0.5 * prof.band_deg, " extrados band", color="c",
            fontsize=7, va="bottom", ha="right")
    ax.set_yticks([-180, -90, 0, 90, 180])
    ax.set_yticklabels(["-180\nintrados", "-90", "0\nextrados", "90", "180\nintrados"], fontsize=8)
    ax.set_xlabel("bend angle theta (deg), 0 = bend inlet")
    ax.set_ylabel("circumferential angle phi (deg)")
    ax.set_title(title or "wear of the unrolled bend wall (grey: no triangle)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_map_panels(maps, path, title="", xlabel="bend angle theta (deg), 0 = bend inlet"):
    """Unrolled wall maps of several runs, one panel each, one colour scale.
    maps = [(label, x_edges, phi_edges, rate)], x the bend angle unless xlabel says otherwise."""
    top = max([np.nanmax(r) for _, _, _, r in maps if np.any(np.isfinite(r))] or [1.0])
    fig, axes = plt.subplots(len(maps), 1, figsize=(9, 1.0 + 2.2 * len(maps)), sharex=True,
                             squeeze=False)
    cmap = plt.get_cmap("inferno").copy()
    cmap.set_bad("0.75")
    for ax, (label, te, pe, rate) in zip(axes[:, 0], maps):
        mesh = ax.pcolormesh(te, pe, np.ma.masked_invalid(rate.T), cmap=cmap, shading="flat",
                             vmin=0.0, vmax=top)
        ax.set_yticks([-180, 0, 180])
        ax.set_yticklabels(["-180", "0 extr.", "180"], fontsize=8)
        ax.set_ylabel("phi (deg)", fontsize=9)
        ax.set_title(label, fontsize=9, loc="left")
    axes[-1, 0].set_xlabel(xlabel)
    cb = fig.colorbar(mesh, ax=axes[:, 0].tolist(), pad=0.02)
    cb.set_label("penetration rate (m/s)")
    cb.formatter.set_powerlimits((-2, 3))
    cb.update_ticks()
    fig.suptitle(title or "wear of the unrolled bend wall (common scale; grey: no triangle)",
                 fontsize=10)
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_sector_speed(x, curves, bend_angle_deg, path, title=""):
    """Mean particle speed per sector; curves = [(label, mean, std, count)]."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    _shade_zones(ax, bend_angle_deg)
    for k, (label, mean, std, cnt) in enumerate(curves):
        color = f"C{k % 10}"
        ax.plot(x, mean, "o-", ms=3, label=label, color=color, lw=1.2)
        with np.errstate(invalid="ignore", divide="ignore"):
            sem = np.where(cnt > 1, std / np.sqrt(np.maximum(cnt, 1)), np.nan)
        ax.fill_between(x, mean - sem, mean + sem, alpha=0.2, color=color, lw=0)
    ax.set_xlim(0.0, bend_angle_deg)
    ax.set_xlabel("bend angle theta (deg), 0 = bend inlet")
    ax.set_ylabel("mean particle speed (m/s)")
    ax.set_title(title or "mean particle speed per sector (band: ±1 s.e. of the samples)",
                 fontsize=10)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_speed_extremes(x, curves, bend_angle_deg, path, title=""):
    """Largest (solid) and smallest (dashed) particle speed per sector; curves = [(label,
    vmax, vmin)] (Fig. 15)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    _shade_zones(ax, bend_angle_deg)
    for k, (label, vmax, vmin) in enumerate(curves):
        color = f"C{k % 10}"
        ax.plot(x, vmax, "-", label=f"{label}: largest", color=color, lw=1.3)
        ax.plot(x, vmin, "--", label=f"{label}: smallest", color=color, lw=1.3)
    ax.set_xlim(0.0, bend_angle_deg)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("bend angle theta (deg), 0 = bend inlet")
    ax.set_ylabel("particle speed (m/s)")
    ax.set_title(title or "particle speed extremes per sector", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_compare(x, runs, bend_angle_deg, path, title="", ylabel="penetration rate (m/s)"):
    """Several runs' extrados curves on one plot; runs = [(label, rate, sem or None, n_windows)]."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    _shade_zones(ax, bend_angle_deg)
    for k, (label, rate, sem, nw) in enumerate(runs):
        color = f"C{k % 10}"
        ax.plot(x, rate, "-", drawstyle="steps-mid", label=label, color=color, lw=1.4)
        if sem is not None:
            ax.fill_between(x, rate - sem, rate + sem, step="mid", alpha=0.22, color=color, lw=0)
    ax.set_xlim(0.0, bend_angle_deg)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("bend angle theta (deg), 0 = bend inlet")
    ax.set_ylabel(ylabel)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    ax.set_title(title or "extrados wear rate (bands: ±1 s.e., batch means)", fontsize=10)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_totals(series, path, title="", mass=False, xlabel="gas velocity (m/s)"):
    """Total wear rate against gas velocity (or the quantity named by xlabel);
    series = [(label, u, value, sem)] arrays."""
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, (label, u, v, e) in enumerate(series):
        order = np.argsort(u)
        ax.errorbar(np.asarray(u)[order], np.asarray(v)[order],
                    yerr=None if e is None or not np.any(np.isfinite(e)) else np.asarray(e)[order],
                    fmt="o-", capsize=3, label=label, color=f"C{k % 10}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("total wear rate (kg/s)" if mass else "total wear rate (m$^3$/s)")
    ax.set_ylim(bottom=0.0)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    ax.set_title(title or "total wear rate of the wall (error bars: ±1 s.e.)", fontsize=10)
    if any(lbl for lbl, *_ in series):
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def plot_radius_curves(by_theta, by_s, bend_angle_deg, path, title=""):
    """Extrados penetration rate of several geometries against the bend angle (left) and the
    distance along the extrados in pipe diameters (right); each list [(label, x, rate, sem)]."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for ax, curves, xl in ((axes[0], by_theta, "bend angle theta (deg), 0 = bend inlet"),
                           (axes[1], by_s, "distance along the extrados s/D = theta (R/D + 1/2)")):
        for k, (label, x, rate, sem) in enumerate(curves):
            color = f"C{k % 10}"
            ax.plot(x, rate, "-", drawstyle="steps-mid", label=label, color=color, lw=1.4)
            if sem is not None and np.any(np.isfinite(sem)):
                ax.fill_between(x, rate - sem, rate + sem, step="mid", alpha=0.22, color=color,
                                lw=0)
        ax.set_xlabel(xl)
        ax.set_xlim(left=0.0)
        ax.grid(alpha=0.3)
    axes[0].set_xlim(0.0, bend_angle_deg)
    axes[0].set_ylim(bottom=0.0)
    axes[0].set_ylabel("extrados penetration rate (m/s)")
    axes[0].ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    axes[1].legend(fontsize=8)
    fig.suptitle(title or "extrados wear per unit area against angle and against distance",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)
