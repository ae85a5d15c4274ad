"""The shape study: spheres, oblate and prolate ellipsoids of one mass, for erodem-report
(docs/report.md "Particle shapes"; the paper's section 3.4, Figs. 13-15, finding 4 of
docs/model.md).

A study with a check named `shapes` (cases/ubend/shapes.toml) gets this section. Which run is
which shape and drag law comes from the runs' `sets` in study.json (the values that differ from
the case template, as erodem.case.study writes them): `particles.shape` (default sphere) and
`particles.drag` (default difelice). The shapes all run with Hoelzer-Sommerfeld drag; the sphere
with Di Felice drag (the check `drag`) is shown beside the Hoelzer-Sommerfeld sphere as an extra,
the drag law's own effect, never as a shape.

Finding 4 (the paper's): "prolate wears most, oblate next, sphere least; in zones 2-3 both
ellipsoids clearly exceed the sphere; the prolate loses more speed in the bend than the oblate".
Rule, with report_findings' significance (2 combined batch-means s.e.):
  order    trend test 'increasing' of the total wear rate over sphere -> oblate -> prolate;
  zones    the zone-mean rate of each ellipsoid exceeds the sphere's in zone 2 and in zone 3, each
           of the four differences significant ('all'); every difference the claimed way but a
           run without s.e. is 'no s.e.'; anything else 'fails';
  supported      order strict and zones all;
  partly         order strict, loose or no s.e., or zones all or no s.e.;
  not supported  otherwise.
  The speed loss in the bend (Fig. 15: largest minus smallest particle speed in the bend, from
  the particle dumps) is printed for the reader; extremes carry no standard error, so it does
  not decide. A shape run missing or without wear -> not decided.

Fig. 15 ("speed extremes per shape in the bend", as the paper plots them): per 3-degree sector
of the bend the largest and the smallest particle speed |v| over all snapshots of the run's
dem/particles_*.txt (particle centres in the bend), and over the whole bend; the speed loss =
largest - smallest over the bend.
"""

import glob
import math
import os
import re

import numpy as np

from erodem_gas.bend import OUTLET

from . import binning
from .particles import bend_sector_speeds
from .post import write_csv
from .report_figures import (PARTICLE_GLOB, SCALE_NOTE, Figure, extrados_figure, map_columns,
                             map_figure)
from .report_findings import (NOT_DECIDED, NOT_SUPPORTED, PARTLY, SUPPORTED, Verdict, compare,
                              trend)

CHECK_SHAPES, CHECK_DRAG = "shapes", "drag"
SHAPE_ORDER = ("sphere", "oblate", "prolate")   # the paper's order, least wear to most
FINDING = 4
OUTLET_MAP_D = 10.0     # Fig. 14b: the outlet leg's first 10 pipe diameters ...
OUTLET_BIN_D = 0.5      # ... in axial bins of D/2 (phi bins as the bend map's)
DRAG_NAMES = {"holzer_sommerfeld": "Hoelzer-Sommerfeld", "difelice": "Di Felice"}
OVERLAP_RE = re.compile(r"largest superquadric wall overlap of the run: ([0-9.eE+-]+) of the "
                        r"smallest half-axis")
NO_CONTACT = "no superquadric wall contact in this run"


def run_sets(study, name):
    """{key: value string} of a run's `sets` in study.json ("key=value" strings)."""
    raw = next((r for r in study.raw.get("runs", []) if r.get("name") == name), {})
    out = {}
    for s in raw.get("sets", []) or []:
        if isinstance(s, str) and "=" in s:
            k, v = s.split("=", 1)
            out[k.strip()] = v.strip()
    return out


def shape_of(study, name):
    return run_sets(study, name).get("particles.shape", "sphere")


def drag_of(study, name):
    return run_sets(study, name).get("particles.drag", "difelice")


def shape_label(study, name):
    sets = run_sets(study, name)
    sh, dr = shape_of(study, name), DRAG_NAMES.get(drag_of(study, name), drag_of(study, name))
    ar = sets.get("particles.aspect_ratio")
    # no comma: the label is a CSV cell of the map figures
    return f"{sh}" + (f" c/a {float(ar):.3g}" if ar and sh != "sphere" else "") + f" ({dr} drag)"


