"""Synthetic fixtures for the post-processing tests: a triangulated bend with legs, wear files.

The wall is built from the bend description alone (not from erodem_gas.bend): a wall point
at bend angle theta and circumferential angle phi is
    c + R e(theta) + a (cos(phi) e(theta) + sin(phi) n),  e(theta) = cos(theta) e0 + sin(theta) t0,
with a = D/2, and a leg point at axial position u is  s + u t0 + a (cos(phi) e0 + sin(phi) n)
(inlet) or  s_end + u t_end + a (cos(phi) e_end + sin(phi) n)  (outlet). Each (theta, phi) cell is
split into two triangles; the tests give every triangle a removed volume W = rate(theta, phi) *
area * window so that the expected binned rate is known in closed form.
"""

import json
import math

import numpy as np

HEADER = "tri,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,E_shear_J,W_m3,impacts,rate_m_s,mass_rate_kg_m2_s"


def default_bend(R=0.041 * 3.25, angle=180.0, D=0.041, L_in=0.2, L_out=0.2):
    """bend.json content in the fixed default frame (docs/case_geometry.md)."""
    return {"schema": "erodem.bend", "schema_version": 1, "bend_radius": R, "bend_angle": angle, "diameter": D,
            "centre": [0.0, R, 0.0], "plane_normal": [0.0, 0.0, 1.0],
            "start_point": [0.0, 0.0, 0.0], "start_tangent": [1.0, 0.0, 0.0],
            "inlet_length": L_in, "outlet_length": L_out}


def rotation(axis, angle_deg):
    """Rodrigues rotation matrix about a unit axis."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    t = math.radians(angle_deg)
    return np.eye(3) + math.sin(t) * K + (1 - math.cos(t)) * K @ K


def transformed_bend(bend, Rm, shift):
    """The same bend rotated by the matrix Rm and shifted (vectors only; scalars unchanged)."""
    out = dict(bend)
    for key in ("centre", "start_point"):
        out[key] = list(Rm @ np.asarray(bend[key]) + shift)
    for key in ("plane_normal", "start_tangent"):
        out[key] = list(Rm @ np.asarray(bend[key]))
    return out


def _frame(bend):
    c = np.asarray(bend["centre"], float)
    s = np.asarray(bend["start_point"], float)
    t0 = np.asarray(bend["start_tangent"], float)
    n = np.asarray(bend["plane_normal"], float)
    R = bend["bend_radius"]
    e0 = (s - c) / R
    return c, s, t0, n, e0, R


def wall_mesh(bend, n_theta=60, n_phi=36, n_leg=10):
    """Triangles of bend + legs: dict of arrays vertices (N,3,3) and labels part/theta/phi/u of
    the cell each triangle came from (cell centre: theta in deg on the bend, u in m on the legs,
    phi in deg), for building expectations."""
    c, s, t0, n, e0, R = _frame(bend)
    a = 0.5 * bend["diameter"]
    big = math.radians(bend["bend_angle"])
    e_end = math.cos(big) * e0 + math.sin(big) * t0
    t_end = -math.sin(big) * e0 + math.cos(big) * t0
    end = c + R * e_end
    phis = np.radians(np.linspace(-180.0, 180.0, n_phi + 1))

    def bend_pt(th, ph):
        e = math.cos(th) * e0 + math.sin(th) * t0
        return c + R * e + a * (math.cos(ph) * e + math.sin(ph) * n)

    def leg_pt(origin, t, e, u, ph):
        return origin + u * t + a * (math.cos(ph) * e + math.sin(ph) * n)

    tris, labels = [], []

    def add_grid(point, us, part, coord_scale=1.0):
        for i in range(len(us) - 1):
            for j in range(n_phi):
                p00, p10 = point(us[i], phis[j]), point(us[i + 1], phis[j])
                p01, p11 = point(us[i], phis[j + 1]), point(us[i + 1], phis[j + 1])
                mid = (coord_scale * 0.5 * (us[i] + us[i + 1]),
                       math.degrees(0.5 * (phis[j] + phis[j + 1])))
                for tri in ((p00, p10, p11), (p00, p11, p01)):
                    tris.append(np.array(tri))
                    labels.append((part,) + mid)

    add_grid(bend_pt, np.linspace(0.0, big, n_theta + 1), "bend", math.degrees(1.0))
    add_grid(lambda u, ph: leg_pt(s, t0, e0, u, ph),
             np.linspace(-bend["inlet_length"], 0.0, n_leg + 1), "inlet")
    add_grid(lambda u, ph: leg_pt(end, t_end, e_end, u, ph),
             np.linspace(0.0, bend["outlet_length"], n_leg + 1), "outlet")
    v = np.array(tris)
    return {"vertices": v, "part": np.array([lb[0] for lb in labels]),
            "coord": np.array([lb[1] for lb in labels]),
            "phi_deg": np.array([lb[2] for lb in labels])}


def triangle_props(v):
    centroid = v.mean(axis=1)
    cr = np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])
    area = 0.5 * np.linalg.norm(cr, axis=1)
    return centroid, cr / (2 * area[:, None]), area


def write_wear_csv(path, centroid, normal, area, W, t0=1.0, t1=2.0, rho=2700.0, mesh="bend",
                   flow_pressure=1e9, columns=None, extra_comments=()):
    """A wear file in the `fix wear/siem` format; columns lets a test drop or rename columns."""
    dur = t1 - t0
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = W / (area * dur)
    cols = HEADER.split(",") if columns is None else columns
    values = {"tri": np.arange(len(area)), "cx_m": centroid[:, 0], "cy_m": centroid[:, 1],
              "cz_m": centroid[:, 2], "nx": normal[:, 0], "ny": normal[:, 1], "nz": normal[:, 2],
              "area_m2": area, "E_shear_J": W * 4.0 * flow_pressure, "W_m3": W,
              "impacts": np.where(W > 0, 1, 0), "rate_m_s": rate, "mass_rate_kg_m2_s": rate * rho}
    with open(path, "w") as f:
        f.write("# erodem fix wear/siem per-triangle wear\n")
        f.write(f"# mesh = {mesh}\n# time = {t1}\n# window_start_s = {t0}\n"
                f"# window_end_s = {t1}\n# flow_pressure_Pa = {flow_pressure}\n# k = 4.0\n"
                f"# wall_density_kg_m3 = {rho}\n")
        for line in extra_comments:
            f.write(f"# {line}\n")
        f.write(",".join(cols) + "\n")
        for i in range(len(area)):
            f.write(",".join(f"{values[c][i]:.12g}" if c in values else "0" for c in cols) + "\n")


def write_bend_json(path, bend):
    with open(path, "w") as f:
        json.dump(bend, f)


def make_wear(centroid, area, W, t0=1.0, t1=2.0, rho=2700.0):
    """An in-memory Wear (as read from a file) for binning tests."""
    from erodem.post.wearfile import Wear
    n = len(area)
    return Wear(source="synthetic", mesh=np.full(n, "bend", dtype=object), tri=np.arange(n),
                centroid=np.asarray(centroid, float), area=np.asarray(area, float),
                W=np.asarray(W, float), impacts=np.where(np.asarray(W) > 0, 1.0, 0.0),
                E_shear=np.asarray(W, float) * 4e9, window_start=t0, window_end=t1,
                duration=t1 - t0, wall_density=rho)
