"""Post-processing of one run: `post_case(case_dir)` and the `erodem-post` command.

Reads the bend description (CASE/geometry/bend.json) and the wear files of `fix wear/siem`
(CASE/dem/wear_*.csv), bins the wear on the bend (erodem.post.binning), finds the three largest
extrados peaks (erodem.post.peaks) and writes to CASE/post/:
  wear_vs_angle.csv/.png   extrados band and whole circumference against bend angle
  wear_legs.csv, wear_along_pipe.png   the straight legs (and the bend between them)
  wall_map.csv/.png        unrolled bend wall, bend angle x circumferential angle
  peaks.csv, summary.json  peaks, total wear rates, options used
  wall_life.json/.csv      with --wall-thickness: remaining wall life (erodem.post.wall_life)
  wall_life_map.png, wall_life.vtk   the wall coloured by life (erodem.post.life_map)
Conventions and formats: docs/post.md.
"""

import argparse
import glob
import json
import math
import os
import sys

import numpy as np

from erodem_gas.bend import BEND, PART_NAMES, BendGeometry

from . import binning, peaks as peakmod, plotting
from .errors import InputError, PostError
from .vtkdump import KINDS as VTK_KINDS, read_vtk_dump
from .life_map import write_life_map
from .wall_life import (DEFAULT_ALLOWED_LOSS, DEFAULT_PATCH_RADIUS_M, PATCH_RADII_M, patches_for,
                        wall_life)
from .wearfile import read_run

CASE_BEND = os.path.join("geometry", "bend.json")
CASE_WEAR_GLOB = os.path.join("dem", "wear_*.csv")
CASE_POST = "post"
CASE_WALL_STL = os.path.join("geometry", "wall.stl")   # the dem stage's wall mesh


def _fmt(v):
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    v = float(v)
    return "nan" if math.isnan(v) else f"{v:.10g}"


def write_csv(path, header, columns, meta=None):
    """CSV with `# key = value` lines, a header row whose names carry the units, then the rows."""
    n = len(columns[0])
    with open(path, "w", encoding="utf-8") as f:
        for k, v in (meta or {}).items():
            f.write(f"# {k} = {v}\n")
        f.write(",".join(header) + "\n")
        for i in range(n):
            f.write(",".join(c[i] if isinstance(c[i], str) else _fmt(c[i]) for c in columns) + "\n")


def read_csv_table(path):
    """Read a CSV written by write_csv: (meta dict, {column: array or list of str})."""
    meta, header, rows = {}, None, []
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                if "=" in s:
                    k, v = s[1:].split("=", 1)
                    meta[k.strip()] = v.strip()
            elif header is None:
                header = s.split(",")
            else:
                rows.append(s.split(","))
    if header is None:
        raise PostError(f"{path}: no header row")
    cols = {}
    for j, name in enumerate(header):
        vals = [r[j] for r in rows]
        try:
            cols[name] = np.array([float(v) for v in vals])
        except ValueError:
            cols[name] = vals
    return meta, cols


def _nan_or(a, n):
    return a if a is not None else np.full(n, np.nan)


def _curve_columns(prefix, c):
    n = len(c.rate)
    return ([f"{prefix}_triangles", f"{prefix}_area_m2", f"{prefix}_W_m3", f"{prefix}_impacts",
             f"{prefix}_rate_m_s", f"{prefix}_rate_sem_m_s", f"{prefix}_mass_rate_kg_m2_s"],
            [c.count, c.area, c.W, c.impacts, c.rate, _nan_or(c.rate_sem, n), c.mass_rate])


def _meta(prof, bend, wear):
    return {"source": wear.source, "window_s": _fmt(prof.duration),
            "window_start_s": _fmt(wear.window_start), "window_end_s": _fmt(wear.window_end),
            "sub_windows": prof.extrados.n_windows, "wall_density_kg_m3": _fmt(prof.wall_density),
            "bend_angle_deg": _fmt(bend.angle_deg), "bend_radius_m": _fmt(bend.radius),
            "extrados_band_deg": _fmt(prof.band_deg) + f" (|phi| <= {prof.band_deg / 2:g} deg)",
            "rate": "sum W / (sum area * window) per bin; NaN = no triangle in the bin"}


