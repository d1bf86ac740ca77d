"""The house's import rules, read from the source (imports inside functions included):
no two project modules import each other, directly or round a longer loop, and the
framework (``curriculum/``) imports nothing beyond numpy, scipy and gymnasium (and
scikit-learn inside ALP-GMM's fit)."""

import ast
import sys

import networkx as nx

from tests.conftest import REPO

PACKAGES = ("curriculum", "envs", "runner", "baselines", "analysis")


def module_name(path) -> str:
    parts = path.relative_to(REPO).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(path) -> set:
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found.add(node.module)
            found |= {f"{node.module}.{a.name}" for a in node.names}
    return found


def project_graph() -> nx.DiGraph:
    files = {module_name(p): p for pkg in PACKAGES for p in (REPO / pkg).rglob("*.py")}
    g = nx.DiGraph()
    g.add_nodes_from(files)
    for mod, path in files.items():
        for imp in imports_of(path):
            # "runner.config.seeds" -> the module runner.config; a package's own
            # __init__ importing its submodules is the package, not a cycle
            target = next((imp.rsplit(".", k)[0] for k in range(imp.count(".") + 1)
                           if imp.rsplit(".", k)[0] in files), None)
            if target and target != mod and not mod.startswith(target + ".") \
                    and not target.startswith(mod + "."):
                g.add_edge(mod, target)
    return g


def test_no_module_imports_one_that_imports_it_back():
    cycles = list(nx.simple_cycles(project_graph()))
    assert cycles == []


def test_the_framework_imports_only_numpy_scipy_and_gymnasium():
    # scikit-learn (and its threadpoolctl) only inside ALPGMM._fit, imported when it fits
    allowed = {"numpy", "scipy", "gymnasium", "curriculum", "__future__", "sklearn",
               "threadpoolctl"}
    for path in (REPO / "curriculum").rglob("*.py"):
        roots = {i.split(".")[0] for i in imports_of(path)} - set(sys.stdlib_module_names)
        assert roots <= allowed, (path.name, roots - allowed)
