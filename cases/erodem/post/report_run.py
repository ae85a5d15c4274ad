"""One run of a study for erodem-report: its wear profile over the whole window and over the
first half, zone numbers (erodem.post.report_zones), totals and run time.

Wear comes from the run's `fix wear/siem` files CASE/dem/wear_*.csv, joined with the same rules
as erodem-post (erodem.post.wearfile.assemble: cumulative dumps -> the last is the total, the
differences are the sub-windows of the batch means) and binned by erodem.post.binning.profile.
Every rate is multiplied by the run's rate_scale (its wear at the paper's mass flow).

Convergence: the "first half" is the wear of the files whose window ends no later than the one
closest to the middle of the whole window (for 4 cumulative dumps: the first two); per zone the
relative change (X_full - X_half) / X_full of the zone peak value and the zone mean, and of the
total wear rate, says how much the numbers move when the window doubles.

Run time: CASE/logs/dem.json (elapsed_s wall time, steps, dt_s, ranks), CASE/logs/post.json;
the mean (and largest) number of particles in flight from the `inflight` column of the thermo
table in CASE/dem/log.dem, else estimated from dem/mass_balance.json as (inserted - out) / 2
(and the count in flight at the end); the paper run's cost is extrapolated from them.
"""

import glob
import json
import math
import os
from dataclasses import dataclass, field

import numpy as np

from erodem_gas.bend import BendGeometry

from . import binning
from .errors import PostError
from .post import CASE_BEND, CASE_WEAR_GLOB
from .report_zones import zone_stats
from .wearfile import EmptyWindow, assemble, read_wear_csv

_TOL_S = 1e-9
# The paper's run: 1 s of feed before wear counts, then 10 s of accumulation (docs/model.md, Cases).
PAPER_SIMULATED_S = 11.0


@dataclass
class Timing:
    dem_s: float = math.nan          # wall time of the dem stage
    post_s: float = math.nan
    ranks: int = 1
    steps: float = math.nan
    dt_s: float = math.nan
    simulated_s: float = math.nan    # steps * dt
    mean_in_flight: float = math.nan
    peak_in_flight: float = math.nan  # largest count in flight (steady state of the feed)
    in_flight_source: str = "not recorded"
    inserted: float = math.nan

    @property
    def core_s_per_simulated_s(self):
        return self.dem_s * self.ranks / self.simulated_s

    @property
    def core_s_per_particle_step(self):
        return self.dem_s * self.ranks / (self.steps * self.mean_in_flight)

    def paper_core_hours(self, rate_scale):
        """Estimated core-hours of the paper's run (PAPER_SIMULATED_S at the nominal feed): cost
        per particle-step x (PAPER_SIMULATED_S / dt) steps x the steady in-flight count times
        rate_scale (in flight ~ feed in a dilute flow). A per-step cost that does not grow with
        the particles (gas field, walls) makes this an upper-side estimate at high feed."""
        return (self.core_s_per_particle_step * PAPER_SIMULATED_S / self.dt_s
                * self.peak_in_flight * rate_scale / 3600.0)


@dataclass
class RunData:
    run: object                      # report_study.Run
    has_wear: bool = False
    note: str = ""                   # why there is no wear
    bend: object = None
    prof: object = None              # binning.Profile over the whole window (with sub-windows)
    sub_profs: list = field(default_factory=list)
    window_s: float = math.nan
    window_start_s: float = math.nan
    n_sub: int = 0
    total: float = math.nan          # scaled total wear rate, m3/s
    total_sem: float = math.nan
    impacts: float = math.nan
    zones: list = field(default_factory=list)        # ZoneStat (scaled)
    half: dict = None                # convergence numbers, or None when impossible
    wear: object = None              # wearfile.Wear over the whole window (unscaled)
    subs: list = field(default_factory=list)         # its sub-windows (unscaled)
    timing: Timing = field(default_factory=Timing)

    @property
    def scale(self):
        return self.run.rate_scale

    def extrados(self):
        """(mid_deg, rate, sem or None) of the extrados curve, scaled."""
        c = self.prof.extrados
        return (c.mid, c.rate * self.scale,
                None if c.rate_sem is None else c.rate_sem * self.scale)


def _read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        return None
    except (OSError, ValueError) as e:
        raise PostError(f"{path}: cannot read as JSON ({e})") from None


def _elapsed(path):
    d = _read_json(path)
    v = (d or {}).get("elapsed_s")
    return float(v) if isinstance(v, (int, float)) else math.nan


