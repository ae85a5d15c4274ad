#!/usr/bin/python3
"""What bounds a multirate stepper's gain (issue 12, first step), from a fixed-step run's particle
dumps: how much of the particles' time is spent where a contact could start within a long step, and
how often particles touch each other.

  near_wall_fraction.py CASE_DIR [--steps "1e-6 3e-6 1e-5 3e-5 1e-4"] [--accel A] [--json OUT]

CASE_DIR: a case whose dem stage ran with `dem.particle_dump_interval` > 0 (dem/particles_*.txt,
dumped in the wear window only, i.e. with the flow through the bend established).

For every dumped (particle, time) sample:
  gap   = (distance of the centre from the wall mesh geometry/wall.stl) - r   (surface gap, m)
The faceted wall lies up to ~0.15 mm inside the circle of diameter D on the default mesh (chord
sag around and along the bend), twice the 150 um grain's radius, so the gap is measured to the
facets themselves: exactly for samples whose axis-based gap is below 3 mm (the facet among the 24
nearest facet centroids), and from the axis (minus that sag bound) for the others, which no long
step evaluated here can reach.
  reach(Dt) = |v| Dt + a_max Dt^2 / 2                              (farthest the surface can move)
(or, sharper, with the approach speed towards the nearest facet in place of |v| plus the closing
of a straight path on the concave wall, v_t^2 Dt^2 / D). A long step Dt is safe for the sample
only if gap > reach(Dt): otherwise a contact could begin
inside it and the particle must be sub-stepped at the contact step dt_c. The samples are uniform in
time, so the fraction f(Dt) of samples not safe is the fraction of particle-time that needs small
steps. Particle-steps of a fixed-step run per particle-second: 1/dt_c; of a multirate run:
f/dt_c + (1 - f)/Dt; the ratio is the bound on the particle-step gain, printed per Dt.
|v| bounds the normal approach speed (conservative); a_max bounds the acceleration (gas drag,
gravity, lift; default 2000 m/s^2; the 150 um grain's drag acceleration at 30 m/s slip is about
1,400 m/s^2 by Schiller-Naumann: pass a larger bound for smaller grains).

Particle-particle contacts: two samples of one dump overlap when their centres are closer than
r_i + r_j; the fraction of particle-time in a p-p contact divided by the p-p contact time gives
collisions per particle-second (t_c = pi sqrt(m_eff / k_n), m_eff = m/2, dem.kn of the case).
With no sample in contact, the 95 % upper bound 3/N (N samples) is printed instead. In a dilute
flow the p-p rate per particle scales with the number concentration, i.e. with the feed.
"""
import argparse
import glob
import json
import math
import os
import sys
import tomllib

import numpy as np

from erodem_gas.bend import BendGeometry
from erodem_gas.polymesh import read_stl_vertices


def read_dump(path):
    """LIGGGHTS `dump custom ... id x y z vx vy vz radius` text: (step, array N x 8)."""
    with open(path) as f:
        lines = f.read().splitlines()
    step = int(lines[1])
    n = int(lines[3])
    head = lines[8].split()[2:]
    want = ["id", "x", "y", "z", "vx", "vy", "vz", "radius"]
    if head[:8] != want:
        raise SystemExit(f"{path}: columns {head}, expected {want} (the dem stage's particle dump)")
    rows = lines[9:9 + n]
    if len(rows) < n or any(len(r.split()) != 8 for r in rows):
        return step, None  # truncated (a run stopped while writing it)
    data = np.loadtxt(rows, ndmin=2) if n else np.zeros((0, 8))
    return step, data


def axis_distance(geo, p):
    """Distance of points from the pipe axis (bend arc and straight legs), m."""
    rel = p - geo.centre
    a, b, g = rel @ geo.e0, rel @ geo.t0, rel @ geo.n
    theta = np.degrees(np.arctan2(b, a)) % 360.0
    in_bend = theta <= geo.angle_deg
    d_bend = np.hypot(np.hypot(a, b) - geo.radius, g)
    u_in = np.minimum((p - geo.start) @ geo.t0, 0.0)
    d_in = np.linalg.norm(p - geo.start - u_in[:, None] * geo.t0, axis=1)
    u_out = np.maximum((p - geo.end) @ geo.t_end, 0.0)
    d_out = np.linalg.norm(p - geo.end - u_out[:, None] * geo.t_end, axis=1)
    return np.where(in_bend, d_bend, np.minimum(d_in, d_out))


