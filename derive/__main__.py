"""``python -m symtop_gen.derive [--out DIR] [--check]``: emit generated/ (or check it is current).

generated/ is byte-for-byte what the derivation prints with one SymPy version, the one each
module's header names.  Run with that version, the check regenerates into a temporary folder
and compares bytes.  Run with another, a byte comparison says nothing (SymPy may print the
same expression differently), so the check compares what it can: each header's source hash
against the derivation sources it lists, and the list of modules against derive/registry.py.
"""
import argparse
import difflib
import re
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from symtop_gen.derive.codegen import DERIVE_DIR, GENERATED_DIR, render_all

_SOURCES_LINE = "# Produced by `make derive` (python -m symtop_gen.derive) from: "
_SYMPY_LINE = re.compile(r"^# SymPy (\S+); total operation count after CSE: \d+$")
_HASH_LINE = re.compile(r"^# Derivation source hash: ([0-9a-f]+)$")


def write(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    files = render_all()
    for name, text in files.items():
        (out_dir / name).write_text(text)
    return files


def purge_numba_cache():
    """Remove numba's cached machine code (``__pycache__/*.nbi``, ``*.nbc``) of the package, its
    generated/ and derive/: numba keys a cached function by its own source file only, so a
    function of symtop_gen compiled with ``cache=True`` that calls a generated function would
    go on running the old generated code after generated/ changed (the specialised cores are
    keyed by the whole tree's hash, symtop_gen.propagators.specialise.package_hash, and need
    no purge).  With $NUMBA_CACHE_DIR set numba keeps that code there instead: say so.
    Returns the number of files removed."""
    import os

    import symtop_gen
    n = 0
    for root in {Path(symtop_gen.__path__[0]), Path(GENERATED_DIR), Path(DERIVE_DIR)}:
        for pattern in ("*.nbi", "*.nbc"):
            for f in root.rglob(f"__pycache__/{pattern}"):
                f.unlink(missing_ok=True)
                n += 1
    if os.environ.get("NUMBA_CACHE_DIR"):
        print(f"note: NUMBA_CACHE_DIR={os.environ['NUMBA_CACHE_DIR']} may hold compiled callers "
              "of the old generated code; clear it", file=sys.stderr)
    return n


def stale_diff(committed=GENERATED_DIR):
    """Unified diff between generated/ and a fresh regeneration ('' when current)."""
    with tempfile.TemporaryDirectory() as tmp:
        files = write(tmp)
        diffs = []
        for name, text in sorted(files.items()):
            old = (Path(committed) / name)
            old_text = old.read_text() if old.exists() else ""
            if old_text != text:
                diffs.extend(difflib.unified_diff(old_text.splitlines(True), text.splitlines(True),
                                                  "generated/" + name, "regenerated/" + name))
        extra = sorted(p.name for p in Path(committed).glob("*.py") if p.name not in files)
        for name in extra:
            diffs.append("generated/%s is not produced by the derivation\n" % name)
        return "".join(diffs)


def read_header(path):
    """(SymPy version, source labels, source hash) from a generated module's header, or None
    for a file without one."""
    lines = Path(path).read_text().splitlines()[:4]
    if len(lines) < 4 or not lines[1].startswith(_SOURCES_LINE):
        return None
    v, h = _SYMPY_LINE.match(lines[2]), _HASH_LINE.match(lines[3])
    if not (v and h):
        return None
    return v.group(1), lines[1][len(_SOURCES_LINE):].split(", "), h.group(1)


def written_by(committed=GENERATED_DIR):
    """{module file name: SymPy version its header names}."""
    out = {}
    for p in sorted(Path(committed).glob("*.py")):
        head = read_header(p)
        if head:
            out[p.name] = head[0]
    return out


def _source_path(label, derive_dir):
    """The file behind a header's source label: derive/x.py is in derive_dir, symtop_gen/...
    in the package (the same labels in a checkout and in an installed copy)."""
    if label.startswith("derive/"):
        return Path(derive_dir) / label[len("derive/"):]
    if label.startswith("symtop_gen/"):
        import symtop_gen
        return Path(symtop_gen.__path__[0]) / label[len("symtop_gen/"):]
    raise ValueError(f"unknown source label {label!r}")


def source_hash_problems(committed=GENERATED_DIR, derive_dir=DERIVE_DIR):
    """What changed since generated/ was written, without regenerating: one line for
    each module whose header's source hash differs from the hash of the sources it lists (or
    has no header), each registered module without a file and each file not registered.
    [] when nothing did.  Independent of the SymPy version."""
    from symtop_gen.codegen.emitter import source_hash
    from symtop_gen.derive.registry import GENERATED
    problems = []
    present = {p.name for p in Path(committed).glob("*.py")} - {"__init__.py"}
    for name in sorted(set(GENERATED) - {p[:-3] for p in present}):
        problems.append(f"generated/{name}.py is missing (derive/registry.py lists it)")
    for fname in sorted(present):
        if fname[:-3] not in GENERATED:
            problems.append(f"generated/{fname} is not produced by the derivation")
            continue
        head = read_header(Path(committed) / fname)
        if head is None:
            problems.append(f"generated/{fname} has no header naming its sources")
            continue
        _, labels, recorded = head
        paths = [(label, _source_path(label, derive_dir)) for label in labels]
        missing = [label for label, path in paths if not path.exists()]
        if missing:
            problems.append(f"generated/{fname}: its sources {', '.join(missing)} are gone")
            continue
        now = source_hash(paths)
        if now != recorded:
            problems.append(f"generated/{fname}: derivation source hash {now}, header says "
                            f"{recorded} (one of {', '.join(labels)} changed)")
    return problems


@dataclass
class Staleness:
    """The answer of :func:`staleness`: ``ok`` (False only when generated/ is stale), a
    one-line ``message`` for a person, and ``detail`` (a diff or the list of problems)."""
    ok: bool
    message: str
    detail: str
    comparison: str          # "bytes" (same SymPy) or "source hashes" (another SymPy)


def staleness(committed=GENERATED_DIR):
    """Is generated/ current?  With the SymPy version that wrote it: regenerate and compare
    bytes.  With another: a printing difference is no staleness, so compare the source hashes
    and the module list (:func:`source_hash_problems`) and say the bytes were not compared."""
    import sympy
    running = sympy.__version__
    versions = sorted(set(written_by(committed).values()))
    if versions == [running]:
        d = stale_diff(committed)
        if d:
            return Staleness(False, "generated/ is stale: run `make derive` and commit generated/",
                             d, "bytes")
        return Staleness(True, f"generated/ is current (SymPy {running}: regenerated into a "
                         "temporary folder, byte-identical)", "", "bytes")
    problems = source_hash_problems(committed)
    by = " and ".join(versions) if versions else "no recorded SymPy"
    if problems:
        return Staleness(False, f"generated/ is stale: the derivation sources changed since SymPy "
                         f"{by} wrote it (running SymPy {running}); run `make derive` with SymPy "
                         f"{by} and commit generated/", "\n".join(problems) + "\n",
                         "source hashes")
    return Staleness(True, f"generated/ written by SymPy {by}, running SymPy {running}: byte "
                     "comparison not applicable; the derivation sources are unchanged (every "
                     "header's source hash matches, every module is there)", "", "source hashes")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m symtop_gen.derive")
    ap.add_argument("--out", default=str(GENERATED_DIR), help="output folder")
    ap.add_argument("--check", action="store_true",
                    help="fail if generated/ is stale: with the SymPy its headers name, "
                    "regenerate into a temporary folder and diff; with another, compare the "
                    "headers' source hashes with the derivation sources")
    args = ap.parse_args(argv)
    if args.check:
        st = staleness(Path(args.out))
        if not st.ok:
            sys.stdout.write(st.detail)
            print("\n" + st.message + ".", file=sys.stderr)
            return 1
        print(st.message + ".")
        return 0
    import sympy
    before = sorted(set(written_by(args.out).values()))
    if before and before != [sympy.__version__]:
        print(f"note: SymPy {sympy.__version__} is writing over what SymPy {' and '.join(before)} "
              "wrote; its printing may differ byte for byte (the headers record the version)",
              file=sys.stderr)
    old = {p.name: p.read_bytes() for p in Path(args.out).glob("*.py")}
    files = write(args.out)
    print("wrote %d files to %s" % (len(files), args.out))
    changed = sorted(n for n, text in files.items() if old.get(n) != text.encode())
    if changed and Path(args.out).resolve() == Path(GENERATED_DIR).resolve():
        n = purge_numba_cache()
        print(f"{len(changed)} changed: removed {n} files of numba's cached machine code from "
              "the source tree (compiled callers of generated functions keep the old code)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