def thermo_column(log_path, columns=("inflight", "v_inflight")):
    """Values of one column (the first of `columns` in a header) of the LIGGGHTS thermo tables
    in a log; [] if the log or the column is absent."""
    try:
        with open(log_path, encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
    except OSError:
        return []
    col, n, vals = None, 0, []
    for line in lines:
        tok = line.split()
        if tok and tok[0] == "Step":
            found = [c for c in columns if c in tok]
            col, n = (tok.index(found[0]), len(tok)) if found else (None, 0)
            continue
        if line.startswith("Loop time"):
            col = None
        if col is not None and len(tok) == n and all(_isnum(t) for t in tok):
            vals.append(float(tok[col]))
    return vals


def _isnum(t):
    try:
        float(t)
        return True
    except ValueError:
        return False


def read_timing(case_dir):
    t = Timing()
    d = _read_json(os.path.join(case_dir, "logs", "dem.json")) or {}
    num = lambda k: float(d[k]) if isinstance(d.get(k), (int, float)) else math.nan
    t.dem_s, t.steps, t.dt_s = num("elapsed_s"), num("steps"), num("dt_s")
    t.ranks = int(d["ranks"]) if isinstance(d.get("ranks"), int) and d["ranks"] > 0 else 1
    t.simulated_s = t.steps * t.dt_s
    t.post_s = _elapsed(os.path.join(case_dir, "logs", "post.json"))
    inflight = thermo_column(os.path.join(case_dir, "dem", "log.dem"))
    if inflight:
        t.mean_in_flight, t.peak_in_flight = float(np.mean(inflight)), float(np.max(inflight))
    mb = _read_json(os.path.join(case_dir, "dem", "mass_balance.json")) or {}
    try:
        t.inserted = float(mb["inserted"]["particles"])
    except (KeyError, TypeError, ValueError):
        pass
    if math.isfinite(t.mean_in_flight):
        t.in_flight_source = "dem/log.dem thermo column inflight (mean over the rows)"
    elif math.isfinite(t.inserted):
        try:
            out = float(mb["out_through_outlet"]["particles"])
        except (KeyError, TypeError, ValueError):
            out = 0.0
        t.mean_in_flight = 0.5 * (t.inserted - out)
        try:
            t.peak_in_flight = float(mb["in_flight"]["particles"])
        except (KeyError, TypeError, ValueError):
            t.peak_in_flight = t.inserted - out
        t.in_flight_source = ("estimate (inserted - out) / 2 from dem/mass_balance.json; "
                              "steady count = in flight at the end")
    return t


def gas_timing(gas_dir):
    """Wall time per stage (s) of a gas case: mesh, cfd, export."""
    return {st: _elapsed(os.path.join(gas_dir, "logs", f"{st}.json"))
            for st in ("mesh", "cfd", "export")}


def _wear_sets(case_dir):
    """Readable wear files of a case grouped by window end: [(end_s, [Wear])], sorted."""
    files = sorted(glob.glob(os.path.join(case_dir, CASE_WEAR_GLOB)))
    by_end = {}
    for p in files:
        try:
            w = read_wear_csv(p)
        except EmptyWindow:
            continue    # dumped before the window began (docs/post.md)
        by_end.setdefault(round(w.window_end / _TOL_S), []).append(w)
    return [(k * _TOL_S, v) for k, v in sorted(by_end.items())]


def _rel(full, half):
    ok = full and math.isfinite(full) and math.isfinite(half)
    return (full - half) / full if ok else math.nan


def load_run(run, bin_deg=binning.DEFAULT_BIN_DEG, band_deg=binning.DEFAULT_BAND_DEG):
    """RunData of a study run; a run without wear files gets has_wear False and a note."""
    rd = RunData(run=run, timing=read_timing(run.case_dir))
    sets = _wear_sets(run.case_dir)
    if not sets:
        rd.note = f"no wear files {CASE_WEAR_GLOB} with a non-empty window"
        return rd
    bend_json = os.path.join(run.case_dir, CASE_BEND)
    if not os.path.isfile(bend_json):
        raise PostError(f"run '{run.name}': no {bend_json}")
    bend = BendGeometry.from_json(bend_json)
    s = run.rate_scale

    def analyse(wears):
        total, subs = assemble(wears)
        prof = binning.profile(total, bend, subs, bin_deg=bin_deg, band_deg=band_deg)
        sub_profs = [binning.profile(w, bend, (), bin_deg=bin_deg, band_deg=band_deg)
                     for w in subs]
        zones = zone_stats(prof.extrados, total.duration,
                           [(p.extrados, w.duration) for p, w in zip(sub_profs, subs)], s)
        return total, subs, prof, sub_profs, zones

    total, subs, prof, sub_profs, zones = analyse([w for _, ws in sets for w in ws])
    rd.has_wear, rd.bend, rd.prof, rd.sub_profs, rd.zones = True, bend, prof, sub_profs, zones
    rd.wear, rd.subs = total, subs
    rd.window_s, rd.window_start_s, rd.n_sub = total.duration, total.window_start, max(1, len(subs))
    rd.total = prof.total_volume_rate * s
    rd.total_sem = prof.total_volume_rate_sem * s
    rd.impacts = prof.total_impacts
    if len(sets) >= 2:
        ends = np.array([e for e, _ in sets])
        middle = total.window_start + 0.5 * total.duration
        k = int(np.argmin(np.abs(ends[:-1] - middle)))   # never the last: a real half
        htot, _, hprof, _, hzones = analyse([w for _, ws in sets[:k + 1] for w in ws])
        rd.half = {
            "half_window_s": htot.duration, "full_window_s": total.duration,
            "total_half": hprof.total_volume_rate * s, "total_full": rd.total,
            "total_rel": _rel(rd.total, hprof.total_volume_rate * s),
            "zones": [{"zone": zf.zone, "peak_half": zh.peak, "peak_full": zf.peak,
                       "peak_rel": _rel(zf.peak, zh.peak),
                       "peak_deg_half": zh.peak_deg, "peak_deg_full": zf.peak_deg,
                       "mean_half": zh.mean, "mean_full": zf.mean,
                       "mean_rel": _rel(zf.mean, zh.mean)}
                      for zf, zh in zip(zones, hzones)]}
    return rd
