"""The study manifest `STUDY/study.json` (schema erodem.study, read by study_json) as erodem-report
and erodem-penetration use it.

It names the study, its profile (free-form values printed in the report), the paper's particle
mass flow, the gas cases, the particle runs (each an erodem-case directory, relative to STUDY),
the sweeps (runs varying one quantity: diameter_m -> the size sweep of finding 2,
gas_velocity_m_s -> the velocity sweep of finding 3) and optional checks (extra runs on one plot).
Every run carries rate_scale = nominal mass flow / its mass flow: the flow is dilute and one-way
coupled, so wear is proportional to the feed, and every wear rate in the report is multiplied by
rate_scale ("at the paper's mass flow"). Format: docs/report.md.
"""

import math
import os
from dataclasses import dataclass, field

from .errors import PostError
from .study_json import read_manifest

SIZE, VELOCITY = "diameter_m", "gas_velocity_m_s"
# `vary` may name the run attribute or the erodem-case key it comes from (erodem.case.study
# writes the case key).
VARY_ALIASES = {"particles.diameter": SIZE, "gas.velocity": VELOCITY,
                "geometry.r_over_d": "r_over_d", "particles.mass_flow": "mass_flow_kg_s",
                "particles.coarse_graining": "coarse_graining"}
# rate_scale given and nominal/mass_flow may differ by this much (rounding in the manifest).
_SCALE_REL_TOL = 1e-3


@dataclass
class Run:
    name: str
    case_dir: str            # absolute
    gas: str
    diameter_m: float
    gas_velocity_m_s: float
    r_over_d: float
    mass_flow_kg_s: float
    rate_scale: float
    coarse_graining: float = 1.0   # alpha: parcels of alpha^3 originals (1 = originals)
    cg_friction: int = 0           # parcel friction: 0 f_s unchanged, 1 f_s / sqrt(alpha)


@dataclass
class Sweep:
    name: str
    title: str
    vary: str                # a Run attribute (diameter_m, gas_velocity_m_s, ...)
    runs: list               # run names in the manifest's order


@dataclass
class Study:
    root: str
    name: str
    title: str
    profile: str
    profile_values: dict
    nominal_mass_flow_kg_s: float
    gas: list                # [{"name", "case_dir" (absolute), ...}]
    runs: dict               # name -> Run, in manifest order
    sweeps: list
    checks: list
    base_run: str = None
    raw: dict = field(default_factory=dict)

    def sweep(self, vary):
        """The first sweep varying `vary`, or None."""
        return next((s for s in self.sweeps if s.vary == vary), None)


def _num(d, key, where, positive=True, required=True):
    if key not in d:
        if required:
            raise PostError(f"{where}: no '{key}'")
        return math.nan
    try:
        v = float(d[key])
    except (TypeError, ValueError):
        raise PostError(f"{where}: {key} = {d[key]!r} is not a number") from None
    if not math.isfinite(v) or (positive and not v > 0):
        raise PostError(f"{where}: {key} = {d[key]!r} must be a positive number")
    return v


def _str(d, key, where):
    v = d.get(key)
    if not isinstance(v, str) or not v:
        raise PostError(f"{where}: '{key}' must be a non-empty string (got {v!r})")
    return v


def _list(d, key, where, required=True):
    v = d.get(key, None if required else [])
    if not isinstance(v, list):
        raise PostError(f"{where}: '{key}' must be a list (got {type(v).__name__})")
    return v


def _case_value(r, key, case_key, default, where):
    """A run's number given as `key`, else from its `sets` ("case_key=value", erodem.case.study),
    else the default."""
    if key in r:
        return _num(r, key, where, positive=False)
    for item in r.get("sets", []) or []:
        if isinstance(item, str) and item.startswith(case_key + "="):
            return _num({key: item.split("=", 1)[1]}, key, f"{where}: sets", positive=False)
    return default


