"""Taylor-mode recurrences of the scaled right-hand side (memo eqs. (18), (51)-(54) in the
scaled state of derive/scaled_state.py; beyond the memo).

A Taylor integrator needs the normalized derivatives x^[k] = x^(k)/k! of the solution at the
start of each step.  They follow from the right-hand side f by automatic differentiation: write
f as a sequence of elementary operations, each of which has a recurrence giving its k-th
coefficient from lower ones, and use x^[k+1] = f^[k] / (k+1).  Here the sequence is built from
the six SymPy expressions generated rhs_scaled emits (derive.emit_scaled_state.scaled_rhs_outputs,
the fused, psi-free accelerations of derive.codegen.fused_accelerations in the scaled state):

1. ``taylor_form``: an exact algebraic rewrite (each step checked: ``check_rewrite``):
   sin/cos of theta and of phi = v + W_phi t become atoms, v' + W_phi and u' + W_psi become the
   plain rates, each acceleration is brought over its monomial denominator, its numerator is
   reduced modulo sin^2 + cos^2 = 1 and written in Horner form; psi'' is written as
   -cos(theta) phi'' + R with R = psi'' + cos(theta) phi'' simplified by SymPy (the axial
   integral, memo eq. (20): d/dt (psi' + phi' cos theta) = K_z / I_z = 0), so that psi'' reuses
   phi''.
2. one ``sympy.cse`` pass over the rewritten outputs;
3. ``decompose``: elementary operations in topological order (hash-consed, so a repeated
   subexpression is computed once):

   ======== =================================== =========================================
   kind     value                               coefficient k (k >= 1)
   ======== =================================== =========================================
   const    parameter-only expression           computed once per step (a scalar)
   time     t0 + tau                            1 at k = 1, else 0
   lin      c0 + sum c_i a_i (c constants)      sum c_i a_i^[k]                  O(1)
   mul      a b                                 sum_{j=0..k} a^[j] b^[k-j]       (Cauchy)
   sq       a^2                                 symmetric Cauchy sum (half of mul)
   div      a / b                               (a^[k] - sum_{j=1..k} b^[j] q^[k-j]) / b^[0]
   sincos   (sin a, cos a)                      s^[k] = sum_{j=1..k} j a^[j] c^[k-j] / k,
                                                c^[k] = -sum_{j=1..k} j a^[j] s^[k-j] / k
   sqrt     sqrt(a)                             (a^[k] - sum_{j=1..k-1} s^[j] s^[k-j]) / (2 s^[0])
   asin     asin(a), b = sqrt(1 - a^2)          from w' b = a':
                                                (a^[k] - sum_{j=1..k-1} j w^[j] b^[k-j] / k) / b^[0]
   atan     atan(a), b = 1 + a^2                the same recurrence
   ======== =================================== =========================================

   (integer powers are products and squares, half-integer ones powers of a ``sqrt``; a quotient
   by a monomial is one ``div``; acos(a) = pi/2 - asin(a) is a ``lin`` of an ``asin``.  sqrt and
   the inverse functions serve the partly lit torque, derive/taylor_partly_lit.py.)

``module_taylor_scaled`` emits the recurrences as one numba kernel (generated/taylor_scaled.py):
an outer loop over the order, straight-line code per operation, inner loops only for the
Cauchy-type sums, every series a row of one preallocated array (contiguous in k).
"""
from functools import lru_cache

import sympy as sp

from symtop_gen.derive import symbols as S
from symtop_gen.derive.codegen import _src
from symtop_gen.derive.emit_scaled_state import SCALED_PARAM_NAMES, SCALED_PARAMS, scaled_rhs_outputs
from symtop_gen.derive.scaled_state import MEAN_RATES, SCALED_STATE

N_STATE = len(SCALED_STATE)
# the kernels emitted: name -> (parameter values substituted, what it is for).  The second is
# the general one with p_hat along the reference Z axis (p_X = p_Y = 0: the Sun-line frame's
# p_hat = (0, 0, -1)); there phi drops out of the torque and the equations are autonomous.
VARIANTS = {
    "taylor_scaled": ((), "any p_hat"),
    "taylor_scaled_z": (((S.p_X, 0), (S.p_Y, 0)), "p_hat along the reference Z axis "
                        "(p_X = p_Y = 0, e.g. the Sun-line frame's (0, 0, -1)); p[2], p[3] are "
                        "not read"),
}


def outputs(variant):
    """rhs_scaled's six expressions with the variant's parameter values substituted."""
    sub = dict(VARIANTS[variant][0])
    return [sp.sympify(e).xreplace(sub) for e in scaled_rhs_outputs()]


# ---------------------------------------------------------------------------------------------
# 1. the exact rewrite
# ---------------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def _atoms():
    """The trigonometric atoms of the scaled RHS and the plain rates, as Dummies."""
    v, th, u, dv, dth, du = SCALED_STATE
    W_phi, W_psi = MEAN_RATES
    arg = W_phi * S.t + v
    st, ct, sa, ca, wphi, wpsi = (sp.Dummy(n, real=True) for n in
                                  ("s_theta", "c_theta", "s_phi", "c_phi", "w_phi", "w_psi"))
    fwd = {sp.sin(th): st, sp.cos(th): ct, sp.sin(arg): sa, sp.cos(arg): ca}
    rates = {dv: wphi - W_phi, du: wpsi - W_psi}
    back = {st: sp.sin(th), ct: sp.cos(th), sa: sp.sin(arg), ca: sp.cos(arg),
            wphi: dv + W_phi, wpsi: du + W_psi}
    return fwd, rates, back, (st, ct), (sa, ca), (wphi, wpsi)


