"""The Python layout of issue 9: imports run one way (erodem -> erodem_gas), gas_link and the stage
runner do not import each other, and no source file edits sys.path (the build/bin wrappers and
the ctest registrations set PYTHONPATH to the two package roots)."""
import ast
import os
import pkgutil
import re
import subprocess
import sys
import unittest

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
GAS = os.path.join(REPO, "flowfield_export", "erodem_gas")
CASE = os.path.join(REPO, "cases", "erodem", "case")


def package_imports(pkg_dir):
    """{module: modules of the same package it imports anywhere (also inside functions)}."""
    names = {m.name for m in pkgutil.iter_modules([pkg_dir])}
    graph = {}
    for name in names:
        with open(os.path.join(pkg_dir, name + ".py"), encoding="utf-8") as f:
            tree = ast.parse(f.read())
        deps = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                if node.module:
                    deps.add(node.module.split(".")[0])
                else:
                    deps.update(a.name for a in node.names)
        graph[name] = deps & names
    return graph


def cycle(graph):
    """One import cycle [a, b, ..., a] of the graph, or None."""
    state = {}

    def visit(node, path):
        state[node] = "open"
        for dep in sorted(graph[node]):
            if state.get(dep) == "open":
                return path[path.index(dep):] + [dep]
            if dep not in state:
                found = visit(dep, path + [dep])
                if found:
                    return found
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node, [node])
            if found:
                return found
    return None


def imported_after(statement):
    """Module names in sys.modules after `statement` in a fresh interpreter (same PYTHONPATH)."""
    code = f"{statement}\nimport sys\nprint('\\n'.join(sorted(sys.modules)))"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"{statement!r} failed:\n{r.stderr}")
    return set(r.stdout.split())


class Layout(unittest.TestCase):
    def test_gas_side_imports_nothing_from_cases(self):
        modules = sorted(m.name for m in pkgutil.iter_modules([GAS]))
        self.assertIn("bend", modules)
        loaded = imported_after("; ".join(f"import erodem_gas.{m}" for m in modules))
        self.assertEqual(sorted(m for m in loaded if m == "erodem" or m.startswith("erodem.")), [])

    def test_gas_link_does_not_import_the_stage_runner(self):
        graph = package_imports(CASE)
        self.assertIn("gas_link", graph["stages"])
        self.assertNotIn("stages", graph["gas_link"])     # also not inside a function
        self.assertIn("stage_table", graph["gas_link"])

    def test_no_import_cycles(self):
        for pkg in (CASE, GAS, os.path.join(REPO, "cases", "erodem", "post")):
            self.assertIsNone(cycle(package_imports(pkg)), pkg)
        self.assertEqual(cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}), ["a", "b", "c", "a"])

    def test_no_sys_path_edits(self):
        pattern = re.compile(r"sys\.path\.(insert|append|extend)|sys\.path\s*(\+?=)")
        found = []
        for top in ("cases", "flowfield_export", "tests", "benchmarks", "scripts"):
            for root, dirs, files in os.walk(os.path.join(REPO, top)):
                dirs[:] = [d for d in dirs if d not in ("__pycache__", ".snakemake")]
                for name in files:
                    if not (name.endswith((".py", ".sh", ".in")) or name == "Snakefile"):
                        continue
                    path = os.path.join(root, name)
                    if path == os.path.abspath(__file__):
                        continue
                    with open(path, encoding="utf-8", errors="replace") as f:
                        for lineno, line in enumerate(f, start=1):
                            if pattern.search(line):
                                found.append(f"{os.path.relpath(path, REPO)}:{lineno}")
        self.assertEqual(found, [])


if __name__ == "__main__":
    unittest.main()
