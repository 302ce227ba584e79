"""``make mutate``: does the test suite catch a wrong formula?

Applies the curated mutations of scripts/mutants.py one at a time -- a flipped sign, a changed
factor or exponent, swapped arguments -- in the derivation (derive/, then the generated modules
whose headers name the edited file are regenerated, as `make derive` would), in generated/
directly, and in the runtime's own formulas (exact solution, partly lit potential, pressure
fields, design figures).  For each mutant it runs the numerical tests (the staleness test and the
other tests that read no number are left out, see EXCLUDED) and records which test failed first,
or "survived".  Writes the table to docs/reference/mutations.md (``--table``).

Where the mutants run.  Never in the working tree: in a dedicated git worktree (default
build/mutate/tree, detached at HEAD, plus the working tree's uncommitted edits of tracked files
and its untracked files) with its own .venv (``make env`` there, once; the editable install maps
symtop_gen.derive and symtop_gen.generated to that tree's derive/ and generated/).  Each mutant's
files are restored byte for byte, with their modification times, in a ``finally`` (Ctrl-C and
SIGTERM included); a journal (build/mutate/<tree>.journal.json) restores them if the process was
killed outright, on the next start.

Speed.  numba's on-disk cache of the tree is kept warm between mutants: for each mutant the cache
files of the edited modules and of every module importing them (transitively: numba does not
notice a changed callee in another file) are set aside and put back afterwards; the specialised
cores get a per-mutant cache directory.  The mutant's first test files (the likely killers) run
with ``pytest -x`` first, then the other numerical tests, ``-x``, under a per-mutant timeout.

    python scripts/mutate.py                 # every mutant; writes the table
    python scripts/mutate.py --only sunline-pressure-exponent,exact-theta-rate-sign
    python scripts/mutate.py --list          # the list, nothing run
    python scripts/mutate.py --merge         # update only the rows run into the existing table
"""
import argparse
import ast
import datetime
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))

from mutants import MUTANTS  # noqa: E402

#: test files not run for a mutant: the staleness test (generated/ vs derive/ byte for byte) and
#: tests that read no number of a formula (layers, caches, command line, docs site, messages of
#: bad input), plus the symbolic derive-vs-memo comparisons (not numerical)
EXCLUDED = {
    "tests/test_generated_current.py": "staleness: generated/ vs derive/ byte for byte",
    "tests/test_architecture.py": "import layers",
    "tests/test_disk_cache.py": "cache machinery",
    "tests/test_precompile.py": "cache machinery",
    "tests/test_docs_site.py": "rendered documentation",
    "tests/test_cli.py": "command line",
    "tests/test_hostile_input.py": "error messages for bad input",
    "tests/test_validation.py": "error messages for bad input",
    "tests/test_memo_printed.py": "symbolic: derivation vs the memo's printed equations",
    "tests/test_verify.py": "symbolic: make check's verdict rows",
}

#: single tests left out for the same reason: they run scripts or clusters, not formulas
DESELECTED = {
    "tests/test_ensembles.py::test_bench_quick_runs": "runs scripts/bench.py --quick",
    "tests/test_fluctuations.py::test_dask_equals_local": "Dask cluster = local loop",
    "tests/test_fluctuations.py::test_results_quick_smoke": "the results report's files",
}

DEFAULT_TREE = ROOT / "build" / "mutate" / "tree"
def journal_path(tree):
    """The journal of a tree's interrupted mutant (one per tree: runs in two trees may overlap)."""
    return tree.parent / (tree.name + ".journal.json")
DEFAULT_TABLE = ROOT / "docs" / "reference" / "mutations.md"


# ------------------------------------------------------------------------------- the tree
def sh(cmd, cwd=None, check=True, **kw):
    return subprocess.run(cmd, cwd=cwd, check=check, text=True, capture_output=True, **kw)