def _reduce(num, st, ct):
    """num modulo sin^2 + cos^2 = 1 (powers of sin(theta) above 1 eliminated)."""
    return sp.expand(sp.rem(sp.expand(num), st ** 2 + ct ** 2 - 1, st))


def _rate_split(num, rates):
    """num = (part with the rates) + (rate-free part), as polynomials in the rates."""
    poly = sp.Poly(num, *rates)
    free = poly.coeff_monomial((0,) * len(rates))
    return sp.expand(num - free), free


def _series_cost(e, state=SCALED_STATE, params=SCALED_PARAMS):
    """Cauchy-type operations (products, quotients, sin/cos pairs) of e decomposed alone."""
    d = Decomposition(state, S.t, params)
    d.handle(e)
    c = d.counts()
    return (sum(c.get(k, 0) for k in ("mul", "sq", "div")) + 2 * c.get("sincos", 0),
            sp.count_ops(e))


def _compact(num, den, st, ct, rates, back=None, state=SCALED_STATE, params=SCALED_PARAMS):
    """The cheapest (fewest Cauchy-type operations) of a few exact forms of num/den: num's
    rate part and rate-free part each factored, as is or reduced modulo sin^2 + cos^2 = 1
    (either power eliminated), their common factors pulled out or not; or the whole fraction
    so (which cancels common factors)."""
    cands = []
    reds = (lambda x: x, lambda x: _reduce(x, st, ct), lambda x: _reduce(x, ct, st))
    rate_part, free = _rate_split(num, rates)
    pieces = []
    for part in (rate_part, free):
        forms = [sp.factor(r(part)) for r in reds]
        pieces.append(min(forms, key=sp.count_ops))
    cands.append((pieces[0] + pieces[1]) / sp.factor(den))
    cands.append(sp.factor_terms(pieces[0] + pieces[1]) / sp.factor(den))
    for r in reds:
        cands.append(sp.factor(r(num) / den))
    back = _atoms()[2] if back is None else back
    return min(cands, key=lambda e: _series_cost(e.xreplace(back), state, params))


def rewrite(exprs, state=SCALED_STATE, params=SCALED_PARAMS, angles=(), spin_rate=True):
    """(phi_dd symbol, expressions): a detrended RHS rewritten exactly for the Taylor
    decomposition.  exprs: d/dt of state = (v, theta, u, v', theta', u', extra...), the first
    six on the scaled state of derive/scaled_state.py, any further ones (auxiliary states, e.g.
    an orbit's anomaly) kept as they are; ``angles``: auxiliary states that enter only through
    their sin and cos (atoms while rewriting).  psi'' is written as -cos(theta) phi'' + R with
    R = psi'' + cos(theta) phi'' simplified by SymPy; phi_dd stands for expression 3.
    ``spin_rate=False``: the state has no u' (psi' is an expression of the others, e.g. by the
    axial integral): exprs = (v', theta', u', v'', theta'', extra...), two accelerations."""
    fwd, rates, back, (st, ct), (sa, ca), (wphi, wpsi) = _atoms()
    fwd, back = dict(fwd), dict(back)
    for x in angles:
        s_, c_ = sp.Dummy(f"s_{x}", real=True), sp.Dummy(f"c_{x}", real=True)
        fwd.update({sp.sin(x): s_, sp.cos(x): c_})
        back.update({s_: sp.sin(x), c_: sp.cos(x)})
    dth = SCALED_STATE[4]
    n_acc = 3 if spin_rate else 2
    acc = [sp.expand(e.xreplace(fwd).xreplace(rates)) for e in exprs[3:3 + n_acc]]
    left = set().union(*(a.free_symbols for a in acc)) & (set(state) - {dth} | {S.t})
    if left:
        raise AssertionError(f"atoms not captured: {left}")
    kw = dict(back=back, state=state, params=params)
    out = []
    for e in acc[:2]:
        n, d = sp.fraction(sp.together(e))
        out.append(_compact(sp.expand(n), d, st, ct, (dth, wphi, wpsi), **kw))
    phi_dd = sp.Symbol("phi_dd", real=True)
    if spin_rate:
        # psi'' = -cos(theta) phi'' + R, R from SymPy (K_z = 0: the axial integral, memo eq. 20)
        n, d = sp.fraction(sp.together(acc[2] + ct * acc[0]))
        R = _compact(sp.expand(n), d, st, ct, (dth, wphi, wpsi), **kw)
        out.append(-ct * phi_dd + R)
    out = [e.xreplace(back) for e in out]
    return phi_dd, list(exprs[:3]) + out + list(exprs[3 + n_acc:])


@lru_cache(maxsize=None)
def taylor_form(variant="taylor_scaled"):
    """(phi_dd symbol, [6 expressions]): the scaled RHS rewritten exactly for the Taylor
    decomposition (memo eqs. 18, 51-54; psi'' via the axial integral, memo eq. 20).  The
    expressions are in t, SCALED_STATE, SCALED_PARAMS and the symbol phi_dd, which stands for
    expression 3 (v'' = phi'')."""
    return rewrite(outputs(variant))


