"""Shared gas fields: a particle case that takes its mesh, gas solve and field.h5 from another case.

A study runs many particle cases (sizes, shapes, seeds) in one gas field; solving the same gas
once per particle run would multiply the cost for nothing. `erodem-case link-gas GAS DIR` makes
DIR's mesh/cfd/export outputs symbolic links to GAS's, after checking that the two case.toml
files agree on every value those stages read ([geometry], [gas], [mesh], [cfd]): the recorded
input hash of each gas stage in GAS must equal DIR's. `erodem-case run DIR` then finds the gas
stages up to date and runs dem and post only. A linked case never runs a gas stage itself (that
would write into GAS): if DIR's values change so that a gas stage is stale, `run` stops with an
error naming the stage and the gas case.
"""
import json
import os

from .params import CaseError, load_case
from .stage_table import STAGES, inputs_hash, recorded_hash, summary_path

LINK_FILE = "gas_link.json"
GAS_STAGE_NAMES = ("mesh", "cfd", "export")
# what the gas stages leave in a case (stage_table.STAGES outputs, by top-level entry)
LINKED_ENTRIES = ("foam", "geometry", "field.h5",
                  "logs/mesh.json", "logs/cfd.json", "logs/export.json")


def linked_gas_case(case_dir):
    """Absolute path of the gas case DIR is linked to, or None."""
    try:
        with open(os.path.join(case_dir, LINK_FILE), encoding="utf-8") as f:
            rel = json.load(f)["gas_case"]
    except FileNotFoundError:
        return None
    except (OSError, ValueError, KeyError) as e:
        raise CaseError(f"{os.path.join(case_dir, LINK_FILE)}: unreadable ({e})")
    return os.path.normpath(os.path.join(case_dir, rel))


def difference(case_dir, gas_dir, stage):
    """Why case_dir's values do not match the gas case for `stage`: 'key = a here, b there, ...'
    for up to 4 differing keys of the sections the stage reads, or '' if the case.toml files
    agree (then the gas case's stage ran with other values than it holds now)."""
    values = load_case(os.path.join(case_dir, "case.toml"))
    gas_values = load_case(os.path.join(gas_dir, "case.toml"))
    keys = sorted(k for k in set(values) | set(gas_values) if k.split(".", 1)[0] in stage.sections)
    diff = [k for k in keys if values.get(k) != gas_values.get(k)]
    return ", ".join(f"{k} = {values.get(k)!r} here, {gas_values.get(k)!r} there"
                     for k in diff[:4])


def link(gas_dir, case_dir):
    """Link case_dir's gas-stage outputs to gas_dir's; returns the linked entries."""
    gas_dir, case_dir = os.path.abspath(gas_dir), os.path.abspath(case_dir)
    if gas_dir == case_dir:
        raise CaseError("link-gas: the gas case and the case are the same directory")
    values = load_case(os.path.join(case_dir, "case.toml"))
    for stage in (s for s in STAGES if s.name in GAS_STAGE_NAMES):
        recorded = recorded_hash(gas_dir, stage)
        if recorded is None:
            raise CaseError(f"link-gas: {gas_dir}/{summary_path(stage.name)} missing or "
                            f"unreadable: run `erodem-case run {gas_dir} --until export` first")
        if recorded != inputs_hash(values, stage):
            what = (difference(case_dir, gas_dir, stage) or
                    f"{gas_dir}'s {stage.name} stage ran with other values than its case.toml "
                    "holds now; rerun it")
            raise CaseError(f"link-gas: {gas_dir} does not hold this case's gas field "
                            f"({stage.name} stage): {what}")
    os.makedirs(os.path.join(case_dir, "logs"), exist_ok=True)
    for entry in LINKED_ENTRIES:
        src = os.path.join(gas_dir, entry)
        dst = os.path.join(case_dir, entry)
        if not os.path.exists(src):
            raise CaseError(f"link-gas: {src} missing: run `erodem-case run {gas_dir} --until "
                            "export` first")
        if os.path.islink(dst):
            os.remove(dst)
        elif os.path.exists(dst):
            raise CaseError(f"link-gas: {dst} exists and is not a link (a gas solve of this case "
                            "itself?); remove it first")
        os.symlink(os.path.relpath(src, os.path.dirname(dst)), dst)
    with open(os.path.join(case_dir, LINK_FILE), "w", encoding="utf-8") as f:
        json.dump({"gas_case": os.path.relpath(gas_dir, case_dir),
                   "linked": list(LINKED_ENTRIES)}, f, indent=2)
        f.write("\n")
    return list(LINKED_ENTRIES)
