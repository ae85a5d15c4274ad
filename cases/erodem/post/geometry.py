"""Pipe-bend coordinates of wall points: bend angle theta, circumferential angle phi, leg position.

The bend is an arc of the pipe axis of radius R about the centre c, in the plane with unit normal n,
starting at the point s with unit tangent t0 and turning by the bend angle Theta (right-handed about
n). With e0 = (s - c)/R (the radial direction at the bend start, so n = e0 x t0), a point p with
p - c = a e0 + b t0 + g n has
    theta = atan2(b, a) mapped to [0, 360) deg    (bend angle; in the bend if theta <= Theta)
    phi   = atan2(g, rho - R), rho = sqrt(a^2 + b^2)  (circumferential angle, deg, (-180, 180])
phi = 0 is the extrados (the wall farthest from c in the bend plane), +-180 the intrados, phi > 0
on the +n side. Straight legs: the inlet leg is the ray s + u t0 (u <= 0), the outlet leg the ray
s_end + u t_end (u >= 0) with s_end, t_end the axis point and tangent at theta = Theta; a point not
in the bend belongs to the leg whose ray is nearer, its position is u (m: negative on the inlet leg
= distance before the bend start, positive on the outlet leg = distance after the bend end) and its
phi is measured from the same extrados direction (e0 on the inlet, e(Theta) on the outlet).
Default frame (docs/case_geometry.md, the same formulas as its bend.json 'bend_angle_of_point'
and 'extrados' entries): s = 0, t0 = +x, c = (0, R, 0), n = +z, e0 = -y.
"""

import json
import math

import numpy as np

from .errors import PostError

INLET, BEND, OUTLET = 0, 1, 2
PART_NAMES = {INLET: "inlet_leg", BEND: "bend", OUTLET: "outlet_leg"}

# Relative mismatch allowed between |start - centre| and the radius, and between the vectors'
# directions (dot products), for values written to bend.json with a few significant digits.
_REL_TOL = 1e-4
_ORTHO_TOL = 1e-3
# Points within this bend-angle distance (deg) of 0 or Theta still count as bend (round-off).
_THETA_TOL_DEG = 1e-9

# Key names accepted in bend.json: first the one erodem-case writes (schema erodem-bend/1,
# flowfield_export/erodem_gas/bend.py), then aliases with explicit units.
_KEYS = {
    "centre": ("centre", "center", "centre_m", "center_m"),
    "normal": ("plane_normal", "normal"),
    "start": ("start_point", "start", "start_point_m"),
    "tangent": ("start_tangent", "tangent"),
    "radius": ("bend_radius", "bend_radius_m", "radius_m"),
    "angle": ("bend_angle", "bend_angle_deg", "angle_deg"),
    "diameter": ("diameter", "pipe_diameter", "diameter_m", "pipe_diameter_m"),
    "inlet_length": ("inlet_length", "inlet_length_m"),
    "outlet_length": ("outlet_length", "outlet_length_m"),
}


def _find(d, what, source, required=True):
    """Look a quantity up under its accepted names, at the top level or one level down."""
    scopes = [d] + [v for v in d.values() if isinstance(v, dict)]
    for scope in scopes:
        for key in _KEYS[what]:
            if key in scope:
                return scope[key]
    if required:
        raise PostError(f"{source}: no '{_KEYS[what][0]}' (also accepted: "
                        f"{', '.join(_KEYS[what][1:])})")
    return None


def _vector(value, name, source):
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise PostError(f"{source}: '{name}' = {value!r} is not a 3-vector of numbers") from None
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise PostError(f"{source}: '{name}' = {value!r} is not a 3-vector of finite numbers")
    return v


def _positive(value, name, source):
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise PostError(f"{source}: '{name}' = {value!r} is not a number") from None
    if not (x > 0 and math.isfinite(x)):
        raise PostError(f"{source}: '{name}' = {value!r} must be a positive finite number")
    return x


def _unit(v, name, source):
    norm = np.linalg.norm(v)
    if norm == 0:
        raise PostError(f"{source}: '{name}' is the zero vector; a direction is required")
    return v / norm


