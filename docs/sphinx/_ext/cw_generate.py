"""Pages generated at build time, into <srcdir>/_generated/ (git-ignored).

- ``python_api.rst`` and ``api/<module>.rst``: the public Python API, from ``cwpy.__all__`` and the
  public submodules' ``__all__``, each name documented once, on the page of the module that
  defines it (autodoc + numpydoc). So the pages follow the package's layout without a list to
  keep in step.
- ``cpp_headers.rst``: one section per public header ``include/cw/*.hpp``, from its ``///``
  comments: the file comment (purpose, frame, state order, units) and the documented
  namespace-level declarations (the entry points). ``detail/`` headers are listed only.
- ``gallery.rst`` and ``figures/``: the figures of ``cwpy demo --out``, run once per build.
"""

from __future__ import annotations

import importlib
import inspect
import pathlib
import pkgutil
import re
import subprocess
import sys
import time
from collections import OrderedDict

ROOT = pathlib.Path(__file__).resolve().parents[3]
RST_SPECIAL = re.compile(r"([\\`*_|])")


def _escape(text: str) -> str:
    return RST_SPECIAL.sub(r"\\\1", text)


def _title(text: str, char: str) -> str:
    return f"{text}\n{char * len(text)}\n"


def _indent(lines, prefix="   "):
    return "\n".join(prefix + line if line.strip() else "" for line in lines)


# --- Python API ----------------------------------------------------------------------------------

def _defining_module(obj, package):
    module = getattr(obj, "__module__", None) if (inspect.isclass(obj) or callable(obj)) else None
    return module if module and module.startswith(package) else None


def _public_names_by_module(package: str = "cwpy"):
    """{module: [(name, obj)]}: first the package face's ``__all__``, each name under the module that
    defines it (plain data under the package itself); then, for every public submodule (not the
    ``cli`` package, documented by ``cwpy --help``), the names of its ``__all__`` that it defines
    and the face does not re-export."""
    pkg = importlib.import_module(package)
    groups: "OrderedDict[str, list]" = OrderedDict()
    seen = set()
    for name in pkg.__all__:
        obj = getattr(pkg, name)
        module = _defining_module(obj, package) or package
        groups.setdefault(module, []).append((name, obj))
        seen.add(id(obj))
    for info in pkgutil.iter_modules(pkg.__path__):
        if info.name.startswith("_") or info.ispkg:
            continue
        mod = importlib.import_module(f"{package}.{info.name}")
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if id(obj) in seen or _defining_module(obj, package) != mod.__name__:
                continue
            groups.setdefault(mod.__name__, []).append((name, obj))
            seen.add(id(obj))
    return pkg, groups


def _directive(module: str, name: str, obj) -> str:
    if inspect.isclass(obj):
        kind = "autoexception" if issubclass(obj, BaseException) else "autoclass"
        return f".. {kind}:: {module}.{name}\n   :members:\n   :undoc-members:\n"
    if callable(obj):
        return f".. autofunction:: {module}.{name}\n"
    # Plain data: autodata would show the docstring of the value's type (float, bool, tuple).
    return (f".. py:data:: {module}.{name}\n   :type: {type(obj).__name__}\n"
            f"   :value: {obj!r}\n")


def write_python_api(out: pathlib.Path) -> None:
    pkg, groups = _public_names_by_module()
    api = out / "api"
    api.mkdir(parents=True, exist_ok=True)
    for old in api.glob("*.rst"):
        old.unlink()
    for module, members in groups.items():
        mod = importlib.import_module(module)
        page = [_title(f"``{module}``", "="), f".. automodule:: {module}\n   :no-members:\n",
                f".. currentmodule:: {module}\n", ".. autosummary::\n"]
        page += [f"   {name}" for name, _ in members]
        page.append("")
        page += [_directive(module, name, obj) for name, obj in members]
        if mod is pkg:
            page.insert(1, "The package face: every public name below is importable as "
                           "``cwpy.<name>``.\n")
        (api / f"{module}.rst").write_text("\n".join(page), encoding="utf-8")
    index = [".. toctree::", "   :maxdepth: 1", ""]
    index += [f"   _generated/api/{module}" for module in groups]
    (out / "python_api.rst").write_text("\n".join(index) + "\n", encoding="utf-8")


# --- C++ headers --------------------------------------------------------------------------------

def _file_comment(lines):
    body = []
    for line in lines:
        if line.startswith("#pragma"):
            continue
        if not line.startswith("///"):
            if body:
                break
            continue
        text = line[3:].removeprefix(" ") if hasattr(str, "removeprefix") else line[3:].lstrip(" ")
        if text.startswith("@file"):
            continue
        body.append(text.rstrip())
    while body and not body[-1]:
        body.pop()
    return body


