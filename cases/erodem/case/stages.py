"""Running the stages of `erodem-case run`: the up-to-date logic.

A stage runs when --force is given, when any of its outputs is missing or older than any of its
inputs (the previous stage's outputs), or when a value in the case.toml sections it reads has
changed since it last ran: its summary logs/<stage>.json keeps a hash of those values. So a new
particle size re-runs dem and post but keeps the mesh and the gas solve. Every stage ends by
writing that summary, which is always one of its outputs, so a failed stage never looks done.
The table of stages (inputs, outputs, sections, summary hash) is stage_table.py.
A case linked to another case's gas field (gas_link.py) takes mesh, cfd and export from there and
never runs them itself.
"""
import json
import os
import time

from . import gas_link
from .params import CaseError, load_case
from .stage_table import STAGE_NAMES, STAGES, inputs_hash, recorded_hash, summary_path


def _mtime(path):
    try:
        return os.stat(path).st_mtime_ns
    except FileNotFoundError:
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