def _check(study, name):
    return next((c for c in study.checks if c.name == name), None)


def has_shapes(study):
    return _check(study, CHECK_SHAPES) is not None


def shape_runs(study, data):
    """({shape: RunData} of the shapes check's runs with wear, [missing run names]); the check's
    runs are taken by their shape, whatever their order."""
    ch = _check(study, CHECK_SHAPES)
    have, missing = {}, []
    for n in ch.runs:
        if n not in data or not data[n].has_wear:
            missing.append(n)
        else:
            have[shape_of(study, n)] = data[n]
    return have, missing


def drag_extra(study, data, sphere):
    """RunData of the drag check's runs other than the shape study's sphere (Di Felice), with
    wear."""
    ch = _check(study, CHECK_DRAG)
    if ch is None:
        return []
    skip = sphere.run.name if sphere is not None else None
    return [data[n] for n in ch.runs if n != skip and n in data and data[n].has_wear]


def _pm(v, s):
    if not math.isfinite(v):
        return "n/a"
    return f"{v:.3g} ± {s:.2g}" if math.isfinite(s) else f"{v:.3g} (no s.e.)"


def zones_test(sphere, ellipsoids, zones=(2, 3)):
    """('all' / 'no s.e.' / 'fails', text): every ellipsoid's zone-mean rate above the
    sphere's in each zone, significantly."""
    n_sig, n_way, parts = 0, 0, []
    for e in ellipsoids:
        for k in zones:
            ze, zs = e.zones[k - 1], sphere.zones[k - 1]
            d, se, sig = compare(ze.mean, ze.mean_sem, zs.mean, zs.mean_sem)
            n_sig += sig == 1
            n_way += d > 0
            parts.append(f"{e.run.name} zone {k} {_pm(ze.mean, ze.mean_sem)} vs sphere "
                         f"{_pm(zs.mean, zs.mean_sem)}: {d:+.3g} (±{se:.2g}, "
                         + ("significant" if sig == 1 else "significantly below" if sig == -1
                            else "not significant") + ")")
    n = len(ellipsoids) * len(zones)
    no_se = any(not math.isfinite(z.mean_sem) for d in [sphere, *ellipsoids]
                for z in (d.zones[k - 1] for k in zones))
    status = ("all" if n_sig == n else "no s.e." if no_se and n_way == n else "fails")
    return status, "; ".join(parts) + f" -> {status}"


def finding4(study, data, speeds=None):
    claim = ("same mass, different shape: prolate ellipsoid wears most, oblate next, sphere "
             "least; in zones 2-3 both ellipsoids clearly exceed the sphere; the prolate loses "
             "more speed in the bend than the oblate")
    have, missing = shape_runs(study, data)
    absent = [s for s in SHAPE_ORDER if s not in have]
    if missing or absent:
        why = []
        if missing:
            why.append(", ".join(missing))
        if absent and not missing:
            why.append("no run of shape " + ", ".join(absent) + " in the shapes check")
        return Verdict(FINDING, claim, NOT_DECIDED, ["missing runs: " + "; ".join(why)])
    rds = [have[s] for s in SHAPE_ORDER]
    st_o, tx_o = trend(list(range(3)), [d.total for d in rds], [d.total_sem for d in rds], +1)
    st_z, tx_z = zones_test(rds[0], rds[1:])
    if st_o == "strict" and st_z == "all":
        v = SUPPORTED
    elif st_o != "fails" or st_z != "fails":
        v = PARTLY
    else:
        v = NOT_SUPPORTED
    reasons = ["total wear rate " + ", ".join(f"{s}: {_pm(d.total, d.total_sem)} m3/s"
                                              for s, d in zip(SHAPE_ORDER, rds)),
               f"order sphere < oblate < prolate (total): {tx_o}",
               f"zones 2-3 (zone-mean rate, m/s): {tx_z}"]
    sp = speeds or {}
    if all(sp.get(have[s].run.name) for s in ("oblate", "prolate")):
        lo = {s: sp[have[s].run.name]["loss"] for s in ("oblate", "prolate")}
        reasons.append(f"speed loss in the bend (largest - smallest speed, for the reader, "
                       f"not deciding): oblate {lo['oblate']:.3g} m/s, prolate "
                       f"{lo['prolate']:.3g} m/s -> prolate "
                       + ("loses more" if lo["prolate"] > lo["oblate"] else "does not lose more"))
    else:
        reasons.append("speed loss in the bend: not recorded (no particle dumps)")
    return Verdict(FINDING, claim, v, reasons)