def prepare_tree(tree):
    """The dedicated worktree at HEAD plus the working tree's uncommitted state; its venv."""
    head = sh(["git", "rev-parse", "HEAD"], cwd=ROOT).stdout.strip()
    if not (tree / ".git").exists():
        tree.parent.mkdir(parents=True, exist_ok=True)
        sh(["git", "worktree", "add", "--detach", str(tree), head], cwd=ROOT)
    else:
        sh(["git", "checkout", "-q", "-f", "--detach", head], cwd=tree)
    sh(["git", "clean", "-q", "-f", "-d", "-e", ".venv", "-e", "__pycache__", "-e", "*.nbi",
        "-e", "*.nbc", "-e", "build", "-e", "*.egg-info"], cwd=tree)
    changed = sh(["git", "diff", "--name-only", "HEAD"], cwd=ROOT).stdout.split()
    untracked = sh(["git", "ls-files", "--others", "--exclude-standard"], cwd=ROOT).stdout.split()
    untracked = [u for u in untracked if not any(part.startswith(".") for part in Path(u).parts)]
    for rel in changed + untracked:
        src, dst = ROOT / rel, tree / rel
        if src.exists():
            dst.parent.mkdir(parents=True, exist_ok=True)
            if not dst.exists() or dst.read_bytes() != src.read_bytes():
                shutil.copy2(src, dst)
        elif dst.exists():
            dst.unlink()
    if not (tree / ".venv" / ".installed").exists():
        print("making the tree's own .venv (once) ...", flush=True)
        subprocess.run(["make", "env"], cwd=tree, check=True)
    return head


# ------------------------------------------------------------------------------- imports
def module_files(tree):
    """{module name: file} for the package as installed from the tree."""
    out = {}
    for base, pkg in ((tree / "symtop_gen", "symtop_gen"), (tree / "derive", "symtop_gen.derive"),
                      (tree / "generated", "symtop_gen.generated")):
        for p in base.rglob("*.py"):
            if "__pycache__" in p.parts:
                continue
            rel = p.relative_to(base).with_suffix("")
            parts = [pkg] + [x for x in rel.parts if x != "__init__"]
            out[".".join(parts)] = p
    return out


def importers_closure(tree, files):
    """The given files and every package file importing one of them, transitively."""
    mods = module_files(tree)
    by_file = {v.resolve(): k for k, v in mods.items()}
    deps = {}
    for name, path in mods.items():
        pkg = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        found = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = pkg.split(".")[: len(pkg.split(".")) - (node.level - 1)]
                    base = ".".join(up + ([base] if base else []))
                found.add(base)
                found.update(base + "." + a.name for a in node.names)
        deps[name] = {d for d in found if d in mods}
    target = {by_file[Path(f).resolve()] for f in files if Path(f).resolve() in by_file}
    changed = True
    while changed:
        changed = False
        for name, ds in deps.items():
            if name not in target and ds & target:
                target.add(name)
                changed = True
    return [mods[n] for n in sorted(target)]


def cache_files(pyfile):
    d = pyfile.parent / "__pycache__"
    if not d.is_dir():
        return []
    stem = pyfile.stem + "."
    return [p for p in d.iterdir() if p.name.startswith(stem) and p.suffix in (".nbi", ".nbc")]


# ------------------------------------------------------------------------------- one mutant
def apply_edit(text, m):
    """The mutated text: m.old replaced by m.new once, inside m.scope's function if given."""
    lo, hi = 0, len(text)
    if m.scope:
        i = text.find("\ndef %s(" % m.scope)
        if i < 0:
            raise ValueError("%s: function %s not found in %s" % (m.id, m.scope, m.file))
        j = text.find("\n@numba", i + 1)
        j2 = text.find("\ndef ", i + 1)
        cands = [k for k in (j, j2) if k > 0]
        lo, hi = i, (min(cands) if cands else len(text))
    region = text[lo:hi]
    n = region.count(m.old)
    if n != 1:
        raise ValueError("%s: the snippet occurs %d times in %s%s (must be once): %r"
                         % (m.id, n, m.file, " " + m.scope if m.scope else "", m.old))
    return text[:lo] + region.replace(m.old, m.new) + text[hi:]


def generated_from(tree, derive_file):
    """Generated modules whose header names derive_file among their sources."""
    names = []
    for p in sorted((tree / "generated").glob("*.py")):
        lines = p.read_text().splitlines()[:2]
        if len(lines) > 1 and "from:" in lines[1]:
            srcs = [s.strip() for s in lines[1].split("from:", 1)[1].split(",")]
            if derive_file in srcs:
                names.append(p.stem)
    return names


REGEN = r'''
import sys
import sympy.core.random as sympy_random
from symtop_gen.codegen.emitter import render_module
from symtop_gen.derive.codegen import GENERATED_DIR, SYMPY_SEED, _resolve
from symtop_gen.derive.registry import GENERATED
for name in sys.argv[1:]:       # as derive/codegen.py render_all, for these modules only
    sympy_random.seed(SYMPY_SEED)
    spec = _resolve(GENERATED[name])()
    text = render_module(spec[0], spec[1], spec[2], spec[3] if len(spec) > 3 else None)
    (GENERATED_DIR / (name + ".py")).write_text(text)
'''


