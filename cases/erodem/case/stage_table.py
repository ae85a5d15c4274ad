"""The stage table of `erodem-case run`: each stage's inputs, outputs, module and the case.toml
sections it reads, its summary file logs/<stage>.json and the hash of the values it ran with.

Both the runner (stages.py) and gas linking (gas_link.py) read this table; it imports neither.
To add a stage: write its run function and append one Stage entry to STAGES.
"""
import hashlib
import importlib
import json
import os
from dataclasses import dataclass
from typing import List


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
          "erodem-post: extrados wear vs bend angle, wall map, peaks, totals, wall life",
          DEM_SECTIONS + ("wall",)),
]
STAGE_NAMES = [s.name for s in STAGES]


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