def rewrite_residuals(phi_dd, new, old):
    """Each rewritten output against the original (True: equal exactly, mod sin^2 + cos^2 = 1,
    derive.verify.trig_poly_zero)."""
    from symtop_gen.derive.verify import trig_poly_zero
    new = [e.xreplace({phi_dd: new[3]}) for e in new]
    v = SCALED_STATE[0]
    a = sp.Symbol("a_phi", real=True)     # phi = v + W_phi t as one angle for the trig test
    sub = {v: a - MEAN_RATES[0] * S.t}
    return [trig_poly_zero(sp.together(sp.expand(n - o).xreplace(sub))) for n, o in zip(new, old)]


def check_rewrite(variant="taylor_scaled"):
    """True when every rewritten output equals rhs_scaled's (exactly, mod sin^2 + cos^2 = 1)."""
    res = rewrite_residuals(*taylor_form(variant), outputs(variant))
    return res == [True] * 6, res


# ---------------------------------------------------------------------------------------------
# 2-3. CSE and the elementary operations
# ---------------------------------------------------------------------------------------------
class Decomposition:
    """Elementary operations of a set of expressions in topological order.

    ``nodes[i] = (kind, args)``; rows of the coefficient array: the state first (row i = state
    component i), then one row per series node (sincos: two rows).  Constants are scalars."""

    def __init__(self, state, t, params):
        self.state = tuple(state)
        self.t = t
        self.params = set(params)
        self.nodes = []          # (kind, args, rows)
        self.key = {}            # hash-consing
        self.consts = []         # parameter-only expressions, in order
        self.const_key = {}
        self.n_rows = len(self.state)
        self.symmap = {}         # CSE symbols -> handle
        self.const_syms = {}     # CSE symbols of parameter-only subexpressions -> expression
        for i, s in enumerate(self.state):
            self.symmap[s] = ("row", i)

    # handles: ("row", r) a series row, ("const", j) a constant, ("zero",)
    def const(self, e):
        e = sp.sympify(e).xreplace(self.const_syms)
        if e == 0:
            return ("zero",)
        if e not in self.const_key:
            self.const_key[e] = len(self.consts)
            self.consts.append(e)
        return ("const", self.const_key[e])

    def _new(self, kind, args, n_rows=1):
        k = (kind, args)
        if k in self.key:
            return self.key[k]
        rows = tuple(range(self.n_rows, self.n_rows + n_rows))
        self.n_rows += n_rows
        self.nodes.append((kind, args, rows))
        h = tuple(("row", r) for r in rows)
        self.key[k] = h[0] if n_rows == 1 else h
        return self.key[k]

    def is_const(self, e):
        return not (e.free_symbols - self.params - set(self.const_syms))

    def time(self):
        return self._new("time", ())

    def handle(self, e):
        """The handle of expression e (series row, constant or zero)."""
        e = sp.sympify(e)
        if self.is_const(e):
            return self.const(e)
        if e in self.symmap:
            return self.symmap[e]
        if e == self.t:
            return self.time()
        if e.is_Add:
            return self._add(e)
        if e.is_Mul:
            return self._mul(e)
        if e.is_Pow:
            b, n = e.as_base_exp()
            if n.is_Integer or (n.is_Rational and n.q == 2):
                return self._mul(e)
            raise NotImplementedError(f"power {e}")
        if isinstance(e, (sp.sin, sp.cos)):
            s, c = self._new("sincos", (self.handle(e.args[0]),), 2)
            return s if isinstance(e, sp.sin) else c
        if isinstance(e, (sp.asin, sp.acos)):
            a = self.handle(e.args[0])
            # w = asin(a): w' sqrt(1 - a^2) = a'; acos(a) = pi/2 - asin(a)
            w = self._new("asin", (a, self.sqrt(self.lin(self.const(1), [(-1, self.product(a, a))]))))
            return w if isinstance(e, sp.asin) else self.lin(self.const(sp.pi / 2), [(-1, w)])
        if isinstance(e, sp.atan):
            a = self.handle(e.args[0])
            # w = atan(a): w' (1 + a^2) = a'
            return self._new("atan", (a, self.lin(self.const(1), [(1, self.product(a, a))])))
        raise NotImplementedError(f"no recurrence for {e.func}: {e}")

    def _split(self, e):
        """e = coefficient (constant expression) * series part."""
        c, rest = [], []
        for f in sp.Mul.make_args(e):
            (c if self.is_const(f) else rest).append(f)
        return sp.Mul(*c), sp.Mul(*rest)

    def lin(self, c0, terms):
        """c0 + sum c h over (c, h) with h series handles."""
        terms = [(c, h) for c, h in terms if h != ("zero",) and c != 0]
        if c0 == ("zero",) and len(terms) == 1 and terms[0][0] == 1:
            return terms[0][1]
        if not terms:
            return c0
        args = (c0, tuple(sorted(((self.const(c), h) for c, h in terms), key=repr)))
        return self._new("lin", args)

    def _add(self, e):
        c0 = sp.Integer(0)
        groups = {}
        for term in sp.Add.make_args(e):
            if self.is_const(term):
                c0 += term
                continue
            c, rest = self._split(term)
            h = self.handle(rest)
            groups[h] = groups.get(h, 0) + c
        return self.lin(self.const(c0), [(c, h) for h, c in groups.items()])

    def product(self, a, b):
        if a == ("zero",) or b == ("zero",):
            return ("zero",)
        if a[0] == "const" or b[0] == "const":
            if a[0] == "const" and b[0] == "const":
                return self.const(self.consts[a[1]] * self.consts[b[1]])
            c, h = (a, b) if a[0] == "const" else (b, a)
            return self.lin(("zero",), [(self.consts[c[1]], h)])
        if a == b:
            return self._new("sq", (a,))
        a, b = sorted((a, b), key=repr)
        return self._new("mul", (a, b))

    def sqrt(self, h):
        """sqrt(h) of a series handle h."""
        if h[0] == "const":
            return self.const(sp.sqrt(self.consts[h[1]]))
        if h == ("zero",):
            return h
        return self._new("sqrt", (h,))

    def power(self, h, n):
        """h^n, n >= 1, by squaring."""
        if n == 1:
            return h
        half = self.power(h, n // 2)
        sq = self.product(half, half)
        return self.product(sq, h) if n % 2 else sq

    def _mul(self, e):
        c, rest = self._split(e)
        num, den = [], []
        for f in sp.Mul.make_args(rest):
            b, n = f.as_base_exp()
            if n.is_Integer:
                (num if n > 0 else den).append((self.handle(b), abs(int(n))))
            elif n.is_Rational and n.q == 2:      # b^(m/2) = sqrt(b)^m
                (num if n > 0 else den).append((self.sqrt(self.handle(b)), abs(int(n.p))))
            else:
                raise NotImplementedError(f"power {f}")

        def prod(fs):
            hs = [self.power(h, n) for h, n in sorted(fs, key=repr)]
            while len(hs) > 1:
                # reuse a product that already exists, else multiply the first two
                pair = next(((i, j) for i in range(len(hs)) for j in range(i + 1, len(hs))
                             if ("mul", tuple(sorted((hs[i], hs[j]), key=repr))) in self.key
                             or (hs[i] == hs[j] and ("sq", (hs[i],)) in self.key)), (0, 1))
                i, j = pair
                p = self.product(hs[i], hs[j])
                hs = [h for m, h in enumerate(hs) if m not in (i, j)] + [p]
            return hs[0] if hs else None

        top = prod(num)
        if den:
            bot = prod(den)
            top = self._new("div", (top if top is not None else self.const(1), bot))
        return self.lin(("zero",), [(c, top)]) if c != 1 else top

    def run(self, defs, outputs):
        """defs: [(symbol, expr)] in order (CSE output); outputs: expressions of the state's
        derivatives.  Returns the handles of the outputs."""
        for s, e in defs:
            if self.is_const(e):
                self.const_syms[s] = sp.sympify(e).xreplace(self.const_syms)
            else:
                self.symmap[s] = self.handle(e)
        return [self.handle(e) for e in outputs]

    def counts(self):
        out = {}
        for kind, _, _ in self.nodes:
            out[kind] = out.get(kind, 0) + 1
        return out


@lru_cache(maxsize=None)
def decomposition(variant="taylor_scaled"):
    """(Decomposition, output handles) of the scaled RHS: one CSE pass over taylor_form()'s
    outputs (phi_dd shared), then the elementary operations."""
    return decompose(*taylor_form(variant))


def decompose(phi_dd, outs, state=SCALED_STATE, params=SCALED_PARAMS, aux=()):
    """(Decomposition, output handles) of rewritten outputs (``rewrite``): one CSE pass
    (phi_dd shared), then the elementary operations.  ``aux``: (symbol, expression) pairs of
    series the outputs use by name (e.g. an orbit's lambda'(nu)), decomposed first."""
    d = Decomposition(state, S.t, params)
    if aux:
        arepl, ared = sp.cse([e for _, e in aux], symbols=sp.numbered_symbols("_a"),
                             order="canonical")
        d.run(list(arepl) + [(s, e) for (s, _), e in zip(aux, ared)], [])
    repl, red = sp.cse(outs, symbols=sp.numbered_symbols("_w"), order="canonical")
    # phi_dd is output 3 itself: define it from the reduced output before the rest uses it
    d.run(repl, [])
    h3 = d.handle(red[3])
    d.symmap[phi_dd] = h3
    hs = d.run([], red)
    return d, hs


# ---------------------------------------------------------------------------------------------
# emission
# ---------------------------------------------------------------------------------------------
class TaylorKernel:
    """A generated item that renders itself (symtop_gen.emitter.render_module): the numba
    kernel filling C[:, 0..order] with the normalized Taylor coefficients.

    Default: the scaled RHS's variant ``variant`` (VARIANTS).  Another model passes
    ``decomposed`` (a callable returning ``decompose``'s answer), its ``state`` and ``params``
    symbols and ``doc`` (the docstring's first sentence, up to the semicolon)."""

    def __init__(self, variant, decomposed=None, state=SCALED_STATE, params=SCALED_PARAMS,
                 doc=None):
        self.name = variant
        self.op_count = 0
        self.n_rows = 0
        self.counts = {}
        self.decomposed = decomposed or (lambda: decomposition(variant))
        self.state, self.params = tuple(state), tuple(params)
        self.doc = doc or ("memo eqs. (18), (51)-(54) in the scaled state (beyond the memo): the "
                           "normalized Taylor coefficients C[i, k] = x_i^(k)(t)/k!, k = 0..order, "
                           "of the state x = (v, theta, u, v', theta', u') at y, time t, p = "
                           f"SCALED_PARAMS; {VARIANTS[variant][1]}")

    def render(self):
        from symtop_gen.codegen.emitter import ArrayArgPrinter, _symbol_map
        d, outs = self.decomposed()
        N_STATE = len(self.state)
        self.n_rows = d.n_rows
        smap = _symbol_map([("t", S.t), ("y", self.state), ("p", self.params)])
        pr = ArrayArgPrinter(smap)
        # constants: one CSE pass of their own, computed once per call
        crepl, cred = sp.cse(d.consts, symbols=sp.numbered_symbols("_k"), order="canonical")
        const_ops = int(sum(sp.count_ops(v) for _, v in crepl) + sum(sp.count_ops(e) for e in cred))
        counts = d.counts()
        self.counts = counts
        series_ops = sum(n for k, n in counts.items() if k != "time")
        self.op_count = const_ops + series_ops

        rows_used = sorted(set(range(N_STATE)) | {r for _, _, rs in d.nodes for r in rs})

        def val(h, k):
            """source of handle h's coefficient k (k an int or the loop variable 'k')."""
            if h[0] == "zero":
                return "0.0"
            if h[0] == "const":
                return f"_c{h[1]}" if k == 0 else "0.0"
            return f"R{h[1]}[{k}]"

        def series(h):
            return h[0] == "row"

        # j a^[j] of a sin/cos argument a: a's derivative row at j - 1 when a is a state
        # component whose derivative is itself a series row (theta' = dtheta), else j a^[j]
        deriv = {("row", i): h for i, h in enumerate(outs) if series(h)}

        def jterm(a, j):
            if a in deriv and deriv[a][1] < N_STATE:
                return f"R{deriv[a][1]}[{j} - 1]"
            return f"{j}*R{a[1]}[{j}]"

        def lin_code(args, row, k):
            c0, terms = args
            parts = []
            for c, h in terms:
                if not series(h) and k != 0:
                    continue
                cs = "" if d.consts[c[1]] == 1 else f"_c{c[1]}*"
                parts.append(cs + val(h, k))
            if k == 0 and c0 != ("zero",):
                parts.append(val(c0, 0))
            return f"R{row}[{k}] = " + (" + ".join(parts) if parts else "0.0")

        def order0(node):
            kind, args, rows = node
            r = rows[0]
            if kind == "time":
                return []
            if kind == "lin":
                return ["    " + lin_code(args, r, 0)]
            if kind in ("mul", "sq"):
                return [f"    R{r}[0] = {val(args[0], 0)}*{val(args[-1], 0)}"]
            if kind == "div":
                a, b = args
                return [f"    _i{r} = 1.0/R{b[1]}[0]",
                        f"    R{r}[0] = {val(a, 0)}*_i{r}"]
            if kind == "sincos":
                s_, c_ = rows
                return [f"    R{s_}[0] = math.sin({val(args[0], 0)})",
                        f"    R{c_}[0] = math.cos({val(args[0], 0)})"]
            if kind == "sqrt":
                return [f"    R{r}[0] = math.sqrt({val(args[0], 0)})",
                        f"    _i{r} = 0.5/R{r}[0]"]
            if kind in ("asin", "atan"):
                a, b = args
                return [f"    R{r}[0] = math.{kind}({val(a, 0)})",
                        f"    _i{r} = 1.0/R{b[1]}[0]"]
            raise AssertionError(kind)

        # order k >= 1: operations scheduled by level (an operation's level is one more than
        # its operands'), the Cauchy-type sums of one level fused into one loop each
        # (a linear combination has its operands' level and is emitted after that level's
        # sums, so it costs no level of its own)
        level = {("row", i): 0 for i in range(N_STATE)}
        for kind, args, rows in d.nodes:
            ops = [h for _, h in args[1]] + [args[0]] if kind == "lin" else list(args)
            lv = max([level.get(h, 0) for h in ops if h[0] == "row"] + [0])
            if kind != "lin":
                lv += 1
            for r in rows:
                level[("row", r)] = lv

        def orderk():
            ind = "        "
            L = []
            for lv in sorted({level[("row", rows[0])] for _, _, rows in d.nodes}):
                group = [n for n in d.nodes if level[("row", n[2][0])] == lv]
                muls = [n for n in group if n[0] == "mul"]
                sqs = [n for n in group if n[0] == "sq"]
                rec = [n for n in group if n[0] in ("div", "sincos")]
                for _, (a,), (r,) in sqs:
                    L += [ind + f"a{r} = 0.0",
                          ind + "for j in range((k + 1)//2):",
                          ind + f"    a{r} += R{a[1]}[j]*R{a[1]}[k - j]",
                          ind + f"a{r} = 2.0*a{r}",
                          ind + "if k % 2 == 0:",
                          ind + f"    a{r} += R{a[1]}[k//2]*R{a[1]}[k//2]",
                          ind + f"R{r}[k] = a{r}"]
                if muls or rec:
                    # one loop over j = 1..k; a product's j = 0 term starts its sum
                    for kind, args, rows in muls + rec:
                        if kind == "mul":
                            a, b = args
                            L.append(ind + f"a{rows[0]} = R{a[1]}[0]*R{b[1]}[k]")
                        elif kind == "div":
                            a = args[0]
                            L.append(ind + f"a{rows[0]} = " + (f"R{a[1]}[k]" if series(a) else "0.0"))
                        else:
                            L += [ind + f"a{rows[0]} = 0.0", ind + f"a{rows[1]} = 0.0"]
                    L.append(ind + "for j in range(1, k + 1):")
                    for kind, args, rows in muls + rec:
                        if kind == "mul":
                            a, b = args
                            L.append(ind + f"    a{rows[0]} += R{a[1]}[j]*R{b[1]}[k - j]")
                        elif kind == "div":
                            L.append(ind + f"    a{rows[0]} -= R{args[1][1]}[j]*R{rows[0]}[k - j]")
                        else:
                            s_, c_ = rows
                            L += [ind + f"    ja{s_} = {jterm(args[0], 'j')}",
                                  ind + f"    a{s_} += ja{s_}*R{c_}[k - j]",
                                  ind + f"    a{c_} -= ja{s_}*R{s_}[k - j]"]
                    for kind, args, rows in muls + rec:
                        if kind == "mul":
                            L.append(ind + f"R{rows[0]}[k] = a{rows[0]}")
                        elif kind == "div":
                            L.append(ind + f"R{rows[0]}[k] = a{rows[0]}*_i{rows[0]}")
                        else:
                            L += [ind + f"R{rows[0]}[k] = a{rows[0]}*rk",
                                  ind + f"R{rows[1]}[k] = a{rows[1]}*rk"]
                # sqrt and the inverse functions: sums over j = 1..k-1 of their own series
                for kind, args, rows in group:
                    r = rows[0]
                    if kind == "sqrt":
                        # s = sqrt(a): s^[k] = (a^[k] - sum_{j=1..k-1} s^[j] s^[k-j]) / (2 s^[0])
                        L += [ind + f"a{r} = R{args[0][1]}[k]",
                              ind + "for j in range(1, k):",
                              ind + f"    a{r} -= R{r}[j]*R{r}[k - j]",
                              ind + f"R{r}[k] = a{r}*_i{r}"]
                    elif kind in ("asin", "atan"):
                        # w' b = a': w^[k] = (a^[k] - sum_{j=1..k-1} j w^[j] b^[k-j] / k) / b^[0]
                        a, b = args
                        L += [ind + f"a{r} = 0.0",
                              ind + "for j in range(1, k):",
                              ind + f"    a{r} += j*R{r}[j]*R{b[1]}[k - j]",
                              ind + f"R{r}[k] = (R{a[1]}[k] - a{r}*rk)*_i{r}"]
                for kind, args, rows in group:
                    if kind == "lin":
                        L.append(ind + lin_code(args, rows[0], "k"))
            return L

        def state_code(k, ind):
            L = []
            for i, h in enumerate(outs):
                kk = "k + 1" if k == "k" else str(k + 1)
                if series(h):
                    rhs = f"R{h[1]}[{k}]" + ("" if k == 0 else "*rk1")
                    L.append(ind + f"R{i}[{kk}] = {rhs}")
                else:
                    L.append(ind + f"R{i}[{kk}] = " + (val(h, 0) if k == 0 else "0.0"))
            return L

        ops_desc = ", ".join(f"{n} {k}" for k, n in sorted(counts.items()) if k != "time")
        doc = (f"{self.doc}.\n\n"
               f"    C: float64[N_ROWS >= {d.n_rows}, >= order + 1], rows 0-{N_STATE - 1} the "
               "state, the rest "
               "the elementary operations' series (work space); order >= 1.  Nothing is allocated.\n"
               f"    Elementary operations per order: {ops_desc}; "
               f"{const_ops} operations on parameters once per call "
               f"(op count {self.op_count}).  The Cauchy-type sums of one level are fused into "
               "one loop.")
        lines = ["@numba.njit(cache=True, fastmath={'reassoc', 'contract'}, error_model='numpy')",
                 f"def {self.name}(t, y, p, order, C):",
                 f'    """{doc}\n    """']
        lines += [f"    R{r} = C[{r}]" for r in rows_used]
        for s_, v in crepl:
            lines.append(f"    {s_} = {pr.doprint(v)}")
        for j_, e in enumerate(cred):
            lines.append(f"    _c{j_} = {pr.doprint(e)}")
        lines.append("    # order 0")
        for i_ in range(N_STATE):
            lines.append(f"    R{i_}[0] = y[{i_}]")
        for kind, args, rows in d.nodes:
            if kind == "time":
                r = rows[0]
                lines += [f"    R{r}[0] = t",
                          "    for k in range(1, order + 1):",
                          f"        R{r}[k] = 0.0",
                          f"    R{r}[1] = 1.0"]
        for node in d.nodes:
            lines += order0(node)
        lines += state_code(0, "    ")
        lines.append("    for k in range(1, order):")
        lines.append("        rk = 1.0/k")
        lines.append("        rk1 = 1.0/(k + 1)")
        lines += orderk()
        lines += state_code("k", "        ")
        return "\n".join(lines) + "\n"


S_ALPHA, C_ALPHA = sp.symbols("s_alpha c_alpha", real=True)


def validity_margins_z():
    """memo eq. (33) in the scaled state with p_hat along Z (p_X = p_Y = 0): the validity margins
    of derive.codegen.validity_margins (cone and top lit margins, |sin theta|) with
    phi = v + W_phi t substituted; they no longer depend on phi.  sin(alpha), cos(alpha) are
    the parameters S_ALPHA, C_ALPHA (computed once per run, ``alpha_trig``)."""
    from symtop_gen.derive.codegen import validity_margins
    from symtop_gen.derive.scaled_state import substitution
    sub = dict(VARIANTS["taylor_scaled_z"][0])
    out = [sp.sympify(e).xreplace(substitution()).xreplace(sub) for e in validity_margins()]
    out = [sp.simplify(e).xreplace({sp.sin(S.alpha): S_ALPHA, sp.cos(S.alpha): C_ALPHA})
           for e in out]
    left = set().union(*(e.free_symbols for e in out)) & {SCALED_STATE[0], S.t, S.alpha}
    if left:
        raise AssertionError(f"validity margins with p_hat along Z depend on {left}")
    return out


def module_taylor_scaled():
    """generated/taylor_scaled.py: the Taylor recurrences of the scaled RHS."""
    from symtop_gen.derive.codegen import GEOM, P_REF
    from symtop_gen.codegen.emitter import Function
    ks = [TaylorKernel(v) for v in VARIANTS]
    for k in ks:
        k.render()                 # fixes n_rows and counts for the constants below
        ok, res = check_rewrite(k.name)
        if not ok:
            raise AssertionError(f"{k.name}: Taylor rewrite differs from rhs_scaled: {res}")
    consts = {"SCALED_STATE": ("v", "theta", "u", "dv", "dtheta", "du"),
              "SCALED_PARAMS": SCALED_PARAM_NAMES,
              "N_ROWS": max(k.n_rows for k in ks),
              "OPERATIONS": {k.name: tuple(sorted(k.counts.items())) for k in ks}}
    return ("Taylor-method recurrences of the scaled right-hand side: memo eqs. (18), (51)-(54) "
            "(beyond the memo); see derive/taylor.py.  N_ROWS rows of work space "
            "serve every kernel.", ks + [
                Function("validity_margins_z", "memo eq. (33) in the scaled state, p_hat along "
                         "Z (p_X = p_Y = 0): out = (cone lit margin, top lit margin, "
                         "|sin(theta)|) as generated/shield_torque.py's validity_margins; "
                         "g = (sin(alpha), cos(alpha)) from alpha_trig.",
                         [("y", SCALED_STATE), ("p_ref", P_REF), ("g", (S_ALPHA, C_ALPHA))],
                         validity_margins_z()),
                Function("alpha_trig", "out = (sin(alpha), cos(alpha)) of the cone angle.",
                         [("geom", GEOM)], [sp.sin(S.alpha), sp.cos(S.alpha)])],
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "emit_scaled_state", "taylor"),
            consts)


