"""erodem-total-wear: total wear rate of the wall against gas velocity (the paper's Fig. 9b).

Each point is one run at one gas velocity; points that share a series label form one line (e.g.
one line per particle size). The total wear rate is sum W / window over every triangle (m3/s),
times the wall density for kg/s; the error bar is the batch-means standard error when the run
has several sub-window wear files. Writes NAME.png and NAME.csv.
"""

import argparse
import math
import os
import sys

import numpy as np

from . import plotting
from .errors import InputError, PostError
from .post import write_csv
from .runs import total_rate


def parse_point(spec):
    """'[SERIES:]VELOCITY' -> (series, velocity in m/s)."""
    series, _, u = spec.rpartition(":")
    try:
        v = float(u)
    except ValueError:
        raise PostError(f"--point {spec}: gas velocity '{u}' is not a number "
                        "(expected [SERIES:]VELOCITY_M_S)") from None
    if not (v > 0 and math.isfinite(v)):
        raise PostError(f"--point {spec}: gas velocity {v} m/s must be positive")
    return series, v


def totals(points, out_dir, name="total_wear_vs_velocity", mass=False, title=""):
    """points = [(series, u, [paths])]; returns the table rows."""
    if not points:
        raise PostError("no points given; use --point [SERIES:]VELOCITY PATH [PATH ...]")
    rows = []
    for series, u, paths in points:
        r, sem, rho, window, nw = total_rate(paths)
        if mass and not math.isfinite(rho):
            raise PostError(f"{paths[0]}: no wall density in the wear file; --mass needs "
                            "wall_density_kg_m3")
        rows.append((series, u, r, sem, r * rho, sem * rho, window, nw, " ".join(paths)))
    rows.sort(key=lambda t: (t[0], t[1]))
    os.makedirs(out_dir, exist_ok=True)
    cols = list(zip(*rows))
    write_csv(os.path.join(out_dir, f"{name}.csv"),
              ["series", "gas_velocity_m_s", "total_wear_rate_m3_s", "total_wear_rate_sem_m3_s",
               "total_wear_rate_kg_s", "total_wear_rate_sem_kg_s", "window_s", "sub_windows",
               "source"],
              [list(c) for c in cols],
              {"total_wear_rate": "sum over all triangles of W / window; sem: batch means over "
               "sub-windows (nan with one window)"})
    series = []
    for s in sorted({r[0] for r in rows}):
        sel = [r for r in rows if r[0] == s]
        k = 4 if mass else 2
        series.append((s, np.array([r[1] for r in sel]), np.array([r[k] for r in sel]),
                       np.array([r[k + 1] for r in sel])))
    plotting.plot_totals(series, os.path.join(out_dir, f"{name}.png"), title, mass)
    return rows


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-total-wear",
        description="Total wear rate of the wall against gas velocity (one line per series), "
                    "error bars from batch means over sub-window wear files. Writes NAME.png "
                    "and NAME.csv.")
    p.add_argument("--point", nargs="+", action="append", required=True,
                   metavar=("[SERIES:]VELOCITY", "PATH"),
                   help="one run: gas velocity in m/s (optionally prefixed by a series label), "
                        "then a case directory, an erodem-post summary.json or its wear CSV "
                        "files; repeat per run")
    p.add_argument("--mass", action="store_true", help="plot kg/s instead of m3/s")
    p.add_argument("--out", default=".", help="output directory (default: current)")
    p.add_argument("--name", default="total_wear_vs_velocity",
                   help="base name of the outputs (default %(default)s)")
    p.add_argument("--title", default="", help="plot title")
    a = p.parse_args(argv)
    try:
        pts = []
        for spec in a.point:
            if len(spec) < 2:
                raise PostError(f"--point {spec[0]}: give a velocity and at least one path")
            s, u = parse_point(spec[0])
            pts.append((s, u, spec[1:]))
        rows = totals(pts, a.out, a.name, a.mass, a.title)
    except InputError as e:
        print(f"erodem-total-wear: error: {e}", file=sys.stderr)
        return 2
    for s, u, r, sem, m, msem, *_ in rows:
        print(f"{s + ': ' if s else ''}u = {u:g} m/s: {r:.4e} m3/s (s.e. {sem:.2e})"
              + (f", {m:.4e} kg/s" if math.isfinite(m) else ""))
    print(f"wrote {os.path.join(a.out, a.name)}.png/.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
