"""The LIGGGHTS input of the dem stage (DIR/dem/in.dem): text generated from case.toml.

Contact law: linear spring-dashpot (docs/model.md eqs. 6-9), LIGGGHTS `hooke/stiffness` with the
paper's k_n, k_t; the normal damping from the restitution coefficient (Ting & Corkum 1992, as
coupling/physics/contact.h), given per unit mass because hooke/stiffness multiplies gamman by the
pair's effective mass: m for particle-wall, m/2 for two equal particles. The contact time and the
time step are those of contact.h: t_c = pi / sqrt(k/m - (eta/2m)^2), dt = t_c / steps_per_contact.
docs/dem_stage.md explains the calibration (a sphere on a facet of the generated wall feels k_n,
e as given: no wall factor) and the mass balance.

Particle shapes (particles.shape, particle_shape.py): a non-sphere has the sphere's volume and
mass, so the contact time and time step are the same; it is an atom_style superquadric particle
inserted by fix particletemplate/superquadric with a random orientation, integrated by fix
nve/superquadric, with `surface superquadric` in pair_style gran and fix wall/gran
(LIGGGHTS-PUBLIC's syntax). The skin, the insertion extrusion and the box padding use its
bounding radius.
"""
import math
import os
import re

from . import particle_shape

PARTICLE_TYPE = 1   # atom type of the particles
WALL_TYPE = 2       # atom type of the wall meshes (material pair 1-2)


# --- contact physics: Python twin of coupling/physics/contact.h ------------------------------

def sphere_mass(density, diameter):
    return density * math.pi / 6.0 * diameter ** 3


def damping_from_restitution(e, k, m_eff):
    """Ting & Corkum (1992): eta = -2 ln(e) sqrt(m k / (ln^2 e + pi^2)) [kg/s]."""
    ln_e = math.log(e)
    return -2.0 * ln_e * math.sqrt(m_eff * k / (ln_e ** 2 + math.pi ** 2))


def contact_time(k, m_eff, eta=0.0):
    """Damped oscillator: t_c = pi / sqrt(k/m - (eta/2m)^2)."""
    return math.pi / math.sqrt(k / m_eff - (eta / (2.0 * m_eff)) ** 2)


def coarse_graining(v):
    """alpha of particles.coarse_graining (1: off)."""
    return float(v.get("particles.coarse_graining", 1.0))


def parcel_diameter(v):
    """Diameter [m] of the simulated particles: alpha d (d itself without coarse graining)."""
    return coarse_graining(v) * v["particles.diameter"]


def contact_settings(v):
    """Contact coefficients and time step for the case values v (flat dotted dict), from the
    particle's own mass (density x the shape's volume).

    The coefficients are the ORIGINALS' (Table 1 for one particle of particles.diameter); under
    coarse graining the script's `coarsegraining` command scales them to the parcel's (k x alpha,
    gamman / alpha: docs/command_coarsegraining.md), which lasts alpha times longer in contact:
    the time step is taken from the parcel's contact time, alpha t_c."""
    alpha = coarse_graining(v)
    m = particle_shape.mass(v)
    kn, e = v["dem.kn"], v["dem.restitution"]
    eta_wall = damping_from_restitution(e, kn, m)          # particle-wall: m_eff = m
    eta_pair = damping_from_restitution(e, kn, 0.5 * m)    # two equal particles: m_eff = m/2
    tc = alpha * contact_time(kn, m, eta_wall)
    dt_contact = tc / v["dem.steps_per_contact"]
    # dem.stepping multirate: LIGGGHTS' timestep is the free-flight step, a whole number of contact
    # steps (fix multirate sub-steps the wall contacts at dt_contact: docs/fix_multirate.md)
    substeps = (max(1, int(round(v["dem.free_flight_step"] / dt_contact)))
                if v["dem.stepping"] == "multirate" else 1)
    return {"mass": m, "parcel_mass": alpha ** 3 * m, "eta_wall": eta_wall, "eta_pair": eta_pair,
            "gamman_wall": eta_wall / m, "gamman_pair": eta_pair / (0.5 * m),
            "contact_time": tc, "dt_contact": dt_contact, "substeps": substeps,
            "dt": substeps * dt_contact}


# --- geometry helpers ---------------------------------------------------------------------

_VERTEX = re.compile(r"vertex\s+(\S+)\s+(\S+)\s+(\S+)")