def write_outputs(prof, found, bend, wear, out_dir, title="", mass_flow=None):
    """All files of one run; returns the summary dict (also written as summary.json).

    mass_flow (kg/s of particles) adds the penetration per particle mass, rate / mass_flow in
    m/kg (the elbow validation's measure, Chen et al. 2004), as columns and a figure.
    """
    os.makedirs(out_dir, exist_ok=True)
    meta = _meta(prof, bend, wear)
    e = prof.extrados.edges
    h1, c1 = _curve_columns("extrados", prof.extrados)
    h2, c2 = _curve_columns("wall", prof.wall)
    if mass_flow is not None:
        meta["particle_mass_flow_kg_s"] = _fmt(mass_flow)
        for c, prefix in ((prof.extrados, "extrados"), (prof.wall, "wall")):
            h2.append(f"{prefix}_penetration_per_mass_m_kg")
            c2.append(c.rate / mass_flow)
    write_csv(os.path.join(out_dir, "wear_vs_angle.csv"),
              ["theta_lo_deg", "theta_hi_deg", "theta_mid_deg"] + h1 + h2,
              [e[:-1], e[1:], prof.extrados.mid] + c1 + c2, meta)

    legs, lo, hi, mid, cols = [], [], [], [], None
    for name, c, ce in (("inlet", prof.inlet, prof.inlet_extrados),
                        ("outlet", prof.outlet, prof.outlet_extrados)):
        legs += [name] * len(c.rate)
        lo.append(c.edges[:-1]), hi.append(c.edges[1:]), mid.append(c.mid)
        hx, cx = _curve_columns("extrados", ce)
        hw, cw = _curve_columns("wall", c)
        part = cx + cw
        cols = part if cols is None else [np.concatenate([a, b]) for a, b in zip(cols, part)]
    write_csv(os.path.join(out_dir, "wear_legs.csv"),
              ["leg", "s_lo_m", "s_hi_m", "s_mid_m"] + hx + hw,
              [legs, np.concatenate(lo), np.concatenate(hi), np.concatenate(mid)] + cols,
              dict(meta, s_m="inlet: negative distance before the bend start; "
                   "outlet: distance after the bend end"))

    te, pe = prof.map_theta_edges, prof.map_phi_edges
    ti, pj = np.meshgrid(np.arange(len(te) - 1), np.arange(len(pe) - 1), indexing="ij")
    ti, pj = ti.ravel(), pj.ravel()
    write_csv(os.path.join(out_dir, "wall_map.csv"),
              ["theta_lo_deg", "theta_hi_deg", "phi_lo_deg", "phi_hi_deg", "area_m2", "W_m3",
               "rate_m_s", "mass_rate_kg_m2_s"],
              [te[ti], te[ti + 1], pe[pj], pe[pj + 1], prof.map_area.ravel(), prof.map_W.ravel(),
               prof.map_rate.ravel(), prof.map_rate.ravel() * prof.wall_density],
              dict(meta, phi="0 = extrados, +-180 = intrados, > 0 on the bend-plane normal side"))

    rho = prof.wall_density
    write_csv(os.path.join(out_dir, "peaks.csv"),
              ["rank", "theta_deg", "rate_m_s", "mass_rate_kg_m2_s", "smoothed_rate_m_s",
               "prominence_m_s"],
              [[p.rank for p in found], [p.x for p in found], [p.value for p in found],
               [p.value * rho for p in found], [p.smoothed for p in found],
               [p.prominence for p in found]], meta)

    png = lambda name: os.path.join(out_dir, name)
    plotting.plot_wear_curve(prof, found, bend.angle_deg, png("wear_vs_angle.png"), title)
    plotting.plot_along_pipe(prof, bend.angle_deg, png("wear_along_pipe.png"), title)
    plotting.plot_wall_map(prof, os.path.join(out_dir, "wall_map.png"), title)
    if mass_flow is not None:
        plotting.plot_wear_curve(prof, found, bend.angle_deg, png("wear_per_mass_vs_angle.png"),
                                 title or f"penetration per particle mass ({mass_flow:g} kg/s "
                                 "of particles)", scale=1.0 / mass_flow,
                                 ylabel="penetration per particle mass (m/kg)", mass_axis=False)

    jnum = lambda v: None if v is None or (isinstance(v, float) and math.isnan(v)) else v
    summary = {
        "source": wear.source,
        "window_s": prof.duration, "window_start_s": wear.window_start,
        "window_end_s": wear.window_end, "sub_windows": prof.extrados.n_windows,
        "wall_density_kg_m3": jnum(rho),
        "total_wear_rate_m3_s": prof.total_volume_rate,
        "total_wear_rate_sem_m3_s": jnum(prof.total_volume_rate_sem),
        "total_wear_rate_kg_s": jnum(prof.total_mass_rate),
        "bend_wear_rate_m3_s": prof.bend_volume_rate,
        "bend_wear_rate_kg_s": jnum(prof.bend_mass_rate),
        "triangles": prof.n_triangles, "bend_triangles": prof.n_bend_triangles,
        "impacts": prof.total_impacts,
        "particle_mass_flow_kg_s": mass_flow,
        "options": {"bin_deg": prof.bin_deg, "extrados_band_deg": prof.band_deg,
                    "phi_bin_deg": prof.phi_bin_deg, "leg_bin_m": prof.leg_bin_m},
        "peaks": [{"rank": p.rank, "theta_deg": p.x, "rate_m_s": p.value,
                   "mass_rate_kg_m2_s": jnum(p.value * rho), "prominence_m_s": p.prominence}
                  for p in found],
    }
    with open(os.path.join(out_dir, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    return summary


def hot_spot_place(bend, wear, hot):
    """Where triangle `hot` of the wear is: part, triangle id, centroid, circumferential angle and
    the bend angle (in the bend) or the leg position (on a leg); {} for no hot spot."""
    if hot < 0:
        return {}
    loc = bend.locate(wear.centroid[hot:hot + 1])
    part = PART_NAMES[int(loc.part[0])]
    where = {"part": part, "triangle": int(wear.tri[hot]),
             "centroid_m": [float(v) for v in wear.centroid[hot]],
             "circumferential_angle_deg": float(loc.circumferential_angle_deg[0])}
    if part == "bend":
        where["bend_angle_deg"] = float(loc.bend_angle_deg[0])
    else:
        where["axial_m"] = float(loc.axial_m[0])
    return where


def _num(v):
    return float(v) if v is not None and np.isfinite(v) else None


def write_wall_life(wear, subs, bend, out_dir, thickness_m, allowed_loss=DEFAULT_ALLOWED_LOSS,
                    patch_radius_m=DEFAULT_PATCH_RADIUS_M, mass_scale=1.0, calibrated=False,
                    wall_stl=None, patch_radii_m=PATCH_RADII_M):
    """wall_life.json (shortest life, lower bound, where, settings, the life at other patch
    radii), wall_life.csv (every patch's life) and the life map (wall_life_map.png, and
    wall_life.vtk on the wall mesh wall_stl) from the run's sub-windows; returns the JSON dict."""
    batches = subs if subs else [wear]
    durations = np.array([b.duration for b in batches])
    # Sub-windows end on time steps, so equal ones differ by up to a step (~1e-5 relative).
    if np.ptp(durations) > 1e-3 * durations.max():
        raise PostError("wall life: the sub-windows differ in length "
                        f"({durations.min():.6g} to {durations.max():.6g} s); give equal ones")
    W = np.array([b.W for b in batches])
    kw = dict(allowed_loss=allowed_loss, mass_scale=mass_scale, impacts=wear.impacts,
              calibrated=calibrated)
    radii = list(patch_radii_m) + ([] if patch_radius_m in patch_radii_m else [patch_radius_m])
    patch = dict(zip(radii, patches_for(wear.centroid, radii)))
    res = wall_life(wear.centroid, wear.area, W, float(durations.mean()), thickness_m,
                    patch_radius_m=patch_radius_m, patch=patch[patch_radius_m], **kw)
    kind = ("absolute (calibrated flow pressure)" if calibrated else
            "relative (uncalibrated: SIEM scales with 1/p, p assumed)")
    sweep = []
    for r in patch_radii_m:
        o = res if r == patch_radius_m else wall_life(
            wear.centroid, wear.area, W, float(durations.mean()), thickness_m, patch_radius_m=r,
            replicates=0, patch=patch[r], **kw)
        sweep.append({"patch_radius_m": r, "life_s": _num(o.life_s),
                      "hot_rate_m_s": _num(o.hot_rate_m_s), "hot_rel_se": _num(o.hot_rel_se),
                      "refused": o.refused})
    out = {"life_s": _num(res.life_s), "lower_bound_s": _num(res.lower_bound_s), "kind": kind,
           "refused": res.refused, "hot_spot": hot_spot_place(bend, wear, res.hot_spot),
           "hot_rate_m_s": _num(res.hot_rate_m_s),
           "hot_rel_se": _num(res.hot_rel_se), "hot_impacts": _num(res.hot_impacts),
           "assumes": "constant wear rate (no change of the wall's shape as it wears), the same "
                      "flow for the whole life",
           "settings": res.settings, "patch_size_sweep": sweep}
    os.makedirs(out_dir, exist_ok=True)
    loc = bend.locate(wear.centroid)
    write_csv(os.path.join(out_dir, "wall_life.csv"),
              ["tri", "cx_m", "cy_m", "cz_m", "bend_angle_deg", "circumferential_angle_deg",
               "patch_rate_m_s", "patch_life_s"],
              [wear.tri, wear.centroid[:, 0], wear.centroid[:, 1], wear.centroid[:, 2],
               np.where(loc.part == BEND, loc.bend_angle_deg, np.nan),
               loc.circumferential_angle_deg, res.patch_rate_m_s,
               np.where(np.isfinite(res.patch_life_s), res.patch_life_s, np.nan)],
              meta={"kind": kind, "thickness_m": thickness_m, "allowed_loss": allowed_loss,
                    "patch_radius_m": patch_radius_m, "mass_scale": mass_scale,
                    "note": "patch_life_s is NaN where the patch has no wear"})
    # The map is an extra: a run whose wall mesh cannot be matched still gets its life.
    try:
        maps = write_life_map(out_dir, bend, wear, res, wall_stl,
                              label=f"patch life (s, {kind.split(' ')[0]})")
        out["map"] = {k: os.path.basename(v) for k, v in maps.items()}
        if wall_stl is None and maps:
            out["map"]["vtk_note"] = "no wall mesh given: no wall_life.vtk"
    except PostError as e:
        out["map"] = {"note": f"not drawn: {e}"}
    with open(os.path.join(out_dir, "wall_life.json"), "w", encoding="utf-8") as f:
        json.dump(out, f, indent=2)
        f.write("\n")
    return out


def case_wear_files(case_dir):
    files = sorted(glob.glob(os.path.join(case_dir, CASE_WEAR_GLOB)))
    if not files:
        raise PostError(f"{case_dir}: no wear files {CASE_WEAR_GLOB} (run the dem stage first)")
    return files


def read_any(paths, skip_empty_windows=False, vtk_field=None, vtk_kind="depth", window=None):
    """Wear CSV files of one run, or one LIGGGHTS VTK mesh dump: (total, sub_windows)."""
    vtks = [p for p in paths if str(p).endswith(".vtk")]
    if not vtks:
        if vtk_field or window:
            raise PostError("--vtk-field/--window apply to a VTK dump (*.vtk) only")
        return read_run(paths, skip_empty_windows)
    if len(paths) != 1:
        raise PostError(f"give one VTK dump per run, not {len(paths)} files ({', '.join(paths)})")
    if not vtk_field:
        raise PostError(f"{paths[0]}: --vtk-field NAME is required for a VTK dump")
    return read_vtk_dump(paths[0], vtk_field, vtk_kind, window), []


def post_files(wear_files, bend_json, out_dir, skip_empty_windows=False,
               bin_deg=binning.DEFAULT_BIN_DEG, band_deg=binning.DEFAULT_BAND_DEG,
               phi_bin_deg=binning.DEFAULT_PHI_BIN_DEG, leg_bin_m=None,
               n_peaks=peakmod.DEFAULT_N_PEAKS,
               peak_separation_deg=peakmod.DEFAULT_MIN_SEPARATION_DEG,
               peak_prominence=peakmod.DEFAULT_MIN_PROMINENCE, title="", vtk_field=None,
               vtk_kind="depth", window=None, wall_density=None, mass_flow=None,
               wall_thickness=None, allowed_loss=DEFAULT_ALLOWED_LOSS,
               patch_radius=DEFAULT_PATCH_RADIUS_M, life_mass_scale=1.0, calibrated=False,
               life_optional=False, wall_stl=None):
    """Post-process given wear files on a given bend; returns the summary dict.

    A single `.vtk` input is a LIGGGHTS mesh dump: vtk_field names its per-triangle field,
    vtk_kind says how to read it (erodem.post.vtkdump) and window = (start_s, end_s) is the time
    over which it accumulated. wall_density (kg/m3) overrides the files' value. mass_flow
    (kg/s of particles) adds penetration per particle mass (m/kg). wall_stl: the wall mesh
    (STL, triangle order = the wear files' tri) for the life map's VTK field.
    """
    if mass_flow is not None and not (mass_flow > 0 and math.isfinite(mass_flow)):
        raise PostError(f"particle mass flow = {mass_flow} kg/s must be positive")
    if not (isinstance(n_peaks, int) and n_peaks >= 1):
        raise PostError(f"number of peaks = {n_peaks} must be an integer >= 1")
    if not peak_separation_deg >= 0:
        raise PostError(f"peak separation = {peak_separation_deg} deg must be >= 0")
    if not 0 <= peak_prominence < 1:
        raise PostError(f"peak prominence = {peak_prominence} must be a fraction in [0, 1)")
    bend = BendGeometry.from_json(bend_json)
    wear, subs = read_any(wear_files, skip_empty_windows, vtk_field, vtk_kind, window)
    if wall_density is not None:
        if not wall_density > 0:
            raise PostError(f"wall density = {wall_density} kg/m3 must be positive")
        wear.wall_density = float(wall_density)
        for sub in subs:
            sub.wall_density = float(wall_density)
    prof = binning.profile(wear, bend, subs, bin_deg=bin_deg, band_deg=band_deg,
                           phi_bin_deg=phi_bin_deg, leg_bin_m=leg_bin_m)
    found = peakmod.find_peaks(prof.extrados.mid, prof.extrados.rate, n=n_peaks,
                               min_separation=peak_separation_deg, min_prominence=peak_prominence)
    summary = write_outputs(prof, found, bend, wear, out_dir, title, mass_flow)
    if wall_thickness is not None:
        try:
            summary["wall_life"] = write_wall_life(wear, subs, bend, out_dir, wall_thickness,
                                                   allowed_loss, patch_radius, life_mass_scale,
                                                   calibrated, wall_stl)
        except PostError as e:
            # The post stage asks for a life on every run; a run that cannot give one (no wear,
            # unequal sub-windows) says why instead of failing the stage's other outputs.
            if not life_optional:
                raise
            summary["wall_life"] = {"refused": str(e), "life_s": None, "lower_bound_s": None}
    return summary


def post_case(case_dir, wear_files=None, bend_json=None, out_dir=None, **options):
    """The `post` stage of a case: CASE/geometry/bend.json + CASE/dem/wear_*.csv -> CASE/post/."""
    case_dir = str(case_dir)
    if not os.path.isdir(case_dir):
        raise PostError(f"{case_dir}: not a case directory")
    stl = os.path.join(case_dir, CASE_WALL_STL)
    if "wall_stl" not in options and not wear_files and os.path.isfile(stl):
        options["wall_stl"] = stl
    return post_files(wear_files or case_wear_files(case_dir),
                      bend_json or os.path.join(case_dir, CASE_BEND),
                      out_dir or os.path.join(case_dir, CASE_POST),
                      skip_empty_windows=not wear_files, **options)


def add_binning_options(p):
    p.add_argument("--bin-deg", type=float, default=binning.DEFAULT_BIN_DEG,
                   help="bend-angle bin width, deg (default %(default)s)")
    p.add_argument("--band-deg", type=float, default=binning.DEFAULT_BAND_DEG,
                   help="full width of the extrados band: triangles with |phi| <= band/2 "
                        "(default %(default)s deg)")
    p.add_argument("--bend", metavar="BEND_JSON",
                   help="bend description (default: CASE/geometry/bend.json)")


def summary_text(s):
    lines = [f"window {s['window_s']:.6g} s ({s['sub_windows']} sub-window(s)), "
             f"{s['triangles']} triangles ({s['bend_triangles']} in the bend)",
             f"total wear rate {s['total_wear_rate_m3_s']:.4e} m3/s"
             + (f" = {s['total_wear_rate_kg_s']:.4e} kg/s" if s["total_wear_rate_kg_s"] is not None
                else " (no wall density: no kg/s)")
             + f"; bend only {s['bend_wear_rate_m3_s']:.4e} m3/s"]
    for p in s["peaks"]:
        lines.append(f"peak {p['rank']}: theta = {p['theta_deg']:.1f} deg, "
                     f"extrados rate = {p['rate_m_s']:.4e} m/s")
    if not s["peaks"]:
        lines.append("no extrados peak (no wear in the band)")
    life = s.get("wall_life")
    if life:
        if life["refused"]:
            lines.append(f"wall life: none ({life['refused']})")
        else:
            h = life["hot_spot"]
            at = (f"theta = {h['bend_angle_deg']:.1f} deg" if "bend_angle_deg" in h
                  else f"{h['part']} at {h['axial_m']:.3g} m")
            lines.append(f"wall life ({life['kind'].split(' ')[0]}): {life['life_s']:.4g} s, "
                         f"lower bound {life['lower_bound_s']:.4g} s, at {at}, "
                         f"phi = {h['circumferential_angle_deg']:.1f} deg")
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(
        prog="erodem-post",
        description="Wear of one run against bend angle (extrados band and whole circumference), "
                    "along the legs, unrolled wall map, total wear rate and the three largest "
                    "extrados peaks. Writes CSV (units in headers), PNG and summary.json.")
    p.add_argument("inputs", nargs="+", metavar="CASE_DIR|WEAR_CSV",
                   help="a case directory (reads dem/wear_*.csv, writes post/) or wear CSV files "
                        "of one run (several: sub-windows or meshes, see docs/post.md)")
    add_binning_options(p)
    p.add_argument("--out", help="output directory (default CASE/post, or ./post for files)")
    p.add_argument("--phi-bin-deg", type=float, default=binning.DEFAULT_PHI_BIN_DEG,
                   help="circumferential bin of the wall map, deg (default %(default)s)")
    p.add_argument("--leg-bin-m", type=float, default=None,
                   help="bin length on the straight legs, m (default: the pipe diameter)")
    p.add_argument("--peaks", type=int, default=peakmod.DEFAULT_N_PEAKS,
                   help="number of peaks to report (default %(default)s)")
    p.add_argument("--peak-separation-deg", type=float,
                   default=peakmod.DEFAULT_MIN_SEPARATION_DEG,
                   help="minimum distance between peaks, deg (default %(default)s)")
    p.add_argument("--peak-prominence", type=float, default=peakmod.DEFAULT_MIN_PROMINENCE,
                   help="minimum prominence as a fraction of the curve's maximum "
                        "(default %(default)s)")
    p.add_argument("--wall-density", type=float, default=None,
                   help="wall density, kg/m3, overriding the wear files' value (for kg rates)")
    p.add_argument("--mass-flow", type=float, default=None, metavar="KG_S",
                   help="particle mass flow, kg/s: adds penetration per particle mass (m/kg) "
                        "columns and wear_per_mass_vs_angle.png (elbow validation)")
    p.add_argument("--vtk-field", metavar="NAME",
                   help="for a LIGGGHTS `dump mesh/gran/VTK` file: the per-triangle field to "
                        "bin (e.g. wear for `wear finnie`, siem_volume)")
    p.add_argument("--vtk-kind", choices=VTK_KINDS, default="depth",
                   help="the VTK field is a depth in m (W = value x area) or a volume in m3 "
                        "(default %(default)s)")
    p.add_argument("--window", type=float, nargs=2, metavar=("START_S", "END_S"),
                   help="accumulation window of a VTK dump, s")
    p.add_argument("--wall-thickness", type=float, default=None, metavar="M",
                   help="wall thickness, m: adds the remaining wall life (wall_life.json/.csv)")
    p.add_argument("--allowed-loss", type=float, default=DEFAULT_ALLOWED_LOSS, metavar="F",
                   help="fraction of the thickness that may be lost (default %(default)s)")
    p.add_argument("--patch-radius", type=float, default=DEFAULT_PATCH_RADIUS_M, metavar="M",
                   help="radius of the patch the penetration rate is averaged over, m "
                        "(default %(default)s)")
    p.add_argument("--life-mass-scale", type=float, default=1.0, metavar="S",
                   help="particle mass flow the life is wanted at over the run's (default 1)")
    p.add_argument("--wall-stl", metavar="STL", default=None,
                   help="wall mesh (ASCII STL, the wear files' triangle order) for the life "
                        "map's VTK field wall_life.vtk (default for a case: geometry/wall.stl)")
    p.add_argument("--calibrated", action="store_true",
                   help="the run's flow pressure p is calibrated: an absolute life (otherwise "
                        "it is labelled relative)")
    p.add_argument("--title", default="", help="title of the figures")
    p.add_argument("-q", "--quiet", action="store_true", help="do not print the summary")
    a = p.parse_args(argv)
    opts = dict(bin_deg=a.bin_deg, band_deg=a.band_deg, phi_bin_deg=a.phi_bin_deg,
                leg_bin_m=a.leg_bin_m, n_peaks=a.peaks, peak_separation_deg=a.peak_separation_deg,
                peak_prominence=a.peak_prominence, title=a.title, vtk_field=a.vtk_field,
                vtk_kind=a.vtk_kind, window=a.window, wall_density=a.wall_density,
                mass_flow=a.mass_flow, wall_thickness=a.wall_thickness,
                allowed_loss=a.allowed_loss, patch_radius=a.patch_radius,
                life_mass_scale=a.life_mass_scale, calibrated=a.calibrated)
    if a.wall_stl:
        opts["wall_stl"] = a.wall_stl
    try:
        if len(a.inputs) == 1 and os.path.isdir(a.inputs[0]):
            s = post_case(a.inputs[0], bend_json=a.bend, out_dir=a.out, **opts)
            out = a.out or os.path.join(a.inputs[0], CASE_POST)
        else:
            if not a.bend:
                raise PostError("--bend BEND_JSON is required when wear files are given")
            out = a.out or "post"
            s = post_files(a.inputs, a.bend, out, **opts)
    except InputError as e:
        print(f"erodem-post: error: {e}", file=sys.stderr)
        return 2
    if not a.quiet:
        print(summary_text(s))
        print(f"outputs in {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
