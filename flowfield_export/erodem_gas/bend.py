"""The pipe bend (straight inlet leg - circular arc - straight outlet leg): where a point is on it,
and its description geometry/bend.json. One module for meshing and post-processing
(docs/case_geometry.md), with one vocabulary:

  bend angle theta (`bend_angle_deg`): deg, 0 at the bend inlet, increasing downstream to the
      bend's total angle Theta (`angle_deg`; 180 for the U-bend, 90 for the elbow). A point is
      in the bend if 0 <= theta <= Theta; inlet-leg points give theta in (270, 360).
  circumferential angle phi (`circumferential_angle_deg`): deg in (-180, 180], the angle around
      the pipe axis measured from the extrados line: 0 on the extrados (the wall farthest from
      the bend centre, in the bend plane), +-180 on the intrados, positive on the side of the
      plane normal n (+z in the case frame), so +90 is the top of the pipe when n points up.

General frame (BendGeometry, read from bend.json): the axis arc has radius R about the centre c,
lies in the plane with unit normal n, starts at s with unit tangent t0 and turns by Theta,
right-handed about n. With e0 = (s - c)/R (so n = e0 x t0), a point p with
p - c = a e0 + b t0 + g n has
    theta = atan2(b, a) mapped to [0, 360)
    phi   = atan2(g, rho - R), rho = sqrt(a^2 + b^2).
Straight legs: the inlet leg is the ray s + u t0 (u <= 0), the outlet leg the ray
s_end + u t_end (u >= 0) with s_end, t_end the axis point and tangent at theta = Theta; a point not
in the bend belongs to the leg whose ray is nearer, its leg position is u (m: negative on the inlet
leg = distance before the bend start, positive on the outlet leg = distance after the bend end) and
its phi is measured from the same extrados direction (e0 on the inlet, e(Theta) on the outlet).

Case frame (Bend, from a case's values; every case of erodem-case is built in it): s = 0,
t0 = +x, c = (0, R, 0), n = +z, e0 = -y. The axis point and tangent at bend angle theta are
c + R (sin theta, -cos theta, 0) and (cos theta, sin theta, 0).
"""
import json
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from .errors import BendError

# bend.json: written by Bend.write_description, read by read_bend_json (which BendGeometry.from_json
# uses). Files written before the schema line carry "schema": "erodem-bend/1" or none: version 1.
BEND_SCHEMA = "erodem.bend"
BEND_SCHEMA_VERSION = 1
_LEGACY_SCHEMAS = ("erodem-bend/1",)

Z = np.array([0.0, 0.0, 1.0])

INLET, BEND, OUTLET = 0, 1, 2
PART_NAMES = {INLET: "inlet_leg", BEND: "bend", OUTLET: "outlet_leg"}

# Relative mismatch allowed between |start - centre| and the radius, and between the vectors'
# directions (dot products), for values written to bend.json with a few significant digits.
_REL_TOL = 1e-4
_ORTHO_TOL = 1e-3
# Points within this bend-angle distance (deg) of 0 or Theta still count as bend (round-off).
_THETA_TOL_DEG = 1e-9


