"""erodem-tracks: particle tracks through the bend, drawn in the bend plane (paper Fig. 8).

Reads LIGGGHTS `dump custom` files with columns id x y z vx vy vz (e.g. the dem stage's
CASE/dem/particles_*.txt: `dump ... custom N particles_*.txt id x y z vx vy vz radius`; any
number of snapshots per file, the files in any order). A particle's track is its centres ordered
by timestep; a snapshot without the particle (it left, or was not yet inserted) ends the track,
so a particle that is missing from a snapshot and comes back has two tracks (segments 0, 1, ...).
Each point is placed with erodem_gas.bend (bend angle theta, circumferential angle phi, leg
position) and projected on the bend plane with the bend frame of docs/post.md:
    plane_x = (p - s).t0   (along the inlet flow),  plane_y = (p - s).(c - s)/R  (toward the centre)
(in erodem-case's default frame plane_x = x, plane_y = y).
Selection, reproducible: the tracks whose largest bend angle reaches --reach-deg (default 90 deg,
or the bend angle if smaller; a point on the outlet leg counts as the whole bend) in particle-id
order; if more than N, N of them evenly spaced in that order (or drawn with --seed); if fewer, the
rest by bend-angle coverage (largest theta span in the bend, then most samples in the bend, then
id). Writes NAME.png (plane view coloured by speed, and speed against bend angle) and NAME.csv.
"""

import argparse
import glob
import json
import math
import os
import sys

import numpy as np

from erodem_gas.bend import BEND, OUTLET, PART_NAMES, BendGeometry

from .errors import InputError, PostError
from .particles import read_dump
from .plotting import _DPI, plt
from .post import write_csv
from .runs import case_or_files

DUMP_COLUMNS = ("id", "x", "y", "z", "vx", "vy", "vz")
DEFAULT_N = 20
DEFAULT_REACH_DEG = 90.0
CASE_DUMP_GLOB = os.path.join("dem", "particles_*.txt")
CASE_DEM_LOG = os.path.join("logs", "dem.json")     # written by erodem-case's dem stage: dt_s


def case_dump_files(case_dir):
    files = sorted(glob.glob(os.path.join(case_dir, CASE_DUMP_GLOB)))
    if not files:
        raise PostError(f"{case_dir}: no particle dumps {CASE_DUMP_GLOB} (set "
                        "dem.particle_dump_interval > 0 and run the dem stage)")
    return files


