"""erodem-impact-spectra: impact speed and angle per wear zone of the extrados (paper Fig. 10).

Reads the per-impact CSV files of `fix wear/siem ... impacts` (erodem.post.impacts), places each
contact point on the bend (erodem_gas.bend: bend angle theta, circumferential angle phi) and
sorts it into the zones of the paper (docs/model.md finding 1, widened to hold the peaks' shoulders:
zone 1 = 20-60, zone 2 = 80-130, zone 3 = 150-180 deg), by default within the extrados band
|phi| <= band/2. Per run and zone:
    impacts per second in a bin = impacts in the bin / window (s)   (runs of any window compare)
    fraction of a bin           = impacts in the bin / impacts in the zone
where impacts are the originals' (each row counts its `weight`, alpha^3 for a parcel of
coarse graining; `rows` counts the rows themselves),
with histograms of the impact speed |v| (m/s) and angle (deg; 90 head-on), means and medians.
Writes NAME.csv (long format), NAME_summary.csv and NAME.png; `impact_spectra()` returns the
numbers for a report generator.
"""

import argparse
import glob
import math
import os
import sys

import numpy as np

from erodem_gas.bend import BEND, BendGeometry

from . import binning
from .errors import InputError, PostError
from .impacts import read_impacts
from .plotting import _DPI, plt
from .post import write_csv
from .runs import case_or_files

# Zones on the extrados, deg (docs/model.md finding 1: peaks at 30-40, 100-110, 170-180 deg; the
# ranges are wide enough to hold each peak's flanks and its shift with gas velocity).
DEFAULT_ZONES = ((20.0, 60.0), (80.0, 130.0), (150.0, 180.0))
DEFAULT_ANGLE_BIN_DEG = 5.0
DEFAULT_SPEED_BIN_M_S = 1.0
CASE_IMPACT_GLOB = os.path.join("dem", "impacts_*.csv")
QUANTITIES = ("speed", "angle")


def case_impact_files(case_dir):
    files = sorted(glob.glob(os.path.join(case_dir, CASE_IMPACT_GLOB)))
    if not files:
        raise PostError(f"{case_dir}: no impact files {CASE_IMPACT_GLOB} (run the dem stage "
                        "with impact output)")
    return files


def check_zones(zones, bend_angle_deg):
    out = []
    for k, z in enumerate(zones, start=1):
        try:
            lo, hi = (float(v) for v in z)
        except (TypeError, ValueError):
            raise PostError(f"zone {k} = {z!r}: give two numbers LO HI (deg)") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 <= lo < hi):
            raise PostError(f"zone {k} = {lo:g}-{hi:g} deg: need 0 <= LO < HI")
        if hi > bend_angle_deg + 1e-9:
            raise PostError(f"zone {k} = {lo:g}-{hi:g} deg ends beyond the bend angle "
                            f"{bend_angle_deg:g} deg; give zones with --zone LO HI")
        out.append((lo, hi))
    if not out:
        raise PostError("no zones given")
    return out


def _count(x):
    """A sum of weights: an int when whole (originals, integer alpha), else a float."""
    x = float(x)
    return int(round(x)) if abs(x - round(x)) < 1e-9 * max(1.0, abs(x)) else x


def _histogram(x, edges, w):
    i = binning._bin_index(np.asarray(x, float), edges)
    return np.bincount(i[i >= 0], weights=np.asarray(w, float)[i >= 0], minlength=len(edges) - 1)


def _stats(x, w):
    """Mean over the originals (weights), median over the rows."""
    return ((float(np.average(x, weights=w)), float(np.median(x))) if len(x)
            else (math.nan, math.nan))


def _rate_sem(imp, mask):
    """Batch-means standard error of an impact rate over the run's K sub-windows (docs/post.md,
    "Uncertainty"): sample std (ddof = 1) of count_k / length_k, divided by sqrt(K)."""
    K = imp.n_windows
    if K < 2:
        return math.nan
    rates = (np.bincount(imp.window[mask], weights=imp.weight[mask], minlength=K)
             / np.asarray(imp.window_lengths))
    return float(np.std(rates, ddof=1) / math.sqrt(K))


