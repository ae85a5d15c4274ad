"""Studies: sets of erodem-case runs over shared gas fields (docs/study.md).

A study file (TOML, e.g. cases/ubend/spheres.toml) names a template, values common to every run,
profiles (run length and feed: `quick`, `paper`), sweeps (one case key varied, others fixed) and
checks (extra runs beside a sweep's). `expand` turns it, for one profile, into the runs and the
gas cases they share: one gas case per distinct set of the values the gas stages read
([geometry], [gas], [mesh], [cfd]), so a size sweep solves the gas once. The Snakemake workflow
(cases/workflow/Snakefile) builds its DAG from the result and writes it as STUDY/study.json, the
manifest the report reads (schema erodem.study, written by erodem.post.study_json; docs/study.md).

Feed. The paper feeds 0.000208 kg/s of sand; at 60 um that is 7e5 particles/s, and a particle
run's cost grows with the particles in flight. A profile's `particle_rate` (1/s) caps the feed at
that many particles per second: mass_flow = min(nominal, particle_rate x particle mass). The gas
field is frozen and the suspension dilute (mass loading 0.004, volume fraction 3e-6 at 30.48 m/s: collisions
between particles are rare), so wear is proportional to the feed; every wear rate is reported at
the nominal feed by multiplying by rate_scale = nominal / simulated mass flow. A `checks` run at
the full feed tests that proportionality (docs/study.md).

Fill. A profile's `fill_gas_transits` k makes every run's fill at least k x pipe length / gas
velocity: the particles' transit scales with 1 / gas velocity, so one fill time for all
velocities is either too short at the lowest or wasted at the highest.

Window. A profile's `wear_time_alpha_power` p makes every run's wear window the profile's
times alpha^p, alpha = particles.coarse_graining (the output interval, hence the fill, stays the
profile's: alpha^p more sub-windows of the same length). At the same kg/s a parcel run feeds
alpha^3 fewer parcels per second, so p = 3 gives every alpha about the same raw impact count
(issue 11 compares coarse graining at equal impact counts: cases/ubend/coarse_graining.toml,
profile equal-impacts).
"""
import json
import math
import os

from erodem.post.study_json import manifest_text, stamped  # noqa: F401  (manifest_text: Snakefile)

from . import particle_shape
from .params import CaseError, PARAMS, parse_set, tomllib, validate
from .stage_table import GAS_SECTIONS
from . import study_resources

# the study's last step (erodem.post): the sweep report (findings 1-3, figures) or, for a
# validation case, the penetration per mass of sand against bend angle
REPORTS = ("erodem-report", "erodem-penetration")
# profile entries that are not case keys
PROFILE_KEYS = {"particle_rate", "fill_gas_transits", "wear_time_alpha_power"}
# short run-name tags of the keys studies vary (others get the key's last part)
TAGS = {"particles.diameter": ("d", 1e6), "gas.velocity": ("u", 1.0),
        "geometry.r_over_d": ("rd", 1.0), "particles.mass_flow": ("mf", 1e6),
        "particles.coarse_graining": ("cg", 1.0)}


def _fail(path, msg):
    raise CaseError(f"{path}: {msg}")


def _case_keys():
    return {p.key for p in PARAMS}


def _check_sets(path, where, sets):
    keys = _case_keys()
    if not isinstance(sets, dict):
        _fail(path, f"{where}: expected a table of case keys")
    for k in sets:
        if k not in keys and k not in PROFILE_KEYS:
            _fail(path, f"{where}: unknown key '{k}' (case keys: `erodem-case params`; "
                        f"profile keys: {', '.join(sorted(PROFILE_KEYS))})")


def tag(key, value):
    prefix, scale = TAGS.get(key, (key.split(".")[-1], 1.0))
    return f"{prefix}{float(value) * scale:g}"


def _template_values(template):
    from .cli import template_dir
    path = os.path.join(template_dir(), f"{template}.toml")
    try:
        with open(path, encoding="utf-8") as f:
            raw = tomllib.loads(f.read())
    except FileNotFoundError:
        raise CaseError(f"study template '{template}': {path} not found")
    return validate(raw, path)


def _case_values(template_values, sets, path, where):
    """Full case values of template + sets, validated by the case table (ranges, kinds)."""
    raw = {}
    for k, val in {**template_values, **sets}.items():
        sec, key = k.split(".", 1)
        raw.setdefault(sec, {})[key] = val
    return validate(raw, f"{path} ({where})")


def pipe_length(v):
    """Centre-line length of the pipe [m]: inlet leg + bend arc + outlet leg."""
    radius = v["geometry.r_over_d"] * v["geometry.diameter"]
    return (v["geometry.inlet_length"] + math.radians(v["geometry.bend_angle"]) * radius
            + v["geometry.outlet_length"])


def _fmt_set(key, value):
    if isinstance(value, (list, tuple)):
        return f"{key}=" + ",".join(repr(float(x)) for x in value)
    return f"{key}={value!r}" if not isinstance(value, str) else f"{key}={value}"


