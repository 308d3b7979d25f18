"""python/cwpy/_core.pyi describes the compiled extension exactly: the same names, and for each
function the same parameters, in order, with the same scalar kinds and return kind as the
signature pybind11 records in the docstring (the stub is what mypy and pyright see of _core)."""

import ast
import re
from pathlib import Path
from typing import Dict, List, Tuple

import pytest

from cwpy import _core

STUB = Path(__file__).resolve().parents[2] / "python" / "cwpy" / "_core.pyi"

# pybind11 type name -> the stub annotations that may stand for it.
_SCALARS = {"float": ("float",), "int": ("int",), "bool": ("bool",), "str": ("str", "Literal")}


def _stub() -> Tuple[Dict[str, ast.FunctionDef], Dict[str, ast.ClassDef], set]:
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    variables = {n.target.id for n in tree.body
                 if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
    return functions, classes, variables


def _runtime_signatures(func) -> List[Tuple[List[Tuple[str, str]], str]]:
    """[(params [(name, pybind type)], return type)] from pybind11's docstring signature(s)."""
    doc = func.__doc__ or ""
    sigs = []
    for m in re.finditer(r"^(?:\d+\. )?" + re.escape(func.__name__) + r"\((.*)\) -> (.+)$", doc, re.M):
        params = []
        depth, start, text = 0, 0, m.group(1)
        pieces = []
        for i, ch in enumerate(text):  # split on top-level commas (types have brackets)
            depth += ch in "[("
            depth -= ch in "])"
            if ch == "," and depth == 0:
                pieces.append(text[start:i])
                start = i + 1
        if text.strip():
            pieces.append(text[start:])
        for piece in pieces:
            name, _, typ = piece.strip().partition(": ")
            params.append((name, typ.split(" = ")[0].strip()))
        sigs.append((params, m.group(2).strip()))
    return sigs


def _public_runtime_names() -> List[str]:
    return sorted(k for k in dir(_core) if not k.startswith("__"))


def test_every_extension_name_is_in_the_stub_and_back():
    functions, classes, variables = _stub()
    stub_names = set(functions) | set(classes) | variables
    runtime = set(_public_runtime_names())
    assert sorted(runtime - stub_names) == [], "in _core but not in _core.pyi"
    private_aliases = {n for n in stub_names if n.startswith("_")}
    assert sorted(stub_names - runtime - private_aliases) == [], "in _core.pyi but not in _core"


def _kind_matches(pybind_type: str, annotation: str) -> bool:
    if pybind_type.startswith("numpy.ndarray"):
        return any(s in annotation for s in ("NDArray", "_A", "ArrayLike"))
    if pybind_type in _SCALARS:
        return annotation.split("[")[0] in _SCALARS[pybind_type] or annotation.startswith(
            tuple(_SCALARS[pybind_type]))
    return True  # handle, object, bound classes: checked by name only


@pytest.mark.parametrize("name", [k for k in _public_runtime_names()
                                  if callable(getattr(_core, k))
                                  and not isinstance(getattr(_core, k), type)])
def test_stub_signature_matches_the_extension(name):
    functions, _, _ = _stub()
    assert name in functions, f"{name}: not a function in _core.pyi"
    stub = functions[name]
    runtime = _runtime_signatures(getattr(_core, name))
    assert runtime, f"{name}: pybind11 recorded no signature"
    params, ret = runtime[0]
    args = stub.args.posonlyargs + stub.args.args
    assert [a.arg for a in args] == [p for p, _ in params], f"{name}: parameter names or order"
    for a, (pname, ptype) in zip(args, params):
        assert a.annotation is not None, f"{name}({pname}): no annotation in the stub"
        annotation = ast.unparse(a.annotation)
        assert _kind_matches(ptype, annotation), f"{name}({pname}): {ptype} vs stub {annotation}"
    assert stub.returns is not None, f"{name}: no return annotation in the stub"
    stub_ret = ast.unparse(stub.returns)
    if ret == "None":
        assert stub_ret == "None", f"{name}: returns None, stub says {stub_ret}"
    elif ret == "tuple":
        assert stub_ret.split("[")[0] in ("Tuple", "tuple"), f"{name}: returns a tuple"
    elif ret in _SCALARS:
        assert _kind_matches(ret, stub_ret), f"{name}: returns {ret}, stub says {stub_ret}"
    elif ret.startswith("numpy.ndarray"):
        assert _kind_matches(ret, stub_ret), f"{name}: returns an array, stub says {stub_ret}"
