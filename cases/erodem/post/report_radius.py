"""Bend radius: geometries compared by penetration per unit area along the extrados, for
erodem-report (docs/report.md "Bend radius").

A degree of bend is a longer stretch of wall at a larger bend radius, so wear per angle bin, or
a total, compares unlike areas. The report therefore compares the penetration rate (removed
volume per unit area and time: per unit area already) against the distance along the extrados
in pipe diameters. The extrados line (phi = 0) is the circle of radius R + D/2 about the bend
centre (flowfield_export/erodem_gas/bend.py: the axis arc has radius R, the wall lies D/2 from
it), so at bend angle theta
    s / D = theta [rad] x (R/D + 1/2),
e.g. the whole 180-degree extrados is 2 pi = 6.28 D long at R/D 1.5 and 3.75 pi = 11.78 D at
R/D 3.25 (1.875 x; along the axis the ratio is R: 2.17 x). The extrados band's triangles
(|phi| <= band / 2, as everywhere in the report) are binned in s/D bins of one width for all
geometries (S_BIN_D), so a peak is averaged over the same length of wall at every R/D.

Finding R (erodem's question, not one of the paper's findings, so not numbered like them: the
paper's finding 4 is the shape finding of report_shapes): "a larger bend radius lengthens
the wall life". Rule: the hot spot's penetration rate (report_life: averaged over the same 10 mm
patch at every R/D, at the paper's mass flow, batch-means s.e.) against R/D ascending, trend
test 'decreasing' of report_findings (2 combined s.e.): strict -> supported; loose or no s.e.
-> partly supported; fails -> not supported. The extrados peak in s/D bins and the total wear
rate are given beside it with their own trend tests, for the reader; they do not decide.
"""

import math
import os
from dataclasses import dataclass

import numpy as np

from erodem_gas.bend import BEND

from . import binning
from .post import write_csv
from .report_findings import NOT_DECIDED, NOT_SUPPORTED, PARTLY, SUPPORTED, Verdict, trend
from .report_figures import SCALE_NOTE, Figure

RADIUS = "r_over_d"
S_BIN_D = 0.25              # bin width along the extrados, pipe diameters (~ 10 mm at D 41 mm)
FINDING = "R"


def extrados_s_over_d(theta_deg, r_over_d):
    """Distance along the extrados line from the bend inlet, in pipe diameters."""
    return np.radians(np.asarray(theta_deg, dtype=float)) * (r_over_d + 0.5)


def theta_of_s(s_over_d, r_over_d):
    """Bend angle (deg) of a distance s/D along the extrados."""
    return np.degrees(np.asarray(s_over_d, dtype=float) / (r_over_d + 0.5))


@dataclass
class SCurve:
    r_over_d: float
    edges: np.ndarray        # s/D
    rate: np.ndarray         # m/s at the paper's mass flow, NaN for empty bins
    sem: np.ndarray          # batch means (NaN without sub-windows)

    @property
    def mid(self):
        return 0.5 * (self.edges[:-1] + self.edges[1:])

    def peak(self):
        """(s/D, theta deg, rate, sem) of the largest bin."""
        j = int(np.nanargmax(self.rate))
        s = float(self.mid[j])
        return s, float(theta_of_s(s, self.r_over_d)), float(self.rate[j]), float(self.sem[j])


def r_over_d_of(rd):
    b = rd.bend
    return b.radius / b.diameter if getattr(b, "diameter", None) else rd.run.r_over_d


def s_curve(rd, band_deg=binning.DEFAULT_BAND_DEG, width=S_BIN_D):
    """Extrados penetration rate of a run (RunData with wear) in s/D bins, scaled."""
    rod = r_over_d_of(rd)
    loc = rd.bend.locate(rd.wear.centroid)
    sel = (loc.part == BEND) & (np.abs(loc.circumferential_angle_deg) <= 0.5 * band_deg)
    s = extrados_s_over_d(loc.bend_angle_deg[sel], rod)
    edges = binning.bin_edges(0.0, float(extrados_s_over_d(rd.bend.angle_deg, rod)), width,
                              "extrados bin (s/D)")

    def rate(w):
        c = binning.binned_curve(s, w.W[sel], w.area[sel], w.impacts[sel], w.duration,
                                 np.nan, edges)
        return c.rate * rd.scale

    subs = [rate(w) for w in rd.subs]
    sem = (np.std(np.vstack(subs), axis=0, ddof=1) / math.sqrt(len(subs)) if len(subs) >= 2
           else np.full(len(edges) - 1, np.nan))
    return SCurve(rod, edges, rate(rd.wear), sem)


def radius_runs(study, data):
    """RunData of the first sweep varying R/D, ascending, with wear; (runs, missing names)."""
    sw = study.sweep(RADIUS)
    if sw is None:
        return None, []
    have = [data[n] for n in sw.runs if n in data and data[n].has_wear]
    missing = [n for n in sw.runs if n not in data or not data[n].has_wear]
    return sorted(have, key=r_over_d_of), missing


def _pm(v, s):
    if not math.isfinite(v):
        return "n/a"
    return f"{v:.3g} ± {s:.2g}" if math.isfinite(s) else f"{v:.3g} (no s.e.)"


