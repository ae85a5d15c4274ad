"""Findings 1-3 of the paper (docs/model.md) decided from a study's numbers, for erodem-report.

A difference a - b counts as significant only when |a - b| > 2 sqrt(se_a^2 + se_b^2) (se: batch
means over the sub-windows, already scaled to the paper's mass flow); without standard errors
nothing is significant. Angles are compared in whole bins (their resolution).

F1 (three zones, zone 1 > zone 2 > zone 3), per run:
   supported      real peaks (the peak finder's) in all three zones and zone1 > zone2 and
                  zone2 > zone3 both significant (zone-peak values);
   not supported  at most one zone has a real peak, or an order is significantly reversed;
   partly         otherwise.
   The study's verdict is that of the base run; the other runs' verdicts are counted.
F2 (size sweep, diameters ascending): "decreases" test (below) on the total wear rate and on the
   zone-3 peak value; supported if the total passes strictly and zone 3 at least loosely;
   partly if one of the two passes at least loosely; else not supported.
F3 (velocity sweep, velocities ascending): "increases" test on the total wear rate; the zone-1
   peak angle at the lowest velocity is later than at every other velocity by >= 1 bin and by
   more than SIGMA combined s.e. of the angles (s.e. from the sub-windows' zone-peak angles,
   when known), and among the others it does not grow with velocity (e.g. angle(45.72) <=
   angle(30.48); broken only by a later angle at the higher velocity that passes the same test);
   supported if the total passes strictly and both angle rules hold; partly if the total passes
   at least loosely or both angle rules hold; else not supported.
Trend test of a sequence in one direction ("decreases"/"increases"):
   strict  every successive difference goes the claimed way and first-vs-last is significant;
   loose   no successive difference significantly against, and first-vs-last significant;
   no s.e. every difference the claimed way but some run has no standard error (one wear
           file): counts as a pass for "partly", never for "supported";
   fails   otherwise.
A sweep with missing runs (not in the study, or without wear data) or fewer than 2 runs is
"not decided (missing runs: ...)".
"""

import math
from dataclasses import dataclass, field

from .report_study import SIZE, VELOCITY

SUPPORTED, PARTLY, NOT_SUPPORTED = "supported", "partly supported", "not supported"
NOT_DECIDED = "not decided"
SIGMA = 2.0   # a difference is significant beyond SIGMA combined standard errors


@dataclass
class Verdict:
    finding: object      # 1-5: the paper's findings (docs/model.md); "R": bend radius
    claim: str
    verdict: str
    reasons: list = field(default_factory=list)   # lines with the deciding numbers
    per_run: dict = field(default_factory=dict)   # F1: run -> verdict


def combined_se(sa, sb):
    return math.sqrt(sa * sa + sb * sb) if math.isfinite(sa) and math.isfinite(sb) else math.nan


def compare(a, sa, b, sb):
    """(difference a - b, combined se, +1/-1 if significantly >/<, 0 if not significant)."""
    d, se = a - b, combined_se(sa, sb)
    sig = 0 if not (math.isfinite(se) and abs(d) > SIGMA * se) else (1 if d > 0 else -1)
    return d, se, sig


def trend(xs, values, sems, direction):
    """Trend test ('strict'/'loose'/'fails') of values ordered by xs; direction -1 or +1.
    Returns (status, text with the numbers)."""
    pairs, n_way, n_sig_way, n_sig_against = [], 0, 0, 0
    for i in range(len(values) - 1):
        d, se, sig = compare(values[i + 1], sems[i + 1], values[i], sems[i])
        way = d * direction > 0
        n_way += way
        n_sig_way += sig == direction
        n_sig_against += sig == -direction
        pairs.append(f"{d:+.3g} (±{se:.2g})")
    d_end, se_end, sig_end = compare(values[-1], sems[-1], values[0], sems[0])
    n = len(values) - 1
    no_se = not all(math.isfinite(x) for x in sems)
    if n_way == n and sig_end == direction:
        status = "strict"
    elif n_sig_against == 0 and sig_end == direction:
        status = "loose"
    elif no_se and n_way == n:
        status = "no s.e."     # the claimed way, but significance cannot be judged
    else:
        status = "fails"
    word = "decreasing" if direction < 0 else "increasing"
    text = (f"{n_way}/{n} successive differences {word} ({n_sig_way} significant, "
            f"{n_sig_against} significantly against): {', '.join(pairs)}; first to last "
            f"{d_end:+.3g} (±{se_end:.2g}, "
            f"{'significant' if sig_end == direction else 'not significant the claimed way'})"
            f" -> {status}")
    return status, text