class BendGeometry:
    """A bend (arc of the pipe axis) with its two straight legs; see the module docstring."""

    def __init__(self, centre, normal, start, tangent, radius, angle_deg, diameter=None,
                 inlet_length=None, outlet_length=None, source="bend"):
        self.source = source
        self.radius = _positive(radius, "radius", source)
        self.angle_deg = _positive(angle_deg, "bend angle", source)
        if self.angle_deg > 360:
            raise PostError(f"{source}: bend angle {angle_deg} deg must be in (0, 360]")
        self.diameter = None if diameter is None else _positive(diameter, "pipe diameter", source)
        self.inlet_length = None if inlet_length is None else float(inlet_length)
        self.outlet_length = None if outlet_length is None else float(outlet_length)
        self.start = _vector(start, "start point", source)
        self.t0 = _unit(_vector(tangent, "start tangent", source), "start tangent", source)
        self.n = _unit(_vector(normal, "plane normal", source), "plane normal", source)
        self.centre = _vector(centre, "centre", source)
        e0 = self.start - self.centre
        if abs(np.linalg.norm(e0) - self.radius) > _REL_TOL * self.radius:
            raise PostError(f"{source}: |start - centre| = {np.linalg.norm(e0):.6g} m differs from "
                            f"the bend radius {self.radius:.6g} m")
        self.e0 = e0 / np.linalg.norm(e0)
        checks = ((self.e0, self.t0, "start tangent is not perpendicular to start - centre"),
                  (self.n, self.t0, "plane normal is not perpendicular to the start tangent"),
                  (self.n, self.e0, "plane normal is not perpendicular to start - centre"))
        for a, b, what in checks:
            if abs(float(a @ b)) > _ORTHO_TOL:
                raise PostError(f"{source}: {what} (dot = {float(a @ b):.3g})")
        if float(np.cross(self.e0, self.t0) @ self.n) < 0:
            raise PostError(f"{source}: the bend turns clockwise about the plane normal; "
                            "expected n = (start - centre)/R x start_tangent")
        big = math.radians(self.angle_deg)
        self.e_end = math.cos(big) * self.e0 + math.sin(big) * self.t0
        self.t_end = -math.sin(big) * self.e0 + math.cos(big) * self.t0
        self.end = self.centre + self.radius * self.e_end

    @classmethod
    def from_dict(cls, d, source="bend.json"):
        if not isinstance(d, dict):
            raise PostError(f"{source}: expected a JSON object, got {type(d).__name__}")
        radius = _positive(_find(d, "radius", source), _KEYS["radius"][0], source)
        start = _find(d, "start", source, required=False)
        tangent = _find(d, "tangent", source, required=False)
        centre = _find(d, "centre", source, required=False)
        normal = _find(d, "normal", source, required=False)
        # Defaults are the fixed frame of docs/case_geometry.md; any vector given overrides them.
        start = np.zeros(3) if start is None else _vector(start, _KEYS["start"][0], source)
        if tangent is None:
            tangent = np.array([1.0, 0.0, 0.0])
        tangent = _unit(_vector(tangent, _KEYS["tangent"][0], source), "start tangent", source)
        if centre is None and normal is None:
            normal = np.array([0.0, 0.0, 1.0])
        if centre is None:
            normal = _unit(_vector(normal, _KEYS["normal"][0], source), "plane normal", source)
            centre = start + radius * np.cross(normal, tangent)
        centre = _vector(centre, _KEYS["centre"][0], source)
        if normal is None:
            e0 = start - centre
            normal = np.cross(e0, tangent)
        return cls(centre=centre, normal=normal, start=start, tangent=tangent, radius=radius,
                   angle_deg=_find(d, "angle", source),
                   diameter=_find(d, "diameter", source, required=False),
                   inlet_length=_find(d, "inlet_length", source, required=False),
                   outlet_length=_find(d, "outlet_length", source, required=False),
                   source=source)

    @classmethod
    def from_json(cls, path):
        try:
            with open(path, encoding="utf-8") as f:
                d = json.load(f)
        except OSError as e:
            raise PostError(f"{path}: cannot read bend description ({e.strerror})") from None
        except json.JSONDecodeError as e:
            raise PostError(f"{path}: not valid JSON ({e.msg} at line {e.lineno})") from None
        return cls.from_dict(d, source=str(path))

    def locate(self, points):
        """Pipe coordinates of points (N x 3, m).

        Returns (part, theta_deg, axial_m, phi_deg), each of length N: part is INLET/BEND/OUTLET;
        theta_deg the bend angle in [0, 360) (meaningful for BEND); axial_m the leg position (NaN in
        the bend); phi_deg the circumferential angle in (-180, 180].
        """
        p = np.atleast_2d(np.asarray(points, dtype=float))
        if p.ndim != 2 or p.shape[1] != 3:
            raise PostError(f"points must be an N x 3 array, got shape {p.shape}")
        rel = p - self.centre
        a, b, g = rel @ self.e0, rel @ self.t0, rel @ self.n
        theta = np.degrees(np.arctan2(b, a)) % 360.0
        theta[theta >= 360.0 - _THETA_TOL_DEG] = 0.0
        rho = np.hypot(a, b)
        phi = np.degrees(np.arctan2(g, rho - self.radius))

        in_bend = theta <= self.angle_deg + _THETA_TOL_DEG
        u_in = (p - self.start) @ self.t0
        d_in = np.linalg.norm(p - self.start - np.minimum(u_in, 0.0)[:, None] * self.t0, axis=1)
        u_out = (p - self.end) @ self.t_end
        d_out = np.linalg.norm(p - self.end - np.maximum(u_out, 0.0)[:, None] * self.t_end, axis=1)
        part = np.where(in_bend, BEND, np.where(d_in <= d_out, INLET, OUTLET))
        axial = np.full(len(p), np.nan)
        axial[part == INLET] = u_in[part == INLET]
        axial[part == OUTLET] = u_out[part == OUTLET]
        for leg, e_ref, u in ((INLET, self.e0, u_in), (OUTLET, self.e_end, u_out)):
            m = part == leg
            if np.any(m):
                t = self.t0 if leg == INLET else self.t_end
                r = p[m] - (self.start if leg == INLET else self.end) - u[m][:, None] * t
                phi[m] = np.degrees(np.arctan2(r @ self.n, r @ e_ref))
        phi[phi <= -180.0] += 360.0
        return part, theta, axial, phi
