"""A synthetic study for the erodem-report tests: case directories whose wear is known exactly.

Each run's extrados (|phi| < 15 deg) penetration rate is a sum of Gaussian zones in the bend
angle theta plus a background on the whole wall,
    rate_k(theta) = bg * f_k + sum_z h_z * g_z[k] * exp(-(theta - mu_z)^2 / (2 sigma_z^2))   (m/s)
in sub-window k (k = 0..3, each of length DT), evaluated at the centre of the fixture mesh cell
(tests/post/fixtures.py: 3-deg cells, so every 3-deg bin holds one value). The wear files are
cumulative from the window start, as `fix wear/siem` writes them: file k holds
W = sum_{j<=k} rate_j * area * DT. The expected zone peaks, totals, standard errors and
half-window changes then follow from these formulas alone (the tests compute them directly).
"""

import json
import math
import os

import numpy as np

import fixtures as fx

DT = 0.025            # s, length of each sub-window
T0 = 0.1              # s, window start
N_SUB = 4
RHO = 2700.0
BG = 1e-11            # m/s, background rate on the whole wall (bend and legs)
_MESH = {}


def mesh(bend):
    key = json.dumps(bend, sort_keys=True)
    if key not in _MESH:
        m = fx.wall_mesh(bend, n_theta=60, n_phi=24, n_leg=3)
        c, n, a = fx.triangle_props(m["vertices"])
        _MESH[key] = (m, c, n, a)
    return _MESH[key]


def gauss(theta, mu, sigma):
    return np.exp(-0.5 * ((np.asarray(theta, float) - mu) / sigma) ** 2)


def extrados_rate(theta, zones, k=None, factors=None, bg=BG):
    """Known extrados rate at theta (deg): zones = [(mu, h, sigma)]; k = sub-window with
    per-zone factor lists factors[z][k] (None: all 1, the mean over the window when the
    factors average to 1)."""
    r = np.full(np.shape(theta), bg * (1.0 if k is None else factors["bg"][k]))
    for z, (mu, h, sig) in enumerate(zones):
        f = 1.0 if k is None else factors[z][k]
        r = r + h * f * gauss(theta, mu, sig)
    return r


def flat_factors(zones, wobble=0.03):
    f = [1 - wobble, 1 + wobble, 1 - wobble, 1 + wobble]
    return {"bg": f, **{z: f for z in range(len(zones))}}


def write_case(case_dir, zones, factors=None, scale=1.0, bg=BG, elapsed=100.0, steps=1000,
               dt=1e-6, ranks=2,
               inflight=(0, 100, 200, 300), inserted=400):
    """One run's case directory (bend.json, 4 cumulative wear files, logs, log.dem).
    zones and bg are rates at the paper's mass flow; the files hold them divided by scale
    (the run's rate_scale: a run fed `scale` times less)."""
    factors = factors or flat_factors(zones)
    bend = fx.default_bend(L_in=0.123, L_out=0.123)
    for sub in ("geometry", "dem", "logs"):
        os.makedirs(os.path.join(case_dir, sub), exist_ok=True)
    fx.write_bend_json(os.path.join(case_dir, "geometry", "bend.json"), bend)
    m, c, n, a = mesh(bend)
    on_bend = m["part"] == "bend"
    extr = on_bend & (np.abs(m["phi_deg"]) < 15)
    W = np.zeros(len(a))
    for k in range(N_SUB):
        rate = np.full(len(a), bg * factors["bg"][k])
        rate[extr] = extrados_rate(m["coord"][extr], zones, k, factors, bg)
        W = W + rate / scale * a * DT
        fx.write_wear_csv(os.path.join(case_dir, "dem", f"wear_{1000 * (k + 1)}.csv"), c, n, a,
                          W, t0=T0, t1=T0 + (k + 1) * DT, rho=RHO)
    # A dump before the window began: must be skipped (docs/post.md).
    fx.write_wear_csv(os.path.join(case_dir, "dem", "wear_0.csv"), c, n, a, 0 * W, t0=T0, t1=T0,
                      rho=RHO)
    with open(os.path.join(case_dir, "logs", "dem.json"), "w") as f:
        json.dump({"stage": "dem", "elapsed_s": elapsed, "steps": steps, "dt_s": dt,
                   "ranks": ranks}, f)
    with open(os.path.join(case_dir, "logs", "post.json"), "w") as f:
        json.dump({"stage": "post", "elapsed_s": 1.5}, f)
    with open(os.path.join(case_dir, "dem", "mass_balance.json"), "w") as f:
        json.dump({"inserted": {"particles": inserted, "mass_kg": 1e-6},
                   "out_through_outlet": {"particles": 0, "mass_kg": 0.0}}, f)
    with open(os.path.join(case_dir, "dem", "log.dem"), "w") as f:
        f.write("LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\n")
        f.write("    Step              t       inflight           m_in            CPU \n")
        for i, v in enumerate(inflight):
            f.write(f"{i * 10:8d} {i * 1e-5:14g} {v:14d} {0:14g} {i:14g}\n")
            f.write("INFO: Particle insertion ins: inserted 8 particle templates\n")
        f.write("Loop time of 12 on 2 procs for 1000 steps with 300 atoms\n")
    return m, a, extr


