"""Contact calibration of the dem stage: what a 150 um sand sphere FEELS on the generated wall.

A single sphere, gas and gravity off, is shot along a wall facet's normal at the facet's centroid
in the inlet leg of a (coarse) U-bend case; the contact lines are the dem stage's own (extracted
from the in.dem it generates) at the stage's own time step. From the per-step position and
velocity the test measures
  * the contact time: zero crossings of the overlap r - (distance of the centre from the facet
    plane), interpolated linearly between steps;
  * the restitution: minus the ratio of the normal velocities after and before.
Expected values are computed here from the paper's Table 1 (docs/model.md: k_n = 2100 N/m, e = 0.8)
with the damped linear oscillator (textbook; Ting & Corkum, J. Eng. Mech. 1992 for eta(e)):
  eta = -2 ln e sqrt(m k / (ln^2 e + pi^2)),  t_c = pi / sqrt(k/m_eff - (eta / (2 m_eff))^2)
with m_eff = m for the wall and m/2 for two equal spheres; within 1 % (pair e: 2 %, see there).
A third check aims at a valley edge between two facets (the bottom line of the leg): the sphere
overlaps both facets, erodem's fix wall/gran resolves the deeper one only (facet_merge_angle,
docs/fix_wall_gran.md), and the contact is the facet's, up to the tilt of the facets against the
sphere's path (LIGGGHTS' stock loop resolved both: twice k_n, DESIGN.md's "twice kn" figure).
"""
import math
import os
import unittest

import numpy as np

import dem_util as du
from require import require_tools, require_programs

KN = 2100.0            # N/m, paper Table 1
E = 0.8                # -, paper Table 1
DIAMETER = 150e-6      # m
DENSITY = 2650.0       # kg/m3
MASS = DENSITY * math.pi / 6.0 * DIAMETER ** 3
SPEED = 10.0           # m/s normal impact speed
GAP_STEPS = 20         # the sphere starts this many steps of flight from the wall
LEG_X = 0.15           # m, impacts at x = -LEG_X in the 0.3 m inlet leg (mesh scale 0.5)


def expected_contact_time(m_eff):
    ln_e = math.log(E)
    eta = -2.0 * ln_e * math.sqrt(m_eff * KN / (ln_e ** 2 + math.pi ** 2))
    return math.pi / math.sqrt(KN / m_eff - (eta / (2.0 * m_eff)) ** 2)


SCRIPT = """atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
read_data data.lmp
neighbor 0.001 bin
neigh_modify delay 0
{dt_line}
{contact}
fix integr all nve/sphere
variable t equal time
{prints}
run {steps}
"""


