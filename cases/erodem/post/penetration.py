"""erodem-penetration: the report of a validation study (docs/study.md): extrados penetration per
mass of sand (m/kg) against bend angle for each run of STUDY/study.json, the measure of the
90-degree elbow validation (docs/model.md "Cases"; Chen, McLaury & Shirazi 2004 report penetration
per mass of sand). It does not depend on the feed: rate / mass flow of the run itself.

    erodem-penetration STUDY_DIR [--out DIR]

Reads each run's post/wear_vs_angle.csv (erodem-post, with its batch-means s.e.) and logs/*.json
(wall times); writes DIR (default STUDY_DIR/report): penetration_per_mass.csv/.png and report.md.
"""
import argparse
import math
import os
import platform
import sys

import numpy as np

from .errors import InputError, PostError
from .post import read_csv_table, write_csv
from .report_run import gas_timing, read_timing
from .report_study import load_study

def run_curve(case_dir, mass_flow):
    """(theta_mid, theta_lo, theta_hi, m_per_kg, sem_per_kg, impacts, meta) of one run."""
    path = os.path.join(case_dir, "post", "wear_vs_angle.csv")
    if not os.path.isfile(path):
        raise PostError(f"{path} missing: run the case's post stage")
    meta, c = read_csv_table(path)
    for col in ("theta_mid_deg", "extrados_rate_m_s", "extrados_rate_sem_m_s"):
        if col not in c:
            raise PostError(f"{path}: column {col} missing")
    if not mass_flow or mass_flow <= 0:
        raise PostError(f"{case_dir}: particle mass flow {mass_flow!r} kg/s is not positive")
    return (c["theta_mid_deg"], c["theta_lo_deg"], c["theta_hi_deg"],
            c["extrados_rate_m_s"] / mass_flow, c["extrados_rate_sem_m_s"] / mass_flow,
            c.get("extrados_impacts"), meta)


def penetration_report(study_dir, out_dir=None):
    study = load_study(study_dir)      # the report's manifest reader: schema, runs, case dirs
    out_dir = out_dir or os.path.join(study.root, "report")
    os.makedirs(out_dir, exist_ok=True)
    gas_dirs = {g["name"]: g["case_dir"] for g in study.gas}
    rows, curves = [], []
    for r in study.runs.values():
        x, lo, hi, y, s, imp, meta = run_curve(r.case_dir, r.mass_flow_kg_s)
        curves.append((r.name, x, lo, hi, y, s))
        yy = np.where(np.isfinite(y), y, -np.inf)
        k = int(np.argmax(yy))
        if not yy[k] > 0:
            raise PostError(f"run {r.name}: no wear on the extrados in its window "
                            f"({os.path.join(r.case_dir, 'post', 'wear_vs_angle.csv')}): a "
                            "longer fill or window is needed")
        timing = read_timing(r.case_dir)
        gas_times = list(gas_timing(gas_dirs[r.gas]).values()) if r.gas in gas_dirs else []
        rows.append({"run": r.name, "peak_theta_deg": float(x[k]),
                     "peak_m_kg": float(y[k]), "peak_sem_m_kg": float(s[k]),
                     "window_s": float(meta.get("window_s", "nan")),
                     "sub_windows": int(float(meta.get("sub_windows", "0"))),
                     "impacts": float(np.nansum(imp)) if imp is not None else float("nan"),
                     "mass_flow_kg_s": r.mass_flow_kg_s,
                     "dem_s": timing.dem_s, "post_s": timing.post_s,
                     "gas_s": sum(gas_times) if gas_times else math.nan})
    # one CSV: theta columns, then m/kg and its s.e. per run
    name0, x0, lo0, hi0 = curves[0][:4]
    header = ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"]
    cols = [lo0, hi0, x0]
    for name, x, lo, hi, y, s in curves:
        if len(x) != len(x0) or not np.allclose(x, x0):
            raise PostError(f"run {name}: bend-angle bins differ from run {name0}'s")
        header += [f"{name}_extrados_penetration_per_mass_m_kg", f"{name}_sem_m_kg"]
        cols += [y, s]
    meta = {"study": study.name, "profile": study.profile,
            "measure": "extrados penetration rate / particle mass flow of the run (m/kg); "
                       "s.e. from batch means over the sub-windows (docs/post.md)"}
    write_csv(os.path.join(out_dir, "penetration_per_mass.csv"), header, cols, meta)
    references = reference_peaks(study.root)
    _plot(curves, os.path.join(out_dir, "penetration_per_mass.png"), study.title, references)
    _markdown(study, rows, out_dir, references)
    return rows


