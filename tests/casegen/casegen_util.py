"""Helpers shared by the erodem-case tests: run the installed wrapper, make coarse cases."""
import os
import subprocess
import tempfile

ERODEM_CASE = os.environ.get("ERODEM_CASE", os.path.join(os.path.dirname(__file__), "..", "..",
                                                          "build", "bin", "erodem-case"))
TEMPLATES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cases",
                         "templates")


def run_cli(*args, env=None, check=False):
    full_env = dict(os.environ)
    full_env.update(env or {})
    p = subprocess.run([ERODEM_CASE, *args], capture_output=True, text=True, env=full_env)
    if check and p.returncode != 0:
        raise AssertionError(f"erodem-case {' '.join(args)} failed:\n{p.stdout}\n{p.stderr}")
    return p


def new_case(template, *sets, parent=None):
    d = tempfile.mkdtemp(prefix=f"casegen_{template}_", dir=parent)
    args = ["new", template, d, "--force"]
    for s in sets:
        args += ["--set", s]
    run_cli(*args, check=True)
    return d


def foam_header_count(path, key):
    """Reads e.g. nCells from the note in a polyMesh owner file header."""
    import re
    with open(path) as f:
        head = f.read(2000)
    return int(re.search(key + r":\s*(\d+)", head).group(1))


def read_text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def read_toml(path):
    import tomllib
    with open(path, "rb") as f:
        return tomllib.load(f)
