"""``python -m symtop_gen.derive [--out DIR] [--check]``: emit generated/ (or check it is current)."""
import argparse
import difflib
import sys
import tempfile
from pathlib import Path

from symtop_gen.derive.codegen import GENERATED_DIR, render_all


def write(out_dir):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    files = render_all()
    for name, text in files.items():
        (out_dir / name).write_text(text)
    return files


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


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m symtop_gen.derive")
    ap.add_argument("--out", default=str(GENERATED_DIR), help="output folder")
    ap.add_argument("--check", action="store_true",
                    help="regenerate into a temporary folder and fail with a diff if stale")
    args = ap.parse_args(argv)
    if args.check:
        d = stale_diff(Path(args.out))
        if d:
            sys.stdout.write(d)
            print("\ngenerated/ is stale: run `make derive` and commit generated/.", file=sys.stderr)
            return 1
        print("generated/ is current.")
        return 0
    files = write(args.out)
    print("wrote %d files to %s" % (len(files), args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
