"""Emit numba functions from SymPy expressions (used by ``python -m symtop_gen.derive``).

In the manner of PyDy's ``codegen/matrix_generator.py``: one common-subexpression pass over all
outputs of a function together, a printer that prints every input symbol as an array element,
and outputs written into a preallocated array.  Functions with a single scalar output may
return it instead.  The output is byte-deterministic for a given expression (no timestamps; run
under a fixed PYTHONHASHSEED).
"""
import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter


class ArrayArgPrinter(PythonCodePrinter):
    """Prints input symbols as ``arg[i]`` and math with the ``math`` module (numba-friendly)."""

    def __init__(self, symbol_map, settings=None):
        super().__init__(settings or {"fully_qualified_modules": True, "standard": "python3"})
        self._map = symbol_map

    def _print_Symbol(self, expr):
        if expr in self._map:
            return self._map[expr]
        return super()._print_Symbol(expr)

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        if exp.is_Integer and 1 < int(exp) <= 4:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"] + 1)
            return "*".join([b] * int(exp))
        if exp == -1:
            return "1.0/" + self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Pow"])
        if exp.is_Integer and -4 <= int(exp) < -1:
            b = self.parenthesize(base, sp.printing.precedence.PRECEDENCE["Mul"] + 1)
            return "1.0/(" + "*".join([b] * (-int(exp))) + ")"
        if exp == sp.Rational(1, 2):
            return "math.sqrt(%s)" % self._print(base)
        return super()._print_Pow(expr, rational=rational)

    def _print_Mul(self, expr):
        # A lone denominator b**k (k = 2..4) is printed as the product b*b...; it needs
        # parentheses: a/(b*b), not a/b*b (correct output is unchanged).
        s = super()._print_Mul(expr)
        for f in sp.Mul.make_args(expr):
            if f.is_Pow and f.exp.is_Integer and -4 <= int(f.exp) < -1:
                den = self._print(sp.Pow(f.base, -f.exp))
                if s.endswith("/" + den):
                    s = s[:-len(den)] + "(" + den + ")"
        return s

    def _print_Rational(self, expr):
        return "(%d.0/%d.0)" % (expr.p, expr.q)

    def _print_Integer(self, expr):
        return "%d.0" % int(expr)

    def _print_Float(self, expr):
        return repr(float(expr))


@dataclass
class Function:
    """A function to emit: name, docstring, inputs (name, symbols or a scalar symbol), outputs."""
    name: str
    doc: str
    inputs: list
    outputs: list
    scalar: bool = False
    op_count: int = field(default=0, init=False)


def _symbol_map(inputs):
    m = {}
    for argname, syms in inputs:
        if isinstance(syms, sp.Symbol):
            m[syms] = argname
        else:
            for i, s in enumerate(syms):
                if s is not None:
                    m[s] = "%s[%d]" % (argname, i)
    return m


def render_function(fn: Function):
    """Source of one ``@numba.njit(cache=True)`` function; sets fn.op_count."""
    exprs = [sp.sympify(e) for e in fn.outputs]
    smap = _symbol_map(fn.inputs)
    free = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
    missing = free - set(smap)
    if missing:
        raise ValueError("%s: output depends on symbols not among its inputs: %s"
                         % (fn.name, sorted(map(str, missing))))
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_x"), order="canonical")
    fn.op_count = int(sum(sp.count_ops(v) for _, v in repl) + sum(sp.count_ops(e) for e in reduced))
    printer = ArrayArgPrinter(smap)
    args = [a for a, _ in fn.inputs] + ([] if fn.scalar else ["out"])
    lines = ["@numba.njit(cache=True, fastmath=False, error_model='numpy')",
             "def %s(%s):" % (fn.name, ", ".join(args)),
             '    """%s\n\n    Operation count after CSE: %d.\n    """' % (fn.doc.strip(), fn.op_count)]
    for s, v in repl:
        lines.append("    %s = %s" % (s, printer.doprint(v)))
    if fn.scalar:
        assert len(reduced) == 1
        lines.append("    return %s" % printer.doprint(reduced[0]))
    else:
        for i, e in enumerate(reduced):
            lines.append("    out[%d] = %s" % (i, printer.doprint(e)))
    return "\n".join(lines) + "\n"


def source_hash(sources):
    """sha256 over the given (label, path) source files: their labels (repository paths) and
    contents, independent of where the checkout or installation lives."""
    h = hashlib.sha256()
    for label, p in sorted(sources):
        h.update(label.encode())
        h.update(b"\0")
        h.update(Path(p).read_bytes())
    return h.hexdigest()[:16]


def render_module(doc, functions, sources, constants=None):
    """A whole generated module: header, imports, constants, functions."""
    # an item with its own ``render()`` (returning source and setting ``op_count``) is emitted
    # as it renders itself, e.g. derive/taylor.py's recurrence kernels
    bodies = [f.render() if hasattr(f, "render") else render_function(f) for f in functions]
    total = sum(f.op_count for f in functions)
    rel = sorted(label for label, _ in sources)
    header = [
        "# GENERATED FILE -- DO NOT EDIT.",
        "# Produced by `make derive` (python -m symtop_gen.derive) from: " + ", ".join(rel),
        "# SymPy %s; total operation count after CSE: %d" % (sp.__version__, total),
        "# Derivation source hash: %s" % source_hash(sources),
        '"""%s"""' % doc.strip(),
        "import math",
        "",
        "import numba",
        "",
    ]
    for name, value in (constants or {}).items():
        header.append("%s = %r" % (name, value))
    if constants:
        header.append("")
    return "\n".join(header) + "\n\n" + "\n\n".join(bodies)