def check_rows():
    """The rewrite used for the recurrences is exact (make check, beyond the memo)."""
    from symtop_gen.derive.verify import Row
    res = {v: check_rewrite(v) for v in VARIANTS}
    ok = all(r[0] for r in res.values())
    return [Row("taylor-1", "Taylor form of the scaled RHS (memo eqs. 18, 51-54; psi'' via the "
                "axial integral, eq. 20) = rhs_scaled", "agrees" if ok else "erratum",
                "identically (mod sin^2 + cos^2 = 1)" if ok else f"differs: {res}")]


# ---------------------------------------------------------------------------------------------
# the same recurrences unrolled for fixed orders (speed)
# ---------------------------------------------------------------------------------------------
# orders of the tolerances 1e-12, 1e-13, 1e-14, 1e-15 and machine eps (and 17 between them)
UNROLLED = {"taylor_scaled_z": (15, 16, 17, 18, 19, 20)}


def pairwise_sum(parts):
    """The sum of the written-out terms ``parts`` as a balanced tree, ((a + b) + (c + d)) ...:
    its dependency chain is about log2(n) additions deep instead of n, so the unrolled
    recurrences are limited by the processor's throughput, not by one long chain per
    coefficient (as heyoka sums its Taylor recurrences pairwise).  "0.0" for no terms."""
    if not parts:
        return "0.0"
    if len(parts) == 1:
        return parts[0]
    m = len(parts) // 2
    return f"({pairwise_sum(parts[:m])} + {pairwise_sum(parts[m:])})"


