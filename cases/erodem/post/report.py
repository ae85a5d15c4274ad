"""erodem-report: the study report generated from the data (issue 5, item 4).

Reads STUDY/study.json (erodem.post.report_study) and every run's wear files, logs and optional
impact / particle dumps (erodem.post.report_run), decides the paper's findings 1-3 from the
numbers (erodem.post.report_findings; finding 4, the shapes, erodem.post.report_shapes; R, the
bend radius, erodem.post.report_radius), draws the figures with the CSVs behind them
(erodem.post.report_figures) and writes STUDY/report/report.md (or --out) with:
study and machine, the verdicts with their numbers, the per-run zone table, convergence
(first half of the window against the whole), run time, figures. Every wear rate is at the
paper's particle mass flow (x rate_scale). Rules and formats: docs/report.md.
"""

import argparse
import datetime
import json
import math
import os
import platform
import subprocess
import sys

from . import binning
from .errors import InputError
from .post import write_csv
from .report_figures import (SCALE_NOTE, Figure, extrados_figure, map_figure, paper_core_hours,
                             run_time_figure, sector_speed_figure, spectra_figure, totals_figure,
                             tracks_figure)
from .report_cg import ALPHA, cg_section_lines, fig16, fig17, finding5
from .report_findings import SIGMA, decide
from .report_findings import compare as compare_values
from .report_life import life_maps_figure, life_section_lines, run_life
from .report_radius import (RADIUS, S_BIN_D, finding_radius, radius_figure, radius_runs,
                            radius_table_lines, s_curve)
from .report_shapes import finding4 as finding4_shapes
from .report_shapes import has_shapes, run_speeds, shape_figures, shape_runs, shapes_section_lines
from .report_run import gas_timing, load_run
from .report_study import SIZE, VELOCITY, load_study
from .report_zones import ZONES_DEG

REPORT_DIR = "report"


def _f(v, fmt=".3g"):
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, fmt)


def _pm(v, s):
    return f"{_f(v)} ± {_f(s, '.2g')}" if isinstance(s, float) and math.isfinite(s) else _f(v)


def _pct(v):
    if not math.isfinite(v):
        return "n/a"
    x = round(100 * v, 1)
    return f"{x if x != 0 else 0.0:+.1f} %"   # no "-0.0 %"


def _command(argv):
    try:
        p = subprocess.run(argv, capture_output=True, text=True, timeout=10)
        return p.stdout.strip() if p.returncode == 0 and p.stdout.strip() else None
    except (OSError, subprocess.SubprocessError):
        return None


def machine():
    """(`uname -a`, `nproc --all`), with Python's view of the same when the commands are missing.
    --all: a Snakemake job runs with OMP_NUM_THREADS = its threads, which plain nproc reports."""
    u = platform.uname()
    return (_command(["uname", "-a"]) or f"{u.system} {u.node} {u.release} {u.version} {u.machine}",
            _command(["nproc", "--all"]) or str(os.cpu_count()))


def optional(fn, name, title, *args):
    """A figure that needs optional data (impacts, particle dumps): bad or unreadable data
    become a note in the report instead of stopping it."""
    try:
        return fn(*args)
    except InputError as e:
        return Figure(name, title, note=f"not drawn: {e}")