class Journal:
    """Originals of the files a mutant touches (bytes, mtime), on disk until restored."""

    def __init__(self, path):
        self.path = path
        self.saved = {}           # path -> (text or None, mtime_ns)
        self.stash = None         # (stash dir, [(original path, stashed path)])

    def save(self, p):
        p = Path(p)
        if str(p) not in self.saved:
            self.saved[str(p)] = (p.read_text() if p.exists() else None,
                                  p.stat().st_mtime_ns if p.exists() else 0)
            self._write()

    def _write(self):
        self.path.parent.mkdir(parents=True, exist_ok=True)
        stash = None if self.stash is None else [str(self.stash[0]),
                                                 [[str(a), str(b)] for a, b in self.stash[1]],
                                                 [str(f) for f in self.stash[2]]]
        self.path.write_text(json.dumps({"files": self.saved, "stash": stash}))

    def stash_caches(self, pyfiles):
        d = Path(tempfile.mkdtemp(prefix="mutate-nbcache-"))
        moved = []
        for f in pyfiles:
            for c in cache_files(f):
                dst = d / ("%d_%s" % (len(moved), c.name))
                shutil.move(str(c), dst)
                moved.append((c, dst))
        self.stash = (d, moved, list(pyfiles))
        self._write()

    def restore(self):
        for p, (text, mtime) in self.saved.items():
            p = Path(p)
            if text is None:
                if p.exists():
                    p.unlink()
                continue
            p.write_text(text)
            os.utime(p, ns=(mtime, mtime))
        if self.stash is not None:
            d, moved, pyfiles = self.stash
            for f in pyfiles:              # the mutant's compiled code goes
                for c in cache_files(Path(f)):
                    c.unlink()
            for orig, st in moved:
                if Path(st).exists():
                    shutil.move(str(st), orig)
            shutil.rmtree(d, ignore_errors=True)
        self.saved, self.stash = {}, None
        if self.path.exists():
            self.path.unlink()

    @classmethod
    def recover(cls, path):
        """Restore after a run that was killed before its finally ran."""
        if not path.exists():
            return False
        data = json.loads(path.read_text())
        j = cls(path)
        j.saved = {k: tuple(v) for k, v in data["files"].items()}
        if data.get("stash"):
            s = data["stash"]
            j.stash = (Path(s[0]), [(Path(a), Path(b)) for a, b in s[1]], [Path(f) for f in s[2]])
        j.restore()
        return True


FAIL_RE = re.compile(r"^(?:FAILED|ERROR) (.+?)(?: - .*)?$", re.M)


def run_pytest(tree, files, env, timeout):
    """(passed, first failing node id or None, seconds); timeout -> (None, None, s)."""
    t0 = time.time()
    if timeout <= 0:
        return None, None, 0.0
    cmd = [str(tree / ".venv" / "bin" / "python"), "-m", "pytest", "-x", "-q", "-p",
           "no:cacheprovider", "-rfE", "--no-header"] + list(files)
    for node in DESELECTED:
        if node.split("::")[0] in files:
            cmd += ["--deselect", node]
    try:
        r = subprocess.run(cmd, cwd=tree, env=env, text=True, capture_output=True,
                           timeout=timeout, start_new_session=True)
    except subprocess.TimeoutExpired:
        return None, None, time.time() - t0
    dt = time.time() - t0
    if r.returncode == 0:
        return True, None, dt
    if r.returncode == 5:            # nothing collected
        return True, None, dt
    m = FAIL_RE.search(r.stdout)
    return False, (m.group(1) if m else "pytest exit %d: %s" % (r.returncode, r.stdout[-300:])), dt


def numerical_test_files(tree):
    return sorted(str(p.relative_to(tree)) for p in (tree / "tests").glob("test_*.py")
                  if str(p.relative_to(tree)) not in EXCLUDED)