class ContactCalibration(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        require_tools("erodem", "erodem-case")
        require_programs("blockMesh")
        cls.tmp = du.new_tmp("dem_cal_")
        cls.case = os.path.join(cls.tmp, "case")
        for args in (("new", "ubend", cls.case, "--set", "mesh.scale=0.5", "--set",
                      "geometry.inlet_length=0.3", "--set", "geometry.outlet_length=0.3"),
                     ("run", cls.case, "--until", "mesh")):
            rc, out = du.case_tool(*args, cwd=cls.tmp)
            if rc != 0:
                raise AssertionError(f"erodem-case {args[0]} failed:\n{out[-2000:]}")
        cls.values, cls.dt_line, cls.contact = du.contact_block(cls.case)
        cls.dt = float(cls.dt_line.split()[3])
        cls.normals, cls.verts = du.read_stl(os.path.join(cls.case, "geometry", "wall.stl"))
        os.makedirs(os.path.join(cls.case, "dem"), exist_ok=True)
        cls.failed = False

    @classmethod
    def tearDownClass(cls):
        if not cls.failed:
            du.shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_spheres(self, name, spheres, steps):
        """spheres: [(position, velocity)]; returns per-step arrays t, x [n,k,3], v [n,k,3]."""
        d = os.path.join(self.case, "dem")
        with open(os.path.join(d, f"{name}.data"), "w") as f:
            f.write(f"calibration\n\n{len(spheres)} atoms\n2 atom types\n"
                    "-0.4 0.2 xlo xhi\n-0.05 0.3 ylo yhi\n-0.05 0.05 zlo zhi\n\nAtoms\n\n")
            for i, (p, _) in enumerate(spheres, 1):
                f.write(f"{i} 1 {DIAMETER!r} {DENSITY!r} {p[0]!r} {p[1]!r} {p[2]!r}\n")
            f.write("\nVelocities\n\n")
            for i, (_, u) in enumerate(spheres, 1):
                f.write(f"{i} {u[0]!r} {u[1]!r} {u[2]!r} 0 0 0\n")
        cols = " ".join(f"${{x{i}}} ${{y{i}}} ${{z{i}}} ${{u{i}}} ${{v{i}}} ${{w{i}}}"
                        for i in range(1, len(spheres) + 1))
        prints = "\n".join(
            f"variable x{i} equal x[{i}]\nvariable y{i} equal y[{i}]\nvariable z{i} equal z[{i}]\n"
            f"variable u{i} equal vx[{i}]\nvariable v{i} equal vy[{i}]\nvariable w{i} equal vz[{i}]"
            for i in range(1, len(spheres) + 1))
        prints += f'\nfix hist all print 1 "${{t}} {cols}" file {name}.hist screen no'
        with open(os.path.join(d, f"in.{name}"), "w") as f:
            f.write(SCRIPT.replace("read_data data.lmp", f"read_data {name}.data").format(
                dt_line=self.dt_line, contact=self.contact, prints=prints, steps=steps))
        rc, out = du.run([os.path.join(du.bin_dir(), "erodem"), "-in", f"in.{name}", "-log",
                          f"log.{name}", "-echo", "none"], d)
        if rc != 0:
            type(self).failed = True
            self.fail(f"erodem failed on in.{name} in {d}:\n{out[-2000:]}")
        h = np.loadtxt(os.path.join(d, f"{name}.hist"), comments="#")
        k = len(spheres)
        return h[:, 0], h[:, 1:].reshape(len(h), k, 6)[:, :, :3], h[:, 1:].reshape(len(h), k, 6)[:, :, 3:]

    def contact_window(self, t, overlap):
        """Start and end of the (single) contact from the sign changes of the overlap."""
        i = np.where(overlap > 0)[0]
        self.assertGreater(len(i), 10, "no contact resolved")
        self.assertTrue(np.all(np.diff(i) == 1), "more than one contact")
        a, b = i[0], i[-1]
        t0 = t[a - 1] + (t[a] - t[a - 1]) * -overlap[a - 1] / (overlap[a] - overlap[a - 1])
        t1 = t[b] + (t[b + 1] - t[b]) * overlap[b] / (overlap[b] - overlap[b + 1])
        return t0, t1, len(i)

    def leg_facet(self):
        """A facet of the inlet leg (x near -0.15 m) and its outward unit normal."""
        c = self.verts.mean(axis=1)
        i = int(np.argmin(np.abs(c[:, 0] + LEG_X) + np.abs(c[:, 2] + 0.01)))
        n = self.normals[i] / np.linalg.norm(self.normals[i])
        return c[i], n

    def test_wall_contact_time_and_restitution(self):
        c, n = self.leg_facet()
        r = 0.5 * DIAMETER
        start = c - n * (r + GAP_STEPS * SPEED * self.dt)
        steps = 2 * GAP_STEPS + 3 * int(expected_contact_time(MASS) / self.dt)
        t, x, v = self.run_spheres("wall", [(start, SPEED * n)], steps)
        overlap = r + (x[:, 0, :] - c) @ n
        t0, t1, nsteps = self.contact_window(t, overlap)
        tc = expected_contact_time(MASS)
        e = -(v[-1, 0, :] @ n) / (v[0, 0, :] @ n)
        print(f"wall: dt = {self.dt:.4e} s, contact {t1 - t0:.5e} s over {nsteps} steps "
              f"(expected {tc:.5e} s), e = {e:.5f}")
        self.assertAlmostEqual((t1 - t0) / tc, 1.0, delta=0.01)
        self.assertAlmostEqual(e / E, 1.0, delta=0.01)

    def test_particle_pair_contact_time_and_restitution(self):
        # two spheres head-on along x on the leg axis, far from the wall
        r = 0.5 * DIAMETER
        gap = GAP_STEPS * 2 * SPEED * self.dt
        a = np.array([-LEG_X - r - 0.5 * gap, 0.0, 0.0])
        b = np.array([-LEG_X + r + 0.5 * gap, 0.0, 0.0])
        tc = expected_contact_time(0.5 * MASS)
        steps = 2 * GAP_STEPS + 3 * int(tc / self.dt)
        t, x, v = self.run_spheres("pair", [(a, (SPEED, 0, 0)), (b, (-SPEED, 0, 0))], steps)
        overlap = 2 * r - np.linalg.norm(x[:, 1, :] - x[:, 0, :], axis=1)
        t0, t1, nsteps = self.contact_window(t, overlap)
        e = -(v[-1, 1, 0] - v[-1, 0, 0]) / (v[0, 1, 0] - v[0, 0, 0])
        print(f"pair: contact {t1 - t0:.5e} s over {nsteps} steps (expected {tc:.5e} s), "
              f"e = {e:.5f}")
        # the stage's time step resolves the wall contact with 50 steps, the shorter pair
        # contact (m_eff = m/2) with 35: the integration error of e grows to ~1 %, hence 2 %
        self.assertAlmostEqual((t1 - t0) / tc, 1.0, delta=0.01)
        self.assertAlmostEqual(e / E, 1.0, delta=0.02)

    def test_valley_edge_like_a_facet(self):
        # the leg's bottom line z = -D/2 is a mesh edge (cells_around is a multiple of 4): a
        # sphere falling on it overlaps the two facets beside it at once. erodem's fix wall/gran
        # resolves only the deeper one (facet_merge_angle, docs/fix_wall_gran.md); LIGGGHTS'
        # stock loop resolved both and the contact was stiffer (3.48 us and e = 0.730 at 10 m/s).
        # The sphere now presses on one facet plane, tilted by alpha/2 against its path (alpha:
        # the angle between the two facet normals), and the two planes take turns: along its path
        # it feels k_n cos^2(alpha/2) and eta cos^2(alpha/2), hence a contact time of
        # t_c / cos(alpha/2) (+1.96 % at this mesh's 22.5 deg) and e^cos(alpha/2) (+0.4 %).
        R = 0.5 * self.values["geometry.diameter"]
        r = 0.5 * DIAMETER
        n = np.array([0.0, 0.0, 1.0])  # into the pipe
        start = np.array([-LEG_X, 0.0, -R + r + (GAP_STEPS + 0.5) * SPEED * self.dt])
        steps = 2 * GAP_STEPS + 3 * int(expected_contact_time(MASS) / self.dt)
        t, x, v = self.run_spheres("edge", [(start, -SPEED * n)], steps)
        # the facets beside the bottom line there: the wall triangles near (x, z) = (-LEG_X, -R)
        c = self.verts.mean(axis=1)
        near = np.where((np.abs(c[:, 0] + LEG_X) < 0.01) & (c[:, 2] < -0.8 * R))[0]
        unit = self.normals[near] / np.linalg.norm(self.normals[near], axis=1)[:, None]
        dist = np.abs((x[:, 0, None, :] - self.verts[near][None, :, 0, :]) * unit[None]).sum(-1)
        overlap = r - dist.min(axis=1)  # the faceted solid's overlap: nearest facet plane
        half_alpha = math.acos(np.abs(unit[:, 2]).max())
        t0, t1, nsteps = self.contact_window(t, overlap)
        tc = expected_contact_time(MASS) / math.cos(half_alpha)
        e = -(v[-1, 0, :] @ n) / (v[0, 0, :] @ n)
        e_expected = E ** math.cos(half_alpha)
        lateral = np.linalg.norm(v[-1, 0, :2])
        print(f"valley edge (facets {2 * math.degrees(half_alpha):.2f} deg apart): contact "
              f"{t1 - t0:.5e} s over {nsteps} steps (expected {tc:.5e} s), e = {e:.5f} "
              f"(expected {e_expected:.5f}), sideways {lateral:.3e} m/s")
        self.assertAlmostEqual((t1 - t0) / tc, 1.0, delta=0.01)
        self.assertAlmostEqual(e / e_expected, 1.0, delta=0.01)
        # the facets' sideways pushes cancel but for the last ones: a bang-bang in the valley
        # leaves at most about two steps' sideways impulse, 2 k_n overlap_max sin(alpha/2) dt / m
        kick = 2.0 * KN * overlap.max() * math.sin(half_alpha) * self.dt / MASS
        self.assertLess(lateral, kick)


if __name__ == "__main__":
    unittest.main()
