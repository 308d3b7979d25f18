"""Print pyproject.toml's [build-system] requires, one per line (for pip install outside isolation).

Runs on every supported Python (3.9+), so it reads the one list it needs without tomllib.
"""

import pathlib
import re
import sys


def build_requires(pyproject: pathlib.Path) -> list:
    text = pyproject.read_text(encoding="utf-8")
    section = re.search(r"^\[build-system\]\s*$(.*?)(?=^\[|\Z)", text, re.M | re.S)
    if section is None:
        raise SystemExit(f"{pyproject}: no [build-system] table")
    requires = re.search(r"^requires\s*=\s*\[(.*?)\]", section.group(1), re.M | re.S)
    if requires is None:
        raise SystemExit(f"{pyproject}: [build-system] has no requires list")
    body = re.sub(r"#.*$", "", requires.group(1), flags=re.M)
    return re.findall(r"""["']([^"']+)["']""", body)


if __name__ == "__main__":
    root = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).parents[1]
    print("\n".join(build_requires(root / "pyproject.toml")))