def load_study(study_dir):
    """Read and check STUDY/study.json; errors are one-line PostErrors naming file and key."""
    study_dir = os.path.abspath(str(study_dir))
    path = os.path.join(study_dir, "study.json")
    if not os.path.isdir(study_dir):
        raise PostError(f"{study_dir}: no such study directory")
    d = read_manifest(path)
    nominal = _num(d, "nominal_mass_flow_kg_s", path)
    gas = []
    for k, g in enumerate(_list(d, "gas", path, required=False)):
        where = f"{path}: gas[{k}]"
        if not isinstance(g, dict):
            raise PostError(f"{where}: must be an object")
        gas.append(dict(g, name=_str(g, "name", where),
                        case_dir=os.path.join(study_dir, _str(g, "case_dir", where))))
    runs = {}
    for k, r in enumerate(_list(d, "runs", path)):
        where = f"{path}: runs[{k}]"
        if not isinstance(r, dict):
            raise PostError(f"{where}: must be an object")
        name = _str(r, "name", where)
        where = f"{path}: run '{name}'"
        if name in runs:
            raise PostError(f"{where}: run name given twice")
        case_dir = os.path.join(study_dir, _str(r, "case_dir", where))
        if not os.path.isdir(case_dir):
            raise PostError(f"{where}: case_dir {case_dir} does not exist")
        mass_flow = _num(r, "mass_flow_kg_s", where, required=False)
        scale = _num(r, "rate_scale", where, required=False)
        if math.isnan(scale):
            if math.isnan(mass_flow):
                raise PostError(f"{where}: give rate_scale or mass_flow_kg_s (the scale to the "
                                "paper's mass flow)")
            scale = nominal / mass_flow
        elif not math.isnan(mass_flow) and abs(scale * mass_flow / nominal - 1) > _SCALE_REL_TOL:
            raise PostError(f"{where}: rate_scale = {scale:g} but nominal_mass_flow_kg_s / "
                            f"mass_flow_kg_s = {nominal / mass_flow:g}")
        runs[name] = Run(name=name, case_dir=case_dir, gas=str(r.get("gas", "")),
                         diameter_m=_num(r, "diameter_m", where),
                         gas_velocity_m_s=_num(r, "gas_velocity_m_s", where),
                         r_over_d=_num(r, "r_over_d", where, required=False),
                         mass_flow_kg_s=mass_flow, rate_scale=scale,
                         coarse_graining=_case_value(r, "coarse_graining",
                                                     "particles.coarse_graining", 1.0, where),
                         cg_friction=int(_case_value(r, "cg_friction", "dem.cg_friction", 0,
                                                     where)))
    if not runs:
        raise PostError(f"{path}: 'runs' is empty")
    sweeps = []
    for k, s in enumerate(_list(d, "sweeps", path, required=False)):
        where = f"{path}: sweeps[{k}]"
        if not isinstance(s, dict):
            raise PostError(f"{where}: must be an object")
        vary = _str(s, "vary", where)
        vary = VARY_ALIASES.get(vary, vary)
        if vary not in VARY_ALIASES.values():
            raise PostError(f"{where}: vary = {s['vary']!r}; allowed: "
                            + ", ".join(f"{v} (or {k})" for k, v in VARY_ALIASES.items()))
        names = [str(n) for n in _list(s, "runs", where)]
        sweeps.append(Sweep(name=_str(s, "name", where), title=str(s.get("title", "")),
                            vary=vary, runs=names))
    checks = []
    for k, c in enumerate(_list(d, "checks", path, required=False)):
        where = f"{path}: checks[{k}]"
        if not isinstance(c, dict):
            raise PostError(f"{where}: must be an object")
        checks.append(Sweep(name=_str(c, "name", where), title=str(c.get("title", "")),
                            vary="", runs=[str(n) for n in _list(c, "runs", where)]))
    base = d.get("base_run")
    if base is not None and base not in runs:
        raise PostError(f"{path}: base_run = {base!r} is not a run of the study")
    return Study(root=study_dir, name=_str(d, "name", path), title=str(d.get("title", "")),
                 profile=str(d.get("profile", "")),
                 profile_values=d.get("profile_values", {}) or {},
                 nominal_mass_flow_kg_s=nominal, gas=gas, runs=runs, sweeps=sweeps,
                 checks=checks, base_run=base or default_base_run(runs, sweeps), raw=d)


def default_base_run(runs, sweeps):
    """The run shared by the size and velocity sweeps (150 um, 30.48 m/s), else the first run."""
    members = [set(s.runs) for s in sweeps if s.vary in (SIZE, VELOCITY)]
    if len(members) >= 2:
        common = [n for n in runs if all(n in m for m in members)]
        if common:
            return common[0]
    return next(iter(runs))