def figures(study, data, out, lives=None, curves=None, speeds=None):
    figs = []
    lives = lives or {}
    if has_shapes(study):
        figs += shape_figures(study, data, out, speeds or {})
    for sw in study.sweeps:
        rds = sorted((data[n] for n in sw.runs if n in data and data[n].has_wear),
                     key=lambda d: getattr(d.run, sw.vary))
        title = sw.title or sw.name
        ext, tot = f"extrados wear rate vs bend angle, {title}", f"total wear rate, {title}"
        # several sweeps of one kind (e.g. a size sweep per velocity): names carry the sweep name
        sfx = f"_{sw.name}" if sum(o.vary == sw.vary for o in study.sweeps) > 1 else ""
        figs.append(map_figure(out, f"fig06_wall_maps_{sw.name}", f"wall maps, {title}", rds,
                               sw.vary))
        if sw.vary == SIZE:
            figs.append(extrados_figure(out, f"fig07_size_extrados{sfx}", ext, rds, sw.vary))
            figs.append(totals_figure(out, f"fig09c_total_wear_vs_size{sfx}", tot, rds, sw.vary,
                                      "particle diameter (um)", 1e6))
        elif sw.vary == VELOCITY:
            figs.append(extrados_figure(out, f"fig09a_velocity_extrados{sfx}", ext, rds, sw.vary))
            figs.append(totals_figure(out, f"fig09b_total_wear_vs_velocity{sfx}", tot, rds, sw.vary,
                                      "gas velocity (m/s)"))
            t11, n11 = f"mean particle speed per 3-deg sector, {title}", f"fig11_sector_speed{sfx}"
            figs.append(optional(sector_speed_figure, n11, t11, out, n11, t11, rds, sw.vary))
        elif sw.vary == ALPHA:
            pass    # Figs. 16 and 17 below, once for the study's alpha sweeps
        elif sw.vary == RADIUS:
            figs.append(extrados_figure(out, f"radius_extrados{sfx}", ext, rds, sw.vary))
            t_s = f"extrados wear rate vs bend angle and vs distance s/D, {title}"
            figs.append(radius_figure(out, f"radius_extrados_s_over_d{sfx}", t_s, rds, curves))
            figs.append(totals_figure(out, f"radius_total_wear{sfx}", tot, rds, sw.vary, "R/D"))
        else:
            figs.append(extrados_figure(out, f"sweep_{sw.name}_extrados", ext, rds, sw.vary))
        figs.append(life_maps_figure(out, f"wall_life_maps_{sw.name}",
                                     f"wall life maps, {title}", rds, lives))
        n10, t10 = f"fig10_impact_spectra_{sw.name}", f"impact spectra per zone, {title}"
        figs.append(optional(spectra_figure, n10, t10, out, n10, t10, rds))
    if study.sweep(ALPHA) is not None:
        figs.append(fig16(out, study, data))
        figs.append(fig17(out, study, data))
    base = data.get(study.base_run)
    if base is not None:
        t8 = f"particle tracks, {base.run.name}"
        figs.append(optional(tracks_figure, "fig08_tracks", t8, out, "fig08_tracks", t8, base))
    for ch in study.checks:
        rds = [data[n] for n in ch.runs if n in data and data[n].has_wear]
        f = extrados_figure(out, f"check_{ch.name}", ch.title or ch.name, rds)
        missing = [n for n in ch.runs if n not in data or not data[n].has_wear]
        if missing:
            f.note = (f.note + "; " if f.note else "") + "missing runs: " + ", ".join(missing)
        figs.append(f)
    gas = {g["name"]: gas_timing(g["case_dir"]) for g in study.gas}
    figs.append(run_time_figure(out, "run_time", [d for d in data.values()], gas))
    return figs, gas