def run_mutant(m, tree, journal, timeout, nb_env):
    t0 = time.time()
    path = tree / m.file
    journal.save(path)
    text = path.read_text()
    new = apply_edit(text, m)
    touched = [path]
    stamp = time.time_ns() + 10 ** 9 * 3600        # a modification time no earlier file has
    path.write_text(new)
    os.utime(path, ns=(stamp, stamp))
    if m.file.startswith("derive/"):
        names = generated_from(tree, m.file)
        if not names:
            raise ValueError("%s: no generated module names %s as a source" % (m.id, m.file))
        gpaths = [tree / "generated" / (n + ".py") for n in names]
        before = {}
        for g in gpaths:
            journal.save(g)
            before[g] = g.read_text()
        r = subprocess.run([str(tree / ".venv" / "bin" / "python"), "-c", REGEN] + names,
                           cwd=tree, env=nb_env, text=True, capture_output=True, timeout=timeout)
        if r.returncode != 0:
            return dict(result="error", detail="regeneration failed: " + r.stderr.strip()[-300:],
                        seconds=time.time() - t0, regenerated=names)
        def code(text):                    # the source hash in the header changes anyway
            return "\n".join(l for l in text.splitlines() if not l.startswith("# Derivation source hash"))
        changed = [g for g in gpaths if g.read_text() != before[g]]
        if not [g for g in changed if code(g.read_text()) != code(before[g])]:
            changed = []
        for g in changed:
            os.utime(g, ns=(stamp, stamp))
        if not changed:
            return dict(result="error", detail="no generated module changed (an equivalent "
                        "mutant: fix the list)", seconds=time.time() - t0, regenerated=names)
        touched += changed
    journal.stash_caches(importers_closure(tree, touched))
    env = dict(nb_env)
    env["SYMTOP_GEN_CACHE_DIR"] = tempfile.mkdtemp(prefix="mutate-cores-")
    try:
        first = [f for f in m.first if f.split("::")[0] not in EXCLUDED
                 and (tree / f.split("::")[0]).exists()]
        nodes = [f for f in first if "::" in f]
        files = [f for f in first if "::" not in f]
        rest = [f for f in numerical_test_files(tree) if f not in files]
        ok, stage = True, "first"
        for group in (nodes, files):           # the likely killing tests alone, then their files
            if ok and group:
                ok, node, dt = run_pytest(tree, group, env, timeout - (time.time() - t0))
        if ok:
            left = timeout - (time.time() - t0)
            ok, node, dt = run_pytest(tree, rest, env, left)
            stage = "rest"
    finally:
        shutil.rmtree(env["SYMTOP_GEN_CACHE_DIR"], ignore_errors=True)
    res = ("killed" if ok is False else "survived" if ok else "timeout")
    return dict(result=res, killer=node, stage=stage, seconds=time.time() - t0,
                files=[str(p.relative_to(tree)) for p in touched])


# ------------------------------------------------------------------------------- the table
def write_table(path, rows, meta):
    killed = sum(r["result"] == "killed" for r in rows.values())
    lines = [
        "# Mutation run",
        "",
        "Written by `make mutate` (scripts/mutate.py; the list is scripts/mutants.py).  Each "
        "mutant is one edit -- a sign, a factor, an exponent, swapped arguments -- in derive/ "
        "(the generated modules naming the file regenerated), in generated/ or in the runtime's "
        "formulas; the numerical tests run against it (`pytest -x`, the mutant's likely killers "
        "first), the staleness test and the tests that read no number left out:",
        "",
    ] + ["- `%s` (%s)" % (k, v) for k, v in {**EXCLUDED, **DESELECTED}.items()] + [
        "",
        "%d mutants: %d killed, %d survived, %d timed out, %d errors; %s."
        % (len(rows), killed, sum(r["result"] == "survived" for r in rows.values()),
           sum(r["result"] == "timeout" for r in rows.values()),
           sum(r["result"] == "error" for r in rows.values()), meta),
        "",
        "| mutant | where | mutation | result | killed by | s |",
        "|---|---|---|---|---|---|",
    ]
    order = [m.id for m in MUTANTS]
    for mid in sorted(rows, key=lambda k: order.index(k) if k in order else 10 ** 6):
        r = rows[mid]
        m = next((x for x in MUTANTS if x.id == mid), None)
        where = r.get("where") or (m.file + (":" + m.scope if m and m.scope else "") if m else "")
        what = (r.get("what") or (m.why if m else "")).replace("|", "\\|")
        killer = r.get("killer") or r.get("detail") or ""
        lines.append("| %s | `%s` | %s | %s | %s | %.0f |" % (
            mid, where, what, r["result"], ("`%s`" % killer if killer else "").replace("|", "\\|"),
            r.get("seconds", 0.0)))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")


