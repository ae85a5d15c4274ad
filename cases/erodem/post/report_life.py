"""Remaining wall life of every run of a study, for erodem-report (docs/report.md "Wall life").

Computed from the run's wear exactly as the post stage does (erodem.post.wall_life on the
sub-windows, the hot spot placed by erodem.post.post.hot_spot_place), but at the paper's
particle mass flow: mass_scale = the run's rate_scale, like every other rate of the report (life
is inversely proportional to the feed). Thickness and allowed loss are the run's case.toml
[wall] values (the case tool's defaults 3 mm and 0.5 when the case has none). The lives are
relative (uncalibrated): SIEM's magnitude scales with 1/p and no run here has a calibrated flow
pressure. Besides the life at the default 5 mm patch radius, the life at every radius of
wall_life.PATCH_RADII_M shows how much the answer depends on the averaging patch.
"""

import math
import os
import tomllib
from dataclasses import dataclass, field

import numpy as np

from .errors import PostError
from .post import hot_spot_place
from .wall_life import (DEFAULT_ALLOWED_LOSS, DEFAULT_MAX_REL_SE, DEFAULT_PATCH_RADIUS_M,
                        PATCH_RADII_M, patches_for, wall_life)


DEFAULT_THICKNESS_M = 3e-3       # the case tool's [wall] thickness default
ASSUMES = ("a constant wear rate (the wall's shape does not change as it wears) and the same "
           "flow for the whole life")
RELATIVE = ("relative (uncalibrated): SIEM's wear scales with 1/p and the flow pressure p is "
            "assumed (1 GPa), so a life compares runs but is not a time to failure until p is "
            "calibrated against a measured penetration rate")


@dataclass
class RunLife:
    res: object                  # wall_life.WallLife at the default patch radius
    where: dict                  # hot_spot_place of its hot spot
    thickness_m: float
    allowed_loss: float
    source: str                  # where thickness and allowed loss came from
    sweep: list = field(default_factory=list)    # [(patch radius m, WallLife)]
    note: str = ""               # why there is no life at all (res None), e.g. unequal windows

    @property
    def hot_rate_sem(self):
        r = self.res
        return r.hot_rate_m_s * r.hot_rel_se if r and math.isfinite(r.hot_rel_se) else math.nan


def wall_settings(case_dir):
    """(thickness m, allowed loss, source) from CASE/case.toml [wall], else the defaults."""
    path = os.path.join(case_dir, "case.toml")
    try:
        with open(path, "rb") as f:
            wall = tomllib.load(f).get("wall", {})
    except FileNotFoundError:
        wall = None
    except (OSError, ValueError) as e:
        raise PostError(f"{path}: cannot read ({e})") from None
    if not wall:
        return DEFAULT_THICKNESS_M, DEFAULT_ALLOWED_LOSS, "defaults (no [wall] in case.toml)"
    return (float(wall.get("thickness", DEFAULT_THICKNESS_M)),
            float(wall.get("allowed_loss", DEFAULT_ALLOWED_LOSS)), "case.toml [wall]")


def run_life(rd, radii_m=PATCH_RADII_M):
    """RunLife of a RunData with wear, or None when the run has no wear data; a run whose life
    cannot be computed (sub-windows of unequal length) gets res None and the reason."""
    if not rd.has_wear:
        return None
    thickness, loss, source = wall_settings(rd.run.case_dir)
    batches = rd.subs if rd.subs else [rd.wear]
    durations = np.array([b.duration for b in batches])
    if np.ptp(durations) > 1e-3 * durations.max():
        return RunLife(None, {}, thickness, loss, source,
                       note=f"sub-windows of unequal length ({durations.min():.6g} to "
                            f"{durations.max():.6g} s)")
    W = np.array([b.W for b in batches])
    kw = dict(allowed_loss=loss, mass_scale=rd.scale, impacts=rd.wear.impacts)
    radii = list(radii_m) + ([] if DEFAULT_PATCH_RADIUS_M in radii_m else [DEFAULT_PATCH_RADIUS_M])
    patch = dict(zip(radii, patches_for(rd.wear.centroid, radii)))
    life = lambda r, **more: wall_life(rd.wear.centroid, rd.wear.area, W,
                                       float(durations.mean()), thickness, patch_radius_m=r,
                                       patch=patch[r], **kw, **more)
    res = life(DEFAULT_PATCH_RADIUS_M)
    sweep = [(r, res if r == DEFAULT_PATCH_RADIUS_M else life(r, replicates=0)) for r in radii_m]
    return RunLife(res, hot_spot_place(rd.bend, rd.wear, res.hot_spot), thickness, loss, source,
                   sweep)


def hours(s):
    return s / 3600.0 if s is not None and math.isfinite(s) else math.nan


def place_text(where):
    if not where:
        return "none"
    at = (f"bend, theta {where['bend_angle_deg']:.1f} deg" if "bend_angle_deg" in where
          else f"{where['part']} leg, {where['axial_m']:+.3f} m")
    return f"{at}, phi {where['circumferential_angle_deg']:.0f} deg"


