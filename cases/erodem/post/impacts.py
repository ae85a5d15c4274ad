"""Reader for the per-impact CSV written by `fix wear/siem ... impacts impacts_*.csv`.

File format (docs/post.md, "Input: impact CSV"): from version 2 on the first line is
`# schema: erodem.wear_siem.impacts N` (a file without it is version 1, the same layout
otherwise; version 3 adds the last column `weight`); `# key = value` comment lines with at least
window_start_s and window_end_s (s; the sub-window the file covers), optionally mesh, time and
impacts (the row count), then the header row
    time_s,particle,tri,x_m,y_m,z_m,nx,ny,nz,vx_m_s,vy_m_s,vz_m_s,speed_m_s,normal_speed_m_s,
    tangential_speed_m_s,angle_deg,radius_m[,weight]
and one row per particle-wall impact (a contact that begins): contact point x, unit normal n from
the particle centre into the wall, particle velocity v relative to the wall at the first contact
step, speed = |v|, normal speed = v.n >= 0, tangential speed = |v - (v.n) n| and
angle = atan2(normal, tangential) in deg (90 head-on, 0 grazing); weight = the originals the
particle stands for (alpha^3 for a parcel of `coarsegraining`, 1 for originals and in files
without the column): impact counts, rates and histograms count originals (sum of weights).
The fix writes v.n signed: a contact can begin while the centre moves away from the wall (7 of
174,000 rows in the U-bend quick study: a particle knocked against the wall by another, or touching the
neighbouring facet of a concave wall while it rebounds from the first). Such receding contacts
are not impacts in the sense of the spectra: they are left out and counted (Impacts.receding).

Several files of one run are disjoint sub-windows (or, at one window, parts of the wall on
different meshes); the run's window is the summed length of its distinct windows. A file with
window_end_s <= window_start_s and no rows is a fill-time file (written before the accumulation
began) and is skipped.
"""

import math
import sys
from dataclasses import dataclass, field

import numpy as np

from .errors import PostError
from .wearfile import parse_number, read_fix_csv

IMPACT_SCHEMA = "erodem.wear_siem.impacts"   # the schema line of version 2 (wearfile.schema_version)

COLUMNS = ("time_s", "particle", "tri", "x_m", "y_m", "z_m", "nx", "ny", "nz", "vx_m_s",
           "vy_m_s", "vz_m_s", "speed_m_s", "normal_speed_m_s", "tangential_speed_m_s",
           "angle_deg", "radius_m", "weight")
# Columns the spectra need; the others are carried along when present.
REQUIRED = ("x_m", "y_m", "z_m", "speed_m_s", "normal_speed_m_s", "angle_deg")
MESH_KEYS = ("mesh", "mesh_id", "meshid")
# Window bounds closer than this (s) are the same instant.
_TIME_TOL_S = 1e-9
# Slack on the angle range [0, 90] deg and on normal speed <= speed (values printed with ~6-10
# significant digits).
_ANGLE_TOL_DEG = 1e-6
_SPEED_REL_TOL = 1e-6


class EmptyImpactWindow(PostError):
    """An impact file of an empty window (window_end_s <= window_start_s, no rows): skipped."""


@dataclass
class Impacts:
    """The impacts of one file, or of all files of one run (concatenated)."""
    source: str
    point: np.ndarray          # N x 3, contact point, m
    speed: np.ndarray          # |v|, m/s
    normal_speed: np.ndarray   # v.n, m/s
    angle: np.ndarray          # deg, 0 grazing .. 90 head-on
    time: np.ndarray           # s (NaN when the file has no time_s column)
    particle: np.ndarray       # particle id (-1 when absent)
    weight: np.ndarray         # originals per row: alpha^3 for a parcel, 1 (also when absent)
    window_start: float        # s (of the first window for a run)
    window_end: float          # s (of the last window for a run)
    duration: float            # s, summed length of the distinct windows
    n_windows: int = 1
    window: np.ndarray = None  # index of each impact's distinct window (0 .. n_windows - 1)
    window_lengths: tuple = ()  # s, length of each distinct window
    mesh: str = "mesh"
    meta: dict = field(default_factory=dict)
    receding: int = 0          # contacts left out: v.n < 0 (centre moving away from the wall)

    def __len__(self):
        return len(self.speed)


