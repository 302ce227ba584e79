"""Print pip constraints that pin every runtime dependency of pyproject.toml at its lowest
supported version (the ``>=`` bound): the lowest-versions CI run installs with them, like a
resolver's lowest-direct mode.  The bounds live only in pyproject.toml; this reads them.

    python .ci/lowest_constraints.py [pyproject.toml] > constraints.txt
"""
import re
import sys
from pathlib import Path

try:
    import tomllib
except ImportError:  # pragma: no cover - Python < 3.11
    import tomli as tomllib

_REQ = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*(\[[^\]]*\])?\s*([^;]*?)\s*(;.*)?$")


def lowest_pins(pyproject):
    """[(name, lowest version, marker or '')] for each entry of [project].dependencies; a
    ValueError names an entry without a ``>=`` lower bound."""
    deps = tomllib.loads(Path(pyproject).read_text())["project"]["dependencies"]
    out = []
    for dep in deps:
        m = _REQ.match(dep)
        if not m:
            raise ValueError(f"cannot parse the dependency {dep!r}")
        name, spec, marker = m.group(1), m.group(3), (m.group(4) or "").lstrip(";").strip()
        lows = [s.strip()[2:].strip() for s in spec.split(",") if s.strip().startswith(">=")]
        if len(lows) != 1:
            raise ValueError(f"dependency {dep!r} needs exactly one '>=' lower bound")
        out.append((name, lows[0], marker))
    return out


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    path = argv[0] if argv else Path(__file__).resolve().parent.parent / "pyproject.toml"
    for name, low, marker in lowest_pins(path):
        print(f"{name}=={low}" + (f"; {marker}" if marker else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
