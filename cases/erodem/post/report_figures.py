"""Figures of erodem-report, each a PNG with the CSV behind it (docs/report.md).

The plots are drawn by erodem.post.plotting (the same figures as erodem-compare,
erodem-total-wear and erodem-sector-speed) from the runs' binned wear, every wear rate times the
run's rate_scale (the wear at the paper's particle mass flow; stated in each CSV header). Impact
spectra (Fig. 10) and particle tracks (Fig. 8) come from erodem.post.spectra / erodem.post.tracks
when those modules and the runs' impact / particle files exist. Each function returns a Figure
(name, png or None, csv or None, note) for the report.
"""

import glob
import math
import os
from dataclasses import dataclass

import numpy as np

from . import plotting
from .compare import column_prefix
from .errors import PostError
from .particles import sector_speed
from .post import write_csv
from .report_study import SIZE, VELOCITY

SCALE_NOTE = ("every wear rate x the run's rate_scale = nominal mass flow / run mass flow "
              "(wear at the paper's particle mass flow; dilute one-way coupled flow: wear "
              "proportional to the feed)")
PARTICLE_GLOB = os.path.join("dem", "particles_*.txt")
IMPACT_GLOB = os.path.join("dem", "impacts_*.csv")


@dataclass
class Figure:
    name: str
    title: str
    png: str = None
    csv: str = None
    note: str = ""


def label(rd, vary=None):
    r = rd.run
    if vary == SIZE:
        return f"{r.diameter_m * 1e6:g} um"
    if vary == VELOCITY:
        return f"{r.gas_velocity_m_s:g} m/s"
    if vary == "r_over_d":
        return f"R/D {r.r_over_d:g}"
    return r.name


def extrados_figure(out, name, title, rds, vary=None, labels=None):
    """Extrados wear rate of several runs vs bend angle, +-1 s.e. bands (Figs. 7, 9a, 13);
    labels: {run name: legend label} in place of label(rd, vary)."""
    if not rds:
        return Figure(name, title, note="no run with wear data")
    mid = rds[0].prof.extrados.mid
    for d in rds[1:]:
        if len(d.prof.extrados.mid) != len(mid) or np.max(np.abs(d.prof.extrados.mid - mid)) > 1e-9:
            raise PostError(f"run '{d.run.name}': bend-angle bins differ from run "
                            f"'{rds[0].run.name}' (different bend angle)")
    edges = rds[0].prof.extrados.edges
    header, cols = ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"], [edges[:-1], edges[1:], mid]
    curves = []
    for d in rds:
        _, rate, sem = d.extrados()
        p = column_prefix(d.run.name)
        header += [f"{p}_rate_m_s", f"{p}_rate_sem_m_s"]
        cols += [rate, sem if sem is not None else np.full(len(rate), np.nan)]
        lbl = labels[d.run.name] if labels else label(d, vary)
        curves.append((f"{lbl} ({d.n_sub} sub-windows)", rate, sem, d.n_sub))
    meta = {"curve": "extrados wear rate (|phi| <= band/2), sum W / (sum area * window) per bin",
            "scaling": SCALE_NOTE, "sem": "batch means over sub-windows, std/sqrt(K)"}
    meta.update({f"run {column_prefix(d.run.name)}": f"{d.run.case_dir}, rate_scale "
                 f"{d.scale:.6g}" for d in rds})
    if labels:
        meta.update({f"label {column_prefix(d.run.name)}": labels[d.run.name] for d in rds})
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, header, cols, meta)
    plotting.plot_compare(mid, curves, rds[0].bend.angle_deg, png,
                          f"{title} (at the paper's mass flow; bands ±1 s.e.)")
    return Figure(name, title, png, csv)


def map_columns(maps):
    """The CSV columns of wall maps [(label, row edges, phi edges, rate[row, phi]), ...]: label,
    row lo/hi, phi lo/hi, rate, one line per cell (rows first)."""
    cols = [[] for _ in range(6)]
    for lbl, re_, pe, rate in maps:
        ti, pj = np.meshgrid(np.arange(len(re_) - 1), np.arange(len(pe) - 1), indexing="ij")
        ti, pj = ti.ravel(), pj.ravel()
        for c, v in zip(cols, ([lbl] * len(ti), re_[ti], re_[ti + 1], pe[pj], pe[pj + 1],
                               rate.ravel())):
            c.extend(v)
    return cols


