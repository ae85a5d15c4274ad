#!/usr/bin/python3
"""Statistical checks of `fix cfd/frozen ... dispersion drw|crw` (turbulent dispersion).

Fields are synthetic k-epsilon boxes of still gas (make_box_field --k --epsilon [--k-wave]);
particles are Stokes spheres (Re_p < 1, so Di Felice's drag is exactly 3 pi mu d |u|). Every
reference below is written out here from the model's definition (docs/fix_cfd_frozen.md
"Turbulent dispersion"), not taken from erodem's code:

  homogeneous_drw / homogeneous_crw  (uniform k, epsilon; crossing no; tracers tau_p = 0.03 T_L
     and heavy particles tau_p = 1.2 T_L; 500 of each)
     seen:  the fluctuation u' the particles see has mean 0 and variance sigma^2 = 2k/3 per
            component;
     felt:  the particles' velocity variance is the first-order (tau_p) filter of the seen
            process: sigma^2 (1/tau) int_0^inf e^{-s/tau} R(s) ds, with R the autocorrelation of
            the seen process: DRW triangular sigma^2 (1 - s/T_e), T_e = 2 T_L (gives
            sigma^2 [1 - (tau/T_e)(1 - e^{-T_e/tau})]); CRW exponential sigma^2 e^{-s/T_L}
            (gives sigma^2 T_L/(T_L + tau));
     MSD:   mean-square displacement over windows of Delta = 40 T_L: Taylor (1921)
            2 D Delta - 2 c - (1/tau) int e^{-s/tau} S(s) ds with D = sigma^2 T_L for both models,
            c = int_0^inf s R(s) ds and S the seen process's structure function (the last term is
            the tau_p filter's offset, integrated numerically here); D is the same for tracers and
            heavy particles (inertia alone does not change it: Reeks 1977).
  well_mixed  tracers uniformly spread in a periodic box with k, epsilon = (1 + 0.8 sin(2 pi y/L))
              times constants (T_L uniform, sigma^2 varying 9x): with crw (Thomson's drift
              correction) they stay uniform: the Fourier coefficients a, b of their y density
              (2/N sum sin, cos) stay within 4.5 sqrt(2/N) of 0 after 30 T_L, while their rms travel
              in y exceeds L/2 (high to low k); drw (no drift correction) shows the
              known spurious drift to low k: a < -10 sqrt(2/N) (the diffusion limit p ~ 1/D(y)
              gives a = 2 (sqrt(1 - 0.8^2) - 1)/0.8 = -1.0).
  every_eddy  `every 1000` with drw: a particle's force changes exactly at its eddy changes
              (every ceil(T_e/dt) steps), not only every 1000 steps.
  mpi         drw and crw (crossing yes, every 7, mean flow crossing ranks): 1 and 2 ranks give
              identical trajectories and eddy states.
  restart     run N + restart + run N = run N + run N (eddy state, draw counters), drw and crw.
  errors      unknown model, negative constant, a field without k and epsilon: refused by name.

Tolerances: a sample mean of N independent draws within 4.5 sigma/sqrt(N); a sample variance
within 4.5 sqrt(2/N_eff) relative, N_eff the number of independent samples (stated per check);
the 1e-6 chance of a false failure per check is moot as all runs are seeded (deterministic).
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

from liggghts_log import MPI_ENV

RHO_F, NU_F = 1.2, 1.5e-5
MU_F = RHO_F * NU_F
Z = 4.5  # sigmas


def run(cmd, cwd, check=True):
    proc = subprocess.run(cmd, cwd=cwd, env=dict(os.environ, **MPI_ENV), capture_output=True,
                          text=True, timeout=600)
    if check and proc.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), proc.returncode,
                                                proc.stdout[-3000:], proc.stderr[-3000:]))
    return proc


def make_field(args, tmp, name, lo, hi, cells, k, eps, u=(0, 0, 0), wave=None, walls=None):
    path = os.path.join(tmp, name)
    cmd = [args.make_field, path, "--box"] + [repr(b) for b in lo + hi] + ["--cells"] + \
          [str(c) for c in cells] + ["--U"] + [repr(x) for x in u] + \
          ["--rho", repr(RHO_F), "--nu", repr(NU_F), "--no-vorticity"]
    if k is not None:
        cmd += ["--k", repr(k), "--epsilon", repr(eps)]
    if wave:
        cmd += ["--k-wave", repr(wave[0]), repr(wave[1])]
    if walls:
        cmd += ["--walls", walls]
    run(cmd, tmp)
    return path


def script(box, boundary, dt, fix_line, groups, dump_every, steps, dump_file, seed=4711,
           vel=(0, 0, 0), read_restart=None, write_restart=None, runs=1, gravity=None):
    """LIGGGHTS input: `groups` = [(type, count, d, rho_p)] created at random in the box."""
    # Ranks split along x, the direction the mpi check's particles travel most (2 cm in 1 cm).
    if read_restart:
        lines = ["atom_modify map array", "processors * 1 1", "read_restart %s" % read_restart,
                 "newton off"]
    else:
        lines = ["atom_style granular", "atom_modify map array", "processors * 1 1",
                 "boundary %s" % boundary,
                 "newton off", "units si",
                 "region box block %r %r %r %r %r %r units box" % tuple(box),
                 "create_box %d box" % len(groups)]
    lines += [
        "communicate single vel yes", "neighbor 0.002 bin", "neigh_modify delay 0",
        "fix m1 all property/global youngsModulus peratomtype %s" % " ".join(["5e6"] * len(groups)),
        "fix m2 all property/global poissonsRatio peratomtype %s" % " ".join(["0.45"] * len(groups)),
        "fix m3 all property/global coefficientRestitution peratomtypepair %d %s"
        % (len(groups), " ".join(["0.8"] * len(groups) ** 2)),
        "fix m4 all property/global coefficientFriction peratomtypepair %d %s"
        % (len(groups), " ".join(["0.5"] * len(groups) ** 2)),
        # No contacts: thousands of random walkers collide now and then, and a contact resolved at
        # these time steps (far above the contact time) would shoot the pair out of the box.
        "pair_style none", "atom_modify sort 0 0.0",  # (sorting needs a pair cutoff)
        "timestep %r" % dt]
    if not read_restart:
        # Uniform random positions (numpy, seeded; LIGGGHTS 3.8's create_atoms random aborts
        # without a message here), at least 2 % of the box from its faces.
        rng = np.random.default_rng(seed)
        lo, hi = np.array(box[0::2]), np.array(box[1::2])
        for typ, count, d, rho_p in groups:
            for x in lo + (hi - lo) * (0.02 + 0.96 * rng.random((count, 3))):
                lines.append("create_atoms %d single %r %r %r units box" % ((typ,) + tuple(x)))
            lines += ["group g%d type %d" % (typ, typ),
                      "set group g%d density %r diameter %r" % (typ, rho_p, d)]
        lines.append("velocity all set %r %r %r units box" % tuple(vel))
    if gravity:
        lines.append("fix grav all gravity %r vector 0 0 -1" % gravity)
    lines += [fix_line, "fix integr all nve/sphere",
              "dump d all custom %d %s id type xu yu zu vx vy vz f_cfd_frozen_eddy_cfd[1] "
              "f_cfd_frozen_eddy_cfd[2] f_cfd_frozen_eddy_cfd[3] f_cfd_frozen_eddy_cfd[4] "
              "f_cfd_frozen_eddy_cfd[5] f_cfd[1] f_cfd[2] f_cfd[3]" % (dump_every, dump_file),
              'dump_modify d sort id format "%d %d' + " %.17g" * 14 + '"',
              "thermo %d" % max(steps, 1)] + ["run %d" % steps] * runs
    if write_restart:
        lines.append("write_restart %s" % write_restart)
    return "\n".join(lines) + "\n"


def run_erodem(args, tmp, text, name, np_=1, check=True):
    path = os.path.join(tmp, "in." + name)
    with open(path, "w") as f:
        f.write(text)
    log = os.path.join(tmp, "log." + name)
    cmd = ([args.mpirun, "-np", str(np_)] if np_ > 1 else []) + \
          [args.erodem, "-in", path, "-log", log, "-screen", "none"]
    return run(cmd, tmp, check), log


def read_dump(path):
    """{step: array (atoms x columns)} of a dump custom file (rows sorted by id)."""
    frames, lines, i = {}, open(path).read().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 9
            frames[step] = np.array([[float(w) for w in l.split()] for l in lines[j:j + n]])
            i = j + n
        else:
            i += 1
    return frames


# Columns of the dump
ID, TYPE, X, V, UP, CLOCK, DRAWS, F = 0, 1, slice(2, 5), slice(5, 8), slice(8, 11), 11, 12, \
    slice(13, 16)


def stokes_tau(d, rho_p):
    return rho_p * d * d / (18 * MU_F)


# --- references written out from the model's definition -----------------------------------------

def seen_autocorrelation(model, sigma2, t_l):
    """R(s) of the fluctuation seen (crossing no): DRW hold 2 T_L (triangular), CRW OU of T_L."""
    if model == "drw":
        te = 2 * t_l
        return lambda s: sigma2 * np.clip(1 - np.abs(s) / te, 0, None)
    return lambda s: sigma2 * np.exp(-np.abs(s) / t_l)


def structure_function(model, sigma2, t_l):
    """S(s) = <(x(t+s) - x(t))^2> of a fluid point moving with the seen process, per component."""
    if model == "drw":
        te = 2 * t_l
        return lambda s: np.where(s <= te, 2 * sigma2 * (s * s / 2 - s ** 3 / (6 * te)),
                                  2 * sigma2 * (s * te / 2 - te * te / 6))
    return lambda s: 2 * sigma2 * t_l * (s - t_l * (1 - np.exp(-s / t_l)))


def felt_variance(model, sigma2, t_l, tau):
    """Velocity variance of a particle of response time tau: (1/tau) int_0^inf e^{-s/tau} R(s) ds."""
    if model == "drw":
        te = 2 * t_l
        return sigma2 * (1 - tau / te * (1 - math.exp(-te / tau)))
    return sigma2 * t_l / (t_l + tau)


def expected_msd(model, sigma2, t_l, tau, delta):
    """2 D delta - 2 c - (1/tau) int e^{-s/tau} S(s) ds (valid for delta >> T_e, tau)."""
    d_taylor = sigma2 * t_l  # int_0^inf R for both models
    c = sigma2 * (2 * t_l) ** 2 / 6 if model == "drw" else sigma2 * t_l * t_l  # int_0^inf s R
    s = np.linspace(0, 40 * tau, 40001)
    w = np.exp(-s / tau) / tau * structure_function(model, sigma2, t_l)(s)
    offset = float(np.sum((w[1:] + w[:-1]) * np.diff(s)) / 2)
    return 2 * d_taylor * delta - 2 * c - offset, d_taylor


# --- checks ----------------------------------------------------------------------------------------

def check_homogeneous(args, tmp, model):
    k, t_l, c_l = 0.015, 0.01, 0.15                 # sigma = 0.1 m/s, T_L = 10 ms
    eps = c_l * k / t_l
    sigma2 = 2 * k / 3
    L = 0.1
    box = (0, L, 0, L, 0, L)
    field = make_field(args, tmp, "uniform.h5", (-0.01,) * 3, (L + 0.01,) * 3, (3, 3, 3), k, eps)
    species = {1: (10e-6, 1000.0), 2: (40e-6, 2500.0)}  # tracer, heavy
    n_each, dt = 500, 1e-4
    # Dumps 437 steps apart: more than two eddies (200 steps each; independent draws), and not
    # commensurate with them, so the dumps sample all phases of the (synchronised) eddies.
    dump_every, n_dumps = 437, 44
    warm_dumps, window_dumps, n_windows = 5, 9, 4      # 0.22 s warm-up, windows of 0.39 s
    steps = dump_every * n_dumps
    t_warm, window = warm_dumps * dump_every * dt, window_dumps * dump_every * dt
    fix = ("fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
           "dispersion %s crossing no lagrangian_time %r seed 12345" % (field, model, c_l))
    dump_file = os.path.join(tmp, "dump.hom")
    text = script(box, "p p p", dt, fix, [(t, n_each, d, r) for t, (d, r) in species.items()],
                  dump_every, steps, dump_file)
    run_erodem(args, tmp, text, "hom_" + model)
    frames = read_dump(dump_file)
    steps_sorted = sorted(frames)
    ok = True

    # seen: all dumps after the first eddy, both species (the fluid process does not depend on tau)
    up = np.concatenate([frames[s][:, UP] for s in steps_sorted
                         if s >= dump_every * warm_dumps]).ravel()
    n = up.size
    mean_tol, var_tol = Z * math.sqrt(sigma2 / n), Z * math.sqrt(2.0 / n)
    var = float(np.mean(up * up))
    m = float(np.mean(up))
    good = abs(m) <= mean_tol and abs(var / sigma2 - 1) <= var_tol
    ok &= good
    print("%s seen: mean %.2e m/s (tol %.1e), variance %.5e = %.4f x 2k/3 (tol %.4f), %d samples"
          % ("OK" if good else "FAIL", m, mean_tol, var, var / sigma2, var_tol, n))

    # felt: particle velocity variance per species
    for typ, (d, rho_p) in species.items():
        tau = stokes_tau(d, rho_p)
        v = np.concatenate([frames[s][frames[s][:, TYPE] == typ][:, V] for s in steps_sorted
                            if s >= dump_every * warm_dumps]).ravel()
        ref = felt_variance(model, sigma2, t_l, tau)
        got = float(np.mean(v * v))
        tol = Z * math.sqrt(2.0 / v.size)
        good = abs(got / ref - 1) <= tol
        ok &= good
        print("%s felt (tau_p = %.3g T_L): <v^2> = %.5e, analytic %.5e (%+.4f; tol %.4f; "
              "2k/3 = %.5e)" % ("OK" if good else "FAIL", tau / t_l, got, ref, got / ref - 1, tol,
                                sigma2))

    # MSD over non-overlapping windows after the warm-up
    marks = [dump_every * (warm_dumps + window_dumps * j) for j in range(n_windows + 1)]
    if any(mk not in frames for mk in marks):
        sys.exit("FAIL: window marks %s not all dumped (every %d)" % (marks, dump_every))
    d_meas = {}
    for typ, (d, rho_p) in species.items():
        tau = stokes_tau(d, rho_p)
        sel = frames[marks[0]][:, TYPE] == typ
        dx = np.concatenate([(frames[b][sel][:, X] - frames[a][sel][:, X]).ravel()
                             for a, b in zip(marks[:-1], marks[1:])])
        ref, d_taylor = expected_msd(model, sigma2, t_l, tau, window)
        got = float(np.mean(dx * dx))
        tol = Z * math.sqrt(2.0 / dx.size)
        d_meas[typ] = got
        good = abs(got / ref - 1) <= tol
        ok &= good
        print("%s MSD (tau_p = %.3g T_L) over %.2f s: %.5e m2, Taylor %.5e (%+.4f; tol %.4f); "
              "2 D Delta = %.5e, D = sigma^2 T_L = %.3e m2/s"
              % ("OK" if good else "FAIL", tau / t_l, window, got, ref, got / ref - 1, tol,
                 2 * d_taylor * window, d_taylor))
    if not ok:
        sys.exit("FAIL homogeneous_%s" % model)


def check_well_mixed(args, tmp):
    L, amp = 0.05, 0.8
    k0, t_l, c_l = 0.015, 0.05, 0.15
    eps0 = c_l * k0 / t_l
    box = (0, L, 0, L, 0, L)
    m = 0.004
    field = make_field(args, tmp, "wave.h5", (-m, -m, -m), (L + m, L + m, L + m), (4, 58, 4), k0,
                       eps0, wave=(amp, L))
    n, dt, steps = 2000, 2e-4, 7500
    results = {}
    for model in ("crw", "drw"):
        fix = ("fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
               "dispersion %s crossing no seed 99" % (field, model))
        dump_file = os.path.join(tmp, "dump.wm_" + model)
        run_erodem(args, tmp, script(box, "p p p", dt, fix, [(1, n, 10e-6, 1000.0)], steps, steps,
                                     dump_file), "wm_" + model)
        frames = read_dump(dump_file)
        y0 = np.mod(frames[0][:, 3], L)
        y1 = np.mod(frames[steps][:, 3], L)
        coef = lambda y: (2 * np.mean(np.sin(2 * np.pi * y / L)), 2 * np.mean(np.cos(2 * np.pi * y / L)))
        results[model] = (coef(y0), coef(y1), float(np.sqrt(np.mean((frames[steps][:, 3] -
                                                                      frames[0][:, 3]) ** 2))))
    noise = math.sqrt(2.0 / n)
    (a0, b0), (a1, b1), spread = results["crw"]
    # spread: the tracers have crossed from high to low k (half a period) and back, on rms
    crw_ok = abs(a1) <= Z * noise and abs(b1) <= Z * noise and spread > L / 2
    print("%s well_mixed crw: density Fourier coefficients a = %+.4f, b = %+.4f after %.2f s "
          "(start %+.4f, %+.4f; tol %.4f); rms y travel %.3f m = %.1f L"
          % ("OK" if crw_ok else "FAIL", a1, b1, steps * dt, a0, b0, Z * noise, spread, spread / L))
    (a0, b0), (a1, b1), spread = results["drw"]
    drw_ok = a1 < -10 * noise
    print("%s well_mixed drw (no drift correction): a = %+.4f, b = %+.4f (start %+.4f): the "
          "spurious drift to low k shows (expected a ~ -1 in the diffusion limit; test: a < %.4f)"
          % ("OK" if drw_ok else "FAIL", a1, b1, a0, -10 * noise))
    if not (crw_ok and drw_ok):
        sys.exit("FAIL well_mixed")


def csanady_time_scales(t_l, sigma2, v, c_l):
    """Csanady (1963): T_L / sqrt(1 + (beta v/u')^2) along the drift, with 4 (beta v/u')^2 across
    it; beta = u' T_L / L_e with the model's eddy size L_e = C_mu^(3/4) k^(3/2)/eps (written out
    here: beta = C_L sqrt(2/3) / 0.09^(3/4))."""
    beta = c_l * math.sqrt(2.0 / 3.0) / 0.09 ** 0.75
    r = beta * v / math.sqrt(sigma2)
    return t_l / math.sqrt(1 + r * r), t_l / math.sqrt(1 + 4 * r * r), beta


def check_csanady(args, tmp):
    """Settling tracers (tau_p = 0.031 T_L) drifting at v_d = g tau_p = 2 u' through uniform
    turbulence, crw with crossing csanady: the long-time diffusivities along (z) and across (x, y)
    the drift are Csanady's D0 / sqrt(1 + (beta v_d/u')^2) and D0 / sqrt(1 + 4 (beta v_d/u')^2),
    D0 = sigma^2 T_L. The model keys the time scales on the particle's instantaneous slip
    |u_f + u' - v|, whose mean square is v_d^2 plus the variance of u' - v, sigma^2 tau/(T + tau)
    per direction (first-order filter of an exponentially correlated u'): the reference takes that
    slip (1.5 % above v_d here; the plain v_d reference is printed beside it)."""
    k, t_l, c_l = 0.015, 0.01, 0.15
    eps = c_l * k / t_l
    sigma2 = 2 * k / 3
    L = 0.1
    field = make_field(args, tmp, "uniform_cs.h5", (-0.01,) * 3, (L + 0.01,) * 3, (3, 3, 3), k, eps)
    d, rho_p = 10e-6, 1000.0
    tau = stokes_tau(d, rho_p)
    v_d = 2 * math.sqrt(sigma2)
    g = v_d / tau
    n, dt = 2000, 1e-4
    dump_every, warm_dumps, window_dumps, n_windows = 500, 1, 6, 4
    steps = dump_every * (warm_dumps + window_dumps * n_windows)
    window = window_dumps * dump_every * dt
    fix = ("fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
           "dispersion crw crossing csanady lagrangian_time %r seed 2718" % (field, c_l))
    dump_file = os.path.join(tmp, "dump.cs")
    run_erodem(args, tmp, script((0, L, 0, L, 0, L), "p p p", dt, fix, [(1, n, d, rho_p)],
                                 dump_every, steps, dump_file, vel=(0, 0, -v_d), gravity=g),
               "csanady")
    frames = read_dump(dump_file)
    marks = [dump_every * (warm_dumps + window_dumps * j) for j in range(n_windows + 1)]
    # reference slip: v_d plus the fluctuation of u' - v (fixed point, two directions across)
    v = v_d
    for _ in range(20):
        t_par, t_perp, beta = csanady_time_scales(t_l, sigma2, v, c_l)
        v = math.sqrt(v_d ** 2 + sigma2 * (tau / (t_par + tau) + 2 * tau / (t_perp + tau)))
    t_par0, t_perp0, _ = csanady_time_scales(t_l, sigma2, v_d, c_l)
    drift = float(np.mean([(frames[b][:, 4] - frames[a][:, 4]) / ((b - a) * dt)
                           for a, b in zip(marks[:-1], marks[1:])]))
    ok = abs(drift / -v_d - 1) < 0.02
    print("%s csanady: mean drift %.5f m/s, v_d = g tau_p = %.5f m/s (Stokes); slip of the "
          "reference %.5f m/s; beta = %.4f, beta v_d/u' = %.3f"
          % ("OK" if ok else "FAIL", drift, -v_d, v, beta, beta * v_d / math.sqrt(sigma2)))
    for name, cols, t_dir, t_dir0 in (("along the drift (z)", [4], t_par, t_par0),
                                      ("across the drift (x, y)", [2, 3], t_perp, t_perp0)):
        dx = []
        for a, b in zip(marks[:-1], marks[1:]):
            for c in cols:
                disp = frames[b][:, c] - frames[a][:, c]
                dx.append(disp - disp.mean())
        dx = np.concatenate(dx)
        ref, d_dir = expected_msd("crw", sigma2, t_dir, tau, window)
        got = float(np.mean(dx * dx))
        tol = Z * math.sqrt(2.0 / dx.size)
        good = abs(got / ref - 1) <= tol
        ok &= good
        print("%s csanady %s: MSD %.5e m2 over %.2f s, reference %.5e (%+.4f; tol %.4f): "
              "D = %.4e m2/s = D0 x %.4f (Csanady with v_d alone: x %.4f; D0 = sigma^2 T_L = "
              "%.3e)" % ("OK" if good else "FAIL", name, got, window, ref, got / ref - 1, tol,
                         d_dir, t_dir / t_l, t_dir0 / t_l, sigma2 * t_l))
    if not ok:
        sys.exit("FAIL csanady")


# Moser, Kim & Mansour (1999) channel DNS, Re_tau = 590: <v'v'>/u_tau^2 at y+ = j * 2.2937109
# (their chan590.reystress profile resampled at uniform y+, sempy's stats/Moser_Channel_ReTau590.csv).
MKM590_VV = [0.0, 1.9871522e-3, 1.7663639e-2, 5.3347496e-2, 1.0682298e-1, 1.7327607e-1,
             2.4763871e-1, 3.2540098e-1, 4.0305104e-1, 4.7799823e-1, 5.4866193e-1, 6.1410899e-1,
             6.7386674e-1, 7.2784982e-1, 7.7627345e-1]


def damped_fraction(y_plus):
    """The chosen profile: <v'v'>+(y+) / <v'v'>+(30) below y+ = 30 (linear between DNS points)."""
    table = np.interp(np.asarray(y_plus), 2.2937109 * np.arange(len(MKM590_VV)), MKM590_VV)
    at30 = np.interp(30.0, 2.2937109 * np.arange(len(MKM590_VV)), MKM590_VV)
    return np.where(np.asarray(y_plus) < 30.0, table / at30, 1.0)


def check_near_wall(args, tmp):
    """Fixed particles (rho 1e12: they do not move) at 1.5 < y+ < 29 in a channel between walls at
    y = 0 and 20 mm (10 mm wall cells), still gas, uniform k: with drw and near_wall damping the
    wall-normal fluctuation they see has variance (2k/3) f(y+), f the DNS profile above, y+ =
    y u_tau/nu with u_tau = C_mu^(1/4) k^(1/2); the tangential ones keep 2k/3."""
    k, t_l, c_l = 0.015, 0.01, 0.15
    eps = c_l * k / t_l
    sigma2 = 2 * k / 3
    u_tau = 0.09 ** 0.25 * math.sqrt(k)
    y30 = 30 * NU_F / u_tau                  # 6.7 mm
    field = make_field(args, tmp, "channel.h5", (0, 0, 0), (0.04, 0.02, 0.04), (2, 2, 2), k, eps,
                       walls="y")
    fix = ("fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
           "dispersion drw crossing no near_wall damping seed 31337" % field)
    dump_file = os.path.join(tmp, "dump.nw")
    n, dump_every, n_dumps = 1000, 211, 60   # dumps more than one eddy (200 steps) apart
    box = (0, 0.04, 0.0, y30 / 0.98 * 0.99, 0, 0.04)
    run_erodem(args, tmp, script(box, "p p p", 1e-4, fix, [(1, n, 40e-6, 1e12)], dump_every,
                                 dump_every * n_dumps, dump_file), "near_wall")
    frames = read_dump(dump_file)
    st = [s for s in sorted(frames) if s > 0]
    y = np.concatenate([frames[s][:, 3] for s in st])
    up = np.concatenate([frames[s][:, UP] for s in st])
    moved = max(float(np.max(np.abs(frames[s][:, X] - frames[0][:, X]))) for s in st)
    y_plus = y * u_tau / NU_F
    expect = sigma2 * damped_fraction(y_plus)
    ok = moved < 1e-6 and y_plus.max() < 30  # 1e-6 m: y+ moves by < 0.005
    print("%s near_wall: %d samples at y+ %.2f-%.2f (particles moved at most %.1e m)"
          % ("OK" if ok else "FAIL", y.size, y_plus.min(), y_plus.max(), moved))
    for lo in range(0, 30, 5):
        sel = (y_plus >= lo) & (y_plus < lo + 5)
        s2 = expect[sel]
        ratio = float(np.sum(up[sel, 1] ** 2) / np.sum(s2))
        tol = Z * math.sqrt(2 * np.sum(s2 ** 2)) / np.sum(s2)
        good = abs(ratio - 1) <= tol
        ok &= good
        print("%s near_wall y+ %2d-%2d: <v'^2> / ((2k/3) f(y+)) = %.4f (tol %.4f), f = %.4f on "
              "average, %d samples" % ("OK" if good else "FAIL", lo, lo + 5, ratio, tol,
                                       float(np.mean(s2)) / sigma2, s2.size))
    for c, name in ((0, "x"), (2, "z")):
        var = float(np.mean(up[:, c] ** 2))
        tol = Z * math.sqrt(2.0 / up.shape[0])
        good = abs(var / sigma2 - 1) <= tol
        ok &= good
        print("%s near_wall tangential %s: variance %.4f x 2k/3 (tol %.4f)"
              % ("OK" if good else "FAIL", name, var / sigma2, tol))
    if not ok:
        sys.exit("FAIL near_wall")


def check_every_eddy(args, tmp):
    k, t_l, c_l, dt = 0.015, 0.00615, 0.15, 1e-4   # T_e = 2 T_L = 123 steps
    eps = c_l * k / t_l
    L = 0.02
    field = make_field(args, tmp, "u.h5", (-0.005,) * 3, (L + 0.005,) * 3, (2, 2, 2), k, eps)
    fix = ("fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
           "dispersion drw crossing no every 1000 seed 5" % field)
    dump_file = os.path.join(tmp, "dump.ee")
    run_erodem(args, tmp, script((0, L, 0, L, 0, L), "p p p", dt, fix,
                                 [(1, 1, 40e-6, 2500.0)], 1, 700, dump_file), "every_eddy")
    frames = read_dump(dump_file)
    st = sorted(frames)
    changes = [s for a, s in zip(st[:-1], st[1:])
               if np.any(frames[s][0, F] != frames[a][0, F])]
    eddy_changes = [s for a, s in zip(st[:-1], st[1:])
                    if frames[s][0, DRAWS] != frames[a][0, DRAWS]]
    te_steps = 2 * t_l / dt
    expected = [j * round(te_steps) for j in range(1, 6)]  # held T_e rounded to whole steps
    ok = changes == eddy_changes == expected
    print("%s every_eddy: with every 1000 the force changes at steps %s = the eddy changes %s "
          "(T_e = %.1f steps)" % ("OK" if ok else "FAIL", changes, eddy_changes, te_steps))
    if not ok:
        sys.exit("FAIL every_eddy")


# The MPI and restart cases: the model, its crossing, extra keywords. The field's outer cells (the
# patch `walls`) are 7.5 mm wall cells over the domain's edges: y+ < 30 within 6.7 mm of them.
SMALL_CASES = {"drw": ("drw", "yes", ""), "crw": ("crw", "yes", ""),
               "drw_near_wall": ("drw", "yes", " near_wall damping wall_profile spalding"),
               "crw_csanady": ("crw", "csanady", " wall_profile spalding")}


def small_case(args, tmp, case):
    model, crossing, extra = SMALL_CASES[case]
    L = 0.02
    field = make_field(args, tmp, "mpi.h5", (-0.005,) * 3, (L + 0.005,) * 3, (4, 4, 4), 0.015,
                       0.15 * 0.015 / 0.005, u=(0.3, 0.1, 0))
    fix = ("fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
           "dispersion %s crossing %s every 7 "
           "seed 77%s" % (field, model, crossing, extra))
    return (0, L, 0, L, 0, L), fix


def check_mpi(args, tmp):
    for model in SMALL_CASES:
        box, fix = small_case(args, tmp, model)
        out = {}
        for np_ in (1, 2):
            dump_file = os.path.join(tmp, "dump.mpi%d_%s" % (np_, model))
            run_erodem(args, tmp, script(box, "p p p", 1e-4, fix, [(1, 20, 40e-6, 2500.0)], 400,
                                         1200, dump_file, vel=(0.3, 0.1, 0)),
                       "mpi%d_%s" % (np_, model), np_=np_)
            out[np_] = read_dump(dump_file)[1200]
        worst = float(np.max(np.abs(out[1] - out[2])))
        travel = float(np.max(np.abs(out[1][:, X])))
        ok = worst == 0.0 and np.all(out[1][:, DRAWS] > 1)
        print("%s mpi %s: 1 vs 2 ranks, 20 particles, 1200 steps: max difference %.1e "
              "(positions, velocities, u', clocks, draw counters %d-%d)"
              % ("OK" if ok else "FAIL", model, worst, out[1][:, DRAWS].min(), out[1][:, DRAWS].max()))
        if not ok:
            sys.exit("FAIL mpi %s" % model)


def check_restart(args, tmp):
    for model in SMALL_CASES:
        box, fix = small_case(args, tmp, model)
        n = 500
        common = dict(box=box, boundary="p p p", dt=1e-4, fix_line=fix,
                      groups=[(1, 20, 40e-6, 2500.0)], dump_every=n, steps=n, vel=(0.3, 0.1, 0))
        full = os.path.join(tmp, "dump.full_" + model)
        run_erodem(args, tmp, script(dump_file=full, runs=2, **common), "full_" + model)
        rst = os.path.join(tmp, "half_%s.restart" % model)
        run_erodem(args, tmp, script(dump_file=os.path.join(tmp, "dump.a"), write_restart=rst,
                                     **common), "a_" + model)
        second = os.path.join(tmp, "dump.b_" + model)
        run_erodem(args, tmp, script(dump_file=second, read_restart=rst, **common), "b_" + model)
        a, b = read_dump(full)[2 * n], read_dump(second)[2 * n]
        worst = float(np.max(np.abs(a - b)))
        ok = worst == 0.0 and np.all(a[:, DRAWS] > 1)
        print("%s restart %s: N + restart + N vs N + N: max difference %.1e over positions, "
              "velocities and the eddy state" % ("OK" if ok else "FAIL", model, worst))
        if not ok:
            sys.exit("FAIL restart %s" % model)


def check_errors(args, tmp):
    L = 0.01
    good = make_field(args, tmp, "g.h5", (-0.002,) * 3, (L + 0.002,) * 3, (2, 2, 2), 0.01, 0.1)
    laminar = make_field(args, tmp, "lam.h5", (-0.002,) * 3, (L + 0.002,) * 3, (2, 2, 2), None, 0)
    open_box = make_field(args, tmp, "open.h5", (-0.002,) * 3, (L + 0.002,) * 3, (2, 2, 2), 0.01,
                          0.1, walls="none")
    base = "fix cfd all cfd/frozen file %s buoyancy no lift off magnus off torque off "
    cases = [
        (base % good + "dispersion rw", ["dispersion 'rw' unknown; valid: off, drw, crw"]),
        (base % good + "dispersion drw lagrangian_time -0.15",
         ["lagrangian_time '-0.15' invalid; must be a number > 0"]),
        (base % good + "dispersion crw crossing maybe", ["crossing 'maybe' unknown; valid: yes, no"]),
        (base % good + "dispersion drw fluctuation random", ["fluctuation 'random' unknown"]),
        (base % good + "dispersion drw seed 0", ["seed '0' invalid; must be an integer >= 1"]),
        (base % laminar + "dispersion drw", ["dispersion needs k and epsilon", laminar]),
        (base % good + "dispersion drw crossing csanady", ["crossing csanady needs dispersion crw"]),
        (base % good + "dispersion crw near_wall damping", ["near_wall damping needs dispersion drw"]),
        (base % good + "dispersion drw near_wall dampen",
         ["near_wall 'dampen' unknown; valid: off, damping"]),
        (base % good + "wall_profile log", ["wall_profile 'log' unknown; valid: linear, spalding"]),
        (base % open_box + "wall_profile spalding",
         ["wall_profile spalding needs a wall patch", open_box]),
        (base % open_box + "dispersion drw near_wall damping", ["near_wall damping needs a wall patch"]),
        (base % laminar + "wall_profile spalding", ["wall_profile spalding needs k", laminar]),
    ]
    for i, (line, expected) in enumerate(cases):
        text = script((0, L, 0, L, 0, L), "p p p", 1e-4, line, [(1, 1, 40e-6, 2500.0)], 1, 1,
                      os.path.join(tmp, "dump.err"))
        proc, log = run_erodem(args, tmp, text, "err%d" % i, check=False)
        out = (open(log, errors="replace").read() if os.path.exists(log) else "") + proc.stdout
        errors = [l for l in out.splitlines() if "ERROR" in l]
        if proc.returncode == 0 or not errors or not all(e in errors[0] for e in expected):
            sys.exit("FAIL errors: %r: exit %d, error %r, expected %r"
                     % (line, proc.returncode, errors[:1], expected))
        print("OK error: %s" % errors[0].strip())


CHECKS = {"csanady": check_csanady, "near_wall": check_near_wall,
          "homogeneous_drw": lambda a, t: check_homogeneous(a, t, "drw"),
          "homogeneous_crw": lambda a, t: check_homogeneous(a, t, "crw"),
          "well_mixed": check_well_mixed, "every_eddy": check_every_eddy, "mpi": check_mpi,
          "restart": check_restart, "errors": check_errors}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=sorted(CHECKS))
    p.add_argument("--erodem", required=True)
    p.add_argument("--make-field", required=True, dest="make_field")
    p.add_argument("--mpirun", default="mpirun")
    p.add_argument("--keep", help="work directory to keep (default: a temporary one)")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    args.make_field = os.path.abspath(args.make_field)
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)
        CHECKS[args.check](args, os.path.abspath(args.keep))
    else:
        with tempfile.TemporaryDirectory() as tmp:
            CHECKS[args.check](args, tmp)


if __name__ == "__main__":
    main()
