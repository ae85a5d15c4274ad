"""blockMesh O-grid of a straight - arc - straight pipe (see docs/case_geometry.md).

Each cross-section: a central square block (edges bulged into arcs) and 4 ring blocks out to the
wall; the section is swept along the axis: one block layer per straight leg and one per bend
segment (<= mesh.segment_angle), with arc edges along the path and around the circumference.
Radial grading puts the first wall-cell centre at the target y+, using the Blasius friction
factor f = 0.316 Re^-0.25 (Blasius 1913, smooth pipe) for the friction velocity
u_tau = U sqrt(f / 8).
"""
import math
from dataclasses import dataclass, field

import numpy as np

from .bend import Bend

CORE_CORNER = 0.55    # core-square corner distance from the axis / pipe radius (on the diagonals)
CORE_EDGE_MID = 0.50  # midpoint of the core square's (arc) edges / pipe radius
MAX_LEG_EXPANSION = 10.0  # largest/smallest axial cell in a leg


def blasius_friction_factor(re: float) -> float:
    """Darcy friction factor of a smooth pipe, Blasius: f = 0.316 Re^-1/4 (Re < 1e5)."""
    return 0.316 * re ** -0.25


def friction_velocity(velocity, diameter, density, viscosity) -> float:
    re = density * velocity * diameter / viscosity
    return velocity * math.sqrt(blasius_friction_factor(re) / 8.0)


def _geometric_ratio(first: float, n: int, length: float) -> float:
    """q such that first * (1 + q + ... + q^(n-1)) = length (q >= 1 if first <= length / n)."""
    if n == 1:
        return 1.0
    def total(q):
        return first * n if abs(q - 1) < 1e-12 else first * (q ** n - 1) / (q - 1)
    lo, hi = 1e-3, 1.0
    while total(hi) < length:
        hi *= 2
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if total(mid) < length else (lo, mid)
    return 0.5 * (lo + hi)


@dataclass
class MeshPlan:
    """Cell counts and gradings derived from the case parameters (before any file is written)."""
    bend: Bend
    n_core: int            # cells along each core-square edge (= a quarter of the circumference)
    n_radial: int
    n_segments: int
    n_per_segment: int
    n_inlet: int
    n_outlet: int
    radial_expansion: float     # blockMesh ratio core->wall (last/first cell)
    radial_growth: float        # wall cell -> next cell inward
    wall_cell: float            # first wall-cell height at the block corners (m)
    inlet_expansion: float      # blockMesh ratio along the inlet leg (last/first)
    outlet_expansion: float
    y_plus_range: tuple         # estimated first-cell-centre y+ (corner, edge middle)
    u_tau: float
    reynolds: float
    notes: list = field(default_factory=list)

    @property
    def cells_per_section(self) -> int:
        return self.n_core ** 2 + 4 * self.n_core * self.n_radial

    @property
    def n_axial(self) -> int:
        return self.n_inlet + self.n_segments * self.n_per_segment + self.n_outlet

    @property
    def n_cells(self) -> int:
        return self.cells_per_section * self.n_axial


def plan(v: dict) -> MeshPlan:
    bend = Bend.from_params(v)
    s = v["mesh.scale"]
    d, r = bend.diameter, bend.diameter / 2
    n_core = max(2, round(v["mesh.cells_around"] * s / 4))
    n_radial = max(2, round(v["mesh.cells_radial"] * s))
    n_seg = max(1, math.ceil(bend.angle_deg / v["mesh.segment_angle"] - 1e-9))
    n_bend = max(n_seg, round(bend.angle_deg / v["mesh.bend_cell_angle"] * s))
    n_per_seg = max(1, round(n_bend / n_seg))
    leg_cell = v["mesh.leg_cell_length"] * d / s
    n_in = max(1, round(bend.inlet_length / leg_cell))
    n_out = max(1, round(bend.outlet_length / leg_cell))
    notes = []

    # radial: wall cell from the y+ target on the mean ring thickness, growth capped
    rho, mu, u = v["gas.density"], v["gas.viscosity"], v["gas.velocity"]
    u_tau = friction_velocity(u, d, rho, mu)
    nu = mu / rho
    t_corner, t_mid = r * (1 - CORE_CORNER), r * (1 - CORE_EDGE_MID)
    t_mean = 0.5 * (t_corner + t_mid)
    h_target = 2.0 * v["mesh.y_plus"] * nu / u_tau
    q = _geometric_ratio(h_target, n_radial, t_mean)
    if q > v["mesh.max_growth"]:
        q = v["mesh.max_growth"]
        notes.append(f"radial growth capped at {q} (mesh.max_growth): y+ above target")
    elif q < 1.0:
        q = 1.0
        notes.append("uniform radial cells give a wall cell below the y+ target")
    h_mean = t_mean / n_radial if q == 1.0 else t_mean * (q - 1) / (q ** n_radial - 1)
    h_corner, h_mid = h_mean * t_corner / t_mean, h_mean * t_mid / t_mean
    yp = (0.5 * h_corner * u_tau / nu, 0.5 * h_mid * u_tau / nu)

    # axial: leg cells next to the bend about as long as the bend cells on the axis
    h_bend = bend.radius * bend.angle / (n_seg * n_per_seg)
    def leg_expansion(length, n):
        if length / n <= h_bend:
            return 1.0
        qa = min(_geometric_ratio(h_bend, n, length), v["mesh.max_growth"])
        return min(qa ** (n - 1), MAX_LEG_EXPANSION)
    e_in = leg_expansion(bend.inlet_length, n_in)
    e_out = leg_expansion(bend.outlet_length, n_out)
    return MeshPlan(bend, n_core, n_radial, n_seg, n_per_seg, n_in, n_out,
                    radial_expansion=1.0 / q ** (n_radial - 1), radial_growth=q,
                    wall_cell=h_corner, inlet_expansion=1.0 / e_in, outlet_expansion=e_out,
                    y_plus_range=yp, u_tau=u_tau, reynolds=rho * u * d / mu, notes=notes)