def reference_peaks(study_dir):
    """[(label, angle_deg)] of the study's [study] reference_peaks (other methods' or measured
    peak angles, study.json), drawn as vertical lines."""
    import json
    with open(os.path.join(study_dir, "study.json"), encoding="utf-8") as f:
        d = json.load(f)
    return [(str(r["label"]), float(r["angle_deg"])) for r in d.get("reference_peaks", [])]


def _plot(curves, path, title, references=()):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for name, x, lo, hi, y, s in curves:
        ax.plot(x, y, "-", label=name)
        ax.fill_between(x, y - s, y + s, alpha=0.25, linewidth=0)
    for k, (label, angle) in enumerate(references):
        ax.axvline(angle, color="k", ls=("--", ":", "-.")[k % 3], lw=1.0,
                   label=f"{label}: peak {angle:g} deg")
    ax.set_xlabel("bend angle (deg)")
    ax.set_ylabel("extrados penetration per mass of sand (m/kg)")
    ax.set_title(title or "penetration per mass of sand", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _fmt_s(v):
    return "-" if v is None or not math.isfinite(v) else f"{v:.0f} s"


def _markdown(study, rows, out_dir, references=()):
    u = platform.uname()
    lines = [f"# {study.title}", "",
             f"Study `{study.name}`, profile `{study.profile}` "
             f"({', '.join(f'{k} = {v}' for k, v in study.profile_values.items())}); "
             f"machine: {u.system} {u.release} {u.machine}, {os.cpu_count()} cores. "
             "Generated by erodem-penetration from the run outputs.", "",
             "Extrados penetration rate per mass of sand fed (m/kg) against bend angle, "
             "±1 standard error from batch means over the sub-windows of the window "
             "(docs/post.md). Independent of the feed rate.", "",
             "![penetration per mass](penetration_per_mass.png)", "",
             "| run | peak at (deg) | peak (m/kg) | window (s) | impacts on the extrados band "
             "| feed (kg/s) | gas stages | dem | post |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['run']} | {r['peak_theta_deg']:.1f} | {r['peak_m_kg']:.3e} ± "
                     f"{r['peak_sem_m_kg']:.1e} | {r['window_s']:.3g} ({r['sub_windows']} sub) | "
                     f"{r['impacts']:.0f} | {r['mass_flow_kg_s']:.3e} | {_fmt_s(r['gas_s'])} | "
                     f"{_fmt_s(r['dem_s'])} | {_fmt_s(r['post_s'])} |")
    if references:
        lines += ["", "Reference peak angles (vertical lines in the figure): " + "; ".join(
            f"{label}: {angle:g} deg" for label, angle in references) + "."]
    lines += ["", "Data: [penetration_per_mass.csv](penetration_per_mass.csv). Wall times are "
              "those of the stages as run (`logs/*.json` of each case)."]
    with open(os.path.join(out_dir, "report.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def main(argv=None):
    p = argparse.ArgumentParser(prog="erodem-penetration", description=__doc__.split("\n\n")[0])
    p.add_argument("study", metavar="STUDY_DIR", help="study directory (holds study.json)")
    p.add_argument("--out", metavar="DIR", help="output directory (default STUDY_DIR/report)")
    a = p.parse_args(argv)
    try:
        rows = penetration_report(a.study, a.out)
    except InputError as e:
        print(f"erodem-penetration: error: {e}", file=sys.stderr)
        return 2
    for r in rows:
        print(f"{r['run']}: extrados penetration per mass peaks at {r['peak_theta_deg']:.1f} deg, "
              f"{r['peak_m_kg']:.3e} m/kg")
    return 0


if __name__ == "__main__":
    sys.exit(main())
