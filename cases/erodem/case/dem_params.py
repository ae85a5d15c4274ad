"""Parameters of the dem stage: [particles] and [dem] of case.toml (docs/erodem_case.md).

Plain tuples (key, kind, default, units, allowed, check, help) so that params.py can append them
to its table without an import cycle. Defaults are the paper's Table 1 (docs/model.md) except where the
paper is silent (friction, flow pressure, time step, skin) or where the default is a short run
(fill_time, wear_time: the paper uses 1 s + 10 s, which takes days on 2 cores).
"""


def _pos(v):
    return v > 0


def _nonneg(v):
    return v >= 0


def _prime_seed(v):
    """LIGGGHTS' insertion wants a prime seed above 10000."""
    return v > 10000 and all(v % q for q in range(2, int(v ** 0.5) + 1))


SHAPES = ("sphere", "prolate", "oblate", "superquadric")   # particle_shape.py
DRAG_LAWS = ("difelice", "holzer_sommerfeld")                # fix cfd/frozen `drag`
DISPERSION = ("off", "drw", "crw")                           # fix cfd/frozen `dispersion`
NEAR_WALL = ("off", "damping")                               # fix cfd/frozen `near_wall`
WALL_PROFILE = ("linear", "spalding")                        # fix cfd/frozen `wall_profile`
INLETS = ("fixed_speed", "gas_speed", "developed")           # particle inlet state (dem_script)