def impact_spectra(runs, bend=None, zones=DEFAULT_ZONES, band_deg=binning.DEFAULT_BAND_DEG,
                   wall=False, speed_bin_m_s=DEFAULT_SPEED_BIN_M_S, speed_max_m_s=None,
                   angle_bin_deg=DEFAULT_ANGLE_BIN_DEG, quiet=False):
    """Impact spectra of several runs; see the module docstring and docs/post.md.

    runs: [(label, paths)], paths = impact CSV files or [case_dir] (or a case dir string).
    bend: a BendGeometry or bend.json path for every run, or None: each case dir's own
    bend.json (runs given as files then need it).
    Returns a dict (plain lists/floats): zones, band_deg (None with wall=True), speed_edges_m_s,
    angle_edges_deg, and runs = [{label, files, window_s, sub_windows, impacts_total, receding_left_out,
    impacts_in_bend, zones: [{zone, theta_lo_deg, theta_hi_deg, impacts, impacts_per_s,
    impacts_per_s_sem, mean_speed_m_s, median_speed_m_s, mean_angle_deg, median_angle_deg,
    mean_normal_speed_m_s, speed: {impacts, impacts_per_s, fraction, outside}, angle: {...}}]}],
    and bend_angle_deg. impacts_per_s_sem is the batch-means standard error over the run's
    sub-windows (sample std of the per-window rates / sqrt(K), K >= 2; NaN for one window).
    """
    if not runs:
        raise PostError("no runs given; use --run LABEL FILE [FILE ...] (or a case directory)")
    labels = [lbl for lbl, _ in runs]
    if len(set(labels)) != len(labels):
        raise PostError(f"run labels {labels} are not distinct")
    inputs = [(lbl, *case_or_files(p, case_impact_files, "impact files")[:2])
              for lbl, p in runs]
    if bend is not None and not isinstance(bend, BendGeometry):
        bend = BendGeometry.from_json(bend)
    bends = {}
    for label, files, case_bend in inputs:
        if bend is None and case_bend is None:
            raise PostError(f"run '{label}': impact files need --bend BEND_JSON (or give a case "
                            "directory)")
        bends[label] = bend or BendGeometry.from_json(case_bend)
    angles = sorted({b.angle_deg for b in bends.values()})
    if angles[-1] - angles[0] > 1e-9:
        raise PostError(f"the runs' bends turn by different angles {angles} deg; compare runs "
                        "of one bend angle (zones are bend angles)")
    zones = check_zones(zones, angles[0])
    if not wall and not (0 < band_deg <= 360):
        raise PostError(f"band width = {band_deg} deg must be in (0, 360]")
    angle_edges = binning.bin_edges(0.0, 90.0, angle_bin_deg, "angle bin width (deg)")
    if not (speed_bin_m_s > 0 and math.isfinite(speed_bin_m_s)):
        raise PostError(f"speed bin width = {speed_bin_m_s} m/s must be a positive number")

    per_run = []
    for label, files, _ in inputs:
        imp = read_impacts(files, quiet=quiet)
        b = bends[label]
        part, theta, _, phi = b.locate(imp.point)
        sel_base = part == BEND
        if not wall:
            sel_base &= np.abs(phi) <= 0.5 * band_deg + 1e-9
        # Zones are half-open [lo, hi), closed at the bend outlet (touching zones share nothing).
        masks = [sel_base & (theta >= lo - 1e-9)
                 & ((theta < hi - 1e-9) | ((hi >= b.angle_deg - 1e-9) & (theta <= hi + 1e-9)))
                 for lo, hi in zones]
        per_run.append((label, files, imp, int(np.sum(part == BEND)), masks))

    top = speed_max_m_s
    if top is None:
        zone_speeds = [r[2].speed[m] for r in per_run for m in r[4]]
        fastest = max([float(np.max(s)) for s in zone_speeds if len(s)] or [speed_bin_m_s])
        top = speed_bin_m_s * (math.floor(fastest / speed_bin_m_s + 1e-9) + 1)
    speed_edges = binning.bin_edges(0.0, float(top), speed_bin_m_s, "speed bin width (m/s)")

    out_runs = []
    for label, files, imp, n_bend, masks in per_run:
        zrows = []
        for k, ((lo, hi), m) in enumerate(zip(zones, masks), start=1):
            w = imp.weight[m]
            n = _count(np.sum(w))
            row = {"zone": f"zone {k}", "theta_lo_deg": lo, "theta_hi_deg": hi, "impacts": n,
                   "rows": int(np.sum(m)), "impacts_per_s": n / imp.duration,
                   "impacts_per_s_sem": _rate_sem(imp, m)}
            row["mean_speed_m_s"], row["median_speed_m_s"] = _stats(imp.speed[m], w)
            row["mean_angle_deg"], row["median_angle_deg"] = _stats(imp.angle[m], w)
            row["mean_normal_speed_m_s"] = _stats(imp.normal_speed[m], w)[0]
            for q, x, edges in (("speed", imp.speed[m], speed_edges),
                                ("angle", imp.angle[m], angle_edges)):
                h = _histogram(x, edges, w)
                row[q] = {"impacts": [_count(v) for v in h],
                          "impacts_per_s": (h / imp.duration).tolist(),
                          "fraction": (h / n if n else np.full(len(h), math.nan)).tolist(),
                          "outside": _count(n - h.sum())}
            zrows.append(row)
        out_runs.append({"label": label, "files": list(files), "window_s": imp.duration,
                         "sub_windows": imp.n_windows,
                         "impacts_total": _count(np.sum(imp.weight)), "rows_total": len(imp),
                         "receding_left_out": imp.receding,
                         "impacts_in_bend": n_bend, "zones": zrows})
    return {"zones": [{"zone": f"zone {k}", "theta_lo_deg": lo, "theta_hi_deg": hi}
                      for k, (lo, hi) in enumerate(zones, start=1)],
            "band_deg": None if wall else float(band_deg), "bend_angle_deg": angles[0],
            "speed_edges_m_s": speed_edges.tolist(), "angle_edges_deg": angle_edges.tolist(),
            "runs": out_runs}