def write_tables(study, data, out):
    """runs.csv (per run and zone) and convergence.csv; returns their paths."""
    rows = [[] for _ in range(18)]
    conv = [[] for _ in range(11)]
    for d in data.values():
        if not d.has_wear:
            continue
        for z in d.zones:
            for c, v in zip(rows, (d.run.name, d.run.diameter_m, d.run.gas_velocity_m_s,
                                   d.scale, z.zone, z.lo_deg, z.hi_deg, z.peak_deg,
                                   z.peak_deg_sem, z.peak,
                                   z.peak_sem, int(z.real_peak), z.mean, z.mean_sem, d.total,
                                   d.total_sem, d.impacts, d.window_s)):
                c.append(v)
        if d.half:
            for z in d.half["zones"]:
                for c, v in zip(conv, (d.run.name, z["zone"], d.half["half_window_s"],
                                       d.half["full_window_s"], z["peak_deg_half"],
                                       z["peak_deg_full"], z["peak_half"], z["peak_full"],
                                       z["peak_rel"], z["mean_rel"], d.half["total_rel"])):
                    c.append(v)
    meta = {"scaling": SCALE_NOTE, "zones": ", ".join(f"{lo:g}-{hi:g} deg" for lo, hi in ZONES_DEG)}
    p1, p2 = os.path.join(out, "runs.csv"), os.path.join(out, "convergence.csv")
    write_csv(p1, ["run", "diameter_m", "gas_velocity_m_s", "rate_scale", "zone", "zone_lo_deg",
                   "zone_hi_deg", "peak_deg", "peak_deg_sem", "peak_rate_m_s",
                   "peak_rate_sem_m_s", "real_peak",
                   "zone_mean_rate_m_s", "zone_mean_rate_sem_m_s", "total_wear_rate_m3_s",
                   "total_wear_rate_sem_m3_s", "impacts", "window_s"], rows,
              dict(meta, real_peak="1 if erodem.post.peaks finds a prominent peak in the zone"))
    write_csv(p2, ["run", "zone", "half_window_s", "full_window_s", "peak_deg_half",
                   "peak_deg_full", "peak_rate_half_m_s", "peak_rate_full_m_s", "peak_rel_change",
                   "zone_mean_rel_change", "total_rel_change"], conv,
              dict(meta, rel_change="(X_full - X_half) / X_full, half = first half of the window"))
    return p1, p2


def convergence_statement(data):
    best = None
    for d in data.values():
        if not d.half:
            continue
        cands = [(abs(z[k]), z[k], f"zone {z['zone']} {what}", d.run.name)
                 for z in d.half["zones"] for k, what in (("peak_rel", "peak value"),
                                                          ("mean_rel", "mean rate"))
                 if math.isfinite(z[k])]
        if math.isfinite(d.half["total_rel"]):
            cands.append((abs(d.half["total_rel"]), d.half["total_rel"], "total wear rate",
                          d.run.name))
        for c in cands:
            if best is None or c[0] > best[0]:
                best = c
    if best is None:
        return "no run has two or more wear dumps: convergence cannot be measured."
    return (f"largest change from the first half of the window to the whole window: "
            f"{_pct(best[1])} ({best[2]}, run {best[3]}).")


def check_lines(study, data):
    """Per `checks` entry: each run's total and zone-1 peak (at the paper's feed) against the
    entry's first run, difference and whether it exceeds SIGMA combined s.e. (e.g. a capped
    feed against the full feed tests the rate_scale proportionality)."""
    lines = []
    for ch in study.checks:
        rds = [data[n] for n in ch.runs if n in data and data[n].has_wear]
        if len(rds) < 2:
            lines.append(f"- {ch.name}: fewer than 2 runs with wear data")
            continue
        ref = rds[0]
        parts = []
        for d in rds[1:]:
            for what, a, sa, b, sb in (
                    ("total", d.total, d.total_sem, ref.total, ref.total_sem),
                    ("zone-1 peak", d.zones[0].peak, d.zones[0].peak_sem, ref.zones[0].peak,
                     ref.zones[0].peak_sem)):
                diff, se, sig = compare_values(a, sa, b, sb)
                rel = diff / b if b else math.nan
                parts.append(f"{d.run.name} vs {ref.run.name}: {what} {_pm(a, sa)} vs "
                             f"{_pm(b, sb)} ({_pct(rel)}; "
                             + ("differs by more than %g s.e." % SIGMA if sig else
                                ("no s.e." if not math.isfinite(se) else
                                 "within %g s.e." % SIGMA)) + ")")
        lines.append(f"- {ch.name} ({ch.title or ch.name}): " + "; ".join(parts))
    return lines


def where_the_time_goes(data, gas):
    tot = lambda xs: sum(x for x in xs if math.isfinite(x))
    g = {st: tot(v[st] for v in gas.values()) for st in ("mesh", "cfd", "export")}
    dem = tot(d.timing.dem_s for d in data.values())
    post = tot(d.timing.post_s for d in data.values())
    whole = sum(g.values()) + dem + post
    share = lambda x: f" ({100 * x / whole:.0f} %)" if whole > 0 else ""
    return (f"Where the time goes (wall clock): gas stages {sum(g.values()):.0f} s"
            f"{share(sum(g.values()))} (mesh {g['mesh']:.0f}, cfd {g['cfd']:.0f}, export "
            f"{g['export']:.0f}) for {len(gas)} gas case(s); dem {dem:.0f} s{share(dem)} for "
            f"{len(data)} run(s); post {post:.0f} s{share(post)}.")


