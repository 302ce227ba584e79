"""Compiled cores specialised per right-hand side, written as modules so numba caches them on disk.

numba caches a function on disk only when it is defined in a module file and calls only module
globals; a core built as a closure over ``rhs`` (or exec'd into a dictionary) is recompiled in
every process, which cost ~8 s before the first ``st.simulate`` returned.  So each core
(DOP853's, the Taylor method's, the parallel ensemble's) is kept as a module-level template, and
per specialisation -- per (rhs, events, n_events, n_state) -- a small module is written into an
on-disk cache directory: it imports the user functions by their module and name, sets the
configuration as module globals, and holds the template (and for DOP853 the step kernels copied
from generated/dop853_kernels.py), every function ``@numba.njit(cache=True)``.  The module is
then imported, and numba's own cache (``__pycache__`` beside it, or ``$NUMBA_CACHE_DIR``) keeps
the machine code.

The module's file name is a hash of everything its machine code depends on: its text (templates,
kernels, configuration, the imported names), numba's version, the source of the whole installed
``symtop_gen`` tree (its subpackages, derive/ and generated/ included: ``package_hash``) and the
source files of any callee outside that tree (``_external_sources``).  numba's cache checks only
the file it compiles, not the callees it inlines, so without this a changed rhs or generated file
could silently reuse an old core; with it, any such change gives a new file name.

A function that cannot be imported by module and name (a closure, a function defined in
``__main__`` or inside another function) gets the same module text built in memory and compiled
without the disk cache, as before.

Cache directory: ``$SYMTOP_GEN_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/symtop_gen``, else
``~/.cache/symtop_gen``; a temporary directory if that one cannot be written.

Pruning.  Every edit of the package gives new file names, so old modules pile up (a few hundred
MB over days of development).  A module's modification time is refreshed whenever a process
loads it; whenever a new module is written, modules unused for ``MAX_AGE_DAYS`` (with their
numba cache files in ``__pycache__`` beside them) are removed.  ``symtop cache`` shows the cache
and ``symtop cache --clear`` empties it (:func:`cache_info`, :func:`clear_cache`).
"""
import functools
import hashlib
import importlib.util
import os
import sys
import tempfile
import types
from pathlib import Path

import numba
from numba.core.dispatcher import Dispatcher

__all__ = ["cache_dir", "package_hash", "importable_name", "generated_kernels", "specialise",
           "cache_info", "clear_cache", "prune_cache", "MAX_AGE_DAYS"]

#: modules not loaded for this many days are removed when a new one is written
MAX_AGE_DAYS = 30.0

# the package's source trees (symtop_gen, and derive/ and generated/ wherever they live)
_PACKAGES = ("symtop_gen", "symtop_gen.derive", "symtop_gen.generated")
_MODULE_PREFIX = "_symtop_gen_specialised_"


def cache_dir():
    """The directory specialised modules are written to (created if needed): see the module
    docstring for the order of choices; ``None`` if no directory at all can be written."""
    env = os.environ.get("SYMTOP_GEN_CACHE_DIR")
    if env:
        choice = Path(env)
    else:
        xdg = os.environ.get("XDG_CACHE_HOME")
        choice = (Path(xdg) if xdg else Path.home() / ".cache") / "symtop_gen"
    uid = os.getuid() if hasattr(os, "getuid") else "user"
    for d in (choice, Path(tempfile.gettempdir()) / f"symtop_gen-{uid}"):
        try:
            d.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        if os.access(d, os.W_OK | os.X_OK):
            return d
    return None


def _package_roots():
    roots = []
    for name in _PACKAGES:
        spec = importlib.util.find_spec(name)
        for loc in (spec.submodule_search_locations or []) if spec else []:
            roots.append((name, os.path.realpath(loc)))
    return roots


@functools.lru_cache(maxsize=None)
def _package_files():
    """{path: label} of every .py file of the installed symtop_gen tree (subpackages included;
    a subpackage's folder inside another root is listed under both, harmlessly).  Plain
    strings, not pathlib: this runs in every process before its first core."""
    files = {}
    for name, root in _package_roots():
        for dirpath, dirnames, filenames in os.walk(root):
            dirnames[:] = sorted(d for d in dirnames if d != "__pycache__" and not d.startswith("."))
            rel = os.path.relpath(dirpath, root).replace(os.sep, "/")
            prefix = name + "/" if rel == "." else name + "/" + rel + "/"
            for f in filenames:
                if f.endswith(".py"):
                    files.setdefault(os.path.join(dirpath, f), prefix + f)
    return files