def map_figure(out, name, title, rds, vary, labels=None):
    """Unrolled wall maps of a sweep on one colour scale (Figs. 6, 14a); labels as in
    extrados_figure."""
    if not rds:
        return Figure(name, title, note="no run with wear data")
    maps = [(labels[d.run.name] if labels else label(d, vary), d.prof.map_theta_edges, d.prof.map_phi_edges,
             d.prof.map_rate * d.scale) for d in rds]
    cols = map_columns(maps)
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, ["run", "theta_lo_deg", "theta_hi_deg", "phi_lo_deg", "phi_hi_deg", "rate_m_s"],
              cols, {"phi": "0 = extrados, +-180 = intrados", "scaling": SCALE_NOTE,
                     "rate": "sum W / (sum area * window) per cell; nan = no triangle"})
    plotting.plot_map_panels(maps, png, f"{title}: unrolled bend wall (one colour scale, "
                             "paper's mass flow)")
    return Figure(name, title, png, csv)


def totals_figure(out, name, title, rds, vary, xlabel, xscale=1.0):
    """Total wear rate (scaled, ±1 s.e.) against the swept quantity (Fig. 9b)."""
    if not rds:
        return Figure(name, title, note="no run with wear data")
    x = np.array([getattr(d.run, vary) * xscale for d in rds])
    v = np.array([d.total for d in rds])
    e = np.array([d.total_sem for d in rds])
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, ["run", f"{vary}", "total_wear_rate_m3_s", "total_wear_rate_sem_m3_s",
                    "window_s", "sub_windows", "rate_scale"],
              [[d.run.name for d in rds], [getattr(d.run, vary) for d in rds], v, e,
               [d.window_s for d in rds], [d.n_sub for d in rds], [d.scale for d in rds]],
              {"total_wear_rate": "sum over all wall triangles of W / window; sem: batch means",
               "scaling": SCALE_NOTE})
    plotting.plot_totals([("", x, v, e)], png, f"{title} (paper's mass flow; ±1 s.e.)",
                         xlabel=xlabel)
    return Figure(name, title, png, csv)


def spectra_figure(out, name, title, rds):
    """Impact speed/angle spectra per zone (Fig. 10) via erodem.post.spectra."""
    have = [d for d in rds if glob.glob(os.path.join(d.run.case_dir, IMPACT_GLOB))]
    if not have:
        return Figure(name, title, note="not recorded (no dem/impacts_*.csv in the runs)")
    try:
        from . import spectra
    except ImportError:
        return Figure(name, title, note="not available (module erodem.post.spectra missing)")
    from .report_zones import ZONES_DEG
    res = spectra.impact_spectra([(label(d, None), [d.run.case_dir]) for d in have],
                                 zones=ZONES_DEG, quiet=True)
    spectra.write_spectra(res, out, name, f"{title} (as simulated, not scaled to the "
                          "paper's feed)")
    note = "" if len(have) == len(rds) else (
        "not recorded for " + ", ".join(d.run.name for d in rds if d not in have))
    return Figure(name, title, os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv"),
                  note)


def tracks_figure(out, name, title, rd):
    """Particle tracks of one run (Fig. 8) via erodem.post.tracks."""
    files = sorted(glob.glob(os.path.join(rd.run.case_dir, PARTICLE_GLOB)))
    if not files:
        return Figure(name, title, note=f"not recorded (no {PARTICLE_GLOB} in {rd.run.name})")
    try:
        from . import tracks
    except ImportError:
        return Figure(name, title, note="not available (module erodem.post.tracks missing)")
    res = tracks.particle_tracks([(label(rd), [rd.run.case_dir])])
    tracks.write_tracks(res, out, name, title)
    return Figure(name, title, os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv"))

def sector_speed_figure(out, name, title, rds, vary):
    """Mean particle speed per 3-deg sector (Fig. 11) from the runs' particle dumps."""
    have = [(d, sorted(glob.glob(os.path.join(d.run.case_dir, PARTICLE_GLOB)))) for d in rds]
    have = [(d, f) for d, f in have if f]
    if not have:
        return Figure(name, title, note=f"not recorded (no {PARTICLE_GLOB} in the runs)")
    header, cols, curves, edges = None, None, [], None
    for d, files in have:
        edges, mean, std, cnt = sector_speed(d.bend, files, d.prof.bin_deg)
        if header is None:
            header = ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"]
            cols = [edges[:-1], edges[1:], 0.5 * (edges[:-1] + edges[1:])]
        p = column_prefix(d.run.name)
        header += [f"{p}_mean_speed_m_s", f"{p}_std_speed_m_s", f"{p}_samples"]
        cols += [mean, std, cnt]
        curves.append((label(d, vary), mean, std, cnt))
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, header, cols, {"speed": "mean |v| of particle centres in the sector over all "
                                  "snapshots; std = sample standard deviation"})
    plotting.plot_sector_speed(cols[2], curves, have[0][0].bend.angle_deg, png, title)
    return Figure(name, title, png, csv)