@dataclass(frozen=True)
class Bend:
    """A bend in the case frame, built from a case's values; the mesh stage meshes it and writes
    its bend.json."""
    diameter: float
    radius: float          # bend radius to the pipe axis
    angle_deg: float       # total bend angle Theta
    inlet_length: float
    outlet_length: float
    gravity: tuple

    @staticmethod
    def from_params(v: dict) -> "Bend":
        d = v["geometry.diameter"]
        return Bend(d, v["geometry.r_over_d"] * d, v["geometry.bend_angle"],
                    v["geometry.inlet_length"], v["geometry.outlet_length"],
                    tuple(v["geometry.gravity"]))

    @property
    def angle(self) -> float:
        """Total bend angle Theta in rad."""
        return math.radians(self.angle_deg)

    @property
    def centre(self) -> np.ndarray:
        return np.array([0.0, self.radius, 0.0])

    def axis_at_bend(self, bend_angle: float):
        """Axis point and tangent at bend angle theta = bend_angle (rad)."""
        p = self.centre + self.radius * np.array([math.sin(bend_angle), -math.cos(bend_angle), 0.0])
        return p, np.array([math.cos(bend_angle), math.sin(bend_angle), 0.0])

    @property
    def end(self):
        return self.axis_at_bend(self.angle)

    @property
    def inlet_centre(self) -> np.ndarray:
        return np.array([-self.inlet_length, 0.0, 0.0])

    @property
    def outlet_centre(self) -> np.ndarray:
        p, t = self.end
        return p + self.outlet_length * t

    @staticmethod
    def section_point(axis_point, tangent, circumferential_angle, rho):
        """Point at circumferential angle phi = circumferential_angle (rad, from the extrados,
        positive toward +z) and distance rho from the axis, in the cross-section at axis_point."""
        # Written from the intrados direction e1 = z x t (toward the bend centre) with
        # alpha = 180 deg - phi: the same point, and the same round-off as the meshes of earlier
        # versions, which measured alpha (blockMeshDicts stay identical digit for digit).
        alpha = math.pi - circumferential_angle
        e1 = np.cross(Z, tangent)
        return axis_point + rho * (math.cos(alpha) * e1 + math.sin(alpha) * Z)

    def distance_to_axis(self, pts: np.ndarray) -> np.ndarray:
        """Distance of points (n,3) from the pipe axis (nearest of the three path pieces)."""
        pts = np.atleast_2d(pts)
        # inlet leg: segment from inlet centre to origin along +x
        d_in = _dist_to_segment(pts, self.inlet_centre, np.zeros(3))
        p_end, _ = self.end
        d_out = _dist_to_segment(pts, p_end, self.outlet_centre)
        # bend: torus axis circle; only for points inside the bend sector
        theta = self.bend_angle_deg(pts)
        q = pts - self.centre
        rho = np.hypot(q[:, 0], q[:, 1])
        d_bend = np.hypot(rho - self.radius, q[:, 2])
        d_bend = np.where(theta <= self.angle_deg + 1e-9, d_bend, np.inf)
        return np.minimum(np.minimum(d_in, d_out), d_bend)

    def bend_angle_deg(self, pts: np.ndarray) -> np.ndarray:
        """Bend angle theta of points in the case frame: atan2((p-C).t0, (p-C).u0) in [0, 360)
        deg, where u0 = (0,-1,0) points from the centre to the bend start and t0 = (1,0,0). A point
        lies in the bend sector if theta <= the total bend angle."""
        q = np.atleast_2d(pts) - self.centre
        return np.degrees(np.arctan2(q[:, 0], -q[:, 1])) % 360.0

    def circumferential_angle_deg(self, pts: np.ndarray) -> np.ndarray:
        """Circumferential angle phi of bend points in the case frame, (-180, 180] deg:
        atan2(q.z, rho - R) with q = p - C and rho its distance from the z axis through C."""
        q = np.atleast_2d(pts) - self.centre
        phi = np.degrees(np.arctan2(q[:, 2], np.hypot(q[:, 0], q[:, 1]) - self.radius))
        return np.where(phi <= -180.0, phi + 360.0, phi)

    def description(self) -> dict:
        """bend.json: what post-processing needs to place wall data on the bend."""
        p_end, t_end = self.end
        r = self.diameter / 2
        return {
            "schema": BEND_SCHEMA,
            "schema_version": BEND_SCHEMA_VERSION,
            "units": {"length": "m", "angle": "deg", "gravity": "m/s^2"},
            "frame": "inlet leg along +x ending at the origin; bend in the x-y plane turning "
                     "toward +y about centre (0, R, 0); see docs/case_geometry.md",
            "diameter": self.diameter,
            "pipe_radius": r,
            "bend_radius": self.radius,
            "r_over_d": self.radius / self.diameter,
            "bend_angle": self.angle_deg,
            "centre": _list(self.centre),
            "plane_normal": _list(Z),
            "start_point": [0.0, 0.0, 0.0],
            "start_tangent": [1.0, 0.0, 0.0],
            "start_radial": [0.0, -1.0, 0.0],
            "end_point": _list(p_end),
            "end_tangent": _list(t_end),
            "inlet_length": self.inlet_length,
            "outlet_length": self.outlet_length,
            "inlet_centre": _list(self.inlet_centre),
            "inlet_normal": [-1.0, 0.0, 0.0],
            "outlet_centre": _list(self.outlet_centre),
            "outlet_normal": _list(t_end),
            "flow_direction_at_inlet": [1.0, 0.0, 0.0],
            "gravity": list(self.gravity),
            "bend_angle_of_point": "theta = atan2((p-centre).start_tangent, "
                                   "(p-centre).start_radial) in degrees mapped to [0, 360); "
                                   "the point is in the bend if theta <= bend_angle",
            "extrados": "q = p - centre; rho = |q - (q.n) n| with n = plane_normal; "
                        "phi = atan2(q.n, rho - bend_radius) in (-180, 180] deg is the "
                        "circumferential angle around the pipe axis from the extrados line; "
                        "phi = 0 extrados line (outer wall), |phi| = 180 intrados line; "
                        "|phi| < 90 is the outer half",
        }

    def write_description(self, path):
        write_bend_json(path, self.description())