class UnrolledTaylorKernel:
    """taylor_scaled_z's recurrences for one fixed order N, unrolled: straight-line code (every
    sum written out), every coefficient a local variable, only the state's written to C."""

    def __init__(self, variant, order, decomposed=None, state=SCALED_STATE, params=SCALED_PARAMS,
                 what=None, extra_rows=()):
        self.variant = variant
        #: work-space rows also written to C (coefficients 0 .. order - 1), e.g. a kernel's
        #: branch rows, which the propagator reads to limit the step
        self.extra_rows = tuple(extra_rows)
        self.order = order
        self.name = f"{variant}_{order}"
        self.op_count = 0
        self.decomposed = decomposed or (lambda: decomposition(variant))
        self.state, self.params = tuple(state), tuple(params)
        self.what = what or ("memo eqs. (18), (51)-(54) in the scaled state; beyond the memo")

    def render(self):
        from symtop_gen.codegen.emitter import ArrayArgPrinter, _symbol_map
        d, outs = self.decomposed()
        N = self.order
        N_STATE = len(self.state)
        pr = ArrayArgPrinter(_symbol_map([("t", S.t), ("y", self.state), ("p", self.params)]))
        crepl, cred = sp.cse(d.consts, symbols=sp.numbered_symbols("_k"), order="canonical")
        self.op_count = int(sum(sp.count_ops(v) for _, v in crepl)
                            + sum(sp.count_ops(e) for e in cred)) + sum(
            n for k, n in d.counts().items() if k != "time")
        deriv = {("row", i): h for i, h in enumerate(outs) if h[0] == "row"}

        def v(h, k):
            if h[0] == "zero":
                return "0.0"
            if h[0] == "const":
                return f"_c{h[1]}" if k == 0 else "0.0"
            return f"x{h[1]}_{k}"

        def jt(a, j):      # j a^[j], from a's derivative row when a is a state component
            if a in deriv and deriv[a][1] < N_STATE:
                return f"x{deriv[a][1]}_{j - 1}"
            return f"{j}.0*x{a[1]}_{j}"

        # the written-out sums are balanced trees (pairwise_sum): LLVM's reassociation keeps a
        # chain written left to right a chain; no nnan/ninf, so a non-finite coefficient still
        # propagates to the core's checks
        L = ["@numba.njit(cache=True, fastmath={'reassoc', 'contract', 'nsz', 'arcp'}, "
             "error_model='numpy')",
             f"def {self.name}(t, y, p, order, C):",
             f'    """{self.variant} for order {N} unrolled ({self.what}): the same recurrences '
             f"as straight-line code; writes C[0:{N_STATE}, 0..{N}] only"
             + (f" and the rows {', '.join(str(r) for r in self.extra_rows)} (0..{N - 1})"
                if self.extra_rows else "") + f".  order must be {N}.\n\n"
             f"    Operation count (as {self.variant}): {self.op_count}.\n    \"\"\""]
        L += [f"    {s_} = {pr.doprint(e)}" for s_, e in crepl]
        L += [f"    _c{j} = {pr.doprint(e)}" for j, e in enumerate(cred)]
        L += [f"    x{i}_0 = y[{i}]" for i in range(N_STATE)]
        for k in range(N):
            for kind, args, rows in d.nodes:
                r = rows[0]
                if kind == "time":
                    L.append(f"    x{r}_{k} = " + ("t" if k == 0 else "1.0" if k == 1 else "0.0"))
                elif kind == "lin":
                    c0, terms = args
                    parts = [("" if d.consts[c[1]] == 1 else f"_c{c[1]}*") + v(h, k)
                             for c, h in terms if h[0] == "row" or k == 0]
                    if k == 0 and c0 != ("zero",):
                        parts.append(v(c0, 0))
                    L.append(f"    x{r}_{k} = " + pairwise_sum(parts))
                elif kind == "mul":
                    a, b = args
                    L.append(f"    x{r}_{k} = " + pairwise_sum([f"{v(a, j)}*{v(b, k - j)}"
                                                                for j in range(k + 1)]))
                elif kind == "sq":
                    (a,) = args
                    terms = [f"{v(a, j)}*{v(a, k - j)}" for j in range((k + 1) // 2)]
                    e = f"2.0*{pairwise_sum(terms)}" if terms else ""
                    if k % 2 == 0:
                        e = (e + " + " if e else "") + f"{v(a, k // 2)}*{v(a, k // 2)}"
                    L.append(f"    x{r}_{k} = {e}")
                elif kind == "div":
                    a, b = args
                    if k == 0:
                        L += [f"    _i{r} = 1.0/{v(b, 0)}", f"    x{r}_0 = {v(a, 0)}*_i{r}"]
                    else:
                        s_ = pairwise_sum([f"{v(b, j)}*x{r}_{k - j}" for j in range(1, k + 1)])
                        L.append(f"    x{r}_{k} = ({v(a, k)} - {s_})*_i{r}")
                elif kind == "sqrt":
                    (a,) = args
                    if k == 0:
                        L += [f"    x{r}_0 = math.sqrt({v(a, 0)})", f"    _i{r} = 0.5/x{r}_0"]
                    else:
                        terms = [f"x{r}_{j}*x{r}_{k - j}" for j in range(1, k)]
                        e = f" - {pairwise_sum(terms)}" if terms else ""
                        L.append(f"    x{r}_{k} = ({v(a, k)}{e})*_i{r}")
                elif kind == "sincos":
                    (a,) = args
                    s_, c_ = rows
                    if k == 0:
                        L += [f"    x{s_}_0 = math.sin({v(a, 0)})",
                              f"    x{c_}_0 = math.cos({v(a, 0)})"]
                    else:
                        rk = repr(1.0 / k)
                        L.append(f"    x{s_}_{k} = " + pairwise_sum(
                            [f"{jt(a, j)}*x{c_}_{k - j}" for j in range(1, k + 1)]) + f"*{rk}")
                        L.append(f"    x{c_}_{k} = -" + pairwise_sum(
                            [f"{jt(a, j)}*x{s_}_{k - j}" for j in range(1, k + 1)]) + f"*{rk}")
                else:
                    raise AssertionError(kind)
            for i, h in enumerate(outs):
                L.append(f"    x{i}_{k + 1} = " + (f"x{h[1]}_{k}*{1.0 / (k + 1)!r}"
                                                   if h[0] == "row" else
                                                   (v(h, 0) if k == 0 else "0.0")))
        L += [f"    C[{i}, {k}] = x{i}_{k}" for i in range(N_STATE) for k in range(N + 1)]
        L += [f"    C[{r}, {k}] = x{r}_{k}" for r in self.extra_rows for k in range(N)]
        return "\n".join(L) + "\n"


def module_taylor_unrolled():
    """generated/taylor_unrolled.py: taylor_scaled_z unrolled for the orders in UNROLLED."""
    ks = [UnrolledTaylorKernel(v, n) for v, orders in UNROLLED.items() for n in orders]
    return ("Taylor-method recurrences of the scaled right-hand side (memo eqs. (18), (51)-(54); "
            "beyond the memo) unrolled for fixed orders: the kernels of "
            "generated/taylor_scaled.py as straight-line code (see derive/taylor.py).", ks,
            _src("rotations", "kinematics", "rigid_body", "cone_geometry", "surface_force",
                 "cone_torque", "flattop_torque", "codegen", "verify", "scaled_state",
                 "emit_scaled_state", "taylor"),
            {"UNROLLED": UNROLLED})