def _fin(v):
    return v if isinstance(v, (int, float)) and math.isfinite(v) else math.nan


def paper_core_hours(d):
    """report_run.Timing.paper_core_hours of a run, NaN when its inputs are missing."""
    t = d.timing
    ok = t.steps > 0 and t.mean_in_flight > 0 and t.dt_s > 0 and t.peak_in_flight > 0
    return _fin(t.paper_core_hours(d.scale)) if ok else math.nan


def run_time_figure(out, name, rds, gas_times):
    """Wall time of the dem stage per run, core-seconds per simulated second and per
    particle-step; gas stage times per gas case."""
    import matplotlib.pyplot as plt
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    t = [d.timing for d in rds]
    per_sim = [_fin(x.core_s_per_simulated_s) if x.simulated_s > 0 else math.nan for x in t]
    per_ps = [_fin(x.core_s_per_particle_step) if x.mean_in_flight > 0 and x.steps > 0
              else math.nan for x in t]
    write_csv(csv, ["run", "diameter_m", "gas_velocity_m_s", "dem_wall_s", "post_wall_s", "ranks",
                    "steps", "dt_s", "simulated_s", "mean_in_flight", "peak_in_flight",
                    "core_s_per_simulated_s", "core_s_per_particle_step",
                    "paper_run_core_h_estimate", "in_flight_source"],
              [[d.run.name for d in rds], [d.run.diameter_m for d in rds],
               [d.run.gas_velocity_m_s for d in rds], [x.dem_s for x in t],
               [x.post_s for x in t], [x.ranks for x in t], [x.steps for x in t],
               [x.dt_s for x in t], [x.simulated_s for x in t], [x.mean_in_flight for x in t],
               [x.peak_in_flight for x in t], per_sim, per_ps,
               [paper_core_hours(d) for d in rds], [x.in_flight_source for x in t]],
              {"cost": "core_s = wall s x ranks; per particle-step = core_s / (steps x mean "
                       "particles in flight)",
               "paper_run_core_h_estimate": "core_s_per_particle_step x (11 s / dt) x "
                       "peak_in_flight x rate_scale / 3600 (paper: 1 s fill + 10 s wear at "
                       "the nominal feed)"} | {
                  f"gas {g}": ", ".join(f"{k} {v:.6g} s" for k, v in st.items())
                  for g, st in gas_times.items()})
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.2))
    names = [d.run.name for d in rds]
    y = np.arange(len(names))
    for k, (ax, vals, xl) in enumerate(((axes[0], [x.dem_s for x in t], "dem stage wall time (s)"),
                                        (axes[1], per_sim, "core-s per simulated s"),
                                        (axes[2], per_ps, "core-s per particle-step"))):
        ax.barh(y, vals, color=f"C{k}")
        ax.set_yticks(y, names if k == 0 else [""] * len(y), fontsize=7)
        ax.set_xlabel(xl)
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 4))
    gn = list(gas_times)
    bottom = np.zeros(len(gn))
    for k, st in enumerate(("mesh", "cfd", "export")):
        vals = np.array([np.nan_to_num(gas_times[g].get(st, math.nan)) for g in gn])
        axes[3].bar(gn, vals, bottom=bottom, label=st, color=f"C{k + 3}")
        bottom += vals
    axes[3].set_ylabel("gas stage wall time (s)")
    axes[3].tick_params(axis="x", labelsize=7, rotation=30)
    if gn:
        axes[3].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle("run time (wall clock; cost in core-seconds)", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=plotting._DPI)
    plt.close(fig)
    return Figure(name, "run time", png, csv)
