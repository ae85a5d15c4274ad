"""Command line of erodem-case: new, list, params, run, link-gas (docs/erodem_case.md)."""
import argparse
import os
import sys

from erodem_gas.errors import InputError

from . import params
from .params import CaseError

PROG = "erodem-case"


def template_dir():
    """cases/templates of the source tree (ERODEM_TEMPLATES overrides)."""
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "..", "templates"))
    return os.environ.get("ERODEM_TEMPLATES", default)


def templates():
    d = template_dir()
    try:
        return sorted(f[:-5] for f in os.listdir(d) if f.endswith(".toml"))
    except FileNotFoundError:
        raise CaseError(f"template directory {d} not found (set ERODEM_TEMPLATES)")


def _first_comment(path):
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("#"):
                return line.lstrip("# ").strip()
    return ""


def cmd_list(args):
    for name in templates():
        print(f"{name:10s} {_first_comment(os.path.join(template_dir(), name + '.toml'))}")


def cmd_params(args):
    print(params.params_table())


def cmd_new(args):
    if args.template not in templates():
        raise CaseError(f"unknown template '{args.template}'; templates: {', '.join(templates())}")
    src = os.path.join(template_dir(), args.template + ".toml")
    sets = dict(params.parse_set(s) for s in args.set)
    text = open(src, encoding="utf-8").read()
    params.validate(params.tomllib.loads(text), src)
    text = params.apply_sets(text, sets)
    params.validate(params.tomllib.loads(text), "new case.toml")
    dest = os.path.join(args.dir, "case.toml")
    if os.path.exists(dest) and not args.force:
        raise CaseError(f"{dest} exists; use --force to overwrite it")
    os.makedirs(args.dir, exist_ok=True)
    with open(dest, "w", encoding="utf-8") as f:
        if sets:
            f.write(f"# erodem-case new {args.template} --set " + " --set ".join(args.set) + "\n")
        f.write(text)
    print(f"wrote {dest} (template {args.template}); next: {PROG} run {args.dir}")


def cmd_run(args):
    from .stages import run_stages
    if args.np < 1:
        raise CaseError(f"--np {args.np}: must be >= 1")
    # Stages run tools in subdirectories of the case: work with its absolute path.
    run_stages(os.path.abspath(args.dir), until=args.until, force=args.force, options={"np": args.np},
               printer=lambda s: print(s, flush=True))


def cmd_link_gas(args):
    from .gas_link import link
    entries = link(args.gas_case, args.dir)
    print(f"{args.dir}: {', '.join(entries)} -> {args.gas_case}; "
          f"next: {PROG} run {args.dir} (runs dem and post only)")


def build_parser():
    from .stage_table import STAGES
    p = argparse.ArgumentParser(prog=PROG, description="Pipe-bend cases for erodem: generate a "
                                "case from a template, then mesh it, solve the gas flow and "
                                "export field.h5, run the particles with wall wear and "
                                "post-process the wear.")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    s = sub.add_parser("list", help="list the case templates",
                       description="List the case templates (cases/templates/*.toml).")
    s.set_defaults(func=cmd_list)
    s = sub.add_parser("params", help="print the table of case parameters",
                       description="Print every case.toml parameter with units, default, "
                                   "allowed range (Markdown table).")
    s.set_defaults(func=cmd_params)
    s = sub.add_parser("new", help="create a case directory from a template",
                       description="Write DIR/case.toml from TEMPLATE, optionally changing values.")
    s.add_argument("template", metavar="TEMPLATE", help="template name (see `list`)")
    s.add_argument("dir", metavar="DIR", help="case directory to create")
    s.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="change a parameter, dotted key, e.g. geometry.r_over_d=1.5, "
                        "gas.velocity=15.24, mesh.scale=0.5, geometry.gravity=0,0,-9.81 "
                        "(repeatable; `params` lists the keys)")
    s.add_argument("--force", action="store_true", help="overwrite an existing case.toml")
    s.set_defaults(func=cmd_new)
    stage_help = "; ".join(f"{st.name}: {st.help}" for st in STAGES)
    s = sub.add_parser("run", help="run the case's stages (mesh, cfd, export, dem, post)",
                       description="Run the stages in order, skipping those whose outputs are "
                                   "newer than their inputs. Stages: " + stage_help)
    s.add_argument("dir", metavar="DIR", help="case directory (holds case.toml)")
    s.add_argument("--np", type=int, default=1, metavar="N", help="MPI ranks for cfd and dem (default 1)")
    s.add_argument("--until", metavar="STAGE", choices=[st.name for st in STAGES],
                   help="stop after this stage (" + ", ".join(st.name for st in STAGES) + ")")
    s.add_argument("--force", action="store_true", help="rerun stages even if up to date")
    s.set_defaults(func=cmd_run)
    s = sub.add_parser("link-gas", help="take the mesh, gas solve and field.h5 from another case",
                       description="Link DIR's mesh/cfd/export outputs (foam/, geometry/, "
                                   "field.h5, their logs) to GAS_CASE's after checking that both "
                                   "case.toml files agree on [geometry], [gas], [mesh], [cfd]; "
                                   "`run DIR` then runs dem and post only. For studies that "
                                   "run many particle cases in one gas field.")
    s.add_argument("gas_case", metavar="GAS_CASE", help="solved case (run --until export)")
    s.add_argument("dir", metavar="DIR", help="case directory (holds case.toml)")
    s.set_defaults(func=cmd_link_gas)
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        args.func(args)
    except InputError as e:    # CaseError, and BendError from a bad bend.json
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"{PROG}: error: {e.filename or ''}: {e.strerror}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    return 0