def write_bend_json(path, description):
    """Writes a bend description (Bend.description()) as bend.json."""
    with open(path, "w", encoding="utf-8") as f:
        json.dump(description, f, indent=2)
        f.write("\n")


def read_bend_json(path) -> dict:
    """The dict of a bend.json, after its schema check: "schema" must be erodem.bend (or the
    version-1 name erodem-bend/1, or absent: files written before the key existed) and
    "schema_version" at most BEND_SCHEMA_VERSION (absent: 1). Raises BendError naming the file."""
    try:
        with open(path, encoding="utf-8") as f:
            d = json.load(f)
    except OSError as e:
        raise BendError(f"{path}: cannot read bend description ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise BendError(f"{path}: not valid JSON ({e.msg} at line {e.lineno})") from None
    if not isinstance(d, dict):
        raise BendError(f"{path}: expected a JSON object, got {type(d).__name__}")
    schema = d.get("schema", BEND_SCHEMA)
    if schema not in (BEND_SCHEMA,) + _LEGACY_SCHEMAS:
        raise BendError(f"{path}: schema {schema!r} is not a bend description; expected "
                        f"{BEND_SCHEMA!r}")
    version = d.get("schema_version", 1)
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
        raise BendError(f"{path}: schema_version {version!r} is not a positive integer")
    if version > BEND_SCHEMA_VERSION:
        raise BendError(f"{path}: {BEND_SCHEMA} version {version} is newer than this erodem reads "
                        f"(up to {BEND_SCHEMA_VERSION}); update erodem")
    return d


class Location(NamedTuple):
    """Where points are on the bend (arrays of one value per point); see BendGeometry.locate."""
    part: np.ndarray                       # INLET, BEND or OUTLET
    bend_angle_deg: np.ndarray             # theta in [0, 360) (meaningful in the bend)
    axial_m: np.ndarray                    # leg position (NaN in the bend)
    circumferential_angle_deg: np.ndarray  # phi in (-180, 180]


# Key names accepted in bend.json: first the one Bend.description writes, then aliases with
# explicit units.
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
        raise BendError(f"{source}: no '{_KEYS[what][0]}' (also accepted: "
                        f"{', '.join(_KEYS[what][1:])})")
    return None


def _vector(value, name, source):
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise BendError(f"{source}: '{name}' = {value!r} is not a 3-vector of numbers") from None
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise BendError(f"{source}: '{name}' = {value!r} is not a 3-vector of finite numbers")
    return v


def _positive(value, name, source):
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise BendError(f"{source}: '{name}' = {value!r} is not a number") from None
    if not (x > 0 and math.isfinite(x)):
        raise BendError(f"{source}: '{name}' = {value!r} must be a positive finite number")
    return x


def _unit(v, name, source):
    norm = np.linalg.norm(v)
    if norm == 0:
        raise BendError(f"{source}: '{name}' is the zero vector; a direction is required")
    return v / norm


class BendGeometry:
    """A bend (arc of the pipe axis) with its two straight legs in any frame, as described by a
    bend.json; see the module docstring."""

    def __init__(self, centre, normal, start, tangent, radius, angle_deg, diameter=None,
                 inlet_length=None, outlet_length=None, source="bend"):
        self.source = source
        self.radius = _positive(radius, "radius", source)
        self.angle_deg = _positive(angle_deg, "bend angle", source)
        if self.angle_deg > 360:
            raise BendError(f"{source}: bend angle {angle_deg} deg must be in (0, 360]")
        self.diameter = None if diameter is None else _positive(diameter, "pipe diameter", source)
        self.inlet_length = None if inlet_length is None else float(inlet_length)
        self.outlet_length = None if outlet_length is None else float(outlet_length)
        self.start = _vector(start, "start point", source)
        self.t0 = _unit(_vector(tangent, "start tangent", source), "start tangent", source)
        self.n = _unit(_vector(normal, "plane normal", source), "plane normal", source)
        self.centre = _vector(centre, "centre", source)
        e0 = self.start - self.centre
        if abs(np.linalg.norm(e0) - self.radius) > _REL_TOL * self.radius:
            raise BendError(f"{source}: |start - centre| = {np.linalg.norm(e0):.6g} m differs from "
                            f"the bend radius {self.radius:.6g} m")
        self.e0 = e0 / np.linalg.norm(e0)
        checks = ((self.e0, self.t0, "start tangent is not perpendicular to start - centre"),
                  (self.n, self.t0, "plane normal is not perpendicular to the start tangent"),
                  (self.n, self.e0, "plane normal is not perpendicular to start - centre"))
        for a, b, what in checks:
            if abs(float(a @ b)) > _ORTHO_TOL:
                raise BendError(f"{source}: {what} (dot = {float(a @ b):.3g})")
        if float(np.cross(self.e0, self.t0) @ self.n) < 0:
            raise BendError(f"{source}: the bend turns clockwise about the plane normal; "
                            "expected n = (start - centre)/R x start_tangent")
        big = math.radians(self.angle_deg)
        self.e_end = math.cos(big) * self.e0 + math.sin(big) * self.t0
        self.t_end = -math.sin(big) * self.e0 + math.cos(big) * self.t0
        self.end = self.centre + self.radius * self.e_end

    @classmethod
    def from_dict(cls, d, source="bend.json"):
        if not isinstance(d, dict):
            raise BendError(f"{source}: expected a JSON object, got {type(d).__name__}")
        radius = _positive(_find(d, "radius", source), _KEYS["radius"][0], source)
        start = _find(d, "start", source, required=False)
        tangent = _find(d, "tangent", source, required=False)
        centre = _find(d, "centre", source, required=False)
        normal = _find(d, "normal", source, required=False)
        # Defaults are the case frame of docs/case_geometry.md; any vector given overrides them.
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
        return cls.from_dict(read_bend_json(path), source=str(path))

    def locate(self, points) -> Location:
        """Where points (N x 3, m) are on the bend: a Location (part, bend_angle_deg, axial_m,
        circumferential_angle_deg), each of length N; unpacks as (part, theta, axial, phi)."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        if p.ndim != 2 or p.shape[1] != 3:
            raise BendError(f"points must be an N x 3 array, got shape {p.shape}")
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
        return Location(part, theta, axial, phi)


def _list(v):
    return [float(c) for c in v]


def _dist_to_segment(pts, a, b):
    ab = b - a
    s = np.clip((pts - a) @ ab / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(pts - (a + s[:, None] * ab), axis=1)
