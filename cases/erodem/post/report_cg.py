"""Coarse graining: parcels of alpha^3 originals against the originals, for erodem-report
(docs/report.md "Coarse graining"; the reference study's section 3.5, Figs. 16-17, finding 5).

The study (cases/ubend/coarse_graining.toml) has sweeps varying `particles.coarse_graining`
(alpha = 1, 2, 3), one per parcel friction rule (`dem.cg_friction` 0: f_s unchanged, 1: the
paper's f_s / sqrt(alpha)); the alpha = 1 run is the same run in both. Every wear rate is at the
paper's mass flow (the runs feed the same kg/s, so rate_scale is the same).

Finding 5 ("coarse graining alpha = 2, 3 reproduces the alpha = 1 wear curve and cuts the run
time by about 40x at alpha = 3") is decided by a rule that does not favour the coarse runs. A
parcel run has alpha^3 fewer impacts than the originals' run in the same simulated time, so its
standard errors are about alpha^1.5 larger; a rule "equal unless they differ by 2 s.e." would
pass a coarse run more easily the noisier it is. So:

  1. Equivalence per zone (TOST, two one-sided t tests at LEVEL each): for zone 1, 2, 3 the
     ratio coarse / alpha-1 of the zone peak value and of the zone mean, with its delta-method
     s.e. sqrt((s_c/x_c)^2 + (s_1/x_1)^2) x ratio and Welch-Satterthwaite degrees of freedom from
     the batch means, must have its (1 - 2 LEVEL) confidence interval inside 1 +- MARGIN. Every
     one of the six must pass (intersection-union: no multiplicity correction is needed). The
     coarse run's own, larger s.e. widens its interval: too few impacts can only make the
     comparison undecided, never equivalent. The rule's basis is read from the runs' windows
     (`basis`): "equal impact counts" when the coarse run's window is alpha^3 times the alpha = 1
     run's (the profile's `wear_time_alpha_power = 3`, e.g. cases/ubend/coarse_graining.toml's
     equal-impacts: the same kg/s is alpha^3 fewer parcels per second, so the raw impact counts
     agree in expectation and so do the two runs' s.e.), "equal simulated time" when the windows
     are equal (the quick profile: the coarse run has alpha^3 fewer impacts and can then only be
     undecided where the alpha = 1 run would be decided). The report states the basis of every
     comparison, the raw impact counts, their weighted counts (x alpha^3) and the window at
     which the coarse run would reach the alpha = 1 run's raw impact count.
  2. No bin of the extrados curve may differ: per bin the t test of the difference with Welch
     degrees of freedom, Holm's step-down correction over the bins with wear in both runs
     (family-wise error LEVEL), so that over ~30 bins one bin beyond 2 s.e. by chance does not
     fail an equal run.

  A coarse run is "equivalent" if 1 and 2 hold; "differs" if a zone ratio's interval lies
  wholly outside 1 +- MARGIN or Holm flags a bin; "undecided" otherwise (an interval straddles
  the margin: too few impacts). A friction rule "reproduces alpha = 1" if each of its coarse
  runs is equivalent, "fails" if one differs. Speed-up = core-s per simulated s at alpha 1 /
  at the largest alpha, measured in the same study; it "holds" at >= SPEEDUP_HOLDS (half the
  paper's 40x). Verdict: supported = a rule reproduces and the speed-up holds; partly = one
  of the two holds and the wear is decided; not supported = every rule fails and the
  speed-up does not hold; not decided = runs missing, or no rule reproduces and one is
  undecided.
"""

import math
import os
from dataclasses import dataclass, field

import numpy as np

from .post import write_csv
from .report_findings import NOT_DECIDED, NOT_SUPPORTED, PARTLY, SUPPORTED, Verdict
from .report_figures import SCALE_NOTE, Figure, _fin
from .report_zones import ZONES_DEG

