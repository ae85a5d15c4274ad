"""The development run of a pipe's particle inlet state (docs/fix_insert_sample.md, "Development
run"): sand fed as the case feeds it (particles.velocity along the axis, +- the uniform
particles.velocity_fluctuation per component, uniform over the face) into a periodic straight
segment of the case's own inlet leg, in the case's own frozen gas field, until it has travelled
metres; the states of the particles crossing planes at increasing travelled distance s show
where the statistics stop changing, and the crossings at the chosen distance are the sample that
`fix insert/sample` (particles.inlet = developed) feeds the elbow from.

Why a periodic segment of the leg: the gas the sand develops in is the gas it then meets (same
mesh, same solution, the leg's nearly developed profile 20-40 D after its uniform inlet), and the
travelled distance is unbounded at the cost of a 0.4 m box. The particles' unwrapped axial
coordinate (LIGGGHTS' image flags, dump xu) minus the feed face's gives the distance each has
travelled. Only spheres, no particle-particle contact (dem.stepping multirate).

    python3 -m erodem.case.inlet_develop GAS_CASE OUT_DIR [--np N] [--length 10] [--sample-at 8]

GAS_CASE: a case with field.h5 and geometry/bend.json (e.g. an elbow90 case after its export
stage). OUT_DIR gets in.develop, pipe.stl, feed.csv (the feed as a sample), dev.dump,
development.csv (statistics against s), sample.csv (the sample) and development.png.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

from . import dem_script, params

SAMPLE_COLUMNS = "x1,x2,ua,u1,u2,wa,w1,w2,diameter"

# The segment of the inlet leg (x from -inlet_length to 0 in the case frame, docs/case_geometry.md)
SEGMENT = (-0.5, -0.1)    # m: 4 D upstream of the bend (its pressure field reaches ~1-2 D)
FEED_X = -0.45            # m: the feed face inside the periodic segment
ALONG = 16                # facet rings along the segment


def wall_polygon(v):
    """Vertices around the case's pipe wall: its mesh's cells around (a multiple of 4, at the
    mesh scale), vertices at 2 pi i / n from +y as erodem_gas writes geometry/wall.stl (elbow90:
    32, checked against its wall.stl). The development pipe is the same polygon, so that the
    sample's positions near the wall fit the case's wall."""
    return max(4, int(round(v["mesh.cells_around"] * v["mesh.scale"] / 4.0)) * 4)


def pipe_stl(radius, x0, x1, around, along=ALONG):
    """ASCII STL of the open polygonal pipe (`around` vertices on the circle of `radius`, one at
    +y) about the x axis from x0 to x1, normals inward (towards the axis, where the particles are)."""
    lines = ["solid pipe"]
    for j in range(along):
        xa, xb = x0 + (x1 - x0) * j / along, x0 + (x1 - x0) * (j + 1) / along
        for i in range(around):
            t0, t1 = 2 * math.pi * i / around, 2 * math.pi * (i + 1) / around
            p = [(xa, radius * math.cos(t0), radius * math.sin(t0)),
                 (xb, radius * math.cos(t0), radius * math.sin(t0)),
                 (xb, radius * math.cos(t1), radius * math.sin(t1)),
                 (xa, radius * math.cos(t1), radius * math.sin(t1))]
            tm = 0.5 * (t0 + t1)
            n = (0.0, -math.cos(tm), -math.sin(tm))
            for tri in ((p[0], p[2], p[1]), (p[0], p[3], p[2])):
                lines.append(f"  facet normal {n[0]!r} {n[1]!r} {n[2]!r}")
                lines.append("    outer loop")
                lines += [f"      vertex {q[0]!r} {q[1]!r} {q[2]!r}" for q in tri]
                lines += ["    endloop", "  endfacet"]
    lines.append("endsolid pipe")
    return "\n".join(lines) + "\n"


def feed_rows(v, n, rng):
    """n rows of the case's feed (dem_script's fix insert/stream): velocity particles.velocity
    along the axis plus a uniform [-f, f] per component, no spin, uniform over the face's area
    (centres up to R - d/2 from the axis)."""
    import numpy as np
    d = v["particles.diameter"]
    r_max = 0.5 * v["geometry.diameter"] - 0.5 * d
    r = r_max * np.sqrt(rng.random(n))
    phi = 2 * math.pi * rng.random(n)
    f = v["particles.velocity_fluctuation"]
    u = rng.uniform(-f, f, size=(n, 3))
    u[:, 0] += v["particles.velocity"]
    u[:, 0] = np.maximum(u[:, 0], 1e-3)   # crosses the face downstream (f < v0 in the templates)
    rows = np.zeros((n, 9))
    rows[:, 0], rows[:, 1] = r * np.cos(phi), r * np.sin(phi)
    rows[:, 2:5] = u
    rows[:, 8] = d
    return rows


def write_sample(path, rows, comment):
    import numpy as np
    with open(path, "w", encoding="utf-8") as f:
        for line in comment.splitlines():
            f.write(f"# {line}\n")
        f.write(SAMPLE_COLUMNS + "\n")
        np.savetxt(f, rows, delimiter=",", fmt="%.9g")


def script(v, field, feed_rate, feed_time, run_time, dump_every, np_ranks):
    """in.develop: the periodic segment, the case's contact law under multirate stepping."""
    c = dem_script.contact_settings(v)
    dt = c["dt"]
    R = 0.5 * v["geometry.diameter"]
    skin = dem_script.neighbor_skin(v)
    pad = R + skin + 0.005
    g = v["geometry.gravity"]
    g_mag = math.sqrt(sum(x * x for x in g))
    kn, kt, mu = v["dem.kn"], v["dem.kt"], v["dem.friction"]
    gw = c["gamman_wall"]
    m_feed = feed_rate * feed_time
    steps = int(round(run_time / dt))
    L = [
        "# erodem inlet development run (erodem.case.inlet_develop): the case's feed in a periodic",
        "# segment of its inlet leg, its gas field; distance travelled = xu - feed face",
        "atom_style granular",
        "atom_modify map array sort 0 0",
        "boundary p f f",
        "newton off",
        "communicate single vel yes",
        "units si",
        f"region box block {SEGMENT[0]!r} {SEGMENT[1]!r} {-pad!r} {pad!r} {-pad!r} {pad!r} units box",
        "create_box 2 box",
        f"neighbor {skin!r} bin",
        f"neigh_modify delay 0 binsize {0.25 * v['geometry.diameter']!r}",
        f"fix m1 all property/global kn peratomtypepair 2 {kn!r} {kn!r} {kn!r} {kn!r}",
        f"fix m2 all property/global kt peratomtypepair 2 {kt!r} {kt!r} {kt!r} {kt!r}",
        f"fix m3 all property/global gamman peratomtypepair 2 {gw!r} {gw!r} {gw!r} {gw!r}",
        "fix m4 all property/global gammat peratomtypepair 2 0.0 0.0 0.0 0.0",
        f"fix m5 all property/global coefficientFriction peratomtypepair 2 {mu!r} {mu!r} {mu!r} {mu!r}",
        "pair_style none",
        f"timestep {dt!r}",
        "fix wall all mesh/surface file pipe.stl type 2",
        "fix walls all wall/gran model hooke/stiffness tangential history mesh n_meshes 1 meshes wall",
        f"fix grav all gravity {g_mag!r} vector {' '.join(repr(x / g_mag) for x in g)}",
        f"fix gas all cfd/frozen file {field} every 1",
        f"fix integr all multirate wall walls substeps {c['substeps']}",
        f"fix ins all insert/sample file feed.csv massrate {feed_rate!r} seed {v['dem.seed']} "
        f"centre {FEED_X!r} 0 0 axis 1 0 0 e1 0 1 0 radius {R!r} "
        f"density {v['particles.density']!r} every 5 mass {m_feed!r}",
        "thermo_style custom step time atoms f_ins[1] cpu",
        f"thermo {max(1, steps // 50)}",
        "thermo_modify lost ignore norm no",
        f"dump d all custom {dump_every} dev.dump id xu y z vx vy vz omegax omegay omegaz radius",
        "dump_modify d sort id",
        f"run {steps}",
    ]
    return "\n".join(L) + "\n"