def finding_radius(study, data, lives, curves):
    claim = ("a larger bend radius lengthens the wall life: the hot spot's penetration rate "
             "(the same 10 mm patch at every R/D) decreases as R/D grows")
    rds, missing = radius_runs(study, data)
    if missing:
        return Verdict(FINDING, claim, NOT_DECIDED, [f"missing runs: {', '.join(missing)}"])
    if not rds or len(rds) < 2:
        return Verdict(FINDING, claim, NOT_DECIDED, ["missing runs: fewer than 2 geometries"])
    xs = [r_over_d_of(d) for d in rds]
    lv = [lives[d.run.name] for d in rds]
    no_life = [d.run.name for d, x in zip(rds, lv) if x is None or x.res is None]
    if no_life:
        return Verdict(FINDING, claim, NOT_DECIDED,
                       [f"missing runs: no wall life for {', '.join(no_life)}"])
    hot = [x.res.hot_rate_m_s for x in lv]
    hot_se = [x.hot_rate_sem for x in lv]
    st, tx = trend(xs, hot, hot_se, -1)
    v = {"strict": SUPPORTED, "loose": PARTLY, "no s.e.": PARTLY}.get(st, NOT_SUPPORTED)
    pk = [curves[d.run.name].peak() for d in rds]
    _, tx_p = trend(xs, [p[2] for p in pk], [p[3] for p in pk], -1)
    _, tx_t = trend(xs, [d.total for d in rds], [d.total_sem for d in rds], -1)
    return Verdict(FINDING, claim, v, [
        "hot-spot rate (5 mm patch, paper's feed) " + ", ".join(
            f"R/D {x:g}: {_pm(h, s)} m/s" for x, h, s in zip(xs, hot, hot_se)),
        f"hot spot (decides): {tx}",
        f"extrados peak in {S_BIN_D:g}-D bins " + ", ".join(
            f"R/D {x:g}: {_pm(p[2], p[3])} m/s at s/D {p[0]:.2f} ({p[1]:.0f} deg)"
            for x, p in zip(xs, pk)),
        f"extrados peak (for the reader): {tx_p}",
        "total wear rate " + ", ".join(f"R/D {x:g}: {_pm(d.total, d.total_sem)} m3/s"
                                       for x, d in zip(xs, rds)),
        f"total (for the reader): {tx_t}"])


def radius_figure(out, name, title, rds, curves):
    """Extrados penetration rate of each geometry against the bend angle and against s/D."""
    from . import plotting
    if not rds:
        return Figure(name, title, note="no run with wear data")
    rows = [[] for _ in range(8)]
    by_theta, by_s = [], []
    for d in rds:
        c = curves[d.run.name]
        mid, rate, sem = d.extrados()
        sem = sem if sem is not None else np.full(len(rate), np.nan)
        e = d.prof.extrados.edges
        lbl = f"R/D {c.r_over_d:g}"
        by_theta.append((lbl, mid, rate, sem))
        by_s.append((lbl, c.mid, c.rate, c.sem))
        for axis, lo, hi, m, r, s in (("theta_deg", e[:-1], e[1:], mid, rate, sem),
                                      ("s_over_d", c.edges[:-1], c.edges[1:], c.mid, c.rate,
                                       c.sem)):
            for col, vals in zip(rows, ([d.run.name] * len(m), [c.r_over_d] * len(m),
                                        [axis] * len(m), lo, hi, m, r, s)):
                col.extend(vals)
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, ["run", "r_over_d", "axis", "lo", "hi", "mid", "rate_m_s", "rate_sem_m_s"],
              rows, {"axis": "theta_deg: bins of bend angle (deg); s_over_d: bins of the "
                             "distance along the extrados in pipe diameters, "
                             "s/D = theta [rad] x (R/D + 1/2)",
                     "rate": "extrados band penetration rate sum W / (sum area * window), m/s",
                     "scaling": SCALE_NOTE, "sem": "batch means over sub-windows"})
    plotting.plot_radius_curves(by_theta, by_s, rds[0].bend.angle_deg, png,
                                f"{title} (paper's mass flow; bands ±1 s.e.)")
    return Figure(name, title, png, csv)


def radius_table_lines(rds, curves, lives, gas, fmt):
    """Per geometry: extrados length, peak per unit area and where, totals, hot spot, life, cost."""
    from .report_figures import paper_core_hours
    from .report_life import hours
    L = ["| R/D | run | extrados length (D) | extrados peak (m/s), 0.25-D bins | at s/D (theta) "
         "| total (m3/s) | bend only (m3/s) | hot spot rate (m/s) | life (h, relative) | "
         "gas cfd (s) | dem wall (s) x ranks | paper run, est. (core-h) |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for d in rds:
        c, lv = curves[d.run.name], lives[d.run.name]
        s, th, pk, pse = c.peak()
        res = lv.res if lv is not None and lv.res is not None else None
        life = ("n/a" if res is None else
                fmt(hours(res.life_s), ".3g") if not res.refused else "none (refused)")
        hot = _pm(res.hot_rate_m_s, lv.hot_rate_sem) if res is not None else "n/a"
        g = gas.get(d.run.gas, {})
        L.append(f"| {c.r_over_d:g} | {d.run.name} | {c.edges[-1]:.2f} | {_pm(pk, pse)} | "
                 f"{s:.2f} ({th:.0f} deg) | {_pm(d.total, d.total_sem)} | "
                 f"{fmt(d.prof.bend_volume_rate * d.scale, '.3g')} | "
                 f"{hot} | {life} | "
                 f"{fmt(g.get('cfd', math.nan), '.0f')} | {fmt(d.timing.dem_s, '.0f')} x "
                 f"{d.timing.ranks} | {fmt(paper_core_hours(d), '.3g')} |")
    return L