def rate_arrays(zones, factors=None, bg=BG):
    """Per sub-window and triangle of the fixture mesh: the rate at the paper's mass flow
    (m/s), and the areas, for the expected totals (sum rate * area)."""
    bend = fx.default_bend(L_in=0.123, L_out=0.123)
    m, c, n, a = mesh(bend)
    extr = (m["part"] == "bend") & (np.abs(m["phi_deg"]) < 15)
    per_k = []
    for k in range(N_SUB):
        f = factors or flat_factors(zones)
        rate = np.full(len(a), bg * f["bg"][k])
        rate[extr] = extrados_rate(m["coord"][extr], zones, k, f, bg)
        per_k.append(rate)
    return np.array(per_k), a


def write_gas(gas_dir, mesh_s=5.0, cfd_s=900.0, export_s=6.0):
    os.makedirs(os.path.join(gas_dir, "logs"), exist_ok=True)
    for st, v in (("mesh", mesh_s), ("cfd", cfd_s), ("export", export_s)):
        with open(os.path.join(gas_dir, "logs", f"{st}.json"), "w") as f:
            json.dump({"stage": st, "elapsed_s": v}, f)


def write_study(root, runs, sweeps, checks=(), nominal=0.000208, extra=None):
    """study.json for runs = [dict(name, d, u, mass_flow)] (case dirs under runs/NAME)."""
    manifest = {"schema": "erodem.study", "schema_version": 1, "name": "synthetic", "profile": "quick",
                "profile_values": {"fill_time": 0.15, "wear_time": 0.1},
                "nominal_mass_flow_kg_s": nominal,
                "gas": [{"name": "u30", "case_dir": "gas/u30", "gas_velocity_m_s": 30.48}],
                "runs": [{"name": r["name"], "case_dir": f"runs/{r['name']}", "gas": "u30",
                          "diameter_m": r["d"], "gas_velocity_m_s": r["u"], "r_over_d": 3.25,
                          "mass_flow_kg_s": r["mass_flow"],
                          "rate_scale": nominal / r["mass_flow"]} for r in runs],
                "sweeps": list(sweeps), "checks": list(checks)}
    manifest.update(extra or {})
    with open(os.path.join(root, "study.json"), "w") as f:
        json.dump(manifest, f, indent=1)
    return manifest


def sem4(values):
    """Batch-means standard error of 4 sub-window values (independent of the code)."""
    v = np.asarray(values, float)
    return float(np.std(v, ddof=1) / math.sqrt(len(v)))


def axis_point(theta_deg, offset=0.0):
    """Point at bend angle theta (deg) at distance R + offset from the centre, in the default
    frame of fixtures.default_bend (centre (0, R, 0), e0 = -y, t0 = +x)."""
    R = fx.default_bend()["bend_radius"]
    t = math.radians(theta_deg)
    e = np.array([math.sin(t), -math.cos(t), 0.0])
    return np.array([0.0, R, 0.0]) + (R + offset) * e


def write_particle_dump(path, snapshots):
    """LIGGGHTS `dump custom` text: snapshots = [(step, [(id, theta_deg, speed), ...])]; each
    particle sits on the bend axis moving along the bend tangent."""
    with open(path, "w") as f:
        for step, parts in snapshots:
            f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(parts)}\n"
                    "ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n"
                    "ITEM: ATOMS id x y z vx vy vz radius\n")
            for pid, th, speed in parts:
                p = axis_point(th)
                t = math.radians(th)
                v = speed * np.array([math.cos(t), math.sin(t), 0.0])
                f.write(f"{pid} {p[0]:.10g} {p[1]:.10g} {p[2]:.10g} {v[0]:.10g} {v[1]:.10g} "
                        f"{v[2]:.10g} 7.5e-05\n")


IMPACT_COLUMNS = ("time_s,particle,tri,x_m,y_m,z_m,nx,ny,nz,vx_m_s,vy_m_s,vz_m_s,speed_m_s,"
                  "normal_speed_m_s,tangential_speed_m_s,angle_deg,radius_m")


def write_impacts(path, thetas, speed=10.0, angle_deg=30.0, t0=T0, t1=T0 + N_SUB * DT):
    """Impact CSV of `fix wear/siem ... impacts` with one head-on-ish impact on the extrados
    wall line (phi = 0) per theta (deg)."""
    a = 0.5 * fx.default_bend()["diameter"]
    vn = speed * math.sin(math.radians(angle_deg))
    vt = speed * math.cos(math.radians(angle_deg))
    with open(path, "w") as f:
        f.write(f"# mesh = wall\n# window_start_s = {t0}\n# window_end_s = {t1}\n"
                f"# impacts = {len(thetas)}\n{IMPACT_COLUMNS}\n")
        for k, th in enumerate(thetas):
            p = axis_point(th, a)
            t = math.radians(th)
            n = np.array([math.sin(t), -math.cos(t), 0.0])     # outward: into the wall
            tan = np.array([math.cos(t), math.sin(t), 0.0])
            v = vn * n + vt * tan
            row = [t0 + 1e-3 * (k + 1), k + 1, 0, *p, *n, *v, speed, vn, vt, angle_deg, 7.5e-5]
            f.write(",".join(f"{x:.12g}" for x in row) + "\n")