def stl_bounds(paths):
    lo, hi = [math.inf] * 3, [-math.inf] * 3
    for p in paths:
        with open(p, encoding="utf-8") as f:
            for m in _VERTEX.finditer(f.read()):
                for i in range(3):
                    c = float(m.group(i + 1))
                    lo[i], hi[i] = min(lo[i], c), max(hi[i], c)
    return lo, hi


def steps_of(interval, dt):
    return max(1, int(round(interval / dt)))


def run_steps(v, dt):
    """Step counts of the run. The wear files are written every out_every steps from step 0, so
    the fill and the window are made whole multiples of it: the first file after the fill then
    has an empty window (skipped by erodem-post) and the last falls on the end of the run.
    The fill and the window thus differ from fill_time and wear_time by less than half an
    output interval each (nothing when they are multiples of output_interval)."""
    wear = steps_of(v["dem.wear_time"], dt)
    every = steps_of(v["dem.output_interval"], dt)
    parts = max(1, int(round(wear / every)))
    every = max(1, wear // parts)
    fill = max(1, int(round(steps_of(v["dem.fill_time"], dt) / every))) * every
    return {"fill_steps": fill, "total_steps": fill + parts * every, "out_every": every}


def inlet_speed(v):
    """Mean speed [m/s] the feed gives the particles along the inlet normal (particles.inlet):
    particles.velocity (fixed_speed, the default), gas.velocity (gas_speed); for developed the
    gas speed stands for the sample's, which approaches it (used for the extrusion and skin)."""
    return v["particles.velocity"] if v["particles.inlet"] == "fixed_speed" else v["gas.velocity"]


def source_top():
    """The top of the erodem source tree (cases/erodem/case/ -> ../../..)."""
    return os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))


def inlet_sample_path(v):
    """Absolute path of particles.inlet_sample (relative paths from the source tree's top)."""
    path = v["particles.inlet_sample"]
    return path if os.path.isabs(path) else os.path.join(source_top(), path)


def sample_insert_every(v, dt):
    """Steps between fix insert/sample's insertions: about 2 particles (parcels) per batch, as the
    insert/stream batches (insertion_extrusion), and at least every 1e-4 s of flow."""
    alpha = coarse_graining(v)
    m = alpha ** 3 * particle_shape.mass(v)
    period = min(1e-4, 2.0 * m / v["particles.mass_flow"])
    return max(1, int(round(period / dt)))


def insertion_extrusion(v):
    """Length [m] of the volume extruded from the inlet face for fix insert/stream. LIGGGHTS
    inserts one batch each time the mean velocity has carried the previous one through it
    (every extrude / v0 s). At least 3 diameters and 1e-4 s of flow, and long enough for 2
    particles per batch: batches of less than one particle lose mass (measured: 17 % too
    little feed at 0.12 particles per batch). Diameters are bounding diameters for non-spheres;
    a parcel's are alpha times larger, its mass alpha^3."""
    alpha = coarse_graining(v)
    m = alpha ** 3 * particle_shape.mass(v)
    period = max(1e-4, 2.0 * m / v["particles.mass_flow"])
    return max(3.0 * alpha * particle_shape.bounding_diameter(v), inlet_speed(v) * period)


# dem.stepping multirate: the skin is at least this many free-flight reaches v0 Dt, so that fix
# multirate's completeness rule (displacement since the build + reach <= skin/2) rebuilds the
# neighbour lists every few steps rather than every step (docs/fix_multirate.md).
MULTIRATE_SKIN_REACHES = 8.0


def neighbor_skin(v):
    """The value of LIGGGHTS' `neighbor` command [m] (LIGGGHTS multiplies it by alpha under
    coarse graining): dem.skin / alpha, so that the run's skin is dem.skin at every alpha, or
    under multirate stepping at least MULTIRATE_SKIN_REACHES x the flight speed (the gas bulk
    velocity, which the particles approach, or their injection velocity if faster) x the
    free-flight step. Fixed path: a parcel's mesh neighbour list holds the triangles within
    its skin, so an alpha-scaled skin made a parcel-step cost more than a particle-step;
    measured on the U-bend at alpha = 3 (benchmarks/step_cost/cg_bench.py, steady window, full
    feed), 2 mm is 15 % cheaper per step than 6 mm in spite of 3x the rebuilds, and the wear
    and impact files are byte-identical (docs/command_coarsegraining.md, "Cost")."""
    if v["dem.stepping"] != "multirate":
        return v["dem.skin"] / coarse_graining(v)
    speed = max(v["gas.velocity"], inlet_speed(v))
    reach = speed * contact_settings(v)["dt"]
    return max(v["dem.skin"], MULTIRATE_SKIN_REACHES * reach)