def _fmt_v(v, s):
    return f"{v:.3g} ± {s:.2g}" if math.isfinite(s) else f"{v:.3g} (no s.e.)"


def f1_run(rd):
    """F1 verdict of one run and its reason line."""
    z = rd.zones
    real = [zs.real_peak for zs in z]
    n_real = sum(real)
    o12 = compare(z[0].peak, z[0].peak_sem, z[1].peak, z[1].peak_sem)
    o23 = compare(z[1].peak, z[1].peak_sem, z[2].peak, z[2].peak_sem)
    if n_real == 3 and o12[2] == 1 and o23[2] == 1:
        v = SUPPORTED
    elif n_real <= 1 or o12[2] == -1 or o23[2] == -1:
        v = NOT_SUPPORTED
    else:
        v = PARTLY
    sig = lambda o: {1: "significantly >", -1: "significantly <", 0: "> (n.s.)" if o[0] > 0
                     else "<= (n.s.)"}[o[2]]
    peaks = "; ".join(f"zone {zs.zone} peak {zs.peak_deg:.1f} deg "
                      f"{_fmt_v(zs.peak, zs.peak_sem)} m/s"
                      f" ({'real peak' if zs.real_peak else 'no peak found'})" for zs in z)
    text = (f"{rd.run.name}: {peaks}; zone1 {sig(o12)} zone2, zone2 {sig(o23)} zone3 -> {v}")
    return v, text


def finding1(study, data):
    claim = ("three extrados wear zones (inlet 30-40, mid-bend 100-110, outlet 170-180 deg); "
             "zone 1 > zone 2 > zone 3")
    runs = [n for n in study.runs if data[n].has_wear]
    if study.base_run not in runs:
        return Verdict(1, claim, NOT_DECIDED,
                       [f"missing runs: {study.base_run} (base run has no wear data)"])
    per = {n: f1_run(data[n]) for n in runs}
    base_v, base_text = per[study.base_run]
    counts = {v: sum(1 for n in runs if per[n][0] == v) for v in (SUPPORTED, PARTLY, NOT_SUPPORTED)}
    reasons = [f"base run {base_text}",
               "all runs: " + ", ".join(f"{k} {c}" for k, c in counts.items()) + f" of {len(runs)}"]
    reasons += [per[n][1] for n in runs if n != study.base_run]
    return Verdict(1, claim, base_v, reasons, {n: per[n][0] for n in runs})


def _sweep_runs(study, data, vary):
    """(sorted list of RunData, None) or (None, reason) for the sweep varying `vary`."""
    sw = study.sweep(vary)
    if sw is None:
        return None, f"missing runs: no sweep varying {vary} in study.json"
    missing = [n for n in sw.runs if n not in study.runs or not data[n].has_wear]
    if missing:
        return None, f"missing runs: {', '.join(missing)}"
    if len(sw.runs) < 2:
        return None, f"missing runs: sweep '{sw.name}' has {len(sw.runs)} run(s), needs >= 2"
    return sorted((data[n] for n in sw.runs), key=lambda d: getattr(d.run, vary)), None


