#!/usr/bin/python3
"""Two reports of the same study run by two methods (e.g. the quick sphere study fixed and
multirate), compared run by run from the report's own CSV files (issue 12, "Statistical"):

  compare_studies.py REF_REPORT_DIR NEW_REPORT_DIR [--margin 0.1] [--level 0.05] [--csv OUT]

REF/NEW_REPORT_DIR: an erodem-report output (report.md, runs.csv, the extrados CSVs of Figs. 7,
9a and the feed check, run_time.csv, and study.json beside it or in it), e.g.
cases/ubend/results/spheres-quick (fixed) and runs/study-ubend-spheres-quick-multirate/report.

Per run present in both (every wear rate is the report's, at the paper's feed):
  * total wear rate and the three extrados zone peaks: the difference in combined standard errors
    z = (new - ref) / sqrt(s_ref^2 + s_new^2) (s: batch means over the K sub-windows); a
    quantity "agrees" if |z| <= 2 (the issue's rule);
  * the extrados curve, bin by bin with a relative margin M: a bin differs if its difference
    exceeds M x the mean of the two by more than the noise, t = (|d| - M |mean|)^+ / se with Welch
    degrees of freedom from the K - 1 of each run, two-sided p; Holm's step-down correction over
    the bins with wear in either run at family-wise error LEVEL (erodem.post.report_cg's t
    distribution, Welch and Holm: the coarse-graining comparison's rule 2, here with a margin).
    Second, a chi-square over the same bins: chi2 = sum of t^2, whose mean and variance under
    equal curves are those of F(1, Welch dof) per bin (t from s.e. of K = 10 batches has heavier
    tails than a normal), bins independent; its standard score z = (chi2 - E) / sqrt(Var) (about
    normal over ~60 bins) flags the curve above the one-sided LEVEL / (number of runs) quantile.
    The chi-square sees a change spread over many bins that no single bin resolves (at the quick
    profile one bin's s.e. is ~27 % of its rate); chi2 / n is printed with z.
Over all runs, 2-s.e. rules on N quantities fail by chance about 5 % x N times even for equal
methods, so the count beyond 2 s.e. is printed with that expectation, and the family-wise
verdict is Holm's over all totals and peaks (p of each z with Welch dof) together with every
curve's two tests: "agree" if none flags anything.
The run times (run_time.csv: dem and post wall time per run, the gas stages) are printed side by
side with their ratio. Exit status 0 if the studies agree, 1 if not, 2 on bad input.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys
from statistics import NormalDist

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "cases"), os.path.join(HERE, "..", "..", "flowfield_export")]
from erodem.post.report_cg import holm, t_two_sided_p, welch_dof  # noqa: E402

MARGIN = 0.10   # relative margin of the bin test (report_cg's zone-ratio margin)
LEVEL = 0.05    # family-wise error of the Holm tests


def read_csv(path):
    """(header list, rows as dicts) of a report CSV (comment lines start with #)."""
    with open(path, encoding="utf-8") as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    rows = list(csv.DictReader(lines))
    return rows


def study_json(report_dir):
    for p in (os.path.join(report_dir, "study.json"),
              os.path.join(report_dir, "..", "study.json")):
        if os.path.isfile(p):
            with open(p, encoding="utf-8") as f:
                return json.load(f)
    sys.exit(f"compare_studies: error: no study.json in or beside {report_dir}")


def sub_windows(study):
    prof = study.get("profile_values", {})
    return int(round(prof["dem.wear_time"] / prof["dem.output_interval"]))


def zone_table(report_dir):
    """{run: {"total": (x, s), "zone1": (x, s), ..., "impacts": n}} from runs.csv."""
    path = os.path.join(report_dir, "runs.csv")
    if not os.path.isfile(path):
        sys.exit(f"compare_studies: error: {path} not found (an erodem-report directory?)")
    out = {}
    for r in read_csv(path):
        d = out.setdefault(r["run"], {})
        d["total"] = (float(r["total_wear_rate_m3_s"]), float(r["total_wear_rate_sem_m3_s"]))
        d[f"zone{r['zone']}"] = (float(r["peak_rate_m_s"]), float(r["peak_rate_sem_m_s"]),
                                 float(r["peak_deg"]))
        d["impacts"] = int(float(r["impacts"]))
    return out


def curves(report_dir):
    """{run: (theta_mid, rate, sem)} of the extrados CSVs (Figs. 7, 9a, the checks)."""
    out = {}
    for path in sorted(glob.glob(os.path.join(report_dir, "*extrados*.csv"))
                       + glob.glob(os.path.join(report_dir, "check_*.csv"))):
        rows = read_csv(path)
        if not rows or "theta_mid_deg" not in rows[0]:
            continue
        mid = np.array([float(r["theta_mid_deg"]) for r in rows])
        for col in rows[0]:
            if col.endswith("_rate_m_s") and not col.endswith("_sem_m_s"):
                run = col[:-len("_rate_m_s")]
                if run in out or f"{run}_rate_sem_m_s" not in rows[0]:
                    continue
                out[run] = (mid, np.array([float(r[col]) for r in rows]),
                            np.array([float(r[f"{run}_rate_sem_m_s"]) for r in rows]))
    return out


def run_times(report_dir):
    """({run: dem + post wall s}, gas wall s total) from run_time.csv."""
    path = os.path.join(report_dir, "run_time.csv")
    runs, gas = {}, 0.0
    if not os.path.isfile(path):
        return runs, math.nan
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("# gas "):
                gas += sum(float(x.split()[-2]) for x in line.split("=", 1)[1].split(","))
    for r in read_csv(path):
        runs[r["run"]] = float(r["dem_wall_s"]) + float(r["post_wall_s"])
    return runs, gas


def z_of(a, b):
    """(z, combined s.e.) of b - a, a and b = (value, s.e.)."""
    se = math.hypot(a[1], b[1])
    return ((b[0] - a[0]) / se if se > 0 else (0.0 if a[0] == b[0] else math.inf)), se


def f1_moments(nu):
    """Mean and variance of t^2 for Student's t with nu dof (F(1, nu)); nu <= 4: variance of
    nu = 5 (the heavier tail's bound is not finite)."""
    nu = max(float(nu), 5.0)
    return nu / (nu - 2.0), 2.0 * nu * nu * (nu - 1.0) / ((nu - 2.0) ** 2 * (nu - 4.0))


def bin_test(mid, ra, sa, rb, sb, dof_a, dof_b, margin=MARGIN, level=LEVEL):
    """Curve b against curve a over the bins with wear in either: dict with bins (tested),
    flagged (bin centres Holm rejects), chi2 (mean of t^2 per bin, t the excess over the margin
    in combined s.e.), chi2_z (its standard score against the mean and variance of t^2 under
    equal curves: F(1, Welch dof) per bin, bins independent, so about normal over ~60 bins),
    beyond_2se (bins with |d| > 2 combined s.e., no margin)."""
    ok = (np.isfinite(ra) & np.isfinite(rb) & np.isfinite(sa) & np.isfinite(sb)
          & ((ra > 0) | (rb > 0)))
    pvals, t2, e_sum, v_sum, naive, idx = [], [], 0.0, 0.0, 0, np.flatnonzero(ok)
    for j in idx:
        d, mean = rb[j] - ra[j], 0.5 * (ra[j] + rb[j])
        va, vb = sa[j] ** 2, sb[j] ** 2
        se = math.sqrt(va + vb)
        excess = max(0.0, abs(d) - margin * abs(mean))
        if se == 0:
            pvals.append(0.0 if excess > 0 else 1.0)
            continue
        dof = welch_dof([(va, dof_a), (vb, dof_b)])
        naive += abs(d) > 2.0 * se
        t2.append((excess / se) ** 2)
        m, v = f1_moments(dof)
        e_sum, v_sum = e_sum + m, v_sum + v
        pvals.append(t_two_sided_p(excess / se, dof))
    rej = holm(pvals, level) if pvals else []
    return {"bins": len(idx), "flagged": [float(mid[j]) for j, r in zip(idx, rej) if r],
            "chi2": float(np.mean(t2)) if t2 else math.nan,
            "chi2_z": (sum(t2) - e_sum) / math.sqrt(v_sum) if v_sum > 0 else math.nan,
            "beyond_2se": int(naive)}


def compare(ref_dir, new_dir, margin=MARGIN, level=LEVEL):
    """Rows (one per run) and the verdict dict."""
    s_ref, s_new = study_json(ref_dir), study_json(new_dir)
    k_ref, k_new = sub_windows(s_ref), sub_windows(s_new)
    dof_ref, dof_new = max(1, k_ref - 1), max(1, k_new - 1)
    z_ref, z_new = zone_table(ref_dir), zone_table(new_dir)
    c_ref, c_new = curves(ref_dir), curves(new_dir)
    t_ref, gas_ref = run_times(ref_dir)
    t_new, gas_new = run_times(new_dir)
    runs = [r["name"] for r in s_ref["runs"] if r["name"] in z_ref and r["name"] in z_new]
    if not runs:
        sys.exit("compare_studies: error: no run is in both reports")
    rows, family = [], []
    for run in runs:
        a, b = z_ref[run], z_new[run]
        row = {"run": run, "impacts_ref": a["impacts"], "impacts_new": b["impacts"]}
        for q in ("total", "zone1", "zone2", "zone3"):
            z, se = z_of(a[q], b[q])
            row[f"{q}_ref"], row[f"{q}_new"], row[f"{q}_z"] = a[q][0], b[q][0], z
            if q != "total":
                row[f"{q}_deg_ref"], row[f"{q}_deg_new"] = a[q][2], b[q][2]
            dof = welch_dof([(a[q][1] ** 2, dof_ref), (b[q][1] ** 2, dof_new)])
            family.append((f"{run} {q}", t_two_sided_p(z, dof) if math.isfinite(z) else 0.0))
        if run in c_ref and run in c_new:
            (mid, ra, sa), (mid_b, rb, sb) = c_ref[run], c_new[run]
            if len(mid) != len(mid_b) or np.max(np.abs(mid - mid_b)) > 1e-9:
                sys.exit(f"compare_studies: error: run {run}: the two extrados curves have "
                         "different bins")
            b = bin_test(mid, ra, sa, rb, sb, dof_ref, dof_new, margin, level)
            row.update(bins=b["bins"], bins_flagged=b["flagged"], chi2_per_bin=b["chi2"],
                       chi2_z=b["chi2_z"], bins_beyond_2se=b["beyond_2se"])
        else:
            row.update(bins=0, bins_flagged=[], chi2_per_bin=math.nan, chi2_z=math.nan,
                       bins_beyond_2se=0)
        row["time_ref_s"], row["time_new_s"] = t_ref.get(run, math.nan), t_new.get(run, math.nan)
        rows.append(row)
    rej = holm([p for _, p in family], level)
    flagged_q = [name for (name, _), r in zip(family, rej) if r]
    beyond = sum(abs(r[f"{q}_z"]) > 2.0 for r in rows for q in ("total", "zone1", "zone2",
                                                                  "zone3"))
    # the chi-square of each curve at one-sided level / (number of runs) (Bonferroni over runs)
    z_crit = NormalDist().inv_cdf(1.0 - level / len(rows))
    for r in rows:
        r["chi2_flagged"] = bool(math.isfinite(r["chi2_z"]) and r["chi2_z"] > z_crit)
    curves_flagged = [r["run"] for r in rows if r["bins_flagged"] or r["chi2_flagged"]]
    verdict = {"runs": len(rows), "quantities": len(family), "beyond_2se": beyond,
               "expected_beyond_2se": 0.0455 * len(family), "holm_flagged": flagged_q,
               "curves_flagged": curves_flagged,
               "agree": not flagged_q and not curves_flagged,
               "chi2_z_crit": z_crit, "gas_ref_s": gas_ref, "gas_new_s": gas_new,
               "sub_windows": (k_ref, k_new), "margin": margin, "level": level}
    return rows, verdict


def fmt_rate(x):
    return f"{x:.3e}"


def print_table(rows, verdict, ref_label, new_label):
    print(f"{ref_label} (ref) against {new_label} (new); z = (new - ref) / combined s.e.; "
          f"K = {verdict['sub_windows'][0]} / {verdict['sub_windows'][1]} sub-windows")
    print()
    print("| run | total m3/s ref / new (z) | zone 1 peak m/s ref / new (z) [deg] | zone 2 peak "
          "(z) [deg] | zone 3 peak (z) [deg] | extrados bins: Holm-flagged / tested, chi2/n "
          "(z), beyond 2 s.e. | impacts ref / new | dem+post s ref / new (ratio) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        cells = [r["run"], f"{fmt_rate(r['total_ref'])} / {fmt_rate(r['total_new'])} "
                           f"({r['total_z']:+.2f})"]
        for q in ("zone1", "zone2", "zone3"):
            cells.append(f"{fmt_rate(r[f'{q}_ref'])} / {fmt_rate(r[f'{q}_new'])} "
                         f"({r[f'{q}_z']:+.2f}) [{r[f'{q}_deg_ref']:g} / {r[f'{q}_deg_new']:g}]")
        cells.append(f"{len(r['bins_flagged'])} / {r['bins']}, {r['chi2_per_bin']:.2f} "
                     f"({r['chi2_z']:+.1f}{'!' if r['chi2_flagged'] else ''}), "
                     f"{r['bins_beyond_2se']}")
        cells.append(f"{r['impacts_ref']} / {r['impacts_new']}")
        ratio = r["time_ref_s"] / r["time_new_s"] if r["time_new_s"] > 0 else math.nan
        cells.append(f"{r['time_ref_s']:.0f} / {r['time_new_s']:.0f} ({ratio:.1f}x)")
        print("| " + " | ".join(cells) + " |")
    v = verdict
    t_ref = sum(r["time_ref_s"] for r in rows) + v["gas_ref_s"]
    t_new = sum(r["time_new_s"] for r in rows) + v["gas_new_s"]
    print()
    print(f"stage wall time: gas {v['gas_ref_s']:.0f} / {v['gas_new_s']:.0f} s, particle runs "
          f"(dem + post) {sum(r['time_ref_s'] for r in rows):.0f} / "
          f"{sum(r['time_new_s'] for r in rows):.0f} s, sum {t_ref:.0f} / {t_new:.0f} s")
    print(f"totals and zone peaks: {v['beyond_2se']} of {v['quantities']} beyond 2 combined s.e. "
          f"(expected by chance for equal methods: {v['expected_beyond_2se']:.1f}); Holm over all "
          f"{v['quantities']} at {v['level']:g}: "
          + (", ".join(v["holm_flagged"]) if v["holm_flagged"] else "none flagged"))
    print(f"extrados curves (excess over a margin of {v['margin']:g} x the mean, in combined "
          f"s.e.; Holm over the bins at {v['level']:g}, and chi2 z above "
          f"{v['chi2_z_crit']:.2f} = one-sided {v['level']:g} / {v['runs']} runs): "
          + (", ".join(v["curves_flagged"]) + " differ" if v["curves_flagged"]
             else "no curve flagged"))
    print("verdict: " + ("the two studies agree" if v["agree"] else "the two studies differ"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ref")
    ap.add_argument("new")
    ap.add_argument("--margin", type=float, default=MARGIN)
    ap.add_argument("--level", type=float, default=LEVEL)
    ap.add_argument("--csv", help="write the per-run table as CSV")
    ap.add_argument("--labels", nargs=2, default=("fixed", "multirate"))
    args = ap.parse_args(argv)
    if not 0 <= args.margin < 1 or not 0 < args.level < 1:
        sys.exit("compare_studies: error: --margin must be in [0, 1), --level in (0, 1)")
    rows, verdict = compare(args.ref, args.new, args.margin, args.level)
    print_table(rows, verdict, *args.labels)
    if args.csv:
        keys = [k for k in rows[0] if k != "bins_flagged"] + ["bins_flagged"]
        with open(args.csv, "w", newline="", encoding="utf-8") as f:
            f.write(f"# compare_studies.py {args.ref} (ref) {args.new} (new); z = (new - ref) / "
                    "combined s.e.\n")
            w = csv.writer(f)
            w.writerow(keys)
            for r in rows:
                w.writerow([" ".join(f"{x:g}" for x in r[k]) if k == "bins_flagged" else r[k]
                            for k in keys])
    return 0 if verdict["agree"] else 1


if __name__ == "__main__":
    sys.exit(main())