def skin(v):
    """The neighbour skin [m] the run has: LIGGGHTS' `neighbor` value times alpha (it scales
    the command's value under coarse graining, as LIGGGHTS-PFM): dem.skin on the fixed path."""
    return coarse_graining(v) * neighbor_skin(v)


def _g(x):
    return repr(float(x))


def restart_name(step):
    return f"dem_{step}.restart"


# --- the box and the closed surface that counts what leaves it elsewhere than the outlet ------

BOX_FACES_STL = "box_faces.stl"   # under DIR/dem, written by the stage (box_faces_stl)


def box_extent(v, bounds):
    """(lo, hi) of the simulation box [m]: the STLs' bounds padded by skin + insertion
    extrusion + 5 mm (the insertion volume lies outside the inlet face)."""
    pad = skin(v) + insertion_extrusion(v) + 0.005
    return [x - pad for x in bounds[0]], [x + pad for x in bounds[1]]


def box_face_inset(v):
    """Distance [m] of the counting surface inside the box faces: more than a skin, so that a
    particle marked on crossing it is deleted (at the next neighbour build, within half a skin
    of travel) before it can reach the box face, where LIGGGHTS would drop it uncounted."""
    return skin(v) + 0.0025


def box_centre(v, bounds):
    lo, hi = box_extent(v, bounds)
    return [0.5 * (a + b) for a, b in zip(lo, hi)]


def box_faces_stl(v, bounds):
    """ASCII STL of the closed box inset from the simulation box by box_face_inset: 12
    triangles, normals outward. Whatever leaves the box crosses it."""
    lo, hi = box_extent(v, bounds)
    d = box_face_inset(v)
    a, b = [x + d for x in lo], [x - d for x in hi]
    lines = ["solid box_faces"]
    for axis in range(3):
        u, w = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, 1):
            corners = []
            # counter-clockwise seen from outside on the hi side, reversed on the lo side
            order = ((0, 0), (1, 0), (1, 1), (0, 1)) if side else ((0, 0), (0, 1), (1, 1), (1, 0))
            for iu, iw in order:
                p = [0.0, 0.0, 0.0]
                p[axis] = (a, b)[side][axis]
                p[u], p[w] = (a, b)[iu][u], (a, b)[iw][w]
                corners.append(p)
            n = [0.0, 0.0, 0.0]
            n[axis] = 1.0 if side else -1.0
            for t in ((corners[0], corners[1], corners[2]), (corners[0], corners[2], corners[3])):
                lines.append("  facet normal " + " ".join(_g(x) for x in n))
                lines.append("    outer loop")
                lines += ["      vertex " + " ".join(repr(float(x)) for x in q) for q in t]
                lines += ["    endloop", "  endfacet"]
    lines.append("endsolid box_faces")
    return "\n".join(lines) + "\n"


# --- the script ---------------------------------------------------------------------------