def _declaration(lines, i):
    """The declaration starting at lines[i], up to its body or ';' (at parenthesis
    depth 0), on one line; and the index of its last line."""
    text, depth = [], 0
    for j in range(i, len(lines)):
        code = lines[j].split("//")[0]
        for k, c in enumerate(code):
            if c == "(":
                depth += 1
            elif c == ")":
                depth -= 1
            elif depth == 0 and c in "{;" and not code.lstrip().startswith("template"):
                text.append(code[:k])
                return re.sub(r"\s+", " ", " ".join(text)).strip(), j
        text.append(code)
    return re.sub(r"\s+", " ", " ".join(text)).strip(), len(lines) - 1


def _brief(comment):
    text = " ".join(comment)
    first = re.split(r"(?<=[.])\s+(?=[A-Z(])", text, maxsplit=1)[0]
    return first if first.endswith(".") else first + "."


def _entry_points(lines):
    """(brief, declaration) of each ``///``-documented declaration at namespace scope, outside
    ``namespace detail``."""
    found, comment, in_detail = [], [], 0
    i = 0
    while i < len(lines):
        line = lines[i]
        if re.match(r"namespace detail\s*\{", line):
            in_detail += 1
        elif re.match(r"\}\s*//\s*namespace detail", line):
            in_detail -= 1
        if line.startswith("///"):
            comment.append(line[3:].strip())
        else:
            if comment and not in_detail and line and not line[0].isspace() and \
                    not line.startswith(("#", "//", "}", "namespace")):
                decl, i = _declaration(lines, i)
                if decl and not any("@file" in c for c in comment):
                    found.append((_brief(comment), decl))
            comment = []
        i += 1
    return found


def write_cpp_headers(out: pathlib.Path) -> None:
    include = ROOT / "include" / "cw"
    page = []
    for header in sorted(include.glob("*.hpp")):
        lines = header.read_text(encoding="utf-8").splitlines()
        comment = _file_comment(lines)
        page.append(_title(header.name, "-"))
        page.append(f"``#include <cw/{header.name}>``\n")
        if comment:
            page.append(_escape(comment[0]) + "\n")
            page.append(".. code-block:: text\n")
            page.append(_indent(comment) + "\n")
        entries = _entry_points(lines)
        if entries:
            page.append("Entry points:\n")
            page.append(".. code-block:: cpp\n")
            block = []
            for brief, decl in entries:
                block += [f"/// {brief}", decl + ";", ""]
            page.append(_indent(block[:-1]) + "\n")
    details = sorted((include / "detail").glob("*.hpp"))
    if details:
        page.append(_title("Internals (cw/detail/)", "-"))
        page.append("Implementation headers, included by the public ones; not an API: " +
                    ", ".join(f"``{d.name}``" for d in details) + ".\n")
    (out / "cpp_headers.rst").write_text("\n".join(page), encoding="utf-8")


# --- figures gallery ----------------------------------------------------------------------------

def _caption(stem: str) -> str:
    m = re.match(r"fig(\d+)([a-z]?)_(.*)", stem)
    words = (m.group(3) if m else stem).replace("_", " ")
    words = re.sub(r"\b(\d+)km\b", r"\1 km", words)
    return (f"Fig. {int(m.group(1))}{m.group(2)} (dissertation numbering): {words}" if m
            else words)


def write_gallery(out: pathlib.Path) -> None:
    figures = out / "figures"
    figures.mkdir(parents=True, exist_ok=True)
    for old in figures.glob("*.png"):
        old.unlink()
    start = time.perf_counter()
    subprocess.run([sys.executable, "-m", "cwpy", "demo", "--quiet", "--out", str(figures)],
                   check=True, stdout=subprocess.DEVNULL)
    seconds = time.perf_counter() - start
    pngs = sorted(figures.glob("*.png"))
    if not pngs:
        raise RuntimeError(f"cwpy demo wrote no figures into {figures}")
    page = [f"Produced by ``cwpy demo --out DIR`` while this site was built "
            f"({len(pngs)} figures, {seconds:.0f} s).\n"]
    for png in pngs:
        page.append(f".. figure:: _generated/figures/{png.name}\n   :width: 90%\n\n"
                    f"   {_escape(_caption(png.stem))} (``{png.name}``)\n")
    (out / "gallery.rst").write_text("\n".join(page), encoding="utf-8")


def generate(app) -> None:
    out = pathlib.Path(app.srcdir) / "_generated"
    out.mkdir(exist_ok=True)
    write_python_api(out)
    write_cpp_headers(out)
    write_gallery(out)


def setup(app):
    app.connect("builder-inited", generate)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