def life_table_lines(data, lives, fmt):
    """Markdown rows: per run the hot spot, its impacts and relative s.e., the life or why none,
    and the life at every patch radius."""
    radii = [r for r, _ in next((lv.sweep for lv in lives.values() if lv), [])] or PATCH_RADII_M
    L = ["| run | thickness x allowed loss | hot spot (5 mm patch) | impacts in patch | "
         "rate (m/s) | rel. s.e. | life (h, relative) | 95 % lower bound (h) | "
         + " | ".join(f"life at r = {1e3 * r:g} mm (h)" for r in radii) + " |",
         "|" + "---|" * (8 + len(radii))]
    for name, d in data.items():
        lv = lives.get(name)
        if lv is None or lv.res is None:
            why = "no wear data" if lv is None else f"none: {lv.note}"
            L.append(f"| {name} | | {why} | | | | | |" + " |" * len(radii))
            continue
        r = lv.res
        life = (f"{fmt(hours(r.life_s), '.3g')}" if not r.refused else f"none: {r.refused}")
        sweep = " | ".join(fmt(hours(o.life_s), '.3g') if not o.refused
                           else f"none (s.e. {fmt(o.hot_rel_se, '.2g')})" for _, o in lv.sweep)
        L.append(f"| {name} | {1e3 * lv.thickness_m:g} mm x {lv.allowed_loss:g} | "
                 f"{place_text(lv.where)} | {fmt(r.hot_impacts, '.0f')} | "
                 f"{fmt(r.hot_rate_m_s, '.3g')} | {fmt(r.hot_rel_se, '.2g')} | {life} | "
                 f"{fmt(hours(r.lower_bound_s), '.3g')} | {sweep} |")
    return L


def life_section_lines(data, lives, fmt):
    """The report's wall-life section (text and table)."""
    sources = sorted({lv.source for lv in lives.values() if lv})
    L = ["## Remaining wall life (relative, uncalibrated)", "",
         "Life of a patch = allowed loss x thickness / its penetration rate at the paper's mass "
         "flow, the rate averaged over the triangles within the patch radius (5 mm: a 10 mm "
         "disc, about 6 of the 4 mm facets) of a triangle; the hot spot is the shortest-lived "
         "patch (erodem.post.wall_life, docs/post.md). The 95 % lower bound bootstraps the "
         "sub-windows and re-selects the hot spot in every replicate (the minimum over "
         "thousands of noisy patches is biased short). A life is refused when the hot spot's "
         f"batch-means relative s.e. exceeds {DEFAULT_MAX_REL_SE:g}: the run cannot support it.",
         "", f"**The lives are {RELATIVE}.** The figure assumes {ASSUMES}. Thickness and allowed "
         "loss: " + (", ".join(sources) or "none") + ".", ""]
    L += life_table_lines(data, lives, fmt)
    L += ["", "The life at other patch radii (last columns, no bootstrap) shows how much the "
          "shortest life depends on the area it is averaged over: a single facet's rate is the "
          "noisiest and depends on the 4 mm facet size; a patch as large as the pipe diameter "
          "smooths the hot spot away.", ""]
    return L


def life_maps_figure(out, name, title, rds, lives):
    """The bend wall of every run coloured by patch life (log scale, one scale), the CSV of every
    bend triangle's life behind it."""
    from erodem_gas.bend import BEND

    from .life_map import plot_life_panels
    from .post import write_csv
    from .report_figures import Figure
    rds = [d for d in rds if getattr(lives.get(d.run.name), "res", None) is not None]
    if not rds:
        return Figure(name, title, note="no run with wear data")

    panels, cols = [], [[] for _ in range(5)]
    for d in rds:
        res = lives[d.run.name].res
        loc = d.bend.locate(d.wear.centroid)
        m = loc.part == BEND
        idx = np.flatnonzero(m)
        hot = (int(np.searchsorted(idx, res.hot_spot))
               if res.hot_spot >= 0 and m[res.hot_spot] else -1)
        life = np.where(np.isfinite(res.patch_life_s[m]), res.patch_life_s[m], np.nan)
        lbl = (f"{d.run.name}: hot spot {place_text(lives[d.run.name].where)}"
               + ("" if not res.refused else " (life refused)"))
        panels.append((lbl, loc.bend_angle_deg[m], loc.circumferential_angle_deg[m], life, hot))
        for c, v in zip(cols, ([d.run.name] * len(idx), d.wear.tri[m], loc.bend_angle_deg[m],
                               loc.circumferential_angle_deg[m], life)):
            c.extend(v)
    # a short run may have wear files but no worn patch in the bend: no life to colour by
    if not any(np.any(np.isfinite(p[3]) & (p[3] > 0)) for p in panels):
        return Figure(name, title, note="no run has a bend patch with a finite life (no wear "
                                        "in the bend in the runs' windows)")
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, ["run", "tri", "bend_angle_deg", "circumferential_angle_deg", "patch_life_s"],
              cols, {"life": "allowed loss x thickness / patch rate at the paper's mass flow; "
                             "5 mm patch radius; nan = no wear", "kind": RELATIVE,
                     "assumes": ASSUMES})
    plot_life_panels(panels, rds[0].bend.angle_deg, png,
                     f"{title}: patch life at the paper's feed (relative; x = hot spot)",
                     label="patch life (s, relative)")
    return Figure(name, title, png, csv)