def findings_lines(verdicts):
    """The report's findings section: one line per verdict, its reasons below it."""
    L = []
    for v in verdicts:
        L.append(f"- **Finding {v.finding}: {v.verdict}.** {v.claim}.")
        L += [f"  - {r}" for r in v.reasons]
    return L


def run_table_lines(data):
    """The per-run table (zone peaks, total, impacts, window, dem wall time) as markdown rows."""
    L = ["| run | " + " | ".join(f"zone {k} ({lo:g}-{hi:g} deg)" for k, (lo, hi)
                                 in enumerate(ZONES_DEG, 1))
         + " | total (m3/s) | impacts | window (s) | dem wall (s) |",
         "|---|---|---|---|---|---|---|---|"]
    for d in data.values():
        if not d.has_wear:
            L.append(f"| {d.run.name} | " + " | ".join(["no data"] * 3) + " | | | | "
                     f"{_f(d.timing.dem_s, '.0f')} |")
            continue
        zs = " | ".join(f"{_f(z.peak_deg, '.1f')} deg: {_pm(z.peak, z.peak_sem)}"
                        + ("" if z.real_peak else " *") for z in d.zones)
        L.append(f"| {d.run.name} | {zs} | {_pm(d.total, d.total_sem)} | {_f(d.impacts, '.0f')} "
                 f"| {_f(d.window_s, '.4g')} ({d.n_sub} sub) | {_f(d.timing.dem_s, '.0f')} |")
    return L


def radius_section_lines(study, data, lives, curves, gas):
    """The bend-radius comparison: per geometry side by side, and how they are compared."""
    rds, missing = radius_runs(study, data)
    if rds is None:
        return []
    L = ["## Bend radius: geometries side by side", "",
         "A degree of bend is a longer stretch of wall at a larger R/D, so wear per angle bin "
         "and totals compare unlike areas. The geometries are compared by the penetration rate "
         "(per unit area) against the distance along the extrados in pipe diameters, "
         "s/D = theta [rad] x (R/D + 1/2) (the extrados line is the circle of radius R + D/2), "
         f"in bins of {S_BIN_D:g} D for every geometry, and against the bend angle "
         "(figures radius_extrados*); the hot spot and its life use the same 10 mm patch at "
         "every R/D. Finding R above decides from the hot spot.", ""]
    if missing:
        L += [f"Missing runs (no wear data): {', '.join(missing)}.", ""]
    if rds:
        L += radius_table_lines(rds, curves, lives, gas, _f) + [""]
    return L