def point_triangle_distance(p, a, b, c):
    """Distance from points p (M x 3) to triangles (M x K x 3 vertices a, b, c, broadcast)."""
    ab, ac = b - a, c - a
    n = np.cross(ab, ac)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    q = p[:, None, :]
    d_plane = np.abs(np.sum((q - a) * n, axis=-1))
    # barycentric coordinates of the projection
    ap = q - a
    d00, d01, d11 = np.sum(ab * ab, -1), np.sum(ab * ac, -1), np.sum(ac * ac, -1)
    d20, d21 = np.sum(ap * ab, -1), np.sum(ap * ac, -1)
    den = d00 * d11 - d01 * d01
    v = (d11 * d20 - d01 * d21) / den
    w = (d00 * d21 - d01 * d20) / den
    inside = (v >= 0) & (w >= 0) & (v + w <= 1)

    def seg(a0, a1):
        e = a1 - a0
        t = np.clip(np.sum((q - a0) * e, -1) / np.sum(e * e, -1), 0.0, 1.0)
        return np.linalg.norm(q - (a0 + t[..., None] * e), axis=-1)

    d_edge = np.minimum(np.minimum(seg(a, b), seg(b, c)), seg(c, a))
    return np.where(inside, d_plane, d_edge), n


class WallDistance:
    """Distance of points from a triangulated wall: exact against the 24 nearest facet centroids."""

    def __init__(self, vertices):
        self.tri = vertices.reshape(-1, 3, 3)
        self.centroid = self.tri.mean(axis=1)

    def __call__(self, p, k=24):
        """(distance, unit normal of the nearest facet turned towards the point)."""
        dist = np.empty(len(p))
        normal = np.empty((len(p), 3))
        for lo in range(0, len(p), 256):
            q = p[lo:lo + 256]
            d2 = ((q[:, None, :] - self.centroid[None, :, :]) ** 2).sum(-1)
            near = np.argpartition(d2, k, axis=1)[:, :k]
            t = self.tri[near]
            d, n = point_triangle_distance(q, t[..., 0, :], t[..., 1, :], t[..., 2, :])
            best = d.argmin(axis=1)
            rows = np.arange(len(q))
            dist[lo:lo + 256] = d[rows, best]
            nb = n[rows, best]
            side = np.sign(np.sum((q - t[rows, best, 0, :]) * nb, axis=1))
            normal[lo:lo + 256] = nb * np.where(side == 0, 1.0, side)[:, None]
        return dist, normal


