"""Pipe path straight - arc - straight in erodem's fixed case frame (docs/case_geometry.md).

Frame: the inlet leg runs along +x and ends at the origin (bend start); the bend centre is at
(0, R, 0); the bend lies in the x-y plane (normal +z) and turns toward +y. At bend angle phi the
pipe axis is at C + R (sin phi, -cos phi, 0) with tangent (cos phi, sin phi, 0). Orientation to
gravity is the separate gravity vector.
Cross-section frame at every station: t (axis tangent), e1 = z x t (in-plane, toward the bend
centre), e2 = z (plane normal); (e1, e2, t) is right-handed. The cross-section angle alpha is
measured from e1 toward e2, so alpha = 0 is the intrados line and alpha = 180 deg the extrados line.
"""
import json
import math
from dataclasses import dataclass

import numpy as np

BEND_SCHEMA = "erodem-bend/1"
Z = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True)
class Bend:
    diameter: float
    radius: float          # bend radius to the pipe axis
    angle_deg: float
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
        return math.radians(self.angle_deg)

    @property
    def centre(self) -> np.ndarray:
        return np.array([0.0, self.radius, 0.0])

    def axis_at_bend(self, phi: float):
        """Axis point and tangent at bend angle phi (rad)."""
        p = self.centre + self.radius * np.array([math.sin(phi), -math.cos(phi), 0.0])
        return p, np.array([math.cos(phi), math.sin(phi), 0.0])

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
    def section_point(axis_point, tangent, alpha, rho):
        """Point at cross-section angle alpha (rad) and distance rho from the axis."""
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
        """Bend angle theta of points: atan2((p-C).t0, (p-C).u0) in [0, 360) deg, where
        u0 = (0,-1,0) points from the centre to the bend start and t0 = (1,0,0). A point lies in
        the bend sector if theta <= bend angle."""
        q = np.atleast_2d(pts) - self.centre
        return np.degrees(np.arctan2(q[:, 0], -q[:, 1])) % 360.0

    def description(self) -> dict:
        """bend.json: what post-processing needs to bin wall data by bend angle."""
        p_end, t_end = self.end
        r = self.diameter / 2
        return {
            "schema": BEND_SCHEMA,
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
                        "psi = atan2(q.n, rho - bend_radius) in (-180, 180] deg is the angle "
                        "around the pipe axis from the extrados line; psi = 0 extrados line "
                        "(outer wall), |psi| = 180 intrados line; |psi| < 90 is the outer half",
        }

    def write_description(self, path):
        with open(path, "w", encoding="utf-8") as f:
            json.dump(self.description(), f, indent=2)
            f.write("\n")


def _list(v):
    return [float(c) for c in v]


def _dist_to_segment(pts, a, b):
    ab = b - a
    s = np.clip((pts - a) @ ab / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(pts - (a + s[:, None] * ab), axis=1)
