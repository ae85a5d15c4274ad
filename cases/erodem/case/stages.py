"""The stage table of `erodem-case run` and the up-to-date logic.

A stage runs when --force is given, when any of its outputs is missing or older than any of its
inputs (the previous stage's outputs), or when a value in the case.toml sections it reads has
changed since it last ran: its summary logs/<stage>.json keeps a hash of those values. So a new
particle size re-runs dem and post but keeps the mesh and the gas solve. Every stage ends by
writing that summary, which is always one of its outputs, so a failed stage never looks done.
To add a stage (dem, post): write its run function and append one Stage entry to STAGES.
A case linked to another case's gas field (gas_link.py) takes mesh, cfd and export from there and
never runs them itself.
"""
import hashlib
import json
import os
import time
from dataclasses import dataclass
from typing import List

import importlib

from . import gas_link
from .params import CaseError, load_case


@dataclass(frozen=True)
class Stage:
    name: str
    inputs: List[str]      # paths relative to the case directory
    outputs: List[str]
    module: str            # <module>.run(case_dir, values, options, printer) -> dict
    help: str
    sections: tuple = ()   # case.toml sections whose values the stage uses

    def run(self, *args):
        # imported on use: `erodem-case list/new` stay fast and numpy-free
        return importlib.import_module(self.module).run(*args)


def summary_path(name):
    return f"logs/{name}.json"


MESH_OUTPUTS = ([f"foam/constant/polyMesh/{f}" for f in ("points", "faces", "owner", "neighbour",
                                                          "boundary")]
                + [f"geometry/{s}.stl" for s in ("wall", "inlet", "outlet")]
                + ["geometry/bend.json", "foam/constant/erodem_bend.json"])

# The mesh stage writes every OpenFOAM dictionary (grading from the gas Reynolds number, solver
# controls), so the gas stages share one section set; the particle stages read the geometry
# (gravity, bend) and their own sections.
GAS_SECTIONS = ("geometry", "gas", "mesh", "cfd")
DEM_SECTIONS = ("geometry", "particles", "dem")

STAGES = [
    Stage("mesh", ["case.toml"], MESH_OUTPUTS + [summary_path("mesh")], "erodem_gas.stage_mesh",
          "blockMesh O-grid + checkMesh; STL walls and bend.json in geometry/", GAS_SECTIONS),
    Stage("cfd", [summary_path("mesh")], [summary_path("cfd")], "erodem_gas.stage_cfd",
          "simpleFoam (RNG k-epsilon) to the residual target; vorticity", GAS_SECTIONS),
    Stage("export", [summary_path("cfd")], ["field.h5", summary_path("export")],
          "erodem_gas.stage_export", "foam2h5: the solved case -> field.h5", GAS_SECTIONS),
    Stage("dem", [summary_path("export")],
          ["dem/in.dem", "dem/mass_balance.json", summary_path("dem")], "erodem.case.stage_dem",
          "erodem: particles fed through the inlet, wear on the wall, mass balance", DEM_SECTIONS),
    Stage("post", [summary_path("dem")], ["post/summary.json", summary_path("post")],
          "erodem.case.stage_post",
          "erodem-post: extrados wear vs bend angle, wall map, peaks, totals", DEM_SECTIONS),
]
STAGE_NAMES = [s.name for s in STAGES]


def _mtime(path):
    try:
        return os.stat(path).st_mtime_ns
    except FileNotFoundError:
        return None


def inputs_hash(values, stage):
    """Hash of the case values in the sections the stage reads (dotted keys 'section.key')."""
    used = {k: values[k] for k in sorted(values) if k.split(".", 1)[0] in stage.sections}
    return hashlib.sha256(json.dumps(used, sort_keys=True, default=str).encode()).hexdigest()


def recorded_hash(case_dir, stage):
    try:
        with open(os.path.join(case_dir, summary_path(stage.name)), encoding="utf-8") as f:
            return json.load(f).get("inputs_hash")
    except (OSError, ValueError):
        return None


def is_up_to_date(case_dir, stage, values, linked=False):
    """linked: the stage's outputs are another case's (gas_link.py); this case.toml's mtime
    then says nothing about them, only the recorded hash of the values does."""
    inputs = [p for p in stage.inputs if not (linked and p == "case.toml")]
    ins = [_mtime(os.path.join(case_dir, p)) for p in inputs]
    outs = [_mtime(os.path.join(case_dir, p)) for p in stage.outputs]
    if any(t is None for t in outs) or any(t is None for t in ins):
        return False
    if recorded_hash(case_dir, stage) != inputs_hash(values, stage):
        return False
    return not ins or min(outs) >= max(ins)


def run_stages(case_dir, until=None, force=False, options=None, printer=print):
    case_toml = os.path.join(case_dir, "case.toml")
    if not os.path.isfile(case_toml):
        raise CaseError(f"{case_dir} is not a case directory (no case.toml); "
                        f"create one with `erodem-case new TEMPLATE {case_dir}`")
    values = load_case(case_toml)
    if until is not None and until not in STAGE_NAMES:
        raise CaseError(f"--until {until}: unknown stage; stages: {', '.join(STAGE_NAMES)}")
    os.makedirs(os.path.join(case_dir, "logs"), exist_ok=True)
    t_all = time.time()
    gas_case = gas_link.linked_gas_case(case_dir)
    for stage in STAGES:
        linked = gas_case is not None and stage.name in gas_link.GAS_STAGE_NAMES
        if linked:
            # never run a gas stage through the links: it would write into the gas case
            if not is_up_to_date(case_dir, stage, values, linked=True):
                diff = gas_link.difference(case_dir, gas_case, stage)
                why = f"; differing: {diff}" if diff else ""
                raise CaseError(f"[{stage.name}] out of date, but this case takes its gas field "
                                f"from {gas_case} (gas_link.json){why}: rerun that case, or "
                                "link this one to a gas case with its values")
            printer(f"[{stage.name}] from the linked gas case {gas_case}")
        elif not force and is_up_to_date(case_dir, stage, values):
            printer(f"[{stage.name}] up to date, skipped")
        else:
            printer(f"[{stage.name}] {stage.help}")
            t0 = time.time()
            summary = stage.run(case_dir, values, options or {}, printer)
            summary["elapsed_s"] = round(time.time() - t0, 2)
            summary["inputs_hash"] = inputs_hash(values, stage)
            with open(os.path.join(case_dir, summary_path(stage.name)), "w") as f:
                json.dump(summary, f, indent=2)
                f.write("\n")
            printer(f"[{stage.name}] done in {summary['elapsed_s']:.1f} s")
        if stage.name == until:
            break
    printer(f"all requested stages done ({time.time() - t_all:.1f} s)")