def dump_blocks(dump_path):
    """The (n, 11) arrays of a `dump custom ... id xu y z vx vy vz omegax omegay omegaz radius`
    file, one per dump, rows sorted by id (dump_modify sort id)."""
    import numpy as np
    with open(dump_path, encoding="utf-8") as f:
        while True:
            line = f.readline()
            if not line:
                return
            if not line.startswith("ITEM: NUMBER OF ATOMS"):
                continue
            n = int(f.readline())
            for _ in range(5):   # BOX BOUNDS + 3 lines, ATOMS header
                f.readline()
            text = "".join(f.readline() for _ in range(n))
            yield np.fromstring(text, sep=" ").reshape(n, 11) if n else np.zeros((0, 11))


def crossings(dump_path, x_face, distances):
    """{s: array of rows (x1, x2, ua, u1, u2, wa, w1, w2, diameter)} of the particles crossing
    the plane at travelled distance s (xu = x_face + s), linearly interpolated between the two
    dumps around the crossing; each particle once per plane (its first crossing), by id."""
    import numpy as np
    out = {s: [] for s in distances}
    seen = {s: set() for s in distances}
    prev = None
    for block in dump_blocks(dump_path):
        if prev is not None and len(block) and len(prev):
            ids = block[:, 0]
            k = np.searchsorted(prev[:, 0], ids)
            ok = (k < len(prev)) & (prev[np.minimum(k, len(prev) - 1), 0] == ids)
            a, b = prev[k[ok]], block[ok]
            sa, sb = a[:, 1] - x_face, b[:, 1] - x_face
            for s in distances:
                hit = (sa < s) & (sb >= s)
                for r in np.nonzero(hit)[0]:
                    pid = int(b[r, 0])
                    if pid in seen[s]:
                        continue
                    seen[s].add(pid)
                    w = (s - sa[r]) / (sb[r] - sa[r])
                    q = a[r] + w * (b[r] - a[r])
                    out[s].append([q[2], q[3], q[4], q[5], q[6], q[7], q[8], q[9], 2 * q[10]])
        prev = block
    return {s: np.array(rows).reshape(-1, 9) for s, rows in out.items()}