def build(v, bend, bounds, resume_step=None, feed_ended=False):
    """in.dem text. bend: geometry/bend.json dict; bounds: (lo, hi) of the STLs [m].
    resume_step: continue a stopped run from restart/dem_<step>.restart instead (same commands
    after the box, the state from the file, the clock set back to step x dt by reset_time).
    feed_ended: that file was written after the feed's last batch (stage_dem.insertion_end)."""
    c = contact_settings(v)
    dt = c["dt"]
    d = v["particles.diameter"]
    sphere = particle_shape.is_sphere(v)
    # LIGGGHTS-PUBLIC's superquadric contact: `surface superquadric` in pair_style gran and wall/gran
    surface = "" if sphere else " surface superquadric"
    v0, fl = inlet_speed(v), v["particles.velocity_fluctuation"]
    n_in = [-x for x in bend["inlet_normal"]]             # into the pipe
    n_out = bend["outlet_normal"]                          # out of the pipe
    s = run_steps(v, dt)
    fill_steps, total_steps, out_every = s["fill_steps"], s["total_steps"], s["out_every"]
    t_fill, t_wear = fill_steps * dt, (total_steps - fill_steps) * dt
    thermo_every = steps_of(v["dem.thermo_interval"], dt)
    restart_every = steps_of(v["dem.restart_interval"], dt)
    multirate = c["substeps"] > 1 or v["dem.stepping"] == "multirate"
    # multirate: the gas forces every free-flight step (held over it by fix multirate)
    gas_every = 1 if multirate else v["dem.gas_every"]
    if v["dem.gas"]:
        # restart files on steps where fix cfd/frozen evaluates the gas forces: a run resumed
        # from them then holds the same forces as the uninterrupted one (bitwise the same run)
        every = gas_every
        restart_every = max(1, int(round(restart_every / every))) * every
    extrude = insertion_extrusion(v)
    mass_total = v["particles.mass_flow"] * (t_fill + t_wear)
    lo, hi = box_extent(v, bounds)
    g = v["geometry.gravity"]
    g_mag = math.sqrt(sum(x * x for x in g))
    g_dir = [x / g_mag for x in g] if g_mag > 0 else [0.0, 0.0, -1.0]
    fl_vec = [fl, fl, fl]

    L = []
    add = L.append
    add("# erodem dem stage: particles through the frozen gas field of this case (generated by")
    add("# erodem-case from ../case.toml; edit the case and rerun the stage rather than this file).")
    add("# Run from DIR/dem: erodem -in in.dem   or   mpirun -np N erodem -in in.dem")
    add("# Units SI. Contact: linear spring-dashpot (docs/model.md eqs. 6-9), docs/dem_stage.md.")
    add("")
    add("# ---- particle and contact figures (printed at start) ----")
    if multirate:
        add(f"variable dt          equal {_g(dt)}   # s, free-flight step = {c['substeps']} contact "
            f"steps of t_c / {v['dem.steps_per_contact']} (dem.stepping multirate)")
    else:
        add(f"variable dt          equal {_g(dt)}   # s, time step = t_c / {v['dem.steps_per_contact']}")
    add(f"variable t_contact   equal {_g(c['contact_time'])}   # s, particle-wall contact time of k_n, e")
    add(f"variable m_particle  equal {_g(c['mass'])}   # kg, one {particle_shape.describe(v)}")
    if c["parcel_mass"] != c["mass"]:
        add(f"variable m_parcel    equal {_g(c['parcel_mass'])}   # kg, one parcel of "
            f"{coarse_graining(v) ** 3:g} originals")
    add(f"variable t_fill      equal {_g(t_fill)}   # s, feeding before the wear window")
    add(f"variable t_end       equal {_g(t_fill + t_wear)}   # s, end of the run")
    add(f"variable steps_fill  equal {fill_steps}")
    add(f"variable steps_total equal {total_steps}")
    if multirate:
        add(f'print "erodem dem: multirate, free-flight step ${{dt}} s, wall contacts at '
            f'{_g(c["dt_contact"])} s = contact time ${{t_contact}} s / '
            f'{v["dem.steps_per_contact"]}; {total_steps} steps to t = ${{t_end}} s"')
    else:
        add('print "erodem dem: time step ${dt} s = contact time ${t_contact} s / '
            f'{v["dem.steps_per_contact"]}; {total_steps} steps to t = ${{t_end}} s"')
    add("")
    alpha = coarse_graining(v)
    if alpha != 1.0:
        # before the box and any fix: every size and contact value below is the originals'
        add(f"# ---- coarse graining: parcels of alpha^3 = {alpha ** 3:g} originals, diameter "
            f"{parcel_diameter(v) * 1e6:g} um ----")
        add(f"coarsegraining {_g(alpha)}" + (" friction sqrt_alpha" if v["dem.cg_friction"] else "")
            + "   # docs/command_coarsegraining.md")
        add("")
    if resume_step is None:
        add("atom_style granular" if sphere else "atom_style superquadric")
        add("atom_modify map array sort 0 0   # no spatial sort: its bins span the whole box")
        add("boundary f f f")
        add("newton off")
        add("communicate single vel yes")
        add("units si")
        add("")
        add("# ---- box: the STL walls padded by skin + insertion extrusion + 5 mm [m] ----")
        add(f"region box block {' '.join(f'{lo[i]:.6g} {hi[i]:.6g}' for i in range(3))} units box")
        add(f"create_box 2 box   # type {PARTICLE_TYPE}: particles, type {WALL_TYPE}: walls")
    else:
        # box, atoms, units, atom style and the fixes' states come from the restart file; the
        # fixes below are defined again with the same IDs so that they take their state back
        add(f"# ---- resumed at step {resume_step} from restart/{restart_name(resume_step)} ----")
        add("atom_modify map array sort 0 0")
        add(f"read_restart restart/{restart_name(resume_step)}")
        add("newton off")
        add("communicate single vel yes")
    add(f"neighbor {_g(neighbor_skin(v))} bin   # skin [m]: a performance setting (DESIGN.md)"
        + (f"; x alpha = {_g(skin(v))} under coarsegraining" if alpha != 1.0 else ""))
    # bins of D/4: skin-sized bins over a 1 m box cost more to clear than the particles need
    # (LIGGGHTS multiplies binsize by alpha under coarse graining: given as D / (4 alpha))
    add(f"neigh_modify delay 0 binsize {_g(0.25 * bend['diameter'] / alpha)}")
    add("")
    add("# ---- contact: BEGIN (materials; type pairs 1-1 particle-particle, 1-2 particle-wall) ----")
    kn, kt, mu = v["dem.kn"], v["dem.kt"], v["dem.friction"]
    add(f"# k_n = {kn:g} N/m, k_t = {kt:g} N/m, e = {v['dem.restitution']:g}, friction {mu:g}")
    add(f"# gamman [1/s] = eta / m_eff: wall eta = {c['eta_wall']:.6g} kg/s (m_eff = m), "
        f"pair eta = {c['eta_pair']:.6g} kg/s (m_eff = m/2)")
    add(f"fix m1 all property/global kn peratomtypepair 2 {_g(kn)} {_g(kn)} {_g(kn)} {_g(kn)}")
    add(f"fix m2 all property/global kt peratomtypepair 2 {_g(kt)} {_g(kt)} {_g(kt)} {_g(kt)}")
    gp, gw = c["gamman_pair"], c["gamman_wall"]
    add(f"fix m3 all property/global gamman peratomtypepair 2 {_g(gp)} {_g(gw)} {_g(gw)} {_g(gw)}")
    add("fix m4 all property/global gammat peratomtypepair 2 0.0 0.0 0.0 0.0   # no tangential dashpot")
    add(f"fix m5 all property/global coefficientFriction peratomtypepair 2 {_g(mu)} {_g(mu)} {_g(mu)} {_g(mu)}")
    if multirate:
        # fix multirate does not sub-step particle-particle contacts and refuses a pair style
        # (they are < 0.003 % of particle-time on the default U-bend: docs/multirate.md)
        add("pair_style none   # dem.stepping multirate: no particle-particle contacts")
    else:
        add(f"pair_style gran model hooke/stiffness tangential history{surface}")
        add("pair_coeff * *")
    add("timestep ${dt}")
    if resume_step is not None:
        # read_restart starts the clock again; the uninterrupted run had step x dt here
        add(f"reset_time {_g(resume_step * dt)}")
    if v["dem.finnie"] > 0:
        # LIGGGHTS' own Finnie wear on the same wall, a reference beside SIEM (field `wear`)
        k_f = _g(v["dem.finnie"])
        add(f"fix m6 all property/global k_finnie peratomtypepair 2 {k_f} {k_f} {k_f} {k_f}")
        add(f"fix wall all mesh/surface/stress file ../geometry/wall.stl type {WALL_TYPE} wear finnie")
    else:
        add(f"fix wall all mesh/surface file ../geometry/wall.stl type {WALL_TYPE}")
    add(f"fix walls all wall/gran model hooke/stiffness tangential history{surface} "
        "mesh n_meshes 1 meshes wall")
    add("# ---- contact: END ----")
    add("")
    add("# ---- forces and integration ----")
    add(f"fix grav all gravity {_g(g_mag)} vector {' '.join(_g(x) for x in g_dir)}   # m/s^2, case gravity")
    if v["dem.gas"]:
        drag = "" if v["particles.drag"] == "difelice" else f" drag {v['particles.drag']}"
        if v["dem.dispersion"] != "off":   # the random stream is keyed on dem.seed and the atom tag
            drag += (f" dispersion {v['dem.dispersion']} lagrangian_time "
                     f"{_g(v['dem.dispersion_time'])} seed {v['dem.seed']}")
            if v["dem.near_wall"] != "off":
                drag += f" near_wall {v['dem.near_wall']}"
        if v["dem.wall_profile"] != "linear":
            drag += f" wall_profile {v['dem.wall_profile']}"
        add(f"fix gas all cfd/frozen file ../field.h5 every {gas_every}{drag}   "
            "# drag, lift, Magnus, buoyancy, torque (eqs. 11-26), held between evaluations")
    if multirate:
        add(f"fix integr all multirate wall walls substeps {c['substeps']}   # docs/fix_multirate.md")
    else:
        add("fix integr all nve/sphere" if sphere else "fix integr all nve/superquadric")
    add("")
    add("# ---- wear on the wall from t_fill on (SIEM, eqs. 27-28) ----")
    add(f"fix wear all wear/siem mesh wall flow_pressure {_g(v['dem.flow_pressure'])} k 4.0 "
        f"start {_g(t_fill)} wall_density {_g(v['dem.wall_density'])} &")
    add(f"    file wear_*.csv every {out_every} impacts impacts_*.csv   # impacts: one row per impact (Fig. 10)")
    add("")
    add("# ---- insertion over the inlet face, removal at the outlet face ----")
    add(f"fix inface all mesh/surface/planar file ../geometry/inlet.stl type {WALL_TYPE}")
    add(f"fix outface all mesh/surface file ../geometry/outlet.stl type {WALL_TYPE}")
    if v["particles.inlet"] == "developed":
        # states drawn from a development run's sample (docs/fix_insert_sample.md); its frame:
        # axis = the flow into the inlet, e1 = toward the bend centre (-start_radial), as the
        # development run's periodic leg segment (erodem.case.inlet_develop) has it
        e1 = [-x for x in bend["start_radial"]]
        add("# states (cross-section position, velocity, spin) drawn from the development run's sample")
        add(f"fix ins all insert/sample file {inlet_sample_path(v)} massrate "
            f"{_g(v['particles.mass_flow'])} seed {v['dem.seed']} &")
        add(f"    centre {' '.join(_g(x) for x in bend['inlet_centre'])} axis "
            f"{' '.join(_g(x) for x in n_in)} e1 {' '.join(_g(x) for x in e1)} &")
        add(f"    radius {_g(0.5 * bend['diameter'])} density {_g(v['particles.density'])} "
            f"type {PARTICLE_TYPE} every {sample_insert_every(v, dt)} mass {_g(mass_total)}")
    else:
        # volume_limit: LIGGGHTS refuses templates under 1e-12 m3 (d < 124 um) as a units guard;
        # the case table already bounds the diameter, so the limit is set below this particle's
        if sphere:
            add(f"fix pts all particletemplate/sphere 32452843 atom_type {PARTICLE_TYPE} "
                f"density constant {_g(v['particles.density'])} radius constant {_g(0.5 * d)} "
                f"volume_limit {_g(0.5 * math.pi / 6.0 * d ** 3)}")
        else:
            a, b, cz = particle_shape.half_axes(v)
            n1, n2 = particle_shape.blockiness(v)
            add(f"# {particle_shape.describe(v)}; bounding radius "
                f"{particle_shape.bounding_radius(v) * 1e6:.4g} um")
            add(f"fix pts all particletemplate/superquadric 32452843 atom_type {PARTICLE_TYPE} "
                f"density constant {_g(v['particles.density'])} shape constant {_g(a)} {_g(b)} {_g(cz)} "
                f"blockiness constant {_g(n1)} {_g(n2)} volume_limit {_g(0.5 * particle_shape.volume(v))}")
        add("fix pdd all particledistribution/discrete 49979687 1 pts 1.0")
        add(f"# velocity {v0:g} m/s along the inlet normal + uniform fluctuation in [-{fl:g}, {fl:g}] m/s per component"
            + ("" if sphere else "; orientation uniformly random"))
        # After its last batch fix insert/stream keeps no next insertion step in the restart file;
        # defined again, it batches anew from the step it is defined on (empty batches: a warning
        # and a reneighbouring each), and the final write_restart's init stops the run with
        # "'start' step can not be before current step" (measured). A resume from such a file
        # gives a start after the run's end instead: no batch more, the counts (f_ins) from the file.
        late_start = f" start {total_steps + 1}" if resume_step is not None and feed_ended else ""
        add(f"fix ins all insert/stream seed {v['dem.seed']} distributiontemplate pdd "
            f"mass {_g(mass_total)} massrate {_g(v['particles.mass_flow'])}{late_start} &")
        add("    overlapcheck yes all_in yes &")
        add(f"    vel uniform {' '.join(_g(v0 * x) for x in n_in)} {' '.join(_g(x) for x in fl_vec)}"
            + ("" if sphere else " orientation random") + " &")
        add(f"    insertion_face inface extrude_length {_g(extrude)}")
    add(f"fix out all massflow/mesh mesh outface vec_side {' '.join(_g(x) for x in n_out)} "
        "count once delete_atoms yes")
    add("# lost: particles leaving elsewhere (back out of the inlet, through the wall) are counted")
    add(f"# and deleted on a closed box {_g(box_face_inset(v))} m inside the simulation box, before")
    add("# LIGGGHTS would drop them uncounted at its faces (point_at_outlet = the box centre:")
    add("# a particle is counted when it crosses the surface away from it)")
    add(f"fix box all mesh/surface file {BOX_FACES_STL} type {WALL_TYPE}")
    add(f"fix lost all massflow/mesh mesh box point_at_outlet "
        f"{' '.join(_g(x) for x in box_centre(v, bounds))} inside_out count once delete_atoms yes")
    add("")
    add("# ---- progress: simulated time, particles in flight, mass in / out, time left ----")
    add("# in flight counts the atoms present (count(all)); inserted, out and lost are the fixes'")
    add("# own counts: inserted = in flight + out + lost is a balance of four independent counts")
    add("variable t        equal time")
    add("variable inflight equal count(all)")
    add("variable n_in     equal f_ins[1]")
    add("variable m_in     equal f_ins[2]")
    add("variable n_out    equal f_out[6]")
    add("variable m_out    equal f_out[5]")
    add("variable n_lost   equal f_lost[6]")
    add("variable m_lost   equal f_lost[5]")
    add("variable E_shear  equal f_wear[1]")
    thermo = "step v_t v_inflight v_m_in v_m_out v_n_lost v_E_shear cpu cpuremain"
    add(f"thermo_style custom {thermo}")
    add(f"thermo {thermo_every}")
    add("thermo_modify lost ignore norm no   # deletions by massflow/mesh are not losses; lost is counted above")
    add("")
    add("# ---- output: wall VTK with wear fields, restart files, optional particle dump ----")
    add(f"dump dmesh all mesh/gran/VTK {out_every} wall_*.vtk siem_energy siem_volume "
        "siem_impacts siem_rate siem_mass_rate" + (" stress wear" if v["dem.finnie"] > 0 else "")
        + " wall")
    add(f"restart {restart_every} restart/dem_*.restart   # the stage resumes from the latest (docs/dem_stage.md)")
    if v["dem.restart_wall_interval"] > 0:
        # and whenever that much wall clock has passed since the last file: a job stopped at its
        # time limit loses at most that; on gas-force steps, as the files above; defined after
        # every fix that acts at the end of a step (docs/fix_restart_walltime.md)
        add(f"fix wallrestart all restart/walltime interval {_g(v['dem.restart_wall_interval'])} "
            f"every {v['dem.gas_every'] if v['dem.gas'] else 1}   # s of wall clock")
    add("")
    if v["dem.particle_dump_interval"] > 0:
        # particle snapshots (tracks, speed per sector) only in the wear window: the fill's
        # transient is not wanted and would double the files
        if resume_step is None or resume_step < fill_steps:
            add("run ${steps_fill} upto")
        add(f"dump dpart all custom {steps_of(v['dem.particle_dump_interval'], dt)} "
            "particles_*.txt id x y z vx vy vz radius"
            + ("" if sphere else " shapex shapey shapez quat1 quat2 quat3 quat4 omegax omegay omegaz"))
    add(f"run {total_steps} upto")
    add("")
    add("# ---- mass balance: inserted = in flight + out through the outlet + lost (counted) ----")
    add('print "MASS_BALANCE inserted_n ${n_in} inserted_kg ${m_in} inflight_n ${inflight} '
        'out_n ${n_out} out_kg ${m_out} lost_n ${n_lost} lost_kg ${m_lost} time_s ${t}"')
    add("write_restart restart/dem_final.restart")
    return "\n".join(L) + "\n"
