"""dem stage: particles through the frozen gas field with erodem (LIGGGHTS + plugin styles).

Writes DIR/dem/in.dem (dem_script.build), runs `mpirun -np N erodem -in in.dem` in DIR/dem (one
rank: plain `erodem`), shows the progress lines, and ends with the mass balance
inserted = in flight + out through the outlet + lost, printed and written to dem/mass_balance.json.
Restart files go to dem/restart/ every dem.restart_interval of simulated time and every
dem.restart_wall_interval of wall clock (fix restart/walltime). A stage that stopped before its
end (killed, out of time on a cluster) resumes from the latest of them when it runs again with the
same script (dem/run.json keeps the fresh script's hash): in.resume.dem reads the restart file,
defines the same fixes again (they take back their state: feed, outlet counts, wear totals,
unwritten impacts) and sets the clock back with `reset_time step x dt`, since LIGGGHTS 3.8's
read_restart does not keep the simulated time, in which the feed, the wear window and the
progress are counted. Files the stopped run wrote after that step are removed first; those up to
it are kept. Any change of the script (case values, erodem-case version) starts over.
docs/dem_stage.md.
"""
import glob
import hashlib
import json
import os
import re
import shutil

from erodem_gas.bend import read_bend_json
from erodem_gas.foam_run import run_tool
from erodem_gas.stage_export import bin_dir

from . import dem_script, particle_shape
from .params import CaseError

RESTART_DIR = "restart"
FRESH = "in.dem"
RESUME = "in.resume.dem"
RUN_RECORD = "run.json"      # the fresh script's hash: what a resume must continue
OUTPUTS = ("wear_*.csv", "impacts_*.csv", "wall_*.vtk", "particles_*.txt")
_STEP = re.compile(r"_(\d+)\.[a-z]+$")


def check_values(v):
    """Cross-parameter checks the per-key ranges cannot express; CaseError names the keys."""
    d, D = v["particles.diameter"], v["geometry.diameter"]
    if d >= 0.25 * D:
        raise CaseError(f"particles.diameter = {d!r}: must be below geometry.diameter / 4 "
                        f"= {0.25 * D!r} m")
    if dem_script.parcel_diameter(v) >= 0.25 * D:
        raise CaseError(f"particles.coarse_graining = {v['particles.coarse_graining']!r}: the "
                        f"parcels' diameter {dem_script.parcel_diameter(v)!r} m must be below "
                        f"geometry.diameter / 4 = {0.25 * D!r} m")
    if v["particles.velocity_fluctuation"] >= v["particles.velocity"]:
        raise CaseError(f"particles.velocity_fluctuation = {v['particles.velocity_fluctuation']!r}"
                        f": must be below particles.velocity = {v['particles.velocity']!r} m/s "
                        "(no particle may start backwards out of the inlet)")
    if v["particles.inlet"] == "developed":
        check_inlet_sample(v)
    dt = dem_script.contact_settings(v)["dt"]
    for key in ("dem.output_interval", "dem.restart_interval", "dem.thermo_interval"):
        if v[key] < dt:
            raise CaseError(f"{key} = {v[key]!r}: shorter than the time step {dt:.4g} s")
    shape_problem = particle_shape.check(v)
    if shape_problem:
        raise CaseError(shape_problem)
    if particle_shape.is_sphere(v):
        if v["dem.skin"] < v["particles.diameter"]:
            raise CaseError(f"dem.skin = {v['dem.skin']!r}: must be at least particles.diameter "
                            f"= {v['particles.diameter']!r} m")
    else:
        # the neighbour lists see the bounding sphere: the skin is measured against its diameter
        bd = particle_shape.bounding_diameter(v)
        if v["dem.skin"] < bd:
            raise CaseError(f"dem.skin = {v['dem.skin']!r}: must be at least the bounding diameter "
                            f"{bd!r} m of the particle (particles.shape = {v['particles.shape']}, "
                            f"aspect_ratio {v['particles.aspect_ratio']!r})")
        if bd >= 0.25 * D:
            raise CaseError(f"particles.aspect_ratio = {v['particles.aspect_ratio']!r}: the "
                            f"particle's bounding diameter {bd!r} m must be below "
                            f"geometry.diameter / 4 = {0.25 * D!r} m")