def read_impact_csv(path):
    """Read one impact file; errors name the file, line and column (EmptyImpactWindow for a
    fill-time file)."""
    path = str(path)
    meta, header, rows, t0, t1 = read_fix_csv(path, "impact file", COLUMNS, REQUIRED,
                                              IMPACT_SCHEMA)
    if not t1 > t0:
        if rows:
            raise PostError(f"{path}: window_end_s = {t1} <= window_start_s = {t0} but the file "
                            f"has {len(rows)} impact rows; an impact needs a window")
        raise EmptyImpactWindow(f"{path}: window_end_s = {t1} <= window_start_s = {t0} "
                                "(fill time, no window)")
    if "impacts" in meta:
        n = parse_number(meta["impacts"], "impacts", path)
        if n != len(rows):
            raise PostError(f"{path}: '# impacts = {meta['impacts']}' but {len(rows)} rows follow "
                            "the header (truncated file?)")
    col = {name: i for i, name in enumerate(header)}
    for lineno, row in rows:
        if len(row) != len(header):
            raise PostError(f"{path}:{lineno}: {len(row)} fields, the header has {len(header)}")
    used = [c for c in COLUMNS if c in col]
    try:
        table = np.array([[r[col[c]] for c in used] for _, r in rows],
                         dtype=float).reshape(-1, len(used))
        bad = not np.all(np.isfinite(table))
    except ValueError:
        bad = True
    if bad:   # the slow pass names the first bad line and column
        for lineno, row in rows:
            for c in used:
                parse_number(row[col[c]], c, f"{path}:{lineno}")
    data = {c: table[:, k] for k, c in enumerate(used)}
    if np.any(data["speed_m_s"] < 0):
        j = int(np.argmax(data["speed_m_s"] < 0))
        raise PostError(f"{path}:{rows[j][0]}: speed_m_s = {data['speed_m_s'][j]:.10g} must not "
                        "be negative")
    # receding contacts (v.n < 0 beyond round-off): counted and left out (module docstring)
    approaching = data["normal_speed_m_s"] >= -(_SPEED_REL_TOL * data["speed_m_s"] + 1e-12)
    receding = int(np.count_nonzero(~approaching))
    data = {c: a[approaching] for c, a in data.items()}
    rows = [r for r, keep in zip(rows, approaching) if keep]
    speed, vn, ang = data["speed_m_s"], data["normal_speed_m_s"], data["angle_deg"]
    slack = _SPEED_REL_TOL * speed + 1e-12
    weight = data.get("weight", np.ones(len(rows)))
    checks = ((vn > speed + slack, "normal_speed_m_s", "exceeds speed_m_s"),
              (~(weight >= 1.0), "weight", "must be >= 1 (alpha^3 of a parcel, 1 for originals)"),
              ((ang < -_ANGLE_TOL_DEG) | (ang > 90 + _ANGLE_TOL_DEG), "angle_deg",
               "must lie in [0, 90] deg"))
    if "time_s" in data:
        # rows fall in the window (start, end] (docs/fix_wear_siem.md, "Impacts file"); the fix
        # prints both with the same format, so an impact at the start instant compares equal
        tol = _TIME_TOL_S + 1e-9 * abs(t1)
        checks += (((data["time_s"] <= t0) | (data["time_s"] > t1 + tol), "time_s",
                    f"lies outside the file's window ({t0:.10g}, {t1:.10g}] s"),)
    for mask, name, what in checks:
        if np.any(mask):
            j = int(np.argmax(mask))
            bad_value = weight[j] if name == "weight" else data[name][j]
            raise PostError(f"{path}:{rows[j][0]}: {name} = {bad_value:.10g} {what}")
    n = len(rows)
    return Impacts(source=path, point=np.column_stack([data["x_m"], data["y_m"], data["z_m"]]),
                   speed=speed, normal_speed=np.maximum(vn, 0.0), angle=np.clip(ang, 0.0, 90.0),
                   time=data.get("time_s", np.full(n, np.nan)),
                   particle=data["particle"].astype(np.int64) if "particle" in data
                   else np.full(n, -1, dtype=np.int64), weight=weight,
                   window_start=t0, window_end=t1, duration=t1 - t0,
                   mesh=next((meta[k] for k in MESH_KEYS if k in meta), "mesh"), meta=meta,
                   receding=receding)


def join(parts):
    """The impacts of one run from its files: windows must be disjoint; at one window each mesh
    once. The run's duration is the summed length of its distinct windows."""
    if not parts:
        raise PostError("no impact files given")
    windows = {}
    for p in parts:
        key = (round(p.window_start / _TIME_TOL_S), round(p.window_end / _TIME_TOL_S))
        windows.setdefault(key, []).append(p)
    ordered = [ws for _, ws in sorted(windows.items())]
    for ws in ordered:
        meshes = [w.mesh for w in ws]
        dup = sorted({m for m in meshes if meshes.count(m) > 1})
        if dup:
            raise PostError(f"mesh '{dup[0]}' appears twice for the window [{ws[0].window_start},"
                            f" {ws[0].window_end}] s: "
                            f"{', '.join(w.source for w in ws if w.mesh == dup[0])}")
    for prev, cur in zip(ordered, ordered[1:]):
        a, b = prev[0], cur[0]
        if b.window_start < a.window_end - _TIME_TOL_S:
            raise PostError(f"{a.source} [{a.window_start}, {a.window_end}] s and {b.source} "
                            f"[{b.window_start}, {b.window_end}] s overlap; impact files of one "
                            "run must be disjoint sub-windows")
    cat = lambda attr: np.concatenate([getattr(p, attr) for p in parts])
    index = {id(p): k for k, ws in enumerate(ordered) for p in ws}
    return Impacts(source=", ".join(p.source for p in parts),
                   point=np.vstack([p.point for p in parts]), speed=cat("speed"),
                   normal_speed=cat("normal_speed"), angle=cat("angle"), time=cat("time"),
                   particle=cat("particle"), weight=cat("weight"),
                   window_start=ordered[0][0].window_start,
                   window_end=ordered[-1][0].window_end,
                   duration=sum(ws[0].duration for ws in ordered), n_windows=len(ordered),
                   window=np.concatenate([np.full(len(p), index[id(p)], dtype=np.int64)
                                          for p in parts]),
                   window_lengths=tuple(ws[0].duration for ws in ordered),
                   mesh=", ".join(sorted({p.mesh for p in parts})), meta=dict(parts[0].meta),
                   receding=sum(p.receding for p in parts))


def read_impacts(paths, quiet=False):
    """Read and join the impact files of one run, skipping fill-time files (note on stderr)."""
    if not paths:
        raise PostError("no impact files given")
    parts = []
    for p in paths:
        try:
            parts.append(read_impact_csv(p))
        except EmptyImpactWindow as e:
            if not quiet:
                print(f"erodem.post: note: skipped {e}", file=sys.stderr)
    if not parts:
        raise PostError(f"{paths[0]}...: no impact file with a window (all have "
                        "window_end_s <= window_start_s)")
    return join(parts)