def write_spectra(result, out_dir, name="impact_spectra", title=""):
    """NAME.csv, NAME_summary.csv and NAME.png of an impact_spectra() result."""
    os.makedirs(out_dir, exist_ok=True)
    region = ("whole circumference" if result["band_deg"] is None
              else f"extrados band |phi| <= {0.5 * result['band_deg']:g} deg")
    meta = {"region": region, "bend_angle_deg": f"{result['bend_angle_deg']:g}"}
    for r in result["runs"]:
        meta[f"run {r['label']}"] = (f"window {r['window_s']:.10g} s in {r['sub_windows']} "
                                     f"sub-window(s); files {' '.join(r['files'])}")
    meta["impacts_per_s"] = "impacts in the bin divided by the run's window (1/s)"
    meta["fraction"] = "impacts in the bin divided by the impacts of the zone"
    meta["impacts_per_s_sem"] = ("batch-means standard error over the sub-windows (std ddof 1 of "
                                 "the per-window rates / sqrt(K)); nan for one window")
    edges = {"speed": np.asarray(result["speed_edges_m_s"]),
             "angle": np.asarray(result["angle_edges_deg"])}
    cols = [[] for _ in range(8)]
    srows = [[] for _ in range(14)]
    for r in result["runs"]:
        for z in r["zones"]:
            for q in QUANTITIES:
                e, h = edges[q], z[q]
                for i in range(len(e) - 1):
                    for c, v in zip(cols, (r["label"], z["zone"], q, e[i], e[i + 1],
                                           h["impacts"][i], h["impacts_per_s"][i],
                                           h["fraction"][i])):
                        c.append(v)
            for c, v in zip(srows, (r["label"], z["zone"], z["theta_lo_deg"], z["theta_hi_deg"],
                                    z["impacts"], r["window_s"], r["sub_windows"],
                                    z["impacts_per_s"], z["impacts_per_s_sem"],
                                    z["mean_speed_m_s"], z["median_speed_m_s"],
                                    z["mean_angle_deg"], z["median_angle_deg"],
                                    z["mean_normal_speed_m_s"])):
                c.append(v)
    base = os.path.join(out_dir, name)
    write_csv(f"{base}.csv", ["run", "zone", "quantity", "bin_lo", "bin_hi", "impacts",
                              "impacts_per_s", "fraction"], cols,
              dict(meta, units="bin_lo/bin_hi in m/s for quantity speed, deg for angle"))
    write_csv(f"{base}_summary.csv",
              ["run", "zone", "theta_lo_deg", "theta_hi_deg", "impacts", "window_s",
               "sub_windows", "impacts_per_s", "impacts_per_s_sem", "mean_speed_m_s", "median_speed_m_s", "mean_angle_deg",
               "median_angle_deg", "mean_normal_speed_m_s"], srows, meta)
    plot_spectra(result, f"{base}.png", title or f"impact spectra per zone ({region})")


