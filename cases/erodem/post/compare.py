"""erodem-compare: the extrados wear rate of several runs against bend angle on one plot
(the paper's Figs. 7 and 9a), with a batch-means band (+-1 standard error) for every run that has
several sub-window wear files. Writes NAME.png, NAME.csv (the curves behind the plot) and
NAME_peaks.csv (the three largest peaks per run, erodem.post.peaks).
"""

import argparse
import os
import re
import sys

import numpy as np

from . import binning, peaks as peakmod, plotting
from .errors import InputError, PostError
from .post import write_csv
from .runs import extrados_curve, wall_map


def column_prefix(label):
    """A CSV-safe column prefix from a run label ('150 um' -> '150_um')."""
    p = re.sub(r"[^A-Za-z0-9.+-]+", "_", label).strip("_")
    return p or "run"


def compare(runs, out_dir, name="compare_extrados", bend_json=None,
            bin_deg=binning.DEFAULT_BIN_DEG, band_deg=binning.DEFAULT_BAND_DEG,
            which="extrados", title="", normalize=False):
    """runs = [(label, [paths])]; returns {label: (rate, sem, peaks)}.

    normalize divides each run's curve (and band) by its own maximum, to compare the shapes of
    wear laws of different magnitude (e.g. SIEM against LIGGGHTS' finnie).
    """
    if not runs:
        raise PostError("no runs given; use --run LABEL PATH [PATH ...]")
    labels = [lbl for lbl, _ in runs]
    prefixes = [column_prefix(lbl) for lbl in labels]
    if len(set(prefixes)) != len(prefixes):
        raise PostError(f"run labels {labels} are not distinct after making them CSV-safe "
                        f"({prefixes})")
    curves, edges0, angle0 = [], None, None
    for label, paths in runs:
        edges, rate, sem, nw, rho, angle = extrados_curve(paths, bend_json, bin_deg, band_deg,
                                                          which)
        if edges0 is None:
            edges0, angle0 = edges, angle
        elif len(edges) != len(edges0) or np.max(np.abs(edges - edges0)) > 1e-9:
            raise PostError(f"run '{label}': its bend-angle bins differ from run '{labels[0]}' "
                            "(different bend angle or bin width)")
        if normalize:
            top = np.nanmax(rate) if np.any(rate > 0) else 1.0
            rate, sem = rate / top, None if sem is None else sem / top
        found = peakmod.find_peaks(0.5 * (edges[:-1] + edges[1:]), rate)
        curves.append((label, rate, sem, nw, found))
    os.makedirs(out_dir, exist_ok=True)
    mid = 0.5 * (edges0[:-1] + edges0[1:])
    header, cols = ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"], [edges0[:-1], edges0[1:], mid]
    unit = "rel" if normalize else "m_s"
    for p, (label, rate, sem, nw, _) in zip(prefixes, curves):
        header += [f"{p}_rate_{unit}", f"{p}_rate_sem_{unit}"]
        cols += [rate, sem if sem is not None else np.full(len(rate), np.nan)]
    meta = {"curve": f"{which} wear rate, sum W / (sum area * window) per bin"
                     + (", divided by each run's maximum" if normalize else ""),
            "extrados_band_deg": f"{band_deg:g}", "sem": "batch means over sub-windows, "
            "std/sqrt(K); nan with a single window"}
    meta.update({f"run {p}": f"{label} ({nw} sub-window(s)): {' '.join(paths)}"
                 for p, (label, paths), (_, _, _, nw, _) in zip(prefixes, runs, curves)})
    write_csv(os.path.join(out_dir, f"{name}.csv"), header, cols, meta)
    rows = [(label, pk) for label, _, _, _, found in curves for pk in found]
    write_csv(os.path.join(out_dir, f"{name}_peaks.csv"),
              ["run", "rank", "theta_deg", f"rate_{unit}", f"prominence_{unit}"],
              [[r[0] for r in rows], [r[1].rank for r in rows], [r[1].x for r in rows],
               [r[1].value for r in rows], [r[1].prominence for r in rows]])
    plotting.plot_compare(mid, [(lbl, r, s, nw) for lbl, r, s, nw, _ in curves], angle0,
                          os.path.join(out_dir, f"{name}.png"),
                          title or f"{which} wear rate (bands: ±1 s.e., batch means)",
                          ylabel="rate / maximum of the run (-)" if normalize
                          else "penetration rate (m/s)")
    return {lbl: (r, s, f) for lbl, r, s, _, f in curves}


