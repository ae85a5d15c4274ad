#!/usr/bin/python3
"""Checks of the `erodem` executable against Debian's stock `liggghts` (run by ctest).

  stock   erodem and liggghts run in.spheres_box (a stock LIGGGHTS input); the thermo tables must be
          identical number for number (same library, same code path: any difference means erodem
          changed LIGGGHTS' behaviour).
  mpi     `mpirun -np 2 erodem` on the same input: a 2-rank grid with atoms on both ranks, and thermo
          equal to the 1-rank liggghts run within 1e-12 relative (summation-order round-off only).
  help    `erodem -h` prints liggghts' own help text unchanged, then every style of the registry table
          (liggghts_plugins/erodem_styles.cpp) with its kind, and for each style with keywords
          its keyword table, with the keywords of its doc page's table.
  help_style  `erodem -h-style NAME` prints exactly NAME's part of that section, exit 0; an
          unknown or missing NAME is one error line on stderr listing the plugin styles, exit 1.
  restart_walltime  fix restart/walltime on 2 ranks, its interval so short that the file is due
          whenever it looks (every 100 steps): it writes each due file 100 steps later, on a
          reneighbouring step, with the `restart` command's name (200, 400, 600, 800; none on the
          last step); the thermo table equals the run without the fix to 1e-12; a run read back
          on 2 ranks from its file of step 600 goes on to the uninterrupted run's kinetic energy
          within 1e-5 (measured 3.1e-6; from a file of the same step written between
          reneighbourings, as a first version did, 3.4e-4 after 100 steps: the pair contact
          history a restart file stores is copied from the neighbour lists only on reneighbouring
          steps); its error lines.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

from liggghts_log import MPI_ENV, thermo
from style_keywords_doc import doc_table

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
INPUT = os.path.join(HERE, "in.spheres_box")
REGISTRY = os.path.join(REPO, "liggghts_plugins", "erodem_styles.cpp")


def run(cmd, cwd):
    env = dict(os.environ, **MPI_ENV)
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=120)
    return proc


def thermo_table(log_path):
    """Rows of numbers of the thermo table(s) in a LIGGGHTS log."""
    return thermo(log_path)[1]


def run_input(exe_cmd, workdir, name):
    log = os.path.join(workdir, "log." + name)
    proc = run(exe_cmd + ["-in", INPUT, "-log", log, "-screen", "none"], workdir)
    if proc.returncode != 0:
        sys.exit("FAIL: %s exited %d\n%s%s" % (" ".join(exe_cmd), proc.returncode, proc.stdout,
                                              proc.stderr))
    rows = thermo_table(log)
    # The input prints thermo every 100 of 1000 steps: 11 rows of step, atoms, ke, rotational ke.
    if len(rows) != 11 or [r[0] for r in rows] != [100.0 * i for i in range(11)]:
        sys.exit("FAIL: %s: unexpected thermo table %s" % (name, rows))
    return log, rows


def check_stock(args):
    with tempfile.TemporaryDirectory() as tmp:
        _, stock = run_input([args.liggghts], tmp, "liggghts")
        _, ours = run_input([args.erodem], tmp, "erodem")
    # The run must do something for the comparison to mean anything: spheres collide, so the
    # kinetic energy does not just follow free fall; it must change by more than 10 %.
    ke = [r[2] for r in stock]
    if max(ke) < 1.1 * min(ke):
        sys.exit("FAIL: stock run shows no dynamics: ke %s" % ke)
    if stock != ours:
        sys.exit("FAIL: thermo differs\nliggghts: %s\nerodem:   %s" % (stock, ours))
    print("OK: %d thermo rows identical (ke %.6e -> %.6e J)" % (len(ours), ke[0], ke[-1]))


def check_mpi(args):
    with tempfile.TemporaryDirectory() as tmp:
        _, serial = run_input([args.liggghts], tmp, "serial")
        log, par = run_input([args.mpirun, "-np", "2", args.erodem], tmp, "np2")
        text = open(log).read()
    if "2 by 1 by 1 MPI processor grid" not in text:
        sys.exit("FAIL: expected a 2 by 1 by 1 processor grid in the 2-rank log")
    # Both ranks own atoms at the end (histogram of Nlocal: one rank at each end, or both equal).
    nlocal = re.search(r"Nlocal:\s+(\S+) ave (\S+) max (\S+) min", text)
    if nlocal is None or float(nlocal.group(3)) < 1:
        sys.exit("FAIL: one rank owns no atoms, the decomposition test is void: %s" %
                 (nlocal.group(0) if nlocal else "no Nlocal line"))
    worst = 0.0
    for a, b in zip(serial, par):
        for x, y in zip(a, b):
            worst = max(worst, abs(x - y) / max(abs(x), 1e-300))
    if len(serial) != len(par) or worst > 1e-12:
        sys.exit("FAIL: 2-rank thermo differs from 1-rank by %.3e relative (limit 1e-12)" % worst)
    print("OK: 2 ranks (%s) match 1 rank within %.2e relative" % (nlocal.group(0), worst))


def registry_entries():
    """(kind, name) of every table line in erodem_styles.cpp, e.g. fix_style<...>("cfd/frozen"."""
    kinds = {"fix_style": "fix", "compute_style": "compute", "pair_style": "pair_style",
             "command_style": "command", "command_override": "command"}
    text = open(REGISTRY).read()
    return [(kinds[m.group(1)], m.group(2))
            for m in re.finditer(r"\b(fix_style|compute_style|pair_style|command_style|command_override)\s*<[^>]*>"
                                 r"\s*\(\s*\"([^\"]+)\"", text)]


def check_help(args):
    with tempfile.TemporaryDirectory() as tmp:
        stock = run([args.liggghts, "-h", "-log", "none"], tmp)
        ours = run([args.erodem, "-h", "-log", "none"], tmp)
    if ours.returncode != 0:
        sys.exit("FAIL: erodem -h exited %d: %s" % (ours.returncode, ours.stderr))
    if not ours.stdout.startswith(stock.stdout.rstrip("\n")):
        sys.exit("FAIL: erodem -h does not start with liggghts' help text")
    tail = ours.stdout[len(stock.stdout.rstrip("\n")):]
    if "erodem plugin styles" not in tail:
        sys.exit("FAIL: no plugin-style section after liggghts' help")
    entries = registry_entries()
    listed = re.findall(r"^(fix|compute|pair_style|command) (\S+)", tail, re.M)
    if sorted(listed) != sorted(entries):
        sys.exit("FAIL: help lists %s, registry table has %s" % (listed, entries))
    print("OK: liggghts help unchanged, plugin styles listed: %s" % listed)
    # Each style's keyword table in the help: the keywords of its doc page's table.
    tables, style = {}, None
    for line in tail.splitlines():
        m = re.match(r"^(fix|compute|pair_style|command) (\S+)", line)
        if m:
            style = m.group(1) + " " + m.group(2)
        elif line.startswith("    ") and style and not line.split()[0] == "keyword":
            tables.setdefault(style, []).append(line.split()[0])
    if not tables:
        sys.exit("FAIL: no keyword table in the plugin-style section of erodem -h")
    for style, names in tables.items():
        page = os.path.join(REPO, "docs", style.replace(" ", "_").replace("/", "_") + ".md")
        doc = [row[0] for row in doc_table(page) or []]
        if names != doc:
            sys.exit("FAIL: erodem -h lists the keywords %s for %s, %s has %s"
                     % (names, style, page, doc))
        print("OK: %s: erodem -h shows the %d keywords of %s" % (style, len(names),
                                                                 os.path.basename(page)))


def check_help_style(args):
    with tempfile.TemporaryDirectory() as tmp:
        full = run([args.erodem, "-h", "-log", "none"], tmp).stdout
        full = full[full.index("* erodem plugin styles"):]  # the plugin section only
        names = [name for _, name in registry_entries()]
        for name in names:
            proc = run([args.erodem, "-h-style", name], tmp)
            # The style's part of erodem -h: from its line to the next style's (or the end).
            lines, part, inside = full.splitlines(), [], False
            for line in lines:
                m = re.match(r"^(fix|compute|pair_style|command) (\S+)", line)
                if m:
                    inside = m.group(2) == name
                if inside:
                    part.append(line)
            part = "\n".join(part).rstrip("\n") + "\n"
            if proc.returncode != 0 or proc.stdout.rstrip("\n") + "\n" != part or proc.stderr:
                sys.exit("FAIL: erodem -h-style %s: exit %d, printed %r, expected %r"
                         % (name, proc.returncode, proc.stdout, part))
            print("OK: erodem -h-style %s: its %d lines of erodem -h" % (name,
                                                                       part.count("\n")))
        for argv, expected in ((["-h-style", "nosuch"], "'nosuch' is not a plugin style; valid: "
                                + ", ".join(names)),
                               (["-h-style"], "-h-style needs a plugin style name: "
                                + ", ".join(names))):
            proc = run([args.erodem] + argv, tmp)
            if proc.returncode != 1 or proc.stdout or proc.stderr.count("\n") != 1 or \
                    expected not in proc.stderr:
                sys.exit("FAIL: erodem %s: exit %d, stderr %r, expected one line with %r"
                         % (" ".join(argv), proc.returncode, proc.stderr, expected))
            print("OK: erodem %s: %s" % (" ".join(argv), proc.stderr.strip()))


def spheres_input(**replace):
    with open(INPUT) as f:
        text = f.read()
    for a, b in replace.items():
        assert a.replace("_", " ") in text or a in text, a
        text = text.replace(a.replace("_", " ") if a.replace("_", " ") in text else a, b)
    return text


def run_text(exe_cmd, workdir, name, text):
    path = os.path.join(workdir, "in." + name)
    with open(path, "w") as f:
        f.write(text)
    log = os.path.join(workdir, "log." + name)
    proc = run(exe_cmd + ["-in", path, "-log", log, "-screen", "none"], workdir)
    return proc, log


def check_restart_walltime(args):
    np2 = [args.mpirun, "-np", "2", args.erodem]
    wall = ("restart 400 rst/b_*.restart\nfix wr all restart/walltime interval 1e-9 every 100\n"
            "compute         rke all erotate/sphere")
    with tempfile.TemporaryDirectory() as tmp:
        os.mkdir(os.path.join(tmp, "rst"))
        proc, log = run_text(np2, tmp, "plain", spheres_input(**{"run             1000":
                                                                "run             1000"}))
        if proc.returncode:
            sys.exit("FAIL: plain run: %s%s" % (proc.stdout, proc.stderr))
        plain = thermo_table(log)
        text = spheres_input(**{"compute         rke all erotate/sphere": wall}).replace(
            "thermo_style    custom step atoms ke c_rke", "thermo_style    custom step atoms ke c_rke f_wr")
        proc, log = run_text(np2, tmp, "wall", text)
        if proc.returncode:
            sys.exit("FAIL: run with fix restart/walltime: %s%s" % (proc.stdout, proc.stderr))
        rows = thermo_table(log)
        files = sorted(int(re.search(r"b_(\d+)", f).group(1)) for f in os.listdir(os.path.join(tmp, "rst")))
        # due at 100, written at 200; due at 300, written at 400 (where `restart 400` falls
        # too: one file); ... due at 900, but 1000 is the last step: none
        want = [200, 400, 600, 800]
        if files != want:
            sys.exit("FAIL: restart files at steps %s, expected %s" % (files, want))
        worst = max(abs(x - y) / max(abs(y), 1e-300)
                    for a, b in zip(rows, plain) for x, y in zip(a[:4], b))
        if len(rows) != len(plain) or worst > 1e-12:
            sys.exit("FAIL: the thermo table changed with fix restart/walltime by %.3e:\n%s\n%s"
                     % (worst, plain, rows))
        # f_wr: the files the fix wrote (at 400 and 800 before Output would)
        if [r[4] for r in rows] != [0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]:
            sys.exit("FAIL: f_wr %s" % [r[4] for r in rows])
        # read back from one of its files (step 600, not a `restart` step) on 2 ranks
        head, tail = text.split("create_box      1 box")
        body = tail.split("set             group all")[0]
        settings = "\n".join(l for l in body.splitlines() if not l.startswith("create_atoms"))
        resumed = ("atom_style granular\natom_modify map array\nread_restart rst/b_600.restart\n"
                   "newton off\ncommunicate single vel yes\n" + settings +
                   "\nfix integr all nve/sphere\ncompute rke all erotate/sphere\n"
                   "thermo_style custom step atoms ke c_rke\n"
                   "thermo_modify format float %22.15e norm no lost ignore\nthermo 100\n"
                   "run 1000 upto\n")
        proc, log = run_text(np2, tmp, "resumed", resumed)
        if proc.returncode:
            sys.exit("FAIL: read back from rst/b_600.restart: %s%s" % (proc.stdout, proc.stderr))
        back = thermo_table(log)
        if [r[0] for r in back] != [600.0 + 100 * i for i in range(5)] or back[-1][1] != plain[-1][1]:
            sys.exit("FAIL: resumed thermo %s" % back)
        for a, b in zip(back, plain[6:]):
            if abs(a[2] - b[2]) > 1e-5 * abs(b[2]):
                sys.exit("FAIL: resumed ke %s differs from %s at step %d" % (a[2], b[2], a[0]))
        print("OK: files at %s; thermo unchanged; resumed from step 600 to ke %.9e (uninterrupted %.9e)"
              % (files, back[-1][2], plain[-1][2]))
        # error lines
        for text, expected in (
                (spheres_input(**{"run             1000": "fix wr all restart/walltime interval 60\nrun 10"}),
                 "fix restart/walltime: needs a `restart N FILE` command with a '*' in FILE before the run"),
                (spheres_input(**{"run             1000": "restart 400 rst/c_*.restart\n"
                                  "fix wr all restart/walltime interval 60\n"
                                  "fix pr all print 100 \"x\"\nrun 10"}),
                 "fix restart/walltime: fix pr (print) acts at the end of the step and is defined "
                 "after this fix; define fix wr after it"),
                (spheres_input(**{"run             1000": "fix wr all restart/walltime interval 0\nrun 10"}),
                 "fix restart/walltime: interval '0' invalid; must be a number > 0 [s]"),
                (spheres_input(**{"run             1000": "fix wr all restart/walltime every 10\nrun 10"}),
                 "fix restart/walltime: keyword 'interval' is required")):
            proc, log = run_text([args.erodem], tmp, "bad", text)
            with open(log, errors="replace") as f:
                out = f.read() + proc.stdout + proc.stderr
            if proc.returncode == 0 or expected not in out:
                sys.exit("FAIL: expected the error %r, got (exit %d):\n%s" % (expected, proc.returncode, out[-1500:]))
            print("OK: %s" % expected)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("check", choices=["stock", "mpi", "help", "help_style", "restart_walltime"])
    p.add_argument("--erodem", required=True)
    p.add_argument("--liggghts", default="/usr/bin/liggghts")
    p.add_argument("--mpirun", default="mpirun")
    args = p.parse_args()
    args.erodem = os.path.abspath(args.erodem)
    {"stock": check_stock, "mpi": check_mpi, "help": check_help,
     "help_style": check_help_style, "restart_walltime": check_restart_walltime}[args.check](args)


if __name__ == "__main__":
    main()