def check_inlet_sample(v):
    """particles.inlet = developed: fix insert/sample feeds spheres of the sample's diameters,
    so the sample must exist and be of this case's particle (docs/fix_insert_sample.md)."""
    if not v["particles.inlet_sample"]:
        raise CaseError("particles.inlet = developed needs particles.inlet_sample (the state sample "
                        "of a development run: python3 -m erodem.case.inlet_develop)")
    if not particle_shape.is_sphere(v) or dem_script.coarse_graining(v) != 1.0:
        raise CaseError("particles.inlet = developed: fix insert/sample feeds spheres of the "
                        "sample's diameter; particles.shape must be sphere and "
                        "particles.coarse_graining 1")
    path = dem_script.inlet_sample_path(v)
    try:
        with open(path, encoding="utf-8") as f:
            lines = [l for l in f if l.strip() and not l.startswith("#")]
    except OSError as e:
        raise CaseError(f"particles.inlet_sample = {v['particles.inlet_sample']!r}: cannot read "
                        f"{path}: {e.strerror}")
    if not lines or lines[0].replace(" ", "").strip() != "x1,x2,ua,u1,u2,wa,w1,w2,diameter":
        raise CaseError(f"particles.inlet_sample {path}: not a state sample (header "
                        "x1,x2,ua,u1,u2,wa,w1,w2,diameter: docs/fix_insert_sample.md)")
    d = v["particles.diameter"]
    for n, line in enumerate(lines[1:], start=1):
        dd = float(line.split(",")[-1])
        if abs(dd - d) > 1e-6 * d:
            raise CaseError(f"particles.inlet_sample {path}: row {n} has diameter {dd!r} m, the "
                            f"case particles.diameter = {d!r} m")


_THERMO = re.compile(r"^\s*(\d+)\s+(\S+)\s+(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$")


def progress_printer(printer, t_end):
    seen = set()   # each distinct warning once (insertion warns at every empty batch)

    def on_line(line):
        m = _THERMO.match(line)
        if m:
            t, n, m_out, lost, cpu, left = (float(m.group(i)) for i in (2, 3, 5, 6, 8, 9))
            printer(f"  t = {t:.4f} / {t_end:.4g} s, {int(n)} in flight, out {m_out:.3e} kg, "
                    f"lost {int(lost)}, {cpu:.0f} s so far, ~{left:.0f} s left")
        elif line.startswith(("erodem dem:", "ERROR", "MASS_BALANCE", "WARNING")):
            if line not in seen:
                seen.add(line)
                printer("  " + line.rstrip())
    return on_line


def drop_files_before_window(dem_dir):
    """fix wear/siem writes its files (wear, impacts) from step 0 on; the files of the fill hold
    empty windows (window_end <= window_start) and nothing else, so they are removed."""
    for p in glob.glob(os.path.join(dem_dir, "wear_*.csv")) + \
            glob.glob(os.path.join(dem_dir, "impacts_*.csv")):
        head = {}
        with open(p, encoding="utf-8") as f:
            for line in f:
                if not line.startswith("#"):
                    break
                m = re.match(r"#\s*(window_start_s|window_end_s)\s*=\s*(\S+)", line)
                if m:
                    head[m.group(1)] = float(m.group(2))
        if len(head) == 2 and head["window_end_s"] <= head["window_start_s"]:
            os.remove(p)


def parse_mass_balance(log_path):
    text = open(log_path, encoding="utf-8", errors="replace").read()
    lines = [l for l in text.splitlines() if l.startswith("MASS_BALANCE ")]
    if not lines:
        raise CaseError(f"erodem printed no MASS_BALANCE line; see {log_path}")
    f = lines[-1].split()[1:]
    raw = {f[i]: float(f[i + 1]) for i in range(0, len(f) - 1, 2)}
    return raw


def mass_balance(raw, m):
    """dem/mass_balance.json from the MASS_BALANCE line: four counts made independently in
    the run (inserted: fix insert/stream; in flight: count(all) of the atoms present; out: fix
    massflow/mesh on the outlet; lost: fix massflow/mesh on a closed box just inside the
    simulation box), and whether
    inserted = in flight + out + lost holds. m: mass of one particle [kg]."""
    n = {k: int(round(raw[k])) for k in ("inserted_n", "inflight_n", "out_n", "lost_n")}
    unaccounted = n["inserted_n"] - n["inflight_n"] - n["out_n"] - n["lost_n"]
    return {
        "units": {"mass": "kg", "time": "s"},
        "time_s": raw["time_s"],
        "particle_mass_kg": m,
        "inserted": {"particles": n["inserted_n"], "mass_kg": raw["inserted_kg"]},
        "in_flight": {"particles": n["inflight_n"], "mass_kg": n["inflight_n"] * m},
        "out_through_outlet": {"particles": n["out_n"], "mass_kg": raw["out_kg"]},
        "lost": {"particles": n["lost_n"], "mass_kg": raw["lost_kg"],
                 "meaning": "counted and deleted on a closed surface just inside the "
                            "simulation box: left other than through the outlet (back out of "
                            "the inlet, through the wall); 0 expected"},
        "unaccounted": unaccounted,
        "balanced": unaccounted == 0,
    }