def compare_maps(runs, out_dir, name="compare_extrados", bend_json=None,
                 bin_deg=binning.DEFAULT_BIN_DEG, phi_bin_deg=binning.DEFAULT_PHI_BIN_DEG,
                 title=""):
    """Wall maps of several runs (Fig. 6): NAME_maps.png and NAME_maps.csv (long format)."""
    maps = []
    for label, paths in runs:
        te, pe, rate = wall_map(paths, bend_json, bin_deg, phi_bin_deg)
        if maps and (rate.shape != maps[0][3].shape or np.max(np.abs(te - maps[0][1])) > 1e-9):
            raise PostError(f"run '{label}': its map cells differ from run '{maps[0][0]}'")
        maps.append((label, te, pe, rate))
    os.makedirs(out_dir, exist_ok=True)
    cols = [[], [], [], [], [], []]
    for label, te, pe, rate in maps:
        ti, pj = np.meshgrid(np.arange(len(te) - 1), np.arange(len(pe) - 1), indexing="ij")
        ti, pj = ti.ravel(), pj.ravel()
        for c, v in zip(cols, ([label] * len(ti), te[ti], te[ti + 1], pe[pj], pe[pj + 1],
                               rate.ravel())):
            c.extend(v)
    write_csv(os.path.join(out_dir, f"{name}_maps.csv"),
              ["run", "theta_lo_deg", "theta_hi_deg", "phi_lo_deg", "phi_hi_deg", "rate_m_s"],
              cols, {"phi": "0 = extrados, +-180 = intrados", "rate": "sum W / (sum area * "
                     "window) per cell; nan = no triangle"})
    plotting.plot_map_panels(maps, os.path.join(out_dir, f"{name}_maps.png"), title)
    return maps


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-compare",
        description="Extrados wear rate against bend angle for several runs on one plot, with "
                    "a +-1 standard-error band (batch means) for runs given several sub-window "
                    "wear files. Writes NAME.png, NAME.csv and NAME_peaks.csv.")
    p.add_argument("--run", nargs="+", action="append", metavar=("LABEL", "PATH"), required=True,
                   help="a run: its label, then a case directory, an erodem-post "
                        "wear_vs_angle.csv, or its wear CSV files (sub-windows); repeat per run")
    p.add_argument("--bend", metavar="BEND_JSON",
                   help="bend description for runs given as wear CSV files")
    p.add_argument("--bin-deg", type=float, default=binning.DEFAULT_BIN_DEG,
                   help="bend-angle bin width, deg (default %(default)s)")
    p.add_argument("--band-deg", type=float, default=binning.DEFAULT_BAND_DEG,
                   help="full width of the extrados band, deg (default %(default)s)")
    p.add_argument("--wall", action="store_true",
                   help="compare whole-circumference curves instead of the extrados band")
    p.add_argument("--normalize", action="store_true",
                   help="divide each curve by its maximum (compare shapes of different wear laws)")
    p.add_argument("--maps", action="store_true",
                   help="also write the runs' unrolled wall maps on one colour scale "
                        "(NAME_maps.png/.csv, Fig. 6)")
    p.add_argument("--phi-bin-deg", type=float, default=binning.DEFAULT_PHI_BIN_DEG,
                   help="circumferential cell of the maps, deg (default %(default)s)")
    p.add_argument("--out", default=".", help="output directory (default: current)")
    p.add_argument("--name", default="compare_extrados",
                   help="base name of the outputs (default %(default)s)")
    p.add_argument("--title", default="", help="plot title")
    a = p.parse_args(argv)
    try:
        bad = [r for r in a.run if len(r) < 2]
        if bad:
            raise PostError(f"--run {bad[0][0]}: give a label and at least one path")
        res = compare([(r[0], r[1:]) for r in a.run], a.out, a.name, a.bend, a.bin_deg,
                      a.band_deg, "wall" if a.wall else "extrados", a.title, a.normalize)
        if a.maps:
            compare_maps([(r[0], r[1:]) for r in a.run], a.out, a.name, a.bend, a.bin_deg,
                         a.phi_bin_deg)
    except InputError as e:
        print(f"erodem-compare: error: {e}", file=sys.stderr)
        return 2
    for label, (_, _, found) in res.items():
        unit = "(rel)" if a.normalize else "m/s"
        print(f"{label}: " + ("; ".join(f"peak {pk.rank} {pk.x:.1f} deg {pk.value:.4e} {unit}"
                                        for pk in found) or "no peak"))
    print(f"wrote {os.path.join(a.out, a.name)}.png/.csv/_peaks.csv"
          + (" and _maps.png/.csv" if a.maps else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
