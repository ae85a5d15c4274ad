"""What a run given on a comparison command line is: a case directory, wear CSV files, or the
outputs of erodem-post (wear_vs_angle.csv / summary.json). Shared by erodem-compare and
erodem-total-wear.
"""

import json
import os

import numpy as np

from erodem_gas.bend import BendGeometry

from . import binning
from .errors import PostError
from .post import CASE_BEND, case_wear_files, read_csv_table
from .wearfile import read_run


def case_or_files(paths, case_files, what):
    """A run given on the command line as one case directory or as its files. Returns (files,
    the case's geometry/bend.json or None, the case directory or None); case_files(case_dir)
    lists a case's files of that kind (and says what is missing)."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    paths = [str(p) for p in paths]
    if not paths:
        raise PostError(f"a run needs {what} or a case directory")
    if len(paths) == 1 and os.path.isdir(paths[0]):
        return case_files(paths[0]), os.path.join(paths[0], CASE_BEND), paths[0]
    for p in paths:
        if os.path.isdir(p):
            raise PostError(f"{p}: a case directory must be the run's only path")
    return paths, None, None


def _is_post_curve(path):
    """True for a wear_vs_angle.csv written by erodem-post (its header has theta_mid_deg)."""
    try:
        with open(path, encoding="utf-8") as f:
            for line in f:
                if not line.startswith("#") and line.strip():
                    return "theta_mid_deg" in line.split(",")
    except OSError as e:
        raise PostError(f"{path}: cannot read ({e.strerror})") from None
    return False


def extrados_curve(paths, bend_json=None, bin_deg=binning.DEFAULT_BIN_DEG,
                   band_deg=binning.DEFAULT_BAND_DEG, which="extrados"):
    """Extrados (or whole-wall, which='wall') curve of one run.

    Returns (edges_deg, rate_m_s, sem_m_s or None, n_windows, wall_density, bend_angle_deg).
    """
    if which not in ("extrados", "wall"):
        raise PostError(f"curve '{which}' unknown; valid: extrados, wall")
    if len(paths) == 1 and os.path.isfile(paths[0]) and _is_post_curve(paths[0]):
        meta, cols = read_csv_table(paths[0])
        edges = np.append(cols["theta_lo_deg"], cols["theta_hi_deg"][-1])
        sem = cols.get(f"{which}_rate_sem_m_s")
        nw = int(float(meta.get("sub_windows", "1")))
        rho = float(meta.get("wall_density_kg_m3", "nan"))
        return (edges, cols[f"{which}_rate_m_s"], sem if nw >= 2 else None, nw, rho,
                float(meta.get("bend_angle_deg", edges[-1])))
    case = len(paths) == 1 and os.path.isdir(paths[0])
    if case:
        wear_files = case_wear_files(paths[0])
        bend_json = bend_json or os.path.join(paths[0], CASE_BEND)
    else:
        wear_files = paths
        if not bend_json:
            raise PostError(f"{paths[0]}: wear files need --bend BEND_JSON (or give a case "
                            "directory or an erodem-post wear_vs_angle.csv)")
    bend = BendGeometry.from_json(bend_json)
    wear, subs = read_run(wear_files, skip_empty_windows=case)
    prof = binning.profile(wear, bend, subs, bin_deg=bin_deg, band_deg=band_deg)
    c = prof.extrados if which == "extrados" else prof.wall
    return c.edges, c.rate, c.rate_sem, c.n_windows, prof.wall_density, bend.angle_deg


def total_rate(paths):
    """Total wear rate of one run: (m3/s, sem m3/s or NaN, wall density, window s, n_windows)."""
    if len(paths) == 1 and paths[0].endswith(".json") and os.path.isfile(paths[0]):
        try:
            with open(paths[0], encoding="utf-8") as f:
                s = json.load(f)
            nan = float("nan")
            val = lambda k: nan if s.get(k) is None else float(s[k])
            return (float(s["total_wear_rate_m3_s"]), val("total_wear_rate_sem_m3_s"),
                    val("wall_density_kg_m3"), float(s["window_s"]), int(s["sub_windows"]))
        except (OSError, ValueError, KeyError) as e:
            raise PostError(f"{paths[0]}: not an erodem-post summary.json ({e})") from None
    case = len(paths) == 1 and os.path.isdir(paths[0])
    wear, subs = read_run(case_wear_files(paths[0]) if case else paths, skip_empty_windows=case)
    sem = float("nan")
    if len(subs) >= 2:
        r = [s.total_volume_rate for s in subs]
        sem = float(np.std(r, ddof=1) / np.sqrt(len(r)))
    return wear.total_volume_rate, sem, wear.wall_density, wear.duration, max(1, len(subs))


def wall_map(paths, bend_json=None, bin_deg=binning.DEFAULT_BIN_DEG,
             phi_bin_deg=binning.DEFAULT_PHI_BIN_DEG):
    """Unrolled wall map of one run: (theta_edges_deg, phi_edges_deg, rate (n_theta, n_phi)).

    For an erodem-post wear_vs_angle.csv the wall_map.csv beside it is read.
    """
    if len(paths) == 1 and os.path.isfile(paths[0]) and _is_post_curve(paths[0]):
        mpath = os.path.join(os.path.dirname(paths[0]), "wall_map.csv")
        if not os.path.isfile(mpath):
            raise PostError(f"{paths[0]}: no wall_map.csv beside it for the map")
        _, m = read_csv_table(mpath)
        te = np.unique(np.concatenate([m["theta_lo_deg"], m["theta_hi_deg"]]))
        pe = np.unique(np.concatenate([m["phi_lo_deg"], m["phi_hi_deg"]]))
        i = np.searchsorted(te, m["theta_lo_deg"])
        j = np.searchsorted(pe, m["phi_lo_deg"])
        rate = np.full((len(te) - 1, len(pe) - 1), np.nan)
        rate[i, j] = m["rate_m_s"]
        return te, pe, rate
    case = len(paths) == 1 and os.path.isdir(paths[0])
    if case:
        bend_json = bend_json or os.path.join(paths[0], CASE_BEND)
    elif not bend_json:
        raise PostError(f"{paths[0]}: wear files need --bend BEND_JSON")
    bend = BendGeometry.from_json(bend_json)
    wear, _ = read_run(case_wear_files(paths[0]) if case else paths, skip_empty_windows=case)
    prof = binning.profile(wear, bend, (), bin_deg=bin_deg, phi_bin_deg=phi_bin_deg)
    return prof.map_theta_edges, prof.map_phi_edges, prof.map_rate