def expand(path, profile, tasks=None, overrides=()):
    """The study of `path` for `profile`: dict with runs, gas cases, sweeps, checks (the
    study.json content, plus `sets` per run/gas case for `erodem-case new --set`).
    tasks: MPI ranks per cfd/dem job; given, the result also holds `job_resources`
    {rule: {gas or run name: {tasks, mem_mb, runtime}}} (study_resources; not in study.json).
    overrides: 'key=value' case values set for every run over the study file's own (run_study.sh
    --set, e.g. dem.stepping=multirate: the same study by another method); recorded in the
    manifest as `overrides`. A key that a sweep varies cannot be overridden."""
    try:
        with open(path, encoding="utf-8") as f:
            raw = tomllib.loads(f.read())
    except OSError as e:
        raise CaseError(f"cannot read study file {path}: {e.strerror}")
    except tomllib.TOMLDecodeError as e:
        raise CaseError(f"{path}: not valid TOML: {e}")
    for sec in raw:
        if sec not in ("study", "base", "profiles", "sweeps", "checks", "resources"):
            _fail(path, f"unknown section [{sec}]; allowed: study, base, profiles, sweeps, "
                        "checks, resources")
    study_resources.check_table(path, raw.get("resources", {}))
    st = raw.get("study", {})
    if "name" not in st or "template" not in st:
        _fail(path, "[study] needs name and template")
    base = raw.get("base", {})
    _check_sets(path, "[base]", base)
    profiles = raw.get("profiles", {})
    if profile not in profiles:
        _fail(path, f"profile '{profile}' not defined; profiles: {', '.join(profiles) or 'none'}")
    prof = profiles[profile]
    _check_sets(path, f"[profiles.{profile}]", prof)
    tvals = _template_values(st["template"])
    base_values = {**tvals, **base}
    nominal = float(base_values["particles.mass_flow"])
    forced = dict(parse_set(o) for o in overrides)
    for i, sw in enumerate(raw.get("sweeps", [])):
        if sw.get("vary") in forced:
            _fail(path, f"--set {sw['vary']}: [[sweeps]] {i + 1} varies that key; "
                        "override another key or add a sweep")

    runs, order = {}, []

    def add_run(sets, name=None):
        sets = {**base, **{k: v for k, v in prof.items() if k not in PROFILE_KEYS}, **sets,
                **forced}
        rate = sets.pop("particle_rate", prof.get("particle_rate", 0.0))
        transits = sets.pop("fill_gas_transits", prof.get("fill_gas_transits", 0.0))
        power = float(sets.pop("wear_time_alpha_power", prof.get("wear_time_alpha_power", 0.0)))
        values = _case_values(tvals, sets, path, name or "run")
        if transits and transits > 0:
            # the fill must outlast the particles' transit, which scales with 1 / gas velocity:
            # at least `transits` times the pipe length over the gas velocity
            values["dem.fill_time"] = max(values["dem.fill_time"],
                                          transits * pipe_length(values) / values["gas.velocity"])
        if power:
            # equal impact counts: alpha^3 fewer parcels per second need alpha^3 the window
            scale = values["particles.coarse_graining"] ** power
            # 12 digits: 0.1 x 27 is 2.7, not 2.7000000000000002
            values["dem.wear_time"] = float(f"{values['dem.wear_time'] * scale:.12g}")
        if values["particles.coarse_graining"] == 1.0:
            values["dem.cg_friction"] = 0   # no parcels, no friction rule: one run for both
        # the cap counts the originals' mass: every coarse-graining ratio runs the same kg/s
        m_p = particle_shape.mass(values)   # every shape has the mass of its sphere
        mass_flow = nominal if not rate or rate <= 0 else min(nominal, float(rate) * m_p)
        values["particles.mass_flow"] = mass_flow
        if name is None:
            name = "_".join(tag(k, values[k]) for k in ("particles.diameter", "gas.velocity"))
            if values["geometry.r_over_d"] != base_values["geometry.r_over_d"]:
                name = tag("geometry.r_over_d", values["geometry.r_over_d"]) + "_" + name
            # shape and drag law, where not the default (a sphere with Di Felice drag)
            if values["particles.shape"] != "sphere":
                name += "_" + values["particles.shape"]
            if values["particles.drag"] != "difelice":
                name += "_" + values["particles.drag"]
            if values["dem.dispersion"] != "off":   # turbulent dispersion: _drw, _crw_tl0.3
                name += "_" + values["dem.dispersion"]
                if values["dem.dispersion_time"] != 0.15:
                    name += "_tl" + f"{values['dem.dispersion_time']:g}"
                if values["dem.near_wall"] != "off":
                    name += "_nw"
            if values["dem.wall_profile"] != "linear":   # _spalding
                name += "_" + values["dem.wall_profile"]
            if values["particles.coarse_graining"] != 1.0:   # parcels: cg3, cg3_fsqrt
                name += "_" + tag("particles.coarse_graining", values["particles.coarse_graining"])
                name += "_fsqrt" if values["dem.cg_friction"] else ""
        for other in order:   # the same values under another name: one run
            if runs[other]["values"] == values:
                return other
        if name in runs:
            if runs[name]["values"] != values:
                _fail(path, f"two different runs are both named '{name}'; give one a name")
            return name
        runs[name] = {"values": values, "mass_flow": mass_flow, "rate": rate}
        order.append(name)
        return name

    sweeps = []
    for i, sw in enumerate(raw.get("sweeps", [])):
        where = f"[[sweeps]] {i + 1}"
        for k in ("name", "vary", "values"):
            if k not in sw:
                _fail(path, f"{where}: needs '{k}'")
        if sw["vary"] not in _case_keys():
            _fail(path, f"{where}: vary = '{sw['vary']}' is not a case key")
        fixed = sw.get("fixed", {})
        _check_sets(path, f"{where} fixed", fixed)
        names = [add_run({**fixed, sw["vary"]: val}) for val in sw["values"]]
        sweeps.append({"name": sw["name"], "title": sw.get("title", sw["name"]),
                       "vary": sw["vary"], "runs": names})
    checks = []
    for i, ch in enumerate(raw.get("checks", [])):
        where = f"[[checks]] {i + 1}"
        if "name" not in ch or "runs" not in ch:
            _fail(path, f"{where}: needs 'name' and 'runs'")
        names = []
        for r in ch["runs"]:
            sets = dict(r.get("set", {}))
            _check_sets(path, f"{where} run", sets)
            names.append(add_run(sets, r.get("name")))
        checks.append({"name": ch["name"], "title": ch.get("title", ch["name"]), "runs": names})
    if not order:
        _fail(path, "no runs: add [[sweeps]] or [[checks]]")

    # gas cases: one per distinct set of gas-stage values
    gas, gas_of = {}, {}
    gas_keys = sorted(k for k in _case_keys() if k.split(".", 1)[0] in GAS_SECTIONS)
    groups = {}
    for name in order:
        v = runs[name]["values"]
        key = json.dumps([v[k] for k in gas_keys])
        groups.setdefault(key, []).append(name)
    varying = [k for k in gas_keys
               if len({json.dumps(runs[g[0]]["values"][k]) for g in groups.values()}) > 1]
    for key, members in groups.items():
        v = runs[members[0]]["values"]
        gname = "_".join(tag(k, v[k]) for k in varying) or tag("gas.velocity", v["gas.velocity"])
        sets = [_fmt_set(k, v[k]) for k in gas_keys if v[k] != tvals.get(k)]
        gas[gname] = {"name": gname, "case_dir": f"gas/{gname}", "sets": sets,
                      "gas_velocity_m_s": v["gas.velocity"],
                      "r_over_d": v["geometry.r_over_d"], "runs": members}
        for m in members:
            gas_of[m] = gname

    run_list = []
    for name in order:
        r = runs[name]
        v = r["values"]
        sets = [_fmt_set(k, v[k]) for k in sorted(v) if v[k] != tvals.get(k)]
        run_list.append({
            "name": name, "case_dir": f"runs/{name}", "gas": gas_of[name], "sets": sets,
            "diameter_m": v["particles.diameter"], "gas_velocity_m_s": v["gas.velocity"],
            "r_over_d": v["geometry.r_over_d"], "mass_flow_kg_s": r["mass_flow"],
            "rate_scale": nominal / r["mass_flow"],
            "coarse_graining": v["particles.coarse_graining"], "cg_friction": v["dem.cg_friction"],
            "fill_time_s": v["dem.fill_time"], "wear_time_s": v["dem.wear_time"]})
    references = st.get("reference_peaks", [])
    if not (isinstance(references, list) and all(
            isinstance(r, dict) and set(r) == {"label", "angle_deg"} and isinstance(r["label"], str)
            and isinstance(r["angle_deg"], (int, float)) for r in references)):
        _fail(path, "[study] reference_peaks: a list of { label = \"...\", angle_deg = A } (peak "
                    "angles of other methods or measurements, drawn in the penetration report)")
    report = st.get("report", "erodem-report")
    if report not in REPORTS:
        _fail(path, f"[study] report = '{report}' unknown; allowed: {', '.join(REPORTS)}")
    result = {"name": st["name"], "title": st.get("title", st["name"]),
                    "template": st["template"], "study_file": os.path.abspath(path),
                    "report": report, "profile": profile, "profile_values": prof,
                    "nominal_mass_flow_kg_s": nominal,
                    "gas": list(gas.values()), "runs": run_list, "sweeps": sweeps,
                    "checks": checks,
                    "reference_peaks": [{"label": r["label"], "angle_deg": float(r["angle_deg"])}
                                        for r in references]}
    if forced:   # only then: the manifests of studies run without --set stay as they were
        result["overrides"] = forced
    if tasks is not None:
        table = raw.get("resources", {})
        result["job_resources"] = {
            "cfd": {g: study_resources.with_overrides(study_resources.cfd_estimate(
                runs[gas[g]["runs"][0]]["values"], tasks), table, "cfd") for g in gas},
            "dem": {n: study_resources.with_overrides(study_resources.dem_estimate(
                runs[n]["values"], pipe_length(runs[n]["values"]), tasks), table, "dem")
                for n in order}}
    return stamped(result)