def markdown(study, data, verdicts, figs, gas, out, tables, lives=None, curves=None,
             speeds=None):
    rel = lambda p: os.path.relpath(p, out)
    uname, ncpu = machine()
    now = datetime.datetime.now(datetime.timezone.utc)
    L = [f"# erodem study report: {study.name}" + (f" ({study.title})" if study.title else ""), "",
         f"Generated by `erodem-report` on {now:%Y-%m-%d %H:%M} UTC "
         "from the study's data; every verdict below is decided by the script "
         "(rules: docs/report.md and the end of this page).", "",
         f"- study directory: `{study.root}`", f"- profile: **{study.profile or 'n/a'}**",
         "- profile values: " + (", ".join(f"{k} = {v}" for k, v in study.profile_values.items())
                                 or "none given"),
         f"- machine: `{uname}`, {ncpu} cores (nproc --all)",
         f"- nominal particle mass flow (paper): {study.nominal_mass_flow_kg_s:g} kg/s", "",
         "**Rates at the paper's mass flow.** Every wear rate in this report and in its CSVs is "
         "the run's rate times its `rate_scale` = nominal mass flow / run mass flow: the flow is "
         "dilute and one-way coupled, so wear is proportional to the particle feed.", "",
         "## Runs", "", "| run | d (um) | u (m/s) | R/D | mass flow (kg/s) | rate_scale | case |",
         "|---|---|---|---|---|---|---|"]
    for d in data.values():
        r = d.run
        L.append(f"| {r.name} | {r.diameter_m * 1e6:g} | {r.gas_velocity_m_s:g} | "
                 f"{_f(r.r_over_d, 'g')} | {_f(r.mass_flow_kg_s, '.4g')} | {r.rate_scale:.4g} | "
                 f"`{os.path.relpath(r.case_dir, study.root)}`"
                 + ("" if d.has_wear else f" ({d.note})") + " |")
    L += ["", ("## Findings of the paper (docs/model.md), decided from the numbers"
               if all(isinstance(v.finding, int) for v in verdicts) else
               "## Findings, decided from the numbers (numbers: the paper's, docs/model.md; R: "
               "bend radius, erodem's question)"), ""]
    L += findings_lines(verdicts)
    L += ["", "## Per run: zone peaks, total wear rate, impacts, window, run time", "",
          "Zone peak = the bin of largest extrados rate in the zone (m/s, ± 1 s.e. batch means); "
          "`*` = no prominent peak there (the zone's maximum is a shoulder or slope).", ""]
    L += run_table_lines(data)
    L += ["", f"Table: [{rel(tables[0])}]({rel(tables[0])}).", ""]
    if lives is not None:
        L += life_section_lines(data, lives, _f)
    L += radius_section_lines(study, data, lives or {}, curves or {}, gas)
    L += cg_section_lines(study, data, _f)
    if has_shapes(study):
        L += shapes_section_lines(study, data, speeds or {}, _f)
    if study.checks:
        L += ["## Checks", "", "Scaled to the paper's feed, against the first run of each "
              "check:", ""] + check_lines(study, data) + [""]
    L += ["## Convergence: first half of the window against the whole", "",
          "Relative change (X_full - X_half) / X_full when the accumulation window doubles "
          "(half = the wear dumps up to the middle of the window).", "",
          "| run | half / full window (s) | " + " | ".join(
              f"zone {k}: peak, mean (angle)" for k in (1, 2, 3)) + " | total |",
          "|---|---|---|---|---|---|"]
    for d in data.values():
        if not d.has_wear:
            continue
        if not d.half:
            L.append(f"| {d.run.name} | one wear dump: not measurable | | | | |")
            continue
        h = d.half
        zs = " | ".join(f"{_pct(z['peak_rel'])}, {_pct(z['mean_rel'])} "
                        f"({_f(z['peak_deg_half'], '.1f')} -> {_f(z['peak_deg_full'], '.1f')} deg)"
                        for z in h["zones"])
        L.append(f"| {d.run.name} | {h['half_window_s']:.4g} / {h['full_window_s']:.4g} | {zs} | "
                 f"{_pct(h['total_rel'])} |")
    L += ["", convergence_statement(data), "", f"Table: [{rel(tables[1])}]({rel(tables[1])}).",
          "", "## Run time", "",
          "| run | d (um) | dem wall (s) | ranks | simulated (s) | mean in flight | "
          "core-s per simulated s | core-s per particle-step | paper run, est. (core-h) | "
          "post (s) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for d in data.values():
        t = d.timing
        per_sim = t.core_s_per_simulated_s if t.simulated_s > 0 else math.nan
        per_ps = (t.core_s_per_particle_step if t.steps > 0 and t.mean_in_flight > 0
                  else math.nan)
        L.append(f"| {d.run.name} | {d.run.diameter_m * 1e6:g} | {_f(t.dem_s, '.0f')} | "
                 f"{t.ranks} | {_f(t.simulated_s, '.4g')} | {_f(t.mean_in_flight, '.0f')} | "
                 f"{_f(per_sim, '.3g')} | {_f(per_ps, '.3g')} | {_f(paper_core_hours(d), '.3g')} "
                 f"| {_f(t.post_s, '.3g')} |")
    L += ["", "Mean in flight: " + "; ".join(sorted({d.timing.in_flight_source
                                                     for d in data.values()})) + ". "
          "Paper run estimate = core-s per particle-step x (11 s / dt) steps x the largest "
          "count in flight x rate_scale (1 s fill + 10 s wear at the paper's feed; in flight "
          "~ feed in a dilute flow).", "", where_the_time_goes(data, gas), ""]
    if gas:
        L += ["| gas case | mesh (s) | cfd (s) | export (s) |", "|---|---|---|---|"]
        L += [f"| {g} | {_f(st['mesh'], '.0f')} | {_f(st['cfd'], '.0f')} | "
              f"{_f(st['export'], '.0f')} |" for g, st in gas.items()]
        L.append("")
    L += ["## Figures", ""]
    for fg in figs:
        if fg.png:
            L += [f"### {fg.name}: {fg.title}", "", f"![{fg.name}]({rel(fg.png)})", "",
                  f"Data: [{rel(fg.csv)}]({rel(fg.csv)})" + (f". {fg.note}" if fg.note else ""), ""]
        else:
            L += [f"### {fg.name}: {fg.title}", "", f"{fg.note}.", ""]
    L += ["## Decision rules", "",
          f"- A difference counts only when larger than {SIGMA:g} combined standard errors "
          "(sqrt(se_a^2 + se_b^2), batch means); angles are compared in whole bins.",
          "- Zones: " + ", ".join(f"zone {k} = {lo:g}-{hi:g} deg" for k, (lo, hi)
                                  in enumerate(ZONES_DEG, 1))
          + " on the extrados curve (the paper's 30-40, 100-110, 170-180 widened); real peak = "
            "the peak finder (erodem.post.peaks) reports a prominent peak in the zone.",
          "- F1, per run: supported = real peaks in all three zones and zone1 > zone2 > zone3 "
          "both significant; not supported = at most one real peak or an order significantly "
          "reversed; partly otherwise. Study verdict = the base run's.",
          "- F2, size sweep: trend test 'decreasing' on the total wear rate and on the zone-3 "
          "peak; supported = total strict and zone 3 at least loose; partly = one of them at "
          "least loose; else not supported.",
          "- F3, velocity sweep: trend test 'increasing' on the total; zone-1 peak angle at the "
          "lowest velocity later than every other by >= 1 bin and by more than 2 combined s.e. "
          "(s.e. of the sub-windows' zone-peak angles) and not so later at higher velocity "
          "among the others; supported = total strict and both angle rules; partly = total at "
          "least loose or both angle rules; else not supported.",
          "- F4, shape check (the paper's section 3.4): trend test 'increasing' on the total "
          "over sphere -> oblate -> prolate; zone-mean rates of both ellipsoids above the "
          "sphere's in zones 2 and 3, each significant; supported = order strict and all four "
          "zone differences significant; partly = the order passes (strict, loose or no s.e.) "
          "or the zone differences do (all significant, or all the claimed way without s.e.); "
          "else not supported. The speed loss in the bend is shown, not deciding.",
          "- FR, bend-radius sweep (erodem's question, not the paper's): trend test "
          "'decreasing' on the hot spot's penetration rate (5 mm patch, paper's feed, "
          "batch-means s.e.) against R/D ascending; supported = strict; partly = loose or no "
          "s.e.; else not supported. The extrados peak in equal s/D bins and the total are "
          "shown with their own trend tests but do not decide.",
          "- F5, coarse-graining sweeps (alpha = 1, 2, 3 per parcel friction rule): a coarse run "
          "is equivalent to alpha 1 when, in every zone, the ratio of the zone peak and of the "
          f"zone mean has its 90 % confidence interval (delta-method s.e., Welch t, TOST at "
          f"5 % per side) inside 1 ± 0.1 and no extrados bin differs after Holm's correction "
          "(family-wise 5 %); it differs when an interval lies wholly outside the margin or Holm "
          "flags a bin; else undecided (too few impacts). A friction rule reproduces alpha 1 "
          "when all its coarse runs are equivalent. Speed-up (core-s per simulated s, alpha 1 / "
          "largest alpha, same study) holds from 20x (half the paper's 40x). Supported = a rule "
          "reproduces and the speed-up holds; partly = one of them, wear decided; not decided "
          "= no rule reproduces and one is undecided; else not supported.",
          "- Wall life: refused (no number) when the hot spot's relative s.e. exceeds 0.2; "
          "lives are relative unless the flow pressure is calibrated (never in a study here).",
          "- Trend test: strict = every successive difference the claimed way and first-to-last "
          "significant; loose = none significantly against and first-to-last significant; "
          "no s.e. = every difference the claimed way but a run without standard error "
          "(counts for partly only); fails otherwise. Missing runs -> not decided.", ""]
    path = os.path.join(out, "report.md")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(L))
    return path