def speed_extremes(bend, files, bin_deg=binning.DEFAULT_BIN_DEG):
    """Per bend sector and over the whole bend, the largest and smallest particle speed of the
    snapshots in the files: dict(edges, vmax, vmin, count (arrays per sector), max, min, loss,
    max_deg, min_deg, samples)."""
    edges = binning.bin_edges(0.0, bend.angle_deg, bin_deg, "sector width (deg)")
    nb = len(edges) - 1
    vmax, vmin = np.full(nb, -np.inf), np.full(nb, np.inf)
    cnt = np.zeros(nb, dtype=int)
    for i, speed in bend_sector_speeds(bend, files, edges):
        np.maximum.at(vmax, i, speed)
        np.minimum.at(vmin, i, speed)
        cnt += np.bincount(i, minlength=nb)
    vmax[cnt == 0], vmin[cnt == 0] = np.nan, np.nan
    mid = 0.5 * (edges[:-1] + edges[1:])
    if not np.any(cnt):
        return dict(edges=edges, vmax=vmax, vmin=vmin, count=cnt, max=math.nan, min=math.nan,
                    loss=math.nan, max_deg=math.nan, min_deg=math.nan, samples=0)
    jmax, jmin = int(np.nanargmax(vmax)), int(np.nanargmin(vmin))
    return dict(edges=edges, vmax=vmax, vmin=vmin, count=cnt, max=float(vmax[jmax]),
                min=float(vmin[jmin]), loss=float(vmax[jmax] - vmin[jmin]),
                max_deg=float(mid[jmax]), min_deg=float(mid[jmin]), samples=int(cnt.sum()))


def run_speeds(rds):
    """{run name: speed_extremes} of the runs that have particle dumps."""
    out = {}
    for d in rds:
        files = sorted(glob.glob(os.path.join(d.run.case_dir, PARTICLE_GLOB)))
        if files:
            out[d.run.name] = speed_extremes(d.bend, files, d.prof.bin_deg)
    return out


def largest_overlap(case_dir):
    """Largest superquadric wall overlap / smallest half-axis of a run from dem/log.dem (the
    largest over the log's `run`s), 0.0 when the log says there was no contact, None when the
    log has no such line (a sphere run, or no log)."""
    try:
        with open(os.path.join(case_dir, "dem", "log.dem"), encoding="utf-8",
                  errors="replace") as f:
            text = f.read()
    except OSError:
        return None
    vals = [float(m.group(1)) for m in OVERLAP_RE.finditer(text)]
    if vals:
        return max(vals)
    return 0.0 if NO_CONTACT in text else None


def outlet_map(rd, length_d=OUTLET_MAP_D, bin_d=OUTLET_BIN_D):
    """(axial edges in D, phi edges, rate) of the outlet leg's first length_d diameters, scaled;
    rate = sum W / (sum area x window) per cell, NaN where no triangle."""
    D = rd.bend.diameter
    loc = rd.bend.locate(rd.wear.centroid)
    out = loc.part == OUTLET
    x = np.where(out, loc.axial_m / D, np.nan)
    far = float(np.nanmax(x)) if np.any(out) else length_d
    xe = binning.bin_edges(0.0, min(length_d, max(far, bin_d)), bin_d, "outlet bin (D)")
    pe = rd.prof.map_phi_edges
    ti = np.searchsorted(xe, x, side="right") - 1
    ti[x == xe[-1]] = len(xe) - 2
    pj = np.searchsorted(pe, loc.circumferential_angle_deg, side="right") - 1
    pj[loc.circumferential_angle_deg == pe[-1]] = len(pe) - 2
    ok = out & (ti >= 0) & (ti < len(xe) - 1) & (pj >= 0) & (pj < len(pe) - 1)
    shape = (len(xe) - 1, len(pe) - 1)
    flat = ti[ok] * shape[1] + pj[ok]
    area = np.bincount(flat, weights=rd.wear.area[ok], minlength=shape[0] * shape[1])
    W = np.bincount(flat, weights=rd.wear.W[ok], minlength=shape[0] * shape[1])
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = np.where(area > 0, W / (area * rd.wear.duration), np.nan) * rd.scale
    return xe, pe, rate.reshape(shape)


