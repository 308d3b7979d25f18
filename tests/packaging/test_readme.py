"""The README's code runs as printed: its Python blocks are executed (against the installed cwpy),
its C++ block is compiled against include/ and run, and it links nothing outside the repository.

Environment (set by the ctest test readme:blocks; defaults for a plain `pytest` run):
  CXX              C++ compiler (default: c++)
  CW_CXX_FLAGS     extra flags (shell words), e.g. the Eigen include dir
                   (default: -I/usr/include/eigen3)
"""

import os
import pathlib
import re
import shlex
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
FENCE = re.compile(r"^```(\w+)\n(.*?)^```", re.M | re.S)


def blocks(language):
    return [m.group(2) for m in FENCE.finditer(README.read_text(encoding="utf-8"))
            if m.group(1) == language]


def test_readme_has_the_blocks_this_test_runs():
    assert len(blocks("python")) >= 1
    assert len(blocks("cpp")) == 1
    assert len(blocks("sh")) >= 2  # the two set-up commands


@pytest.mark.parametrize("index", range(len(blocks("python"))))
def test_python_block_runs(index, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # anything a block writes stays out of the source tree
    code = compile(blocks("python")[index], f"README.md python block {index}", "exec")
    exec(code, {"__name__": "__readme__"})


def test_cpp_block_compiles_and_runs(tmp_path):
    (source,) = blocks("cpp")
    main = tmp_path / "readme.cpp"
    main.write_text(source, encoding="utf-8")
    cxx = os.environ.get("CXX", "c++")
    flags = shlex.split(os.environ.get("CW_CXX_FLAGS", "-I/usr/include/eigen3"))
    exe = tmp_path / "readme"
    cmd = [cxx, "-std=c++17", "-O1", "-Wall", "-Wextra", "-Werror", "-Wno-unused-variable",
           "-Wno-unused-but-set-variable",
           f"-I{ROOT / 'include'}", *flags, str(main), "-o", str(exe)]
    build = subprocess.run(cmd, capture_output=True, text=True)
    assert build.returncode == 0, shlex.join(cmd) + "\n" + build.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stdout + run.stderr


def test_links_stay_inside_the_repository():
    text = README.read_text(encoding="utf-8")
    assert not re.findall(r"\b(?:https?|ftp)://\S+", text), "README links outside the repository"
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        path = (ROOT / target.split("#")[0]).resolve()
        assert path.is_relative_to(ROOT) if hasattr(path, "is_relative_to") else \
            str(path).startswith(str(ROOT)), f"README links outside the repository: {target}"
        assert path.exists(), f"README links to a missing file: {target}"