def case_time_step(case_dir):
    """The DEM time step (s) from CASE/logs/dem.json, or None when it is not there."""
    try:
        with open(os.path.join(case_dir, CASE_DEM_LOG), encoding="utf-8") as f:
            dt = float(json.load(f)["dt_s"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return dt if dt > 0 and math.isfinite(dt) else None


def read_samples(files):
    """All particle-snapshots of the files: (step, id, xyz (N,3), v (N,3)) sorted by id, then step,
    and the steps of all snapshots (empty ones too). The same (step, id) in two files (a dump
    rewritten on restart) is kept once (the first)."""
    steps, ids, data, all_steps = [], [], [], set()
    for path in files:
        for step, d in read_dump(path, DUMP_COLUMNS):
            all_steps.add(step)
            pid = d[:, 0]
            if np.any(pid != np.round(pid)):
                raise PostError(f"{path}: step {step}: particle ids are not integers")
            if len(np.unique(pid)) != len(pid):
                raise PostError(f"{path}: step {step}: a particle id appears twice in one snapshot")
            steps.append(np.full(len(d), step, dtype=np.int64))
            ids.append(pid.astype(np.int64))
            data.append(d[:, 1:])
    if not steps:
        raise PostError("no particle dump files given")
    step, pid, d = np.concatenate(steps), np.concatenate(ids), np.vstack(data)
    if len(step) == 0:
        raise PostError(f"{files[0]}...: no particle in any snapshot")
    # first occurrence of each (id, step): stable sort keeps file order among equal keys
    order = np.lexsort((step, pid))
    step, pid, d = step[order], pid[order], d[order]
    keep = np.ones(len(step), bool)
    keep[1:] = (pid[1:] != pid[:-1]) | (step[1:] != step[:-1])
    return step[keep], pid[keep], d[keep, :3], d[keep, 3:], np.array(sorted(all_steps))


def build_tracks(step, pid, snaps):
    """Split the samples (sorted by id, then step) into tracks: a new track starts at a new id or
    where the particle skipped one of the snapshot steps snaps (sorted). Returns the list of
    (particle, segment, slice) and the number of snapshots."""
    k = np.searchsorted(snaps, step)                 # snapshot index of each sample
    new = np.ones(len(step), bool)
    new[1:] = (pid[1:] != pid[:-1]) | (k[1:] != k[:-1] + 1)
    starts = np.flatnonzero(new)
    ends = np.append(starts[1:], len(step))
    tracks, seg = [], {}
    for a, b in zip(starts, ends):
        p = int(pid[a])
        seg[p] = seg.get(p, -1) + 1
        tracks.append((p, seg[p], slice(a, b)))
    return tracks, len(snaps)


def _select(metrics, n, reach_deg, seed):
    """Indices of the selected tracks (see the module docstring), in (particle, segment) order."""
    reach = [i for i, m in enumerate(metrics) if m["theta_max_deg"] >= reach_deg - 1e-9]
    if len(reach) > n:
        if seed is None:
            pick = np.unique(np.round(np.linspace(0, len(reach) - 1, n)).astype(int))
        else:
            pick = np.sort(np.random.default_rng(seed).choice(len(reach), n, replace=False))
        chosen = [reach[i] for i in pick]
    else:
        taken = set(reach)
        rest = sorted((i for i in range(len(metrics)) if i not in taken),
                      key=lambda i: (-metrics[i]["theta_span_deg"], -metrics[i]["in_bend_samples"],
                                     -metrics[i]["samples"], metrics[i]["particle"],
                                     metrics[i]["segment"]))
        chosen = reach + rest[:n - len(reach)]
    return sorted(chosen, key=lambda i: (metrics[i]["particle"], metrics[i]["segment"]))


def _plane(bend, p):
    rel = np.atleast_2d(p) - bend.start
    return np.column_stack([rel @ bend.t0, -(rel @ bend.e0)])


def _run_inputs(paths):
    """(dump files, the case's bend.json or None, its time step or None) of one run."""
    files, bend_json, case_dir = case_or_files(paths, case_dump_files, "particle dump files")
    return files, bend_json, case_time_step(case_dir) if case_dir else None


def particle_tracks(runs, bend=None, n=DEFAULT_N, seed=None, reach_deg=None, dt=None):
    """Tracks of several runs; see the module docstring and docs/post.md.

    runs: [(label, paths)], paths = dump files or [case_dir] (or a case dir string).
    bend: a BendGeometry or bend.json path for every run, or None: each case dir's own
    bend.json (runs given as files then need it).
    dt: time step (s) for time = step * dt; None: a case's logs/dem.json, else no time.
    Returns a dict (plain lists/floats but for the BendGeometry objects): n, seed, bend,
    bend_angle_deg and reach_deg (of the first run), and runs = [{label, files, bend,
    bend_angle_deg, reach_deg, dt_s, snapshots, tracks_total, tracks_reaching, tracks:
    [{particle, segment, theta_max_deg, theta_span_deg, samples, in_bend_samples, step, time_s (None without dt),
    xyz_m, plane_m, part, theta_deg (NaN off the bend), phi_deg, leg_m (NaN in the bend),
    speed_m_s}]}] with the selected tracks in (particle, segment) order.
    """
    if not runs:
        raise PostError("no runs given; use --run LABEL DUMP [DUMP ...] (or a case directory)")
    if not (isinstance(n, (int, np.integer)) and n >= 1):
        raise PostError(f"number of tracks = {n!r} must be a positive integer")
    if dt is not None and not (dt > 0 and math.isfinite(dt)):
        raise PostError(f"time step = {dt} s must be a positive number")
    labels = [lbl for lbl, _ in runs]
    if len(set(labels)) != len(labels):
        raise PostError(f"run labels {labels} are not distinct")
    inputs = [(lbl, *_run_inputs(p)) for lbl, p in runs]
    if bend is not None and not isinstance(bend, BendGeometry):
        bend = BendGeometry.from_json(bend)

    out = []
    for label, files, case_bend, case_dt in inputs:
        if bend is None and case_bend is None:
            raise PostError(f"run '{label}': dump files need --bend BEND_JSON (or give a case "
                            "directory)")
        run_bend = bend or BendGeometry.from_json(case_bend)
        reach = (min(DEFAULT_REACH_DEG, run_bend.angle_deg) if reach_deg is None
                 else float(reach_deg))
        if not (0.0 <= reach <= run_bend.angle_deg):
            raise PostError(f"reach angle = {reach_deg} deg must lie in "
                            f"[0, {run_bend.angle_deg:g}] (the bend angle)")
        run_dt = dt if dt is not None else case_dt
        step, pid, xyz, v, snaps = read_samples(files)
        tracks, n_snaps = build_tracks(step, pid, snaps)
        part, theta, axial, phi = run_bend.locate(xyz)
        in_bend = part == BEND
        speed = np.linalg.norm(v, axis=1)
        metrics = []
        for p, s, sl in tracks:
            th = theta[sl][in_bend[sl]]
            tmax = run_bend.angle_deg if np.any(part[sl] == OUTLET) else (
                float(th.max()) if len(th) else -math.inf)
            metrics.append({"particle": p, "segment": s, "theta_max_deg": tmax,
                            "theta_span_deg": float(th.max() - th.min()) if len(th) else -1.0,
                            "samples": sl.stop - sl.start, "in_bend_samples": len(th)})
        chosen = _select(metrics, n, reach, seed)
        sel = []
        for i in chosen:
            sl = tracks[i][2]
            m = dict(metrics[i])
            if not math.isfinite(m["theta_max_deg"]):
                m["theta_max_deg"] = math.nan
            m["theta_span_deg"] = max(m["theta_span_deg"], 0.0) if m["in_bend_samples"] else \
                math.nan
            m.update({
                "step": step[sl].tolist(),
                "time_s": None if run_dt is None else (step[sl] * run_dt).tolist(),
                "xyz_m": xyz[sl].tolist(), "plane_m": _plane(run_bend, xyz[sl]).tolist(),
                "part": [PART_NAMES[int(q)] for q in part[sl]],
                "theta_deg": np.where(in_bend[sl], theta[sl], np.nan).tolist(),
                "phi_deg": phi[sl].tolist(), "leg_m": axial[sl].tolist(),
                "speed_m_s": speed[sl].tolist()})
            sel.append(m)
        out.append({"label": label, "files": list(files), "bend": run_bend,
                    "bend_angle_deg": run_bend.angle_deg, "reach_deg": reach, "dt_s": run_dt,
                    "snapshots": n_snaps,
                    "tracks_total": len(tracks),
                    "tracks_reaching": sum(m["theta_max_deg"] >= reach - 1e-9 for m in metrics),
                    "tracks": sel})
    return {"bend_angle_deg": out[0]["bend_angle_deg"], "reach_deg": out[0]["reach_deg"],
            "n": int(n), "seed": seed, "runs": out, "bend": out[0]["bend"]}


def write_tracks(result, out_dir, name="tracks", title="", speed_panel=True):
    """NAME.csv and NAME.png of a particle_tracks() result."""
    os.makedirs(out_dir, exist_ok=True)
    meta = {"plane": "plane_x_m = (p - start).t0, plane_y_m = (p - start).(centre - start)/R "
                     "(bend frame of docs/post.md)",
            "selection": f"up to {result['n']} tracks per run reaching the run's reach angle, "
                         "then by bend-angle coverage" +
                         ("" if result["seed"] is None else f"; seed {result['seed']}"),
            "theta_deg": "bend angle, nan off the bend; leg_m: leg position, nan in the bend",
            "time_s": "step * dt (nan when the time step is unknown)"}
    for r in result["runs"]:
        meta[f"run {r['label']}"] = (f"{r['tracks_total']} tracks in {r['snapshots']} snapshots, "
                                     f"{r['tracks_reaching']} reaching {r['reach_deg']:g} deg; "
                                     f"bend angle {r['bend_angle_deg']:g} deg; dt = {r['dt_s']} s; "
                                     f"files {' '.join(r['files'])}")
    header = ["run", "track", "particle", "segment", "step", "time_s", "x_m", "y_m", "z_m",
              "plane_x_m", "plane_y_m", "part", "theta_deg", "phi_deg", "leg_m", "speed_m_s"]
    cols = [[] for _ in header]
    for r in result["runs"]:
        for k, t in enumerate(r["tracks"]):
            m = len(t["step"])
            time = t["time_s"] or [math.nan] * m
            for j in range(m):
                row = (r["label"], k, t["particle"], t["segment"], t["step"][j], time[j],
                       *t["xyz_m"][j], *t["plane_m"][j], t["part"][j], t["theta_deg"][j],
                       t["phi_deg"][j], t["leg_m"][j], t["speed_m_s"][j])
                for c, x in zip(cols, row):
                    c.append(x)
    base = os.path.join(out_dir, name)
    write_csv(f"{base}.csv", header, cols, meta)
    plot_tracks(result, f"{base}.png", title, speed_panel)


def _walls(ax, bend, lengths):
    """Pipe walls in the bend plane: arcs of radius R -+ D/2 and the legs' wall lines (the axis
    dashed when the diameter is unknown)."""
    th = np.radians(np.linspace(0.0, bend.angle_deg, 181))
    e = np.outer(np.cos(th), bend.e0) + np.outer(np.sin(th), bend.t0)
    a = 0.5 * bend.diameter if bend.diameter else None
    offsets = (-a, a) if a else (0.0,)
    style = dict(color="0.3", lw=1.0) if a else dict(color="0.5", lw=0.8, ls="--")
    L_in, L_out = lengths
    for off in offsets:
        xy = _plane(bend, bend.centre + (bend.radius + off) * e)
        ax.plot(xy[:, 0], xy[:, 1], **style)
        for origin, t, er, L in ((bend.start, bend.t0, bend.e0, -L_in),
                                 (bend.end, bend.t_end, bend.e_end, L_out)):
            seg = _plane(bend, np.array([origin + off * er, origin + L * t + off * er]))
            ax.plot(seg[:, 0], seg[:, 1], **style)


def plot_tracks(result, path, title="", speed_panel=True):
    """Per run: the tracks in the bend plane coloured by speed (common scale) and, optionally,
    speed against bend angle."""
    from matplotlib.collections import LineCollection
    runs = result["runs"]
    speeds = [s for r in runs for t in r["tracks"] for s in t["speed_m_s"]]
    vmin, vmax = (min(speeds), max(speeds)) if speeds else (0.0, 1.0)
    if vmax <= vmin:
        vmin, vmax = vmin - 0.5, vmax + 0.5
    norm = plt.Normalize(vmin, vmax)
    cmap = plt.get_cmap("viridis")
    ncol = 2 if speed_panel else 1
    fig, axes = plt.subplots(len(runs), ncol, figsize=(6.5 * ncol, 5.2 * len(runs)),
                             squeeze=False, gridspec_kw={"width_ratios": [1.3, 1][:ncol]})
    for row, r in zip(axes, runs):
        ax, bend = row[0], r["bend"]
        D = bend.diameter or 0.1 * bend.radius
        legs = [np.asarray(t["leg_m"]) for t in r["tracks"]]
        parts = [np.asarray(t["part"]) for t in r["tracks"]]
        reach_in = max([float(-np.min(l[p == "inlet_leg"])) for l, p in zip(legs, parts)
                        if np.any(p == "inlet_leg")] + [D])
        reach_out = max([float(np.max(l[p == "outlet_leg"])) for l, p in zip(legs, parts)
                         if np.any(p == "outlet_leg")] + [D])
        L_in = min(bend.inlet_length, reach_in) if bend.inlet_length else reach_in
        L_out = min(bend.outlet_length, reach_out) if bend.outlet_length else reach_out
        _walls(ax, bend, (L_in, L_out))
        for t in r["tracks"]:
            xy = np.asarray(t["plane_m"])
            sp = np.asarray(t["speed_m_s"])
            if len(xy) > 1:
                lc = LineCollection(np.stack([xy[:-1], xy[1:]], axis=1), cmap=cmap, norm=norm,
                                    lw=1.3)
                lc.set_array(0.5 * (sp[:-1] + sp[1:]))
                ax.add_collection(lc)
            ax.scatter(xy[:, 0], xy[:, 1], c=sp, cmap=cmap, norm=norm, s=6, zorder=3)
        ax.set_aspect("equal", adjustable="datalim")
        ax.autoscale_view()
        ax.set_xlabel("along the inlet flow, (p - start).t0 (m)")
        ax.set_ylabel("toward the bend centre (m)")
        ax.set_title(f"{r['label']}: {len(r['tracks'])} of {r['tracks_total']} tracks "
                     f"({r['tracks_reaching']} reach {r['reach_deg']:g} deg)", fontsize=9,
                     loc="left")
        cb = fig.colorbar(plt.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, pad=0.02,
                          shrink=0.85)
        cb.set_label("particle speed |v| (m/s)")
        if speed_panel:
            ax2 = row[1]
            for k, t in enumerate(r["tracks"]):
                th = np.asarray(t["theta_deg"])
                ax2.plot(th, t["speed_m_s"], "-", marker=".", ms=3, lw=0.9,
                         color=f"C{k % 10}", alpha=0.8)
            ax2.set_xlim(0.0, bend.angle_deg)
            ax2.set_xlabel("bend angle theta (deg), 0 = bend inlet")
            ax2.set_ylabel("particle speed |v| (m/s)")
            ax2.set_title("speed along the track in the bend", fontsize=9, loc="left")
            ax2.grid(alpha=0.3)
    fig.suptitle(title or "particle tracks in the bend plane", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=_DPI)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-tracks",
        description="Particle tracks through the bend (paper Fig. 8) from LIGGGHTS `dump custom` "
                    "files with columns id x y z vx vy vz. Writes NAME.png and NAME.csv.")
    p.add_argument("--run", nargs="+", action="append", metavar=("LABEL", "PATH"), required=True,
                   help="a run: its label, then its dump files or one case directory "
                        "(CASE/dem/particles_*.txt)")
    p.add_argument("--bend", metavar="BEND_JSON", help="bend description (default: the case's)")
    p.add_argument("--n", type=int, default=DEFAULT_N, help="tracks per run (default %(default)s)")
    p.add_argument("--reach-deg", type=float, help="bend angle a track must reach to be preferred "
                   f"(default {DEFAULT_REACH_DEG:g}, or the bend angle if smaller)")
    p.add_argument("--seed", type=int, help="draw the tracks at random with this seed instead of "
                   "evenly spaced in particle-id order")
    p.add_argument("--dt", type=float, help="time step, s (time = step * dt; default: a case's "
                   "logs/dem.json)")
    p.add_argument("--no-speed-panel", action="store_true", help="plane view only")
    p.add_argument("--out", default=".", help="output directory (default: current)")
    p.add_argument("--name", default="tracks", help="base name (default %(default)s)")
    p.add_argument("--title", default="", help="plot title")
    p.add_argument("-q", "--quiet", action="store_true", help="no summary on stdout")
    a = p.parse_args(argv)
    try:
        for run in a.run:
            if len(run) < 2:
                raise PostError(f"--run {run[0]}: give a label and dump files or a case dir")
        res = particle_tracks([(r[0], r[1:]) for r in a.run], a.bend, a.n, a.seed, a.reach_deg,
                              a.dt)
        write_tracks(res, a.out, a.name, a.title, not a.no_speed_panel)
    except InputError as e:
        print(f"erodem-tracks: error: {e}", file=sys.stderr)
        return 2
    if not a.quiet:
        for r in res["runs"]:
            print(f"{r['label']}: {r['tracks_total']} tracks in {r['snapshots']} snapshots, "
                  f"{r['tracks_reaching']} reach {r['reach_deg']:g} deg; drew "
                  f"{len(r['tracks'])}")
        print(f"wrote {os.path.join(a.out, a.name)}.png/.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