def thermo_rows(log_path):
    """(t, in flight, m_in, m_out) of every progress line of the dem log (numpy-free)."""
    rows = []
    with open(log_path, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = _THERMO.match(line)
            if m:
                rows.append(tuple(float(m.group(i)) for i in (2, 3, 4, 5)))
    return rows


def window_flow(rows, t_fill):
    """Over the wear window: mean particles in flight (the cost driver), and the mass out
    through the outlet over the mass fed, both over the window (1 when the outflow has reached
    the feed, i.e. the fill was long enough: the study reports it per run)."""
    win = [r for r in rows if r[0] >= t_fill - 1e-12]
    if len(win) < 2:
        return {}
    (t0, _, in0, out0), (t1, _, in1, out1) = win[0], win[-1]
    fed = in1 - in0
    return {"mean_in_flight": sum(r[1] for r in win) / len(win),
            "fed_kg": fed, "out_kg": out1 - out0,
            "out_over_fed": (out1 - out0) / fed if fed > 0 else None,
            "from_s": t0, "to_s": t1}


def step_of(path):
    m = _STEP.search(os.path.basename(path))
    return int(m.group(1)) if m else None


_INSERTION_END = re.compile(r"particles \(mass \S+\) within (\d+) steps")


def insertion_end(dem_dir):
    """The step of fix insert/stream's last batch, from its INFO line ("N particles ... within
    E steps") in the stopped run's logs (the smallest, should a resumed run count from its own
    start), or None. The feed does end before the run: its mass is massrate x the run's time, fed
    in batches every insert_every steps, so the last batch falls up to one batch period (a few
    % of a short test run, nothing of a long one) before the end."""
    ends = []
    for log in glob.glob(os.path.join(dem_dir, "log*.dem")):
        with open(log, encoding="utf-8", errors="replace") as f:
            ends += [int(m.group(1)) for m in _INSERTION_END.finditer(f.read())]
    return min(ends) if ends else None


def resume_point(dem_dir, script, total_steps):
    """Step of the latest restart file of an unfinished run of this very script, or None.
    Files written after the feed's end count too (the resume script then keeps the feed off:
    dem_script.build's feed_ended)."""
    try:
        with open(os.path.join(dem_dir, RUN_RECORD), encoding="utf-8") as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    if record.get("script_sha256") != hashlib.sha256(script.encode()).hexdigest():
        return None
    steps = [step_of(p) for p in glob.glob(os.path.join(dem_dir, RESTART_DIR, "dem_*.restart"))]
    steps = [n for n in steps if n is not None and 0 < n < total_steps]
    return max(steps) if steps else None


def remove_outputs(dem_dir, after_step=None):
    """Result files of an earlier run: all of them, or those written after `after_step`."""
    for pattern in OUTPUTS:
        for p in glob.glob(os.path.join(dem_dir, pattern)):
            n = step_of(p)
            if after_step is None or (n is not None and n > after_step):
                os.remove(p)
    if after_step is not None:
        for p in glob.glob(os.path.join(dem_dir, RESTART_DIR, "dem_*.restart")):
            n = step_of(p)
            if n is None or n > after_step:
                os.remove(p)


def run(case_dir, v, options, printer):
    check_values(v)
    exe = os.path.join(bin_dir(), "erodem")
    if not os.access(exe, os.X_OK):
        raise CaseError(f"erodem not found in {bin_dir()}; build erodem first (cmake --build build)")
    geo = os.path.join(case_dir, "geometry")
    stls = [os.path.join(geo, f"{s}.stl") for s in ("wall", "inlet", "outlet")]
    for p in stls + [os.path.join(geo, "bend.json")]:
        if not os.path.isfile(p):
            raise CaseError(f"{p} missing: run the mesh stage first")
    if v["dem.gas"] and not os.path.isfile(os.path.join(case_dir, "field.h5")):
        raise CaseError(f"{case_dir}/field.h5 missing: run the export stage first (or dem.gas = 0)")
    bend = read_bend_json(os.path.join(geo, "bend.json"))
    bounds = dem_script.stl_bounds(stls)
    dem_dir = os.path.join(case_dir, "dem")
    os.makedirs(os.path.join(dem_dir, RESTART_DIR), exist_ok=True)
    # the surface that counts particles leaving the box elsewhere than the outlet (the same
    # for a fresh and a resumed run: its fix takes its counts back from the restart file)
    with open(os.path.join(dem_dir, dem_script.BOX_FACES_STL), "w", encoding="utf-8") as f:
        f.write(dem_script.box_faces_stl(v, bounds))

    c = dem_script.contact_settings(v)
    script = dem_script.build(v, bend, bounds)
    steps = dem_script.run_steps(v, c["dt"])
    total = steps["total_steps"]
    t_end = total * c["dt"]
    if c["substeps"] > 1:   # multirate: the step is the free-flight one, contacts at dt_contact
        printer(f"  multirate: free-flight step {c['dt']:.4g} s = {c['substeps']} x contact step "
                f"{c['dt_contact']:.4g} s (particle-wall contact time {c['contact_time']:.4g} s / "
                f"{v['dem.steps_per_contact']}); {total} steps to t = {t_end:.6g} s, wear from "
                f"t = {steps['fill_steps'] * c['dt']:.6g} s")
    else:
        printer(f"  time step {c['dt']:.4g} s = particle-wall contact time "
                f"{c['contact_time']:.4g} s / {v['dem.steps_per_contact']}; {total} steps to "
                f"t = {t_end:.6g} s, wear from t = {steps['fill_steps'] * c['dt']:.6g} s")
    resume = resume_point(dem_dir, script, total)
    earlier_rows = []
    if resume is None:
        # a new run: results and restarts of an earlier one would mix with this one's
        shutil.rmtree(os.path.join(dem_dir, RESTART_DIR), ignore_errors=True)
        os.makedirs(os.path.join(dem_dir, RESTART_DIR))
        remove_outputs(dem_dir)
        with open(os.path.join(dem_dir, FRESH), "w", encoding="utf-8") as f:
            f.write(script)
        with open(os.path.join(dem_dir, RUN_RECORD), "w", encoding="utf-8") as f:
            json.dump({"script": FRESH, "script_sha256": hashlib.sha256(script.encode()).hexdigest(),
                       "total_steps": total}, f, indent=2)
        inp, log = FRESH, "log.dem"
    else:
        printer(f"  resuming the stopped run at step {resume} (t = {resume * c['dt']:.6g} s) from "
                f"{RESTART_DIR}/{dem_script.restart_name(resume)}")
        remove_outputs(dem_dir, after_step=resume)
        # the progress lines of the stopped run up to the restart step, for the window flow
        if os.path.isfile(os.path.join(dem_dir, "log.dem")):
            earlier_rows = [r for r in thermo_rows(os.path.join(dem_dir, "log.dem"))
                            if r[0] <= resume * c["dt"] + 1e-12]
            os.replace(os.path.join(dem_dir, "log.dem"),
                       os.path.join(dem_dir, f"log.before_{resume}.dem"))
        end = insertion_end(dem_dir)
        feed_ended = end is not None and resume >= end
        if feed_ended:
            printer(f"  the feed had ended (last batch at step {end}): the resumed run inserts "
                    "nothing more")
        with open(os.path.join(dem_dir, RESUME), "w", encoding="utf-8") as f:
            f.write(dem_script.build(v, bend, bounds, resume_step=resume, feed_ended=feed_ended))
        inp, log = RESUME, "log.dem"
    np_ = int(options.get("np", 1))
    cmd = ([exe] if np_ == 1 else ["mpirun", "-np", str(np_), exe]) + \
        ["-in", inp, "-log", log, "-echo", "none"]
    run_tool(cmd, dem_dir, os.path.join(case_dir, "logs", "erodem.log"),
             on_line=progress_printer(printer, t_end))

    drop_files_before_window(dem_dir)
    raw = parse_mass_balance(os.path.join(dem_dir, "log.dem"))
    balance = mass_balance(raw, c["parcel_mass"])   # one simulated particle (a parcel under coarse graining)
    with open(os.path.join(dem_dir, "mass_balance.json"), "w", encoding="utf-8") as f:
        json.dump(balance, f, indent=2)
        f.write("\n")
    n_in, n_fl = balance["inserted"]["particles"], balance["in_flight"]["particles"]
    n_out, n_lost = balance["out_through_outlet"]["particles"], balance["lost"]["particles"]
    printer(f"  mass balance at t = {raw['time_s']:.4g} s: inserted {n_in} ({raw['inserted_kg']:.4e} kg)"
            f" = in flight {n_fl} + out {n_out} ({raw['out_kg']:.4e} kg) + lost {n_lost}")
    if n_lost:
        printer(f"  WARNING: {n_lost} particle(s) lost (left the box elsewhere than the outlet)")
    if balance["unaccounted"]:
        printer(f"  WARNING: the counts do not balance: {balance['unaccounted']} particle(s) "
                "unaccounted for (inserted - in flight - out - lost)")
    flow = window_flow(earlier_rows + thermo_rows(os.path.join(dem_dir, "log.dem")),
                       steps["fill_steps"] * c["dt"])
    if flow.get("out_over_fed") is not None:
        printer(f"  wear window: {flow['mean_in_flight']:.0f} particles in flight on average, "
                f"outflow / feed = {flow['out_over_fed']:.3f} (1: steady)")
    return {"stage": "dem", "dt_s": c["dt"], "contact_time_s": c["contact_time"], "steps": total,
            "fill_steps": steps["fill_steps"], "ranks": np_, "window_flow": flow,
            "resumed_at_step": resume,
            "mass_balance": "dem/mass_balance.json", "lost": n_lost}