def make_report(study_dir, out=None, bin_deg=binning.DEFAULT_BIN_DEG,
                band_deg=binning.DEFAULT_BAND_DEG):
    """Write the report of a study; returns (report.md path, verdicts)."""
    study = load_study(study_dir)
    out = os.path.abspath(out or os.path.join(study.root, REPORT_DIR))
    os.makedirs(out, exist_ok=True)
    data = {n: load_run(r, bin_deg, band_deg) for n, r in study.runs.items()}
    lives = {n: run_life(d) for n, d in data.items()}
    verdicts = decide(study, data)
    curves = {}
    rds, _ = radius_runs(study, data)
    if rds is not None:
        curves = {d.run.name: s_curve(d, band_deg) for d in rds}
        verdicts.append(finding_radius(study, data, lives, curves))
    speeds = {}
    if has_shapes(study):
        speeds = run_speeds(shape_runs(study, data)[0].values())
        verdicts.append(finding4_shapes(study, data, speeds))
    if study.sweep(ALPHA) is not None:
        verdicts.append(finding5(study, data))
    # the paper's findings by number, then erodem's own questions (R: bend radius)
    verdicts.sort(key=lambda v: (isinstance(v.finding, str), str(v.finding).zfill(3)))
    figs, gas = figures(study, data, out, lives, curves, speeds)
    tables = write_tables(study, data, out)
    with open(os.path.join(out, "findings.json"), "w", encoding="utf-8") as f:
        json.dump([{"finding": v.finding, "verdict": v.verdict, "claim": v.claim,
                    "reasons": v.reasons, "per_run": v.per_run} for v in verdicts], f, indent=2)
        f.write("\n")
    return (markdown(study, data, verdicts, figs, gas, out, tables, lives, curves, speeds),
            verdicts)


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-report",
        description="Report of a study (STUDY/study.json, schema erodem.study): the "
                    "paper's findings (1-3; 4 with a shapes check; 5 with coarse-graining "
                    "sweeps) and erodem's (R) decided from the numbers, zone peaks, convergence, "
                    "run time and figures with their CSVs. Writes STUDY/report/report.md "
                    "(docs/report.md).")
    p.add_argument("study", metavar="STUDY_DIR", help="study directory holding study.json")
    p.add_argument("--out", help="output directory (default STUDY/report)")
    p.add_argument("--bin-deg", type=float, default=binning.DEFAULT_BIN_DEG,
                   help="bend-angle bin width, deg (default %(default)s)")
    p.add_argument("--band-deg", type=float, default=binning.DEFAULT_BAND_DEG,
                   help="full width of the extrados band, deg (default %(default)s)")
    p.add_argument("-q", "--quiet", action="store_true", help="do not print the verdicts")
    a = p.parse_args(argv)
    try:
        path, verdicts = make_report(a.study, a.out, a.bin_deg, a.band_deg)
    except InputError as e:
        print(f"erodem-report: error: {e}", file=sys.stderr)
        return 2
    if not a.quiet:
        for v in verdicts:
            print(f"finding {v.finding}: {v.verdict}")
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
