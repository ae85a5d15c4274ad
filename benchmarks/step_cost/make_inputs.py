#!/usr/bin/python3
"""Writes the step-cost benchmark's dem inputs (step_cost.sh; not a test).

  make_inputs.py CASE_DIR STEPS [STEPS ...]

CASE_DIR is an erodem case whose mesh stage has run (geometry/*.stl, bend.json). Writes
CASE_DIR/dem/box_faces.stl and, for each STEPS, CASE_DIR/dem/in.STEPS: the dem stage's own script
(erodem/case/dem_script.py: walls, contact law, fix wear/siem, insertion, outlet and box counters,
thermo, dumps) whose final `run` line stops at step STEPS instead. Prints the time step and the
wall's triangle count.
"""
import os
import re
import sys

from erodem.case import dem_script                  # PYTHONPATH: cases/ and flowfield_export/
from erodem.case.params import load_case
from erodem_gas.bend import read_bend_json


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    case_dir, steps = sys.argv[1], [int(s) for s in sys.argv[2:]]
    v = load_case(os.path.join(case_dir, "case.toml"))
    geo = os.path.join(case_dir, "geometry")
    stls = [os.path.join(geo, f"{s}.stl") for s in ("wall", "inlet", "outlet")]
    bend = read_bend_json(os.path.join(geo, "bend.json"))
    bounds = dem_script.stl_bounds(stls)
    dem_dir = os.path.join(case_dir, "dem")
    os.makedirs(dem_dir, exist_ok=True)
    with open(os.path.join(dem_dir, dem_script.BOX_FACES_STL), "w", encoding="utf-8") as f:
        f.write(dem_script.box_faces_stl(v, bounds))
    script = dem_script.build(v, bend, bounds)
    total = dem_script.run_steps(v, dem_script.contact_settings(v)["dt"])["total_steps"]
    for n in steps:
        if n > total:
            sys.exit(f"make_inputs.py: {n} steps is past the case's end ({total} steps); "
                     "lengthen dem.wear_time")
        text, count = re.subn(r"^run \d+ upto$", f"run {n} upto", script, flags=re.M)
        if count != 1:
            sys.exit("make_inputs.py: the dem script has no single final `run N upto` line")
        with open(os.path.join(dem_dir, f"in.{n}"), "w", encoding="utf-8") as f:
            f.write(text)
    with open(stls[0], encoding="utf-8") as f:
        n_tri = sum(1 for line in f if line.lstrip().startswith("facet"))
    print(f"dt={dem_script.contact_settings(v)['dt']:.6g} triangles={n_tri}")


if __name__ == "__main__":
    main()