def outlet_map_figure(out, name, title, rds, labels):
    """Fig. 14b: the outlet part of the wall (outlet leg, axial x phi) per shape, one scale."""
    from . import plotting
    if not rds:
        return Figure(name, title, note="no run with wear data")
    maps = [(labels[d.run.name],) + outlet_map(d) for d in rds]
    cols = map_columns(maps)
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, ["run", "x_lo_d", "x_hi_d", "phi_lo_deg", "phi_hi_deg", "rate_m_s"], cols,
              {"x": "distance along the outlet leg from the bend outlet, pipe diameters",
               "phi": "0 = extrados line continued, +-180 = intrados", "scaling": SCALE_NOTE,
               "rate": "sum W / (sum area * window) per cell; nan = no triangle"})
    plotting.plot_map_panels(maps, png, f"{title} (one colour scale, paper's mass flow)",
                             xlabel="distance from the bend outlet along the outlet leg (D)")
    return Figure(name, title, png, csv)


def speed_figure(out, name, title, rds, labels, speeds):
    """Fig. 15: the largest and smallest particle speed per bend sector, per shape."""
    from . import plotting
    have = [d for d in rds if d.run.name in speeds]
    if not have:
        return Figure(name, title, note=f"not recorded (no {PARTICLE_GLOB} in the shape runs)")
    edges = speeds[have[0].run.name]["edges"]
    header = ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"]
    cols = [edges[:-1], edges[1:], 0.5 * (edges[:-1] + edges[1:])]
    curves = []
    from .compare import column_prefix
    for d in have:
        s = speeds[d.run.name]
        p = column_prefix(d.run.name)
        header += [f"{p}_max_speed_m_s", f"{p}_min_speed_m_s", f"{p}_samples"]
        cols += [s["vmax"], s["vmin"], s["count"]]
        curves.append((labels[d.run.name], s["vmax"], s["vmin"]))
    png, csv = os.path.join(out, f"{name}.png"), os.path.join(out, f"{name}.csv")
    write_csv(csv, header, cols, {
        "speed": "largest / smallest |v| of particle centres in the sector over all snapshots "
                 "(as simulated)"} | {
        f"bend {column_prefix(d.run.name)}":
            f"max {speeds[d.run.name]['max']:.6g} m/s, min {speeds[d.run.name]['min']:.6g} m/s, "
            f"loss {speeds[d.run.name]['loss']:.6g} m/s" for d in have})
    plotting.plot_speed_extremes(cols[2], curves, have[0].bend.angle_deg, png, title)
    return Figure(name, title, png, csv)


def shape_figures(study, data, out, speeds):
    """Figs. 13, 14a, 14b, 15 of the shape study (the Di Felice sphere beside Fig. 13's)."""
    have, _ = shape_runs(study, data)
    rds = [have[s] for s in SHAPE_ORDER if s in have]
    rds += [d for s, d in have.items() if s not in SHAPE_ORDER]
    extra = drag_extra(study, data, have.get("sphere"))
    labels = {d.run.name: shape_label(study, d.run.name) for d in rds}
    labels.update({d.run.name: shape_label(study, d.run.name) + " (extra: the drag law alone)"
                   for d in extra})
    return [
        extrados_figure(out, "fig13_shapes_extrados", "extrados wear rate vs bend angle per "
                        "particle shape", rds + extra, labels=labels),
        map_figure(out, "fig14a_shapes_wall_maps", "wall maps of the bend per particle shape",
                   rds, None, labels=labels),
        outlet_map_figure(out, "fig14b_shapes_outlet_maps", "wall maps of the outlet part per "
                          "particle shape", rds, labels),
        speed_figure(out, "fig15_shapes_speed_extremes", "particle speed extremes in the bend "
                     "per shape", rds, labels, speeds)]