def plot_spectra(result, path, title):
    """Rows = zones, columns = speed / angle histograms (impacts per second per bin), one step
    line per run."""
    nz = len(result["zones"])
    fig, axes = plt.subplots(nz, 2, figsize=(10, 1.2 + 2.4 * nz), squeeze=False)
    se, ae = np.asarray(result["speed_edges_m_s"]), np.asarray(result["angle_edges_deg"])
    for k, zone in enumerate(result["zones"]):
        for j, (q, e, xl) in enumerate((("speed", se, "impact speed |v| (m/s)"),
                                        ("angle", ae, "impact angle (deg), 90 = head-on"))):
            ax = axes[k, j]
            for c, r in enumerate(result["runs"]):
                z = r["zones"][k]
                y = np.asarray(z[q]["impacts_per_s"])
                ax.stairs(y, e, color=f"C{c % 10}", lw=1.4,
                          label=f"{r['label']} ({z['impacts']} impacts)")
            ax.set_xlim(e[0], e[-1])
            ax.set_ylim(bottom=0.0)
            ax.grid(alpha=0.3)
            ax.set_ylabel("impacts per s per bin", fontsize=8)
            ax.set_title(f"{zone['zone']}: {zone['theta_lo_deg']:g}-{zone['theta_hi_deg']:g} deg",
                         fontsize=9, loc="left")
            if k == nz - 1:
                ax.set_xlabel(xl)
            if j == 1:
                ax.legend(fontsize=7, loc="upper left")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-impact-spectra",
        description="Impact speed and angle spectra per extrados wear zone (paper Fig. 10) from "
                    "the impact CSV files of `fix wear/siem ... impacts`. Writes NAME.csv, "
                    "NAME_summary.csv and NAME.png.")
    p.add_argument("--run", nargs="+", action="append", metavar=("LABEL", "PATH"), required=True,
                   help="a run: its label, then its impact files or one case directory "
                        "(CASE/dem/impacts_*.csv)")
    p.add_argument("--bend", metavar="BEND_JSON", help="bend description (default: the case's)")
    p.add_argument("--zone", nargs=2, type=float, action="append", metavar=("LO", "HI"),
                   help="a zone's bend-angle range, deg (repeat; default: 20 60, 80 130, 150 180)")
    p.add_argument("--band-deg", type=float, default=binning.DEFAULT_BAND_DEG,
                   help="extrados band width, deg (|phi| <= band/2; default %(default)s)")
    p.add_argument("--wall", action="store_true", help="whole circumference instead of the band")
    p.add_argument("--speed-bin", type=float, default=DEFAULT_SPEED_BIN_M_S,
                   help="speed bin width, m/s (default %(default)s)")
    p.add_argument("--speed-max", type=float, help="upper end of the speed bins, m/s (default: "
                   "one bin above the fastest zone impact)")
    p.add_argument("--angle-bin-deg", type=float, default=DEFAULT_ANGLE_BIN_DEG,
                   help="impact-angle bin width, deg (default %(default)s)")
    p.add_argument("--out", default=".", help="output directory (default: current)")
    p.add_argument("--name", default="impact_spectra", help="base name (default %(default)s)")
    p.add_argument("--title", default="", help="plot title")
    p.add_argument("-q", "--quiet", action="store_true", help="no notes, no summary")
    a = p.parse_args(argv)
    try:
        for run in a.run:
            if len(run) < 2:
                raise PostError(f"--run {run[0]}: give a label and impact files or a case dir")
        if a.speed_max is not None and not (a.speed_max > 0 and math.isfinite(a.speed_max)):
            raise PostError(f"--speed-max {a.speed_max} must be a positive number (m/s)")
        res = impact_spectra([(r[0], r[1:]) for r in a.run], a.bend, a.zone or DEFAULT_ZONES,
                             a.band_deg, a.wall, a.speed_bin, a.speed_max, a.angle_bin_deg,
                             quiet=a.quiet)
        write_spectra(res, a.out, a.name, a.title)
    except InputError as e:
        print(f"erodem-impact-spectra: error: {e}", file=sys.stderr)
        return 2
    if not a.quiet:
        for r in res["runs"]:
            zs = "; ".join(f"{z['zone']} {z['impacts']} ({z['impacts_per_s']:.4g}/s, mean "
                           f"{z['mean_speed_m_s']:.3g} m/s at {z['mean_angle_deg']:.3g} deg)"
                           for z in r["zones"])
            print(f"{r['label']}: {r['impacts_total']} impacts in {r['window_s']:.6g} s; {zs}")
        print(f"wrote {os.path.join(a.out, a.name)}.png/.csv/_summary.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