@functools.lru_cache(maxsize=None)
def package_hash():
    """sha256 (hex, 16 digits) of the source of the installed symtop_gen tree: every .py file of
    symtop_gen and its subpackages, derive/ and generated/ included, by label and content.
    Computed once per process, when a core is first specialised (~1 MB read: milliseconds)."""
    h = hashlib.sha256()
    for p, label in sorted(_package_files().items(), key=lambda kv: kv[1]):
        h.update(label.encode())
        h.update(b"\0")
        with open(p, "rb") as f:
            h.update(f.read())
        h.update(b"\0")
    return h.hexdigest()[:16]


def importable_name(fn):
    """``(module, qualname)`` under which ``fn`` (a numba dispatcher) can be imported, or
    ``None`` (a closure, a local function, a function of ``__main__``, a name that is rebound)."""
    py = getattr(fn, "py_func", None)
    if py is None:
        return None
    mod_name, qual = getattr(py, "__module__", None), getattr(py, "__qualname__", "")
    if not mod_name or mod_name == "__main__" or "<" in qual or "." in qual:
        return None
    mod = sys.modules.get(mod_name)
    if mod is None or getattr(mod, qual, None) is not fn:
        return None
    if not mod_name.startswith(_MODULE_PREFIX) and not getattr(mod, "__file__", None):
        return None
    return mod_name, qual


def _callee_dispatchers(fn):
    """numba dispatchers ``fn`` may call through its globals (direct names and attributes of
    module globals), found from its code objects without compiling anything."""
    py = fn.py_func
    names, stack = set(), [py.__code__]
    while stack:
        code = stack.pop()
        names.update(code.co_names)
        stack.extend(c for c in code.co_consts if isinstance(c, types.CodeType))
    g = py.__globals__
    out = []
    for name in names:
        v = g.get(name)
        if isinstance(v, Dispatcher):
            out.append(v)
        elif isinstance(v, types.ModuleType):
            out.extend(a for a in (getattr(v, n, None) for n in names) if isinstance(a, Dispatcher))
    return out


def _external_sources(fns):
    """Source files (path, contents) of the modules ``fns`` and their callees, transitively,
    that lie outside the symtop_gen tree (whose files ``package_hash`` already covers)."""
    inside = set(_package_files())
    seen, files, stack = set(), {}, list(fns)
    while stack:
        fn = stack.pop()
        if id(fn) in seen:
            continue
        seen.add(id(fn))
        mod = sys.modules.get(fn.py_func.__module__)
        f = getattr(mod, "__file__", None)
        if f and not fn.py_func.__module__.startswith(_MODULE_PREFIX):
            p = os.path.realpath(f)
            if p not in inside and p not in files:
                try:
                    with open(p, "rb") as fh:
                        files[p] = fh.read()
                except OSError:
                    files[p] = b"<unreadable>"
        stack.extend(_callee_dispatchers(fn))
    return sorted(files.items())


@functools.lru_cache(maxsize=None)
def generated_kernels():
    """{name: source} of the functions in generated/dop853_kernels.py (decorator included),
    read from the file (``make derive`` writes it; it is not imported)."""
    spec = importlib.util.find_spec("symtop_gen.generated.dop853_kernels")
    text = Path(spec.origin).read_text()
    blocks, cur = {}, None
    for line in text.splitlines():
        if line.startswith("@numba.njit"):
            cur = [line]
        elif cur is not None and not line.startswith((" ", "def ")) and line.strip():
            cur = None
        elif cur is not None:
            if line.startswith("def "):
                blocks[line[4:line.index("(")]] = cur
            cur.append(line)
    return {name: "\n".join(lines).rstrip() + "\n" for name, lines in blocks.items()}


class _NoDiskCache:
    """Stands in for ``numba`` in a specialisation built in memory: the same decorators without
    ``cache=True`` (numba cannot cache code that has no module file)."""

    @staticmethod
    def njit(*args, **kw):
        kw.pop("cache", None)
        return numba.njit(*args, **kw)


def _module_text(kind, prologue, names, consts, body):
    lines = ['"""A %s core specialised by symtop_gen.propagators.specialise (do not edit: it is '
             'rewritten under a new name whenever what it depends on changes)."""' % kind,
             "import math", "", "import numba", "import numpy as np", "", prologue.strip(), ""]
    for alias, (mod, qual) in sorted(names.items()):
        lines.append("from %s import %s as %s" % (mod, qual, alias))
    lines.append("")
    for k, v in consts.items():
        lines.append("%s = %r" % (k, v))
    return "\n".join(lines) + "\n\n" + body