ALPHA = "coarse_graining"
FINDING = 5
MARGIN = 0.10          # equivalence margin on the zone ratios coarse / alpha 1
LEVEL = 0.05           # each one-sided test of the TOST; Holm's family-wise error over the bins
PAPER_SPEEDUP = 40.0   # the reference study's run-time ratio at alpha = 3
SPEEDUP_HOLDS = 20.0   # the speed-up part of finding 5 holds from half the paper's
RULES = {0: "f_s unchanged", 1: "f_s / sqrt(alpha)"}


# --- Student's t distribution (integer degrees of freedom; no scipy in erodem.post) ----------

def t_abs_cdf(t, dof):
    """P(|T| <= t) for Student's t with integer dof >= 1 (Abramowitz & Stegun 26.7.3-4)."""
    dof = int(dof)
    if dof < 1:
        raise ValueError(f"degrees of freedom {dof} < 1")
    t = abs(float(t))
    if math.isinf(t):
        return 1.0
    th = math.atan(t / math.sqrt(dof))
    c2, s = math.cos(th) ** 2, math.sin(th)
    if dof % 2 == 1:
        term, acc = 1.0, 1.0 if dof > 1 else 0.0
        for k in range(1, (dof - 3) // 2 + 1):    # 1 + 2/3 c2 + 2.4/(3.5) c2^2 + ...
            term *= c2 * (2 * k) / (2 * k + 1)
            acc += term
        return (2.0 / math.pi) * (th + (s * math.cos(th) * acc if dof > 1 else 0.0))
    term, acc = 1.0, 1.0
    for k in range(1, (dof - 2) // 2 + 1):        # 1 + 1/2 c2 + 1.3/(2.4) c2^2 + ...
        term *= c2 * (2 * k - 1) / (2 * k)
        acc += term
    return s * acc


def t_two_sided_p(t, dof):
    return max(0.0, 1.0 - t_abs_cdf(t, dof))


def t_quantile(p, dof):
    """t with P(T <= t) = p (0.5 < p < 1), by bisection."""
    target = 2.0 * p - 1.0
    lo, hi = 0.0, 1.0
    while t_abs_cdf(hi, dof) < target:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if t_abs_cdf(mid, dof) < target else (lo, mid)
    return 0.5 * (lo + hi)


def welch_dof(parts):
    """Welch-Satterthwaite dof of a sum of variances [(variance, dof)], floored (conservative),
    at least 1."""
    num = sum(v for v, _ in parts) ** 2
    den = sum(v * v / n for v, n in parts if n > 0)
    return max(1, int(math.floor(num / den))) if den > 0 else max(1, min(n for _, n in parts))


def holm(pvals, level=LEVEL):
    """Holm's step-down rejections (bool array) of the p-values at family-wise error level."""
    p = np.asarray(pvals, float)
    rejected = np.zeros(len(p), dtype=bool)
    m = len(p)
    for k, j in enumerate(np.argsort(p)):
        if p[j] > level / (m - k):
            break
        rejected[j] = True
    return rejected


# --- the comparison of one coarse run with the alpha = 1 run ---------------------------------

@dataclass
class Ratio:
    what: str            # "zone 2 peak", "zone 2 mean"
    coarse: float
    coarse_sem: float
    ref: float
    ref_sem: float
    ratio: float = math.nan
    sem: float = math.nan
    lo: float = math.nan   # (1 - 2 LEVEL) confidence interval of the ratio
    hi: float = math.nan
    dof: int = 1
    status: str = "undecided"   # equivalent / differs / undecided

    def text(self):
        return (f"{self.what} {self.ratio:.3f} [{self.lo:.3f}, {self.hi:.3f}] "
                f"({self.status})")


def ratio_test(what, x, sx, y, sy, dof_x, dof_y, margin=MARGIN, level=LEVEL):
    """TOST of x / y against 1 +- margin (module docstring, rule 1)."""
    r = Ratio(what, x, sx, y, sy)
    if not (math.isfinite(x) and math.isfinite(y) and y > 0 and math.isfinite(sx)
            and math.isfinite(sy)):
        return r                  # no s.e. (one sub-window) or no wear: undecided
    r.ratio = x / y
    vx = (sx / x) ** 2 if x > 0 else math.inf
    vy = (sy / y) ** 2
    r.sem = r.ratio * math.sqrt(vx + vy)
    r.dof = welch_dof([(vx, dof_x), (vy, dof_y)]) if math.isfinite(vx) else 1
    q = t_quantile(1.0 - level, r.dof)
    r.lo, r.hi = r.ratio - q * r.sem, r.ratio + q * r.sem
    if r.lo >= 1.0 - margin and r.hi <= 1.0 + margin:
        r.status = "equivalent"
    elif r.hi < 1.0 - margin or r.lo > 1.0 + margin:
        r.status = "differs"
    return r


@dataclass
class BinTest:
    n_bins: int = 0
    flagged: list = field(default_factory=list)    # bin centres (deg) Holm rejects
    naive: int = 0                                  # bins beyond 2 combined s.e. (uncorrected)


def bin_test(mid, c_rate, c_sem, c_dof, o_rate, o_sem, o_dof, level=LEVEL):
    """Per-bin t tests of coarse - alpha 1 with Holm's correction (module docstring, rule 2)."""
    c_rate, c_sem, o_rate, o_sem = (np.asarray(a, float) for a in (c_rate, c_sem, o_rate, o_sem))
    ok = (np.isfinite(c_rate) & np.isfinite(o_rate) & np.isfinite(c_sem) & np.isfinite(o_sem)
          & ((c_rate > 0) | (o_rate > 0)))
    idx = np.flatnonzero(ok)
    pvals, naive = [], 0
    for j in idx:
        d = c_rate[j] - o_rate[j]
        vc, vo = c_sem[j] ** 2, o_sem[j] ** 2
        se = math.sqrt(vc + vo)
        if se == 0:
            pvals.append(0.0 if d != 0 else 1.0)
            continue
        naive += abs(d) > 2.0 * se
        pvals.append(t_two_sided_p(d / se, welch_dof([(vc, c_dof), (vo, o_dof)])))
    rej = holm(pvals, level) if pvals else np.zeros(0, dtype=bool)
    return BinTest(n_bins=len(idx), flagged=[float(mid[j]) for j, r in zip(idx, rej) if r],
                   naive=int(naive))


@dataclass
class Comparison:
    rd: object               # the coarse run's RunData
    alpha: float
    ratios: list             # Ratio per zone peak and mean
    bins: BinTest
    status: str              # equivalent / differs / undecided
    window_for_equal_impacts_s: float = math.nan
    basis: str = ""          # equal impact counts / equal simulated time / windows ...


EQUAL_IMPACTS = "equal impact counts"
EQUAL_TIME = "equal simulated time"
WINDOW_TOL = 0.02     # relative: the dem stage rounds a window to whole output intervals


def basis(alpha, window_s, ref_window_s, tol=WINDOW_TOL):
    """What the comparison of a coarse run (window_s) with the alpha = 1 run (ref_window_s) holds
    equal: EQUAL_IMPACTS if window_s / ref_window_s = alpha^3 (expected raw impact counts equal:
    alpha^3 fewer parcels per second at the same kg/s), EQUAL_TIME if it is 1, else the ratio."""
    if not (math.isfinite(window_s) and math.isfinite(ref_window_s) and ref_window_s > 0):
        return "unknown windows"
    q = window_s / ref_window_s
    if abs(q / alpha ** 3 - 1.0) <= tol:
        return EQUAL_IMPACTS
    if abs(q - 1.0) <= tol:
        return EQUAL_TIME
    return f"window {q:.3g}x alpha 1's (alpha^3 = {alpha ** 3:g})"


def _dof(rd):
    return max(1, rd.n_sub - 1)


def compare_run(rd, alpha, ref):
    """Comparison of a coarse run (RunData, alpha) with the alpha = 1 run `ref`."""
    ratios = []
    for zc, zo in zip(rd.zones, ref.zones):
        for what, x, sx, y, sy in ((f"zone {zc.zone} peak", zc.peak, zc.peak_sem, zo.peak,
                                    zo.peak_sem),
                                   (f"zone {zc.zone} mean", zc.mean, zc.mean_sem, zo.mean,
                                    zo.mean_sem)):
            ratios.append(ratio_test(what, x, sx, y, sy, _dof(rd), _dof(ref)))
    mid, c_rate, c_sem = rd.extrados()
    _, o_rate, o_sem = ref.extrados()
    nan = np.full(len(mid), np.nan)
    bins = bin_test(mid, c_rate, nan if c_sem is None else c_sem, _dof(rd), o_rate,
                    nan if o_sem is None else o_sem, _dof(ref))
    if any(r.status == "differs" for r in ratios) or bins.flagged:
        status = "differs"
    elif all(r.status == "equivalent" for r in ratios):
        status = "equivalent"
    else:
        status = "undecided"
    need = (rd.window_s * ref.impacts / rd.impacts
            if rd.impacts and rd.impacts > 0 and math.isfinite(ref.impacts) else math.nan)
    return Comparison(rd, alpha, ratios, bins, status, need,
                      basis(alpha, rd.window_s, ref.window_s))


# --- the study's coarse-graining runs ---------------------------------------------------------

def cg_sweeps(study, data):
    """{rule (0 / 1): [(alpha, RunData)] ascending} of the sweeps varying alpha (runs with wear;
    a sweep's rule is its coarse runs' dem.cg_friction), and the names of the runs without
    wear; (None, []) when the study has no such sweep."""
    sweeps = [s for s in study.sweeps if s.vary == ALPHA]
    if not sweeps:
        return None, []
    out, missing = {}, []
    for sw in sweeps:
        missing += [n for n in sw.runs if n not in data or not data[n].has_wear]
        rds = [data[n] for n in sw.runs if n in data and data[n].has_wear]
        rules = sorted({int(d.run.cg_friction) for d in rds if d.run.coarse_graining > 1.0})
        pairs = out.setdefault(rules[0] if rules else 0, [])
        for d in rds:
            if all(d is not e for _, e in pairs):
                pairs.append((d.run.coarse_graining, d))
    for pairs in out.values():
        pairs.sort(key=lambda p: p[0])
    return out, sorted(set(missing))


def _ref(pairs):
    return next((d for a, d in pairs if a == 1.0), None)


def comparisons(study, data):
    """{rule: [Comparison]} of every coarse run against the alpha = 1 run of its sweep."""
    sw, _ = cg_sweeps(study, data)
    out = {}
    for rule, pairs in (sw or {}).items():
        ref = _ref(pairs)
        if ref is not None:
            out[rule] = [compare_run(d, a, ref) for a, d in pairs if a > 1.0]
    return out


def core_s(rd):
    t = rd.timing
    return t.dem_s * t.ranks


def per_simulated_s(rd):
    t = rd.timing
    return _fin(t.core_s_per_simulated_s) if t.simulated_s > 0 else math.nan


def particle_steps_per_s(rd):
    """Particle-steps per simulated second: mean in flight / dt."""
    t = rd.timing
    return t.mean_in_flight / t.dt_s if t.dt_s > 0 and t.mean_in_flight > 0 else math.nan


def speedups(ref, rd):
    """(per simulated s, per run, particle-step ratio) of the alpha = 1 run over a coarse run."""
    div = lambda a, b: a / b if math.isfinite(a) and math.isfinite(b) and b > 0 else math.nan
    return (div(per_simulated_s(ref), per_simulated_s(rd)), div(core_s(ref), core_s(rd)),
            div(particle_steps_per_s(ref), particle_steps_per_s(rd)))


def finding5(study, data):
    claim = ("coarse graining alpha = 2, 3 reproduces the alpha = 1 extrados wear curve and cuts "
             f"the run time by about {PAPER_SPEEDUP:g}x at alpha = 3")
    sw, missing = cg_sweeps(study, data)
    if missing:
        return Verdict(FINDING, claim, NOT_DECIDED, [f"missing runs: {', '.join(missing)}"])
    comps = comparisons(study, data)
    if not comps or not any(comps.values()):
        return Verdict(FINDING, claim, NOT_DECIDED,
                       ["missing runs: no alpha = 1 run beside a coarse run"])
    reasons, rule_status = [], {}
    for rule, cs in sorted(comps.items()):
        st = ("reproduces" if all(c.status == "equivalent" for c in cs) else
              "fails" if any(c.status == "differs" for c in cs) else "undecided")
        rule_status[rule] = st
        for c in cs:
            bins = (f"{len(c.bins.flagged)} of {c.bins.n_bins} bins differ after Holm "
                    f"({c.bins.naive} beyond 2 s.e. uncorrected)"
                    + (": " + ", ".join(f"{x:.1f}" for x in c.bins.flagged) + " deg"
                       if c.bins.flagged else ""))
            reasons.append(f"{RULES.get(rule, rule)}, alpha {c.alpha:g} ({c.rd.run.name}): "
                           f"{c.status} at {c.basis} (window {c.rd.window_s:.3g} s vs "
                           f"{_ref(sw[rule]).window_s:.3g} s); ratios to alpha 1 [90 % CI]: "
                           + "; ".join(r.text() for r in c.ratios) + f"; {bins}; impacts "
                           f"{c.rd.impacts:.0f} (x alpha^3 = {c.rd.impacts * c.alpha ** 3:.0f}) "
                           f"vs {_ref(sw[rule]).impacts:.0f}; equal raw impact counts need "
                           f"{c.window_for_equal_impacts_s:.3g} s of window")
        reasons.append(f"{RULES.get(rule, rule)}: {st} alpha = 1 (compared at "
                       + ", ".join(sorted({c.basis for c in cs})) + ")")
    ok = [RULES.get(r, r) for r, s in sorted(rule_status.items()) if s == "reproduces"]
    reasons.append("friction rule reproducing alpha = 1: " + (", ".join(ok) if ok else "none"))
    # speed-up at the largest alpha, per rule (the rules differ only in the friction coefficient,
    # so their costs should agree; the larger decides)
    best = math.nan
    for rule, pairs in sorted(sw.items()):
        ref, (a_max, d_max) = _ref(pairs), pairs[-1]
        if ref is None or a_max <= 1.0:
            continue
        s_sim, s_run, s_ps = speedups(ref, d_max)
        reasons.append(f"speed-up at alpha {a_max:g} ({RULES.get(rule, rule)}): "
                       f"{s_sim:.3g}x per simulated s, {s_run:.3g}x per run (core-s); "
                       f"particle-steps {s_ps:.3g}x fewer (alpha^4 = {a_max ** 4:g} on the "
                       f"fixed-step path); paper {PAPER_SPEEDUP:g}x at alpha 3")
        if math.isfinite(s_sim) and not s_sim <= best:
            best = s_sim
    speed = math.isfinite(best) and best >= SPEEDUP_HOLDS
    reasons.append(f"speed-up {'holds' if speed else 'does not hold'} "
                   f"(>= {SPEEDUP_HOLDS:g}x per simulated s at the largest alpha)")
    if ok and speed:
        v = SUPPORTED
    elif not ok and any(s == "undecided" for s in rule_status.values()):
        v = NOT_DECIDED
    elif ok or speed:
        v = PARTLY
    else:
        v = NOT_SUPPORTED
    return Verdict(FINDING, claim, v, reasons)


# --- figures 16, 17 and the report section ----------------------------------------------------

def fig16(out, study, data, name="fig16_cg_extrados"):
    """Extrados curves alpha = 1, 2, 3 with +-1 s.e. bands, one panel per friction rule."""
    import matplotlib.pyplot as plt

    from . import plotting
    title = "extrados wear rate, coarse graining alpha = 1, 2, 3 (Fig. 16)"
    sw, _ = cg_sweeps(study, data)
    if not sw:
        return Figure(name, title, note="no run with wear data")
    rules = sorted(sw)
    fig, axes = plt.subplots(1, len(rules), figsize=(7 * len(rules), 4.5), squeeze=False)
    cols = [[] for _ in range(8)]
    for ax, rule in zip(axes[0], rules):
        for k, (a, d) in enumerate(sw[rule]):
            mid, rate, sem = d.extrados()
            sem = sem if sem is not None else np.full(len(rate), np.nan)
            ax.plot(mid, rate, "-", drawstyle="steps-mid", color=f"C{k}", lw=1.4,
                    label=f"alpha {a:g} ({d.impacts:.0f} impacts)")
            ax.fill_between(mid, rate - sem, rate + sem, step="mid", alpha=0.22, color=f"C{k}",
                            lw=0)
            e = d.prof.extrados.edges
            for c, v in zip(cols, ([d.run.name] * len(mid), [a] * len(mid),
                                   [RULES.get(rule, rule)] * len(mid), e[:-1], e[1:], mid, rate,
                                   sem)):
                c.extend(v)
        ax.set_xlim(0.0, float(sw[rule][0][1].bend.angle_deg))
        ax.set_ylim(bottom=0.0)
        ax.set_xlabel("bend angle theta (deg)")
        ax.set_ylabel("penetration rate (m/s), paper's mass flow")
        ax.set_title(f"parcel friction {RULES.get(rule, rule)}", fontsize=9)
        for lo, hi in ZONES_DEG:
            ax.axvspan(lo, hi, color="0.9", zorder=0)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(title + "; bands ±1 s.e.", fontsize=10)
    fig.tight_layout()
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    fig.savefig(png, dpi=plotting._DPI)
    plt.close(fig)
    write_csv(csv, ["run", "alpha", "friction", "theta_lo_deg", "theta_hi_deg", "theta_mid_deg",
                    "rate_m_s", "rate_sem_m_s"], cols,
              {"scaling": SCALE_NOTE, "sem": "batch means over sub-windows"})
    return Figure(name, title, png, csv)


def fig17(out, study, data, name="fig17_cg_run_time"):
    """Core-s per simulated s and per run against alpha, and the speed-up over alpha = 1."""
    import matplotlib.pyplot as plt

    from . import plotting
    title = "run time against the coarse-graining ratio (Fig. 17)"
    sw, _ = cg_sweeps(study, data)
    if not sw:
        return Figure(name, title, note="no run with wear data")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    cols = [[] for _ in range(11)]
    for k, rule in enumerate(sorted(sw)):
        pairs, ref = sw[rule], _ref(sw[rule])
        al = np.array([a for a, _ in pairs])
        ps = np.array([per_simulated_s(d) for _, d in pairs])
        pr = np.array([core_s(d) for _, d in pairs])
        sp = np.array([speedups(ref, d)[0] if ref is not None else math.nan for _, d in pairs])
        lbl = RULES.get(rule, rule)
        for ax, v in zip(axes, (ps, pr, sp)):
            ax.plot(al, v, "o-", color=f"C{k}", label=lbl)
        for a, d in pairs:
            s_sim, s_run, s_ps = speedups(ref, d) if ref is not None else (math.nan,) * 3
            t = d.timing
            for c, v in zip(cols, (d.run.name, a, lbl, t.dem_s, t.ranks, core_s(d),
                                   t.simulated_s, per_simulated_s(d), s_sim, s_run, s_ps)):
                c.append(v)
    a_ref = np.linspace(1.0, max(a for p in sw.values() for a, _ in p), 30)
    axes[2].plot(a_ref, a_ref ** 4, "k:", label="alpha^4 (particle-steps)")
    axes[2].plot([3.0], [PAPER_SPEEDUP], "k*", ms=10, label=f"paper {PAPER_SPEEDUP:g}x")
    for ax, yl in zip(axes, ("core-s per simulated s", "core-s per run (dem stage)",
                             "speed-up over alpha 1 (per simulated s)")):
        ax.set_xlabel("alpha")
        ax.set_ylabel(yl)
        ax.set_yscale("log")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.suptitle(title + ", measured in this study", fontsize=10)
    fig.tight_layout()
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    fig.savefig(png, dpi=plotting._DPI)
    plt.close(fig)
    write_csv(csv, ["run", "alpha", "friction", "dem_wall_s", "ranks", "core_s", "simulated_s",
                    "core_s_per_simulated_s", "speedup_per_simulated_s", "speedup_per_run",
                    "particle_step_ratio"], cols,
              {"cost": "core_s = dem wall s x ranks", "speedup": "alpha 1 run / this run, same "
               "study and machine", "particle_step_ratio": "(mean in flight / dt) of alpha 1 "
               "over this run's"})
    return Figure(name, title, png, csv)


def cg_section_lines(study, data, fmt):
    """The coarse-graining section of the report: the rule, and per coarse run its numbers."""
    sw, missing = cg_sweeps(study, data)
    if sw is None:
        return []
    comps = comparisons(study, data)
    bases = sorted({c.basis for cs in comps.values() for c in cs}) or ["-"]
    L = ["## Coarse graining: parcels against the originals", "",
         "Each coarse run is compared with the alpha = 1 run of the same study at "
         f"**{', '.join(bases)}** (from the runs' windows: equal impact counts when a coarse "
         "run's window is alpha^3 times alpha 1's, column 'basis'), by a rule that does not "
         "favour the noisier coarse runs: per zone the ratio coarse / alpha 1 of the zone "
         f"peak and of the zone mean must have its {100 * (1 - 2 * LEVEL):.0f} % confidence "
         f"interval (delta-method s.e., Welch t) inside 1 ± {MARGIN:g} (equivalence, TOST), "
         "and no bin of the extrados curve may differ after Holm's correction over the "
         f"bins (family-wise {LEVEL:g}). A run with too few impacts gets wide intervals: undecided, not "
         "equivalent. At equal simulated time a coarse run has alpha^3 fewer raw impacts "
         "(column 'window for equal impacts'). Rules: docs/report.md.", ""]
    if missing:
        L += [f"Missing runs (no wear data): {', '.join(missing)}.", ""]
    L += ["| run | friction | alpha | status | basis | zone 1 peak, mean ratio | "
          "zone 2 peak, mean ratio | zone 3 peak, mean ratio | bins differing (Holm) | "
          "impacts (x alpha^3) | window for equal impacts (s) | core-s per sim. s | "
          "speed-up (sim. s, run) |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for rule, cs in sorted(comps.items()):
        ref = _ref(sw[rule])
        L.append(f"| {ref.run.name} | - | 1 | reference | window {fmt(ref.window_s, '.3g')} s "
                 "| 1 | 1 | 1 | - | "
                 f"{fmt(ref.impacts, '.0f')} | - | {fmt(per_simulated_s(ref), '.3g')} | 1 |")
        for c in cs:
            zr = [f"{r.ratio:.3f} [{r.lo:.2f}, {r.hi:.2f}]" for r in c.ratios]
            s_sim, s_run, _ = speedups(ref, c.rd)
            L.append(f"| {c.rd.run.name} | {RULES.get(rule, rule)} | {c.alpha:g} | {c.status} | "
                     f"{c.basis} | "
                     + " | ".join(f"{zr[2 * k]}, {zr[2 * k + 1]}" for k in range(3))
                     + f" | {len(c.bins.flagged)} / {c.bins.n_bins} | "
                     f"{fmt(c.rd.impacts, '.0f')} ({fmt(c.rd.impacts * c.alpha ** 3, '.0f')}) | "
                     f"{fmt(c.window_for_equal_impacts_s, '.3g')} | "
                     f"{fmt(per_simulated_s(c.rd), '.3g')} | {fmt(s_sim, '.3g')}x, "
                     f"{fmt(s_run, '.3g')}x |")
    return L + [""]
