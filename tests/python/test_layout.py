"""The package layout: the deprecated module names still work (with a DeprecationWarning) and
re-export what they used to; no submodule imports the package face."""

import ast
import importlib
import pathlib
import sys

import pytest

import cwpy
from cwpy import collision, inertial, maneuver, scenarios, tables

# cwpy.collision_probability is the function (the package face re-exports it); the module:
collision_probability_module = importlib.import_module("cwpy.collision_probability")

DEPRECATED = [("design", maneuver, "cwpy.maneuver"),
              ("probability", collision_probability_module, "cwpy.collision_probability"),
              ("catalog", scenarios, "cwpy.scenarios"),
              ("study", collision, "cwpy.collision"),
              ("dissertation", tables, "cwpy.tables")]


@pytest.mark.parametrize("old, new, hint", DEPRECATED)
def test_deprecated_module_warns_and_reexports(old, new, hint):
    sys.modules.pop(f"cwpy.{old}", None)
    with pytest.warns(DeprecationWarning, match=f"cwpy.{old} is deprecated; use {hint}"):
        mod = importlib.import_module(f"cwpy.{old}")
    for name in mod.__all__:
        assert hasattr(mod, name), name
    shared = set(mod.__all__) & set(getattr(new, "__all__", ()))
    assert shared
    for name in shared:
        assert getattr(mod, name) is getattr(new, name), name


def test_study_keeps_the_inertial_names():
    sys.modules.pop("cwpy.study", None)
    with pytest.warns(DeprecationWarning):
        study = importlib.import_module("cwpy.study")
    assert study.gibbs is inertial.gibbs and study.closest_approach is collision.closest_approach


def test_dissertation_keeps_its_set_up_helpers():
    sys.modules.pop("cwpy.dissertation", None)
    with pytest.warns(DeprecationWarning):
        d = importlib.import_module("cwpy.dissertation")
    sc, v = scenarios.SCENARIOS["leo220"], scenarios.vehicle("SOHO")
    assert (d.exhaust_velocity(sc) == scenarios.exhaust_velocity(sc.ve)).all()
    assert d.burn(sc, v).mdot == scenarios.make_burn(sc, v).mdot
    assert (d.initial_state(sc) == scenarios.initial_state(sc)).all()


def _face_imports(path, root):
    """Names a module imports from the package face ``cwpy/__init__.py`` (not a submodule)."""
    depth = len(path.relative_to(root).parts) - 1  # 0 for cwpy/x.py, 1 for cwpy/cli/x.py
    face = set(cwpy.__all__) | {"__version__"}
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found += [a.name for a in node.names if a.name == "cwpy"]
        elif isinstance(node, ast.ImportFrom):
            to_root = (node.level == depth + 1 and node.module is None) or (
                node.level == 0 and node.module == "cwpy")
            if to_root:
                found += [a.name for a in node.names if a.name in face or (
                    a.name != "_core"  # the extension, not a source file
                    and not ((root / f"{a.name}.py").exists() or (root / a.name).is_dir()))]
    return found


def test_no_submodule_imports_the_package_face():
    root = pathlib.Path(cwpy.__file__).resolve().parent
    for path in sorted(root.rglob("*.py")):
        if path.resolve() == (root / "__init__.py").resolve():
            continue
        assert _face_imports(path, root) == [], path.name


def test_package_face_defines_nothing():
    root = pathlib.Path(cwpy.__file__).resolve().parent
    tree = ast.parse((root / "__init__.py").read_text())
    defs = [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef,
                                                          ast.ClassDef, ast.Lambda))]
    assert defs == []