def specialise(kind, prologue, funcs, consts, body):
    """Return a namespace with ``body`` compiled against ``funcs`` and ``consts``.

    kind: a short tag ("dop853", "taylor", "ensemble") for the file name; prologue: import
    lines the body needs; funcs: {global name: numba dispatcher} the body calls (rhs, events,
    ...); consts: {global name: int, float, bool or tuple of ints}; body: source of ``@numba.njit(cache=True)``
    functions.  With every function importable the module is written into ``cache_dir()`` (once)
    and imported, so numba caches it on disk; otherwise it is built in memory without the disk
    cache."""
    names = {alias: importable_name(fn) for alias, fn in funcs.items()}
    where = cache_dir() if all(names.values()) else None
    if where is not None:
        text = _module_text(kind, prologue, names, consts, body)
        h = hashlib.sha256(text.encode())
        for part in (numba.__version__, sys.version.split()[0], package_hash()):
            h.update(b"\0" + part.encode())
        for p, data in _external_sources(funcs.values()):
            h.update(b"\0" + p.encode() + b"\0" + data)
        mod_name = "%s%s_%s" % (_MODULE_PREFIX, kind, h.hexdigest()[:20])
        mod = sys.modules.get(mod_name)
        if mod is not None:
            return mod
        path = where / (mod_name[len(_MODULE_PREFIX):] + ".py")
        try:
            if not path.exists():
                tmp = path.with_name("%s.%d.tmp" % (path.name, os.getpid()))
                tmp.write_text(text)
                os.replace(tmp, path)
                prune_cache(where, keep=(path,))
            else:
                try:
                    os.utime(path)          # in use: not pruned
                except OSError:
                    pass
            spec = importlib.util.spec_from_file_location(mod_name, path)
            mod = importlib.util.module_from_spec(spec)
            sys.modules[mod_name] = mod
            spec.loader.exec_module(mod)
            return mod
        except OSError:
            sys.modules.pop(mod_name, None)
    # in memory: the same text, the functions bound directly, no disk cache
    ns = {"__name__": "%s%s_in_memory" % (_MODULE_PREFIX, kind)}
    exec(compile("import math\nimport numpy as np\n" + prologue, "<specialised %s prologue>" % kind,
                 "exec"), ns)
    ns["numba"] = _NoDiskCache
    ns.update(funcs)
    ns.update(consts)
    exec(compile(body, "<specialised %s core>" % kind, "exec"), ns)
    return types.SimpleNamespace(**{k: v for k, v in ns.items() if not k.startswith("__")})


def _module_files(where):
    """(module path, [its numba cache files]) for every specialised module in ``where``."""
    where = Path(where)
    pyc = where / "__pycache__"
    out = []
    for p in sorted(where.glob("*.py")):
        extra = sorted(pyc.glob(p.stem + ".*")) if pyc.is_dir() else []
        out.append((p, extra))
    return out


def _remove(paths):
    n = 0
    for p in paths:
        try:
            n += p.stat().st_size
            p.unlink()
        except OSError:
            pass
    return n


def prune_cache(where=None, max_age_days=None, keep=(), now=None):
    """Remove the specialised modules of ``where`` (default :func:`cache_dir`) not loaded for
    ``max_age_days`` (default :data:`MAX_AGE_DAYS`), with their numba cache files; leftover
    temporary files of interrupted writes too.  Best effort (a file another process removed
    first is skipped).  Returns (modules removed, bytes freed)."""
    import time
    where = cache_dir() if where is None else Path(where)
    if where is None or not Path(where).is_dir():
        return 0, 0
    age = MAX_AGE_DAYS if max_age_days is None else float(max_age_days)
    if not age >= 0:
        raise ValueError(f"max_age_days must be >= 0, got {max_age_days!r}")
    limit = (time.time() if now is None else now) - age * 86400.0
    keep = {Path(k) for k in keep}
    n_mod, freed = 0, 0
    for p, extra in _module_files(where):
        try:
            old = p.stat().st_mtime < limit
        except OSError:
            continue
        if old and p not in keep:
            freed += _remove(extra + [p])
            n_mod += 1
    for t in Path(where).glob("*.tmp"):
        try:
            if t.stat().st_mtime < limit:
                freed += _remove([t])
        except OSError:
            pass
    return n_mod, freed


def cache_info(where=None):
    """{"dir", "modules", "bytes"} of the specialisation cache (numba's files beside the modules
    included; with ``$NUMBA_CACHE_DIR`` set numba keeps its machine code there instead)."""
    where = cache_dir() if where is None else Path(where)
    if where is None or not Path(where).is_dir():
        return {"dir": None if where is None else str(where), "modules": 0, "bytes": 0}
    mods = _module_files(where)
    size = 0
    for p, extra in mods:
        for q in [p] + extra:
            try:
                size += q.stat().st_size
            except OSError:
                pass
    return {"dir": str(where), "modules": len(mods), "bytes": size}


def clear_cache(where=None):
    """Remove every specialised module of the cache and its numba cache files; the next run
    of each core compiles it again (about 10 s).  Returns (modules removed, bytes freed)."""
    where = cache_dir() if where is None else Path(where)
    if where is None or not Path(where).is_dir():
        return 0, 0
    n_mod, freed = 0, 0
    for p, extra in _module_files(where):
        freed += _remove(extra + [p])
        n_mod += 1
    return n_mod, freed