def statistics(rows, R):
    """One line of development.csv for the crossings `rows` at one plane."""
    import numpy as np
    r = np.hypot(rows[:, 0], rows[:, 1]) / R
    spin = np.sqrt(rows[:, 5] ** 2 + rows[:, 6] ** 2 + rows[:, 7] ** 2)
    return {
        "n": len(rows),
        "ua_mean": rows[:, 2].mean(), "ua_std": rows[:, 2].std(),
        "ut_rms": math.sqrt(float((rows[:, 3] ** 2 + rows[:, 4] ** 2).mean() / 2)),
        "spin_mean": spin.mean(), "spin_rms": math.sqrt(float((spin ** 2).mean())),
        "r_mean": r.mean(),
        "frac_r_gt_0.8": float((r > 0.8).mean()),
    }


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m erodem.case.inlet_develop", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gas_case")
    ap.add_argument("out")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--length", type=float, default=10.0, help="m, longest travelled distance")
    ap.add_argument("--sample-at", type=float, default=8.0, help="m, distance of the sample plane")
    ap.add_argument("--rate", type=float, default=6000.0, help="particles/s fed")
    ap.add_argument("--feed-time", type=float, default=0.2, help="s of feeding")
    ap.add_argument("--analyse-only", action="store_true")
    a = ap.parse_args(argv)
    import numpy as np
    v = params.load_case(os.path.join(a.gas_case, "case.toml"))
    v = dict(v)
    v["dem.stepping"] = "multirate"
    os.makedirs(a.out, exist_ok=True)
    R = 0.5 * v["geometry.diameter"]
    m = dem_script.sphere_mass(v["particles.density"], v["particles.diameter"])
    distances = [0.1, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0]
    distances = [s for s in distances if s <= a.length] 
    if a.sample_at not in distances:
        distances = sorted(distances + [a.sample_at])
    info = {}
    if not a.analyse_only:
        rng = np.random.default_rng(v["dem.seed"])
        write_sample(os.path.join(a.out, "feed.csv"), feed_rows(v, 4000, rng),
                     "the case's feed: particles.velocity along the axis +- "
                     "particles.velocity_fluctuation, uniform over the face")
        with open(os.path.join(a.out, "pipe.stl"), "w", encoding="utf-8") as f:
            f.write(pipe_stl(R, *SEGMENT, wall_polygon(v)))
        # long enough for the slowest fed particle to travel `length` at ~ the gas speed after
        # its acceleration (a 0.1 s margin)
        run_time = a.feed_time + 0.1 + a.length / (0.8 * v["gas.velocity"])
        dt = dem_script.contact_settings(v)["dt"]
        dump_every = max(1, int(round(4e-4 / dt)))
        field = os.path.abspath(os.path.join(a.gas_case, "field.h5"))
        with open(os.path.join(a.out, "in.develop"), "w", encoding="utf-8") as f:
            f.write(script(v, field, a.rate * m, a.feed_time, run_time, dump_every, a.np))
        erodem = os.path.join(os.environ.get("ERODEM_BIN", ""), "erodem")
        cmd = [erodem, "-in", "in.develop", "-log", "log.develop", "-echo", "none"]
        if a.np > 1:
            cmd = ["mpirun", "-np", str(a.np)] + cmd
        t0, c0 = time.time(), os.times()
        subprocess.run(cmd, cwd=a.out, check=True, stdout=subprocess.DEVNULL)
        c1 = os.times()
        info = {"wall_s": time.time() - t0, "cpu_s": c1.children_user + c1.children_system
                - c0.children_user - c0.children_system, "ranks": a.np,
                "load_average_1min_at_end": os.getloadavg()[0], "run_time_s": run_time,
                "fed_particles_per_s": a.rate, "feed_time_s": a.feed_time}
    cross = crossings(os.path.join(a.out, "dev.dump"), FEED_X, distances)
    stats = [dict(s=s, **statistics(cross[s], R)) for s in distances if len(cross[s])]
    keys = list(stats[0])
    with open(os.path.join(a.out, "development.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(keys) + "\n")
        for st in stats:
            f.write(",".join(f"{st[k]:.6g}" for k in keys) + "\n")
    sample = cross[a.sample_at]
    write_sample(os.path.join(a.out, "sample.csv"), sample,
                 f"erodem inlet state sample: {len(sample)} particles crossing the plane "
                 f"{a.sample_at:g} m after the feed face of a development run\n"
                 f"(erodem.case.inlet_develop, gas case {os.path.basename(os.path.abspath(a.gas_case))}, "
                 f"gas {v['gas.velocity']:g} m/s, {v['particles.diameter'] * 1e6:g} um, "
                 f"fed at {v['particles.velocity']:g} +- {v['particles.velocity_fluctuation']:g} m/s)\n"
                 "frame: axis = flow direction at the plane, e1 = the pipe's y, e2 = axis x e1; "
                 "schema docs/fix_insert_sample.md")
    if info:
        with open(os.path.join(a.out, "run.json"), "w", encoding="utf-8") as f:
            json.dump(info, f, indent=1)
    plot(stats, v, os.path.join(a.out, "development.png"), a.sample_at)
    for st in stats:
        print(" ".join(f"{k}={st[k]:.4g}" for k in keys))
    return 0


def plot(stats, v, path, sample_at):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    s = [st["s"] for st in stats]
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    ax[0].plot(s, [v["gas.velocity"] - st["ua_mean"] for st in stats], "o-")
    ax[0].set_ylabel("velocity lag U_bulk - mean u_axial (m/s)")
    ax[1].plot(s, [st["spin_mean"] for st in stats], "o-", label="mean |omega|")
    ax[1].set_ylabel("spin (rad/s)")
    ax[2].plot(s, [st["r_mean"] for st in stats], "o-", label="mean r/R")
    ax[2].plot(s, [st["frac_r_gt_0.8"] for st in stats], "s-", label="fraction r/R > 0.8")
    ax[2].plot(s, [st["ut_rms"] / 10 for st in stats], "^-", label="rms transverse u / 10 m/s")
    ax[2].legend(fontsize=7)
    for a_ in ax:
        a_.set_xlabel("distance travelled s (m)")
        a_.axvline(sample_at, color="grey", ls=":")
        a_.grid(alpha=0.3)
    fig.suptitle("inlet development: the case's feed in a periodic segment of its inlet leg")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    sys.exit(main())
