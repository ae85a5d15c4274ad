"""erodem-sector-speed: mean particle speed per 3-degree sector along the bend (paper Fig. 11).

Reads LIGGGHTS/LAMMPS `dump custom` text files (any number of snapshots per file; columns found
by name: x y z vx vy vz, e.g. `dump d all custom N dump.*.txt id type x y z vx vy vz radius`),
places every particle centre with erodem_gas.bend, and averages |v| over all
particle-snapshots whose centre lies in a bend sector:
    mean speed of a sector = sum |v_i| / n  (m/s), with the sample standard deviation and n.
Several runs go on one plot. Writes NAME.png and NAME.csv.
"""

import argparse
import os
import sys

import numpy as np

from erodem_gas.bend import BEND, BendGeometry

from . import binning, plotting
from .errors import InputError, PostError
from .post import write_csv

NEEDED = ("x", "y", "z", "vx", "vy", "vz")


def read_dump(path, columns=NEEDED):
    """Snapshots of one dump file: list of (timestep, N x len(columns) array of those columns,
    default x y z vx vy vz)."""
    path = str(path)
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise PostError(f"{path}: cannot read particle dump ({e.strerror})") from None
    snaps, i = [], 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            if lines[i].strip():
                raise PostError(f"{path}:{i + 1}: expected 'ITEM: TIMESTEP' (a `dump custom` "
                                f"text file), got {lines[i][:40]!r}")
            i += 1
            continue
        try:
            step = int(lines[i + 1])
            if not lines[i + 2].startswith("ITEM: NUMBER OF ATOMS"):
                raise ValueError
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith("ITEM: ATOMS"):
                j += 1
        except (IndexError, ValueError):
            raise PostError(f"{path}:{i + 1}: truncated or malformed snapshot header") from None
        names = lines[j].split()[2:]
        missing = [c for c in columns if c not in names]
        if missing:
            raise PostError(f"{path}:{j + 1}: dump lacks column(s) {', '.join(missing)} "
                            f"(has: {' '.join(names)}); dump custom ... {' '.join(columns)}")
        rows = lines[j + 1:j + 1 + n]
        if len(rows) != n:
            raise PostError(f"{path}: snapshot of step {step} has {len(rows)} of {n} atoms")
        try:
            table = np.array([r.split() for r in rows], dtype=float).reshape(n, len(names))
        except ValueError:
            raise PostError(f"{path}: step {step}: a row is not {len(names)} numbers") from None
        snaps.append((step, table[:, [names.index(c) for c in columns]]))
        i = j + 1 + n
    if not snaps:
        raise PostError(f"{path}: no snapshot found")
    return snaps


def bend_sector_speeds(bend, files, edges):
    """Per snapshot of the files, (sector index, speed) of the particles in the bend's sectors
    `edges` (deg; the last edge belongs to the last sector)."""
    nb = len(edges) - 1
    for path in files:
        for _, d in read_dump(path):
            if len(d) == 0:
                continue
            part, theta, _, _ = bend.locate(d[:, :3])
            speed = np.linalg.norm(d[:, 3:], axis=1)
            i = np.searchsorted(edges, theta, side="right") - 1
            i[theta == edges[-1]] = nb - 1
            ok = (part == BEND) & (i >= 0) & (i < nb)
            yield i[ok], speed[ok]


def sector_speed(bend, files, bin_deg=binning.DEFAULT_BIN_DEG):
    """(edges_deg, mean_speed, std_speed, count) over all snapshots of the files."""
    edges = binning.bin_edges(0.0, bend.angle_deg, bin_deg, "sector width (deg)")
    nb = len(edges) - 1
    s1, s2, cnt = np.zeros(nb), np.zeros(nb), np.zeros(nb)
    for i, speed in bend_sector_speeds(bend, files, edges):
        s1 += np.bincount(i, weights=speed, minlength=nb)
        s2 += np.bincount(i, weights=speed ** 2, minlength=nb)
        cnt += np.bincount(i, minlength=nb)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(cnt > 0, s1 / cnt, np.nan)
        var = np.where(cnt > 1, (s2 - cnt * mean ** 2) / (cnt - 1), np.nan)
    return edges, mean, np.sqrt(np.maximum(var, 0.0)), cnt.astype(int)


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-sector-speed",
        description="Mean particle speed per bend sector (paper Fig. 11) from LIGGGHTS `dump "
                    "custom` files with columns x y z vx vy vz. Writes NAME.png and NAME.csv.")
    p.add_argument("--run", nargs="+", action="append", metavar=("LABEL", "DUMP"), required=True,
                   help="a run: its label, then its dump files (all snapshots are used)")
    p.add_argument("--bend", metavar="BEND_JSON", required=True, help="bend description")
    p.add_argument("--bin-deg", type=float, default=binning.DEFAULT_BIN_DEG,
                   help="sector width, deg (default %(default)s)")
    p.add_argument("--out", default=".", help="output directory (default: current)")
    p.add_argument("--name", default="sector_speed", help="base name (default %(default)s)")
    p.add_argument("--title", default="", help="plot title")
    a = p.parse_args(argv)
    try:
        bend = BendGeometry.from_json(a.bend)
        header, cols, curves, edges = None, None, [], None
        for run in a.run:
            if len(run) < 2:
                raise PostError(f"--run {run[0]}: give a label and at least one dump file")
            edges, mean, std, cnt = sector_speed(bend, run[1:], a.bin_deg)
            curves.append((run[0], mean, std, cnt))
        from .compare import column_prefix
        header = ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"]
        cols = [edges[:-1], edges[1:], 0.5 * (edges[:-1] + edges[1:])]
        for label, mean, std, cnt in curves:
            pre = column_prefix(label)
            header += [f"{pre}_mean_speed_m_s", f"{pre}_std_speed_m_s", f"{pre}_samples"]
            cols += [mean, std, cnt]
        os.makedirs(a.out, exist_ok=True)
        write_csv(os.path.join(a.out, f"{a.name}.csv"), header, cols,
                  {"speed": "mean |v| of particle centres in the sector over all snapshots; "
                   "std = sample standard deviation; samples = particle-snapshots"})
        plotting.plot_sector_speed(0.5 * (edges[:-1] + edges[1:]), curves, bend.angle_deg,
                                   os.path.join(a.out, f"{a.name}.png"), a.title)
    except InputError as e:
        print(f"erodem-sector-speed: error: {e}", file=sys.stderr)
        return 2
    for label, mean, _, cnt in curves:
        print(f"{label}: {int(cnt.sum())} particle-snapshots in the bend; mean speed "
              f"{np.nanmean(mean):.3g} m/s over the sectors")
    print(f"wrote {os.path.join(a.out, a.name)}.png/.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
