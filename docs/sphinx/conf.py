"""Sphinx configuration of the cw / cwpy API site.

Build (the test command runs this, warnings as errors):
    python -m sphinx -W --keep-going -b html docs/sphinx build/docs/html
with a Python that has cwpy and the ``docs`` extra installed (``pip install .[docs]``).
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).parent / "_ext"))

import cwpy  # noqa: E402  (the installed package is what gets documented)

project = "cw"
author = "the cw developers"
copyright = "2026, the cw developers"
release = cwpy.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "cw_generate",
]
# The only pages written by hand are in this folder; _generated/ is written at build time by
# _ext/cw_generate.py. Its top-level files are included by the hand-written pages, its api/
# pages are documents of their own.
exclude_patterns = ["_build", "_generated/*.rst"]
templates_path = []
autosummary_generate = False
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"  # numpydoc sections carry the types (with units)
numpydoc_show_class_members = False  # autodoc :members: lists them; no stub pages needed
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

html_theme = "alabaster"
html_static_path = []
html_title = f"cw {release}"