def _stations(bend: Bend, n_seg: int):
    """(axis point, tangent, bend angle theta in rad or None) at every block-layer boundary,
    inlet first."""
    p0, t0 = bend.axis_at_bend(0.0)
    out = [(bend.inlet_centre, t0, None)]
    for j in range(n_seg + 1):
        theta = bend.angle * j / n_seg
        p, t = bend.axis_at_bend(theta)
        out.append((p, t, theta))
    p_end, t_end = bend.end
    out.append((bend.outlet_centre, t_end, None))
    return out


def _corner_angle(j):
    """Circumferential angle phi (rad) of O-grid corner j = 0..3: 135, 45, -45, -135 deg, so the
    extrados (phi = 0) and the intrados (180) run through the middle of ring blocks."""
    return math.radians(135.0 - 90.0 * j)


def _edge_mid_angle(k):
    """Circumferential angle phi (rad) of the middle of the arc from corner k to corner k + 1."""
    return math.radians(90.0 - 90.0 * k)


def _fmt(p):
    return "(" + " ".join(f"{c:.10g}" for c in p) + ")"


def block_mesh_dict(mp: MeshPlan) -> str:
    bend = mp.bend
    r = bend.diameter / 2
    st = _stations(bend, mp.n_segments)
    verts, edges, blocks = [], [], []
    for p, t, _ in st:
        for j in range(4):
            verts.append(Bend.section_point(p, t, _corner_angle(j), CORE_CORNER * r))
        for j in range(4):
            verts.append(Bend.section_point(p, t, _corner_angle(j), r))
    def vid(i, j):
        return 8 * i + j
    for i, (p, t, _) in enumerate(st):
        for k in range(4):
            mid = _edge_mid_angle(k)
            edges.append((vid(i, k), vid(i, (k + 1) % 4),
                          Bend.section_point(p, t, mid, CORE_EDGE_MID * r)))
            edges.append((vid(i, 4 + k), vid(i, 4 + (k + 1) % 4), Bend.section_point(p, t, mid, r)))
    for i in range(len(st) - 1):
        theta_a, theta_b = st[i][2], st[i + 1][2]
        if theta_a is not None and theta_b is not None:
            pm, tm = bend.axis_at_bend(0.5 * (theta_a + theta_b))
            for j in range(4):
                edges.append((vid(i, j), vid(i + 1, j),
                              Bend.section_point(pm, tm, _corner_angle(j), CORE_CORNER * r)))
                edges.append((vid(i, 4 + j), vid(i + 1, 4 + j),
                              Bend.section_point(pm, tm, _corner_angle(j), r)))
        if i == 0:
            n_ax, g_ax = mp.n_inlet, mp.inlet_expansion
        elif i == len(st) - 2:
            n_ax, g_ax = mp.n_outlet, mp.outlet_expansion
        else:
            n_ax, g_ax = mp.n_per_segment, 1.0
        core = [vid(i, j) for j in range(4)] + [vid(i + 1, j) for j in range(4)]
        blocks.append((core, (mp.n_core, mp.n_core, n_ax), (1.0, 1.0, g_ax)))
        for k in range(4):
            k1 = (k + 1) % 4
            base = lambda s: [vid(s, k1), vid(s, k), vid(s, 4 + k), vid(s, 4 + k1)]
            blocks.append((base(i) + base(i + 1), (mp.n_core, mp.n_radial, n_ax),
                           (1.0, mp.radial_expansion, g_ax)))

    def section_faces(i):
        faces = [[vid(i, j) for j in range(4)]]
        for k in range(4):
            k1 = (k + 1) % 4
            faces.append([vid(i, k1), vid(i, k), vid(i, 4 + k), vid(i, 4 + k1)])
        return faces
    wall_faces = [[vid(i, 4 + k), vid(i, 4 + (k + 1) % 4), vid(i + 1, 4 + (k + 1) % 4),
                   vid(i + 1, 4 + k)] for i in range(len(st) - 1) for k in range(4)]

    lines = [FOAM_HEADER.format(cls="dictionary", obj="blockMeshDict"),
             "// Generated by erodem-case from case.toml: edit the case file, not this one.",
             f"// {mp.n_cells} cells; O-grid, {mp.n_segments} bend segments",
             "convertToMeters 1;", "", "vertices", "("]
    lines += [f"    {_fmt(p)} // {n}" for n, p in enumerate(verts)]
    lines += [");", "", "blocks", "("]
    for vs, n, g in blocks:
        lines.append(f"    hex ({' '.join(map(str, vs))}) ({n[0]} {n[1]} {n[2]}) "
                     f"simpleGrading ({g[0]:.10g} {g[1]:.10g} {g[2]:.10g})")
    lines += [");", "", "edges", "("]
    lines += [f"    arc {a} {b} {_fmt(p)}" for a, b, p in edges]
    lines += [");", "", "boundary", "("]
    def patch(name, kind, faces):
        out = [f"    {name}", "    {", f"        type {kind};", "        faces", "        ("]
        out += [f"            ({' '.join(map(str, f))})" for f in faces]
        return out + ["        );", "    }"]
    lines += patch("inlet", "patch", section_faces(0))
    lines += patch("outlet", "patch", section_faces(len(st) - 1))
    lines += patch("walls", "wall", wall_faces)
    lines += [");", "", "mergePatchPairs", "(", ");", ""]
    return "\n".join(lines)


FOAM_HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
"""