def read_rows(path):
    rows = {}
    if not path.exists():
        return rows
    for line in path.read_text().splitlines():
        if not line.startswith("| ") or line.startswith("| mutant") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if len(cells) != 6:
            continue
        rows[cells[0]] = dict(where=cells[1].strip("`"), what=cells[2].replace("\\|", "|"),
                              result=cells[3], killer=cells[4].strip("`") or None,
                              seconds=float(cells[5] or 0))
    return rows


# ------------------------------------------------------------------------------- main
def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/mutate.py")
    ap.add_argument("--tree", type=Path, default=DEFAULT_TREE)
    ap.add_argument("--table", type=Path, default=DEFAULT_TABLE)
    ap.add_argument("--only", default="", help="comma-separated mutant ids")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds per mutant")
    ap.add_argument("--merge", action="store_true", help="keep the table's other rows")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--merge-from", type=Path, action="append", default=[],
                    help="add the rows of another table (a run in a second --tree); nothing runs")
    ap.add_argument("--no-baseline", action="store_true",
                    help="skip the unmutated run of every mutant's first test files")
    args = ap.parse_args(argv)
    ids = [m.id for m in MUTANTS]
    assert len(ids) == len(set(ids)), "duplicate mutant ids"
    todo = [m for m in MUTANTS if not args.only or m.id in args.only.split(",")]
    if args.list:
        for m in todo:
            print("%-40s %-45s %s" % (m.id, m.file + (":" + m.scope if m.scope else ""), m.why))
        print(len(todo), "mutants")
        return 0
    tree = args.tree.resolve()
    if args.merge_from:
        rows = read_rows(args.table)
        for other in args.merge_from:
            rows.update(read_rows(other))
        rows = {k: v for k, v in rows.items() if k in ids}     # mutants no longer on the list go
        meta = "merged from %s" % ", ".join([str(args.table)] + [str(o) for o in args.merge_from])
        write_table(args.table, rows, meta)
        print("%d rows written to %s" % (len(rows), args.table))
        return 0
    if Journal.recover(journal_path(tree)):
        print("restored the files of an interrupted mutant", flush=True)
    head = prepare_tree(tree)
    # every edit must apply to the unmutated tree before anything runs
    for m in todo:
        apply_edit((tree / m.file).read_text(), m)
    nb_env = {k: v for k, v in os.environ.items() if not k.startswith("PYTEST")}
    nb_env.pop("NUMBA_CACHE_DIR", None)
    nb_env["PYTHONHASHSEED"] = "0"
    nb_env["PYTHONDONTWRITEBYTECODE"] = "1"
    def on_term(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_term)
    if not args.no_baseline:
        files = numerical_test_files(tree)
        print("baseline (unmutated) run of %d test files ..." % len(files), flush=True)
        env = dict(nb_env, SYMTOP_GEN_CACHE_DIR=str(tree / "build" / "cores"))
        ok, node, dt = run_pytest(tree, files, env, 3 * args.timeout)
        if not ok:
            print("the unmutated tree fails %s: fix that first" % node)
            return 2
        print("baseline passes (%.0f s)" % dt, flush=True)
    rows = read_rows(args.table) if args.merge else {}
    journal = Journal(journal_path(tree))
    stop = {"flag": False}
    t_all = time.time()
    try:
        for i, m in enumerate(todo, 1):
            print("[%d/%d] %s (%s) ..." % (i, len(todo), m.id, m.file), end=" ", flush=True)
            try:
                r = run_mutant(m, tree, journal, args.timeout, nb_env)
            except (ValueError, subprocess.TimeoutExpired) as e:
                r = dict(result="error", detail=str(e)[:300], seconds=0.0)
            finally:
                journal.restore()
            r["where"] = m.file + (":" + m.scope if m.scope else "")
            r["what"] = m.why
            rows[m.id] = r
            print("%s %s (%.0f s)" % (r["result"], r.get("killer") or r.get("detail") or "",
                                      r["seconds"]), flush=True)
            write_table(args.table, rows, "last run %s UTC at %s, %.0f s for %d mutants" % (
                datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
                head[:10], time.time() - t_all, i))
    except KeyboardInterrupt:
        journal.restore()
        stop["flag"] = True
        print("\ninterrupted: files restored", flush=True)
    finally:
        journal.restore()
    surv = [k for k, r in rows.items() if r["result"] != "killed"]
    print("%d mutants, %d not killed%s" % (len(rows), len(surv), (": " + ", ".join(surv)) if surv else ""))
    return 1 if (surv or stop["flag"]) else 0


if __name__ == "__main__":
    sys.exit(main())