DEM_PARAMS = [
    # particles (paper Table 1)
    ("particles.density", "float", 2650.0, "kg/m^3", "> 0", _pos, "particle (sand) density"),
    ("particles.diameter", "float", 150e-6, "m", "1e-6 < d < D/4", lambda v: 1e-6 < v < 0.01,
     "particle diameter (paper: 60, 100, 150, 200, 250 um)"),
    ("particles.mass_flow", "float", 0.000208, "kg/s", "> 0", _pos,
     "particle mass flow through the inlet"),
    ("particles.coarse_graining", "float", 1.0, "-", "1 <= alpha <= 10", lambda v: 1 <= v <= 10,
     "coarse graining: each particle is a parcel of alpha^3 originals, diameter alpha d, same mass "
     "flow (1 = off; docs/command_coarsegraining.md)"),
    ("particles.velocity", "float", 2.5, "m/s", "> 0", _pos,
     "mean initial velocity along the inlet normal (into the pipe)"),
    ("particles.velocity_fluctuation", "float", 1.6, "m/s", "0 <= f < velocity",
     _nonneg, "half-width of the uniform fluctuation added to each velocity component"),
    ("particles.inlet", "choice", "fixed_speed", "-", ", ".join(INLETS), lambda v: v in INLETS,
     "particle state at the inlet face: fixed_speed (particles.velocity along the normal +- the "
     "fluctuation), gas_speed (gas.velocity +- the fluctuation), developed (drawn from the state "
     "sample particles.inlet_sample by fix insert/sample; docs/fix_insert_sample.md)"),
    ("particles.inlet_sample", "choice", "", "-", "a CSV path (absolute, or relative to the "
     "source tree's top)", lambda v: isinstance(v, str),
     "state sample of a development run for particles.inlet = developed "
     "(python3 -m erodem.case.inlet_develop; schema docs/fix_insert_sample.md)"),
    # particle shape at the sphere's volume (particle_shape.py; docs/physics.md)
    ("particles.shape", "choice", "sphere", "-", ", ".join(SHAPES), lambda v: v in SHAPES,
     "particle shape, at the volume (mass) of the sphere of particles.diameter; non-spheres are "
     "superquadric particles (fix particletemplate/superquadric, orientation random)"),
    ("particles.aspect_ratio", "float", 1.0, "-", "0.1 <= c/a <= 10", lambda v: 0.1 <= v <= 10,
     "c/a: half-axis along the symmetry axis over the equatorial one (prolate > 1, oblate < 1; "
     "not used for spheres)"),
    ("particles.blockiness", "vec2", [2.0, 2.0], "-", "2 <= n1, n2 <= 10",
     lambda v: all(2.0 <= n <= 10.0 for n in v),
     "superquadric blockiness n1 (along the symmetry axis), n2 (equatorial); shape superquadric only"),
    ("particles.drag", "choice", "difelice", "-", ", ".join(DRAG_LAWS), lambda v: v in DRAG_LAWS,
     "drag law of fix cfd/frozen (holzer_sommerfeld: with the particle's sphericities)"),
    # dem: contact (paper eqs. 6-9, Table 1) and run control
    ("dem.kn", "float", 2100.0, "N/m", "> 0", _pos, "normal contact stiffness k_n"),
    ("dem.kt", "float", 600.0, "N/m", "> 0", _pos, "tangential contact stiffness k_t"),
    ("dem.restitution", "float", 0.8, "-", "0 < e <= 1", lambda v: 0 < v <= 1,
     "normal restitution coefficient (particle-wall and particle-particle)"),
    ("dem.friction", "float", 0.3, "-", "0 <= mu <= 2", lambda v: 0 <= v <= 2,
     "Coulomb friction coefficient f_s (paper: not given)"),
    ("dem.cg_friction", "int", 0, "-", "0 or 1", lambda v: v in (0, 1),
     "with coarse graining: 0 parcel friction f_s (the literature's), 1 f_s / sqrt(alpha) (the "
     "paper's eq. 30; E_shear per parcel then low by up to 1/sqrt(alpha))"),
    ("dem.fill_time", "float", 0.045, "s", "> 0", _pos,
     "feeding time before wear is accumulated (paper: 1 s)"),
    ("dem.wear_time", "float", 0.02, "s", "> 0", _pos,
     "wear accumulation window after fill_time (paper: 10 s)"),
    ("dem.steps_per_contact", "int", 50, "-", "10 <= n <= 1000", lambda v: 10 <= v <= 1000,
     "time step = particle-wall contact time / n"),
    ("dem.stepping", "choice", "fixed", "-", "fixed, multirate",
     lambda v: v in ("fixed", "multirate"),
     "fixed: every particle at t_c / steps_per_contact; multirate: fix multirate, free-flight "
     "steps of free_flight_step, wall contacts sub-stepped at t_c / steps_per_contact (spheres, "
     "no particle-particle contacts: docs/fix_multirate.md)"),
    ("dem.free_flight_step", "float", 2.0e-5, "s", "> 0", _pos,
     "multirate: the free-flight (LIGGGHTS) step, rounded to a whole number of contact steps "
     "(docs/multirate.md: 2e-5 s is the gas cell-crossing time of the default U-bend)"),
    ("dem.skin", "float", 0.002, "m", "> 0", _pos,
     "neighbour-list skin (performance only; DESIGN.md: 2 mm fastest)"),
    ("dem.flow_pressure", "float", 1.0e9, "Pa", "> 0", _pos,
     "wall plastic flow pressure p of SIEM, eq. 27 (paper: not given; Al 6061-T6 ~ 1 GPa)"),
    ("dem.wall_density", "float", 2700.0, "kg/m^3", "> 0", _pos, "wall (aluminium) density"),
    ("dem.output_interval", "float", 0.005, "s", "> 0", _pos,
     "simulated time between wear CSV / wall VTK dumps"),
    ("dem.particle_dump_interval", "float", 0.0, "s", ">= 0 (0: none)", _nonneg,
     "simulated time between particle dumps (dump custom id x y z vx vy vz radius) in the wear window, 0 for none"),
    ("dem.restart_interval", "float", 0.01, "s", "> 0", _pos,
     "simulated time between restart files (a stopped run resumes from the latest: docs/dem_stage.md)"),
    ("dem.restart_wall_interval", "float", 1800.0, "s", ">= 0 (0: off)", _nonneg,
     "wall clock between restart files besides those of restart_interval (a job stopped at its "
     "time limit loses at most this much; fix restart/walltime; 0: off)"),
    ("dem.thermo_interval", "float", 0.001, "s", "> 0", _pos,
     "simulated time between progress lines"),
    ("dem.gas", "int", 1, "-", "0 or 1", lambda v: v in (0, 1),
     "1: gas forces from field.h5 (fix cfd/frozen); 0: no gas (tests)"),
    ("dem.gas_every", "int", 50, "-", "1 <= n <= 1000", lambda v: 1 <= v <= 1000,
     "fix cfd/frozen `every`: gas forces re-evaluated every n steps and held in between "
     "(50 x 9.4e-8 s = one contact time, 4e4 times shorter than the sand's response time)"),
    ("dem.dispersion", "choice", "off", "-", ", ".join(DISPERSION), lambda v: v in DISPERSION,
     "fix cfd/frozen `dispersion`: turbulent dispersion by the gas fluctuations (k, epsilon of "
     "field.h5): off, drw (eddy-interaction random walk), crw (Langevin with the well-mixed drift)"),
    ("dem.dispersion_time", "float", 0.15, "-", "> 0", _pos,
     "fix cfd/frozen `lagrangian_time`: C_L of T_L = C_L k/eps (0.15 Fluent's k-epsilon value; "
     "0.1006 Gosman-Ioannides' eddy lifetime; 0.5 OpenFOAM's k/eps; docs/fix_cfd_frozen.md)"),
    ("dem.near_wall", "choice", "off", "-", ", ".join(NEAR_WALL), lambda v: v in NEAR_WALL,
     "fix cfd/frozen `near_wall`: damping (with dem.dispersion = drw) scales the wall-normal "
     "fluctuation below y+ = 30 to the channel-DNS profile (docs/fix_cfd_frozen.md)"),
    ("dem.wall_profile", "choice", "linear", "-", ", ".join(WALL_PROFILE),
     lambda v: v in WALL_PROFILE,
     "fix cfd/frozen `wall_profile`: mean gas velocity below the wall-cell centres, the linear "
     "interpolant or Spalding's law of the wall (the solved flow rate within 0.5 %)"),
    ("dem.finnie", "float", 0.0, "1/Pa", ">= 0 (0: off)", _nonneg,
     "k_finnie of LIGGGHTS' built-in Finnie wear, recorded beside SIEM for comparison (0: off)"),
    ("dem.seed", "int", 15485863, "-", "prime > 10000", _prime_seed,
     "random seed of the insertion"),
]