def pp_contacts(x, r):
    """Number of particles of one snapshot that overlap another (brute force, N ~ 1e3)."""
    n = len(x)
    if n < 2:
        return 0
    touching = np.zeros(n, dtype=bool)
    for lo in range(0, n, 512):
        d = np.linalg.norm(x[lo:lo + 512, None, :] - x[None, :, :], axis=2)
        d[np.arange(min(512, n - lo)), np.arange(lo, min(lo + 512, n))] = np.inf
        touching[lo:lo + 512] = (d < (r[lo:lo + 512, None] + r[None, :])).any(axis=1)
    return int(touching.sum())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case")
    ap.add_argument("--steps", default="1e-6 3e-6 1e-5 3e-5 1e-4",
                    help="long steps Dt to evaluate, s (space-separated)")
    ap.add_argument("--accel", type=float, default=2000.0, help="a_max, m/s^2")
    ap.add_argument("--json", help="also write the figures to this file")
    args = ap.parse_args(argv)

    case = args.case
    with open(os.path.join(case, "case.toml"), "rb") as f:
        cfg = tomllib.load(f)
    geo = BendGeometry.from_json(os.path.join(case, "geometry", "bend.json"))
    diameter = cfg["geometry"]["diameter"]
    wall = WallDistance(read_stl_vertices(os.path.join(case, "geometry", "wall.stl")))
    sag = 0.0005  # m, more than the facets' sag inside the circle on any mesh of the templates
    rho_p = cfg["particles"]["density"]
    kn = cfg["dem"]["kn"]
    files = sorted(glob.glob(os.path.join(case, "dem", "particles_*.txt")),
                   key=lambda s: int(s.rsplit("_", 1)[1].split(".")[0]))
    if not files:
        sys.exit(f"{case}/dem: no particles_*.txt (run the dem stage with "
                 "dem.particle_dump_interval > 0)")
    steps = [float(s) for s in args.steps.split()]

    gaps, speeds, radii, approaches, tangentials = [], [], [], [], []
    pp_samples = 0
    n_samples = 0
    for path in files:
        _, d = read_dump(path)
        if d is None:
            print(f"{path}: truncated, skipped", file=sys.stderr)
            continue
        if len(d) == 0:
            continue
        x, v, r = d[:, 1:4], d[:, 4:7], d[:, 7]
        gap = 0.5 * diameter - sag - axis_distance(geo, x) - r
        close = gap < 0.003
        dist, normal = wall(x[close])
        gap[close] = dist - r[close]
        speed = np.linalg.norm(v, axis=1)
        # approach speed towards the nearest facet, and the tangential speed; far samples: |v|
        approach = speed.copy()
        tangential = np.zeros(len(d))
        vn = np.sum(v[close] * normal, axis=1)
        approach[close] = np.maximum(-vn, 0.0)
        tangential[close] = np.sqrt(np.maximum(speed[close] ** 2 - vn * vn, 0.0))
        gaps.append(gap)
        speeds.append(speed)
        approaches.append(approach)
        tangentials.append(tangential)
        radii.append(r)
        pp_samples += pp_contacts(x, r)
        n_samples += len(d)
    gap = np.concatenate(gaps)
    speed = np.concatenate(speeds)
    approach = np.concatenate(approaches)
    tangential = np.concatenate(tangentials)
    r = np.concatenate(radii)
    r_mean = float(r.mean())
    m = rho_p * 4.0 / 3.0 * math.pi * r_mean ** 3
    t_c_wall = math.pi * math.sqrt(m / kn)
    t_c_pp = math.pi * math.sqrt(0.5 * m / kn)
    dt_c = t_c_wall / cfg["dem"].get("steps_per_contact", 50)

    rows = []
    for dt in steps:
        reach = speed * dt + 0.5 * args.accel * dt * dt
        f = float(np.mean(gap <= reach))
        # normal-approach bound: the gap closes at most by the approach speed, the acceleration
        # bound and the wall's curvature (a straight path meets a concave wall of radius D/2)
        reach_n = (approach * dt
                   + 0.5 * (args.accel + tangential ** 2 / (0.5 * diameter)) * dt * dt)
        fn = float(np.mean(gap <= reach_n))
        rows.append({"long_step_s": dt,
                     "speed_bound": {"fraction_needing_contact_steps": f,
                                     "particle_step_gain_bound": 1.0 / (f + (1.0 - f) * dt_c / dt)},
                     "approach_bound": {"fraction_needing_contact_steps": fn,
                                        "particle_step_gain_bound":
                                            1.0 / (fn + (1.0 - fn) * dt_c / dt)}})
    in_contact = float(np.mean(gap <= 0.0))
    pp_fraction = pp_samples / n_samples
    pp_bound = pp_samples == 0
    if pp_bound:
        pp_fraction = 3.0 / n_samples  # 95 % upper bound with no event among n_samples
    result = {
        "case": os.path.basename(os.path.abspath(case)),
        "dumps": len(files), "samples": n_samples,
        "contact_step_s": dt_c, "wall_contact_time_s": t_c_wall, "pp_contact_time_s": t_c_pp,
        "a_max_m_s2": args.accel,
        "fraction_in_wall_contact": in_contact,
        "fraction_in_pp_contact": pp_fraction,
        "pp_is_upper_bound": pp_bound,
        "pp_collisions_per_particle_second": pp_fraction / t_c_pp,
        "gap_quantiles_m": {q: float(np.quantile(gap, q)) for q in (0.01, 0.05, 0.1, 0.5)},
        "long_steps": rows,
    }
    print(f"{case}: {n_samples} particle samples from {len(files)} dumps; "
          f"contact step dt_c = {dt_c:.3g} s (t_c wall {t_c_wall:.3g} s)")
    print(f"  in wall contact: {100 * in_contact:.3f} % of particle-time; "
          f"in p-p contact: {'< ' if pp_bound else ''}{100 * pp_fraction:.4f} % "
          f"= {'< ' if pp_bound else ''}{pp_fraction / t_c_pp:.3g} p-p collisions per "
          f"particle-second")
    print("  reach over a long step Dt bounded by |v| Dt + a Dt^2/2 (speed) or by the approach "
          "speed to the nearest facet + a and wall curvature (approach):")
    print(f"  {'Dt (s)':>8} {'speed: needs dt_c (%)':>22} {'gain <=':>8} "
          f"{'approach: needs dt_c (%)':>25} {'gain <=':>8}")
    for row in rows:
        sb, ab = row["speed_bound"], row["approach_bound"]
        print(f"  {row['long_step_s']:8.3g} {100 * sb['fraction_needing_contact_steps']:22.3f} "
              f"{sb['particle_step_gain_bound']:8.1f} "
              f"{100 * ab['fraction_needing_contact_steps']:25.3f} "
              f"{ab['particle_step_gain_bound']:8.1f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