def finding2(study, data):
    claim = ("wear decreases with particle size (60 -> 250 um at one mass flow); zone 3 weaker "
             "with size")
    rds, why = _sweep_runs(study, data, SIZE)
    if rds is None:
        return Verdict(2, claim, NOT_DECIDED, [why])
    xs = [d.run.diameter_m for d in rds]
    st_t, tx_t = trend(xs, [d.total for d in rds], [d.total_sem for d in rds], -1)
    st_z, tx_z = trend(xs, [d.zones[2].peak for d in rds], [d.zones[2].peak_sem for d in rds], -1)
    if st_t == "strict" and st_z != "fails":
        v = SUPPORTED
    elif st_t != "fails" or st_z != "fails":
        v = PARTLY
    else:
        v = NOT_SUPPORTED
    sizes = ", ".join(f"{x * 1e6:g} um: {_fmt_v(d.total, d.total_sem)} m3/s"
                      for x, d in zip(xs, rds))
    z3 = ", ".join(f"{x * 1e6:g} um: {_fmt_v(d.zones[2].peak, d.zones[2].peak_sem)} m/s"
                   for x, d in zip(xs, rds))
    return Verdict(2, claim, v, [f"total wear rate {sizes}", f"total: {tx_t}",
                                 f"zone-3 peak {z3}", f"zone 3: {tx_z}"])


def finding3(study, data):
    claim = ("wear and total wear rate rise with gas velocity; zone-1 peak later at the lowest "
             "velocity (paper: 35 deg at 30.48, 33 deg at 45.72 m/s)")
    rds, why = _sweep_runs(study, data, VELOCITY)
    if rds is None:
        return Verdict(3, claim, NOT_DECIDED, [why])
    xs = [d.run.gas_velocity_m_s for d in rds]
    st_t, tx_t = trend(xs, [d.total for d in rds], [d.total_sem for d in rds], +1)
    ang = [d.zones[0].peak_deg for d in rds]
    ase = [d.zones[0].peak_deg_sem for d in rds]
    bin_deg = rds[0].prof.bin_deg
    tol = 1e-6 * bin_deg

    def later_than(i, j):
        """Angle i later than angle j by >= 1 bin and, with s.e., by more than SIGMA s.e."""
        d, se, _ = compare(ang[i], ase[i], ang[j], ase[j])
        return (math.isfinite(d) and d >= bin_deg - tol
                and not (math.isfinite(se) and d <= SIGMA * se))

    later = all(later_than(0, j) for j in range(1, len(ang)))
    # among the others the angle must not grow with velocity: a later angle at a higher
    # velocity breaks the rule only when later_than holds for it (>= 1 bin, beyond the s.e.)
    monotone = all(math.isfinite(ang[j]) and not later_than(j + 1, j)
                   for j in range(1, len(ang) - 1)) and all(math.isfinite(a) for a in ang[1:])
    if st_t == "strict" and later and monotone:
        v = SUPPORTED
    elif st_t != "fails" or (later and monotone):
        v = PARTLY
    else:
        v = NOT_SUPPORTED
    tot = ", ".join(f"{x:g} m/s: {_fmt_v(d.total, d.total_sem)} m3/s" for x, d in zip(xs, rds))
    angs = ", ".join(f"{x:g} m/s: {a:.1f}" + (f" ± {s:.2g}" if math.isfinite(s) else "")
                     + " deg" + ("" if d.zones[0].real_peak else " (no peak found)")
                     for x, a, s, d in zip(xs, ang, ase, rds))
    return Verdict(3, claim, v, [
        f"total wear rate {tot}", f"total: {tx_t}",
        f"zone-1 peak angle {angs} (bins of {bin_deg:g} deg)",
        f"lowest velocity later than every other by >= 1 bin: {'yes' if later else 'no'}; "
        f"not later at higher velocity among the others: {'yes' if monotone else 'no'}"])


def decide(study, data):
    """The three Verdicts, in order."""
    return [finding1(study, data), finding2(study, data), finding3(study, data)]