def shapes_section_lines(study, data, speeds, fmt):
    """The report's shape section: per shape the numbers behind finding 4, the overlap of each
    superquadric run, run times, and the Di Felice sphere beside the Hoelzer-Sommerfeld one."""
    from .report_figures import paper_core_hours
    have, missing = shape_runs(study, data)
    ch = _check(study, CHECK_SHAPES)
    L = ["## Particle shapes (the paper's section 3.4, Figs. 13-15)", "",
         f"The check `{CHECK_SHAPES}` ({ch.title or ch.name}): every shape at the mass of the "
         "sphere, all with Hoelzer-Sommerfeld drag. Finding 4 above is decided by this rule "
         "(2 combined s.e., as findings 1-3): the total wear rate passes the trend test "
         "'increasing' over sphere -> oblate -> prolate, and both ellipsoids' zone-mean rates "
         "exceed the sphere's in zones 2 and 3 (four differences, each significant); supported "
         "= order strict and all four zone differences significant; partly = the order passes "
         "(strict, loose or no s.e.) or the zone differences do (all significant, or all the "
         "claimed way without s.e.); else not supported. The speed loss in the bend (largest "
         "minus smallest particle speed there, Fig. 15) is shown but does not decide "
         "(extremes have no standard error).", ""]
    if missing:
        L += [f"Missing runs (no wear data): {', '.join(missing)}.", ""]
    extra = drag_extra(study, data, have.get("sphere"))
    rows = [have[s] for s in SHAPE_ORDER if s in have] + extra
    if not rows:
        return L
    L += ["| run | shape, drag | total (m3/s) | " + " | ".join(
              f"zone {k} peak (m/s) | zone {k} mean (m/s)" for k in (1, 2, 3))
          + " | bend speed max / min / loss (m/s) | largest wall overlap / c | dem wall (s) x "
          "ranks | core-s per particle-step | paper run, est. (core-h) |",
          "|" + "---|" * 14]
    for d in rows:
        sp = speeds.get(d.run.name)
        ov = largest_overlap(d.run.case_dir)
        sphere = shape_of(study, d.run.name) == "sphere"
        ov_s = ("n/a (sphere)" if sphere and ov is None else "not in log" if ov is None
                else "no contact" if ov == 0 else f"{ov:.3g}")
        sp_s = (f"{sp['max']:.3g} / {sp['min']:.3g} / {sp['loss']:.3g}"
                if sp and sp["samples"] else "not recorded")
        t = d.timing
        per_ps = (t.core_s_per_particle_step if t.steps > 0 and t.mean_in_flight > 0
                  else math.nan)
        zs = " | ".join(f"{_pm(z.peak, z.peak_sem)} at {fmt(z.peak_deg, '.1f')} deg | "
                        f"{_pm(z.mean, z.mean_sem)}" for z in d.zones)
        L.append(f"| {d.run.name} | {shape_label(study, d.run.name)} | "
                 f"{_pm(d.total, d.total_sem)} | {zs} | {sp_s} | {ov_s} | "
                 f"{fmt(t.dem_s, '.0f')} x {t.ranks} | {fmt(per_ps, '.3g')} | "
                 f"{fmt(paper_core_hours(d), '.3g')} |")
    L.append("")
    sphere = have.get("sphere")
    for d in extra:
        if sphere is None:
            break
        diff, se, sig = compare(d.total, d.total_sem, sphere.total, sphere.total_sem)
        rel = diff / sphere.total if sphere.total else math.nan
        L += [f"The drag law alone (check `{CHECK_DRAG}`, not a shape): {d.run.name} "
              f"({shape_label(study, d.run.name)}) against {sphere.run.name}: total "
              f"{_pm(d.total, d.total_sem)} vs {_pm(sphere.total, sphere.total_sem)} m3/s, "
              f"{diff:+.3g} ({100 * rel:+.1f} %; "
              + ("more than 2 combined s.e." if sig else "within 2 combined s.e."
                 if math.isfinite(se) else "no s.e.") + ").", ""]
    L += ["Largest wall overlap / c: the largest overlap of a superquadric with the wall over "
          "the run divided by the particle's smallest half-axis (fix wall/gran's line in "
          "dem/log.dem; above 0.5 the run warned). Speeds are as simulated (particle dumps "
          "dem/particles_*.txt, centres in the bend).", ""]
    return L
