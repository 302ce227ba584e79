"""What ``python -m symtop_gen.derive`` emits as generated/dop853_kernels.py: the DOP853 step
kernels with the tableau written in as literals (no physics; no SymPy).

The compiled DOP853 core (symtop_gen/propagators/dop853.py) calls two kernels per problem:

* ``step_stages``: the 12 stages of one trial step, the first-same-as-last evaluation and the
  error norm; emitted once with loops over the state components and once unrolled for each
  fixed state size in ``UNROLLED_SIZES`` (``step_stages_<n>``: the Euler-angle models have 6
  components, the quaternion ones 7; the sizes below them are the test problems');
* ``dense_stages``: the three extra stages and the coefficients of the 7th-order interpolant,
  with loops only (it runs only for output points and events, and unrolling it would double the
  compile time).

Each stage's sum over the tableau is a balanced tree over its nonzero entries in stage order
(the same terms as SciPy's sums up to its BLAS ordering); the stages are separate 1-D arrays
k0..k15, so no array view is made per stage and the first-same-as-last swap is a pointer swap.
The step kernel may contract ``a*b + c`` into fused multiply-adds (one rounding instead of two);
nothing is reassociated.  The kernels call ``rhs`` as a global: they are not called from the
generated module itself but copied, as text, into the module the runtime writes per
right-hand side (symtop_gen/propagators/specialise.py), which defines ``rhs``; that is what
lets numba cache the whole core on disk.
"""
import re
from pathlib import Path

from symtop_gen.derive.codegen import _src

#: the fixed state sizes with an unrolled step kernel
UNROLLED_SIZES = (1, 2, 3, 4, 5, 6, 7, 8)

STEP_DECORATOR = "@numba.njit(cache=True, fastmath={'contract'})"
DENSE_DECORATOR = "@numba.njit(cache=True)"


def _tableau():
    from symtop_gen.propagators import dop853_tableau as T
    return T


def _tree_sum(terms):
    """Source summing ``terms`` pairwise (a balanced tree): the same terms as a left-to-right
    sum, but a dependency chain of log2(len) additions instead of len - 1, which is what bounds
    a stage's latency (the stages run one after another)."""
    if len(terms) == 1:
        return terms[0]
    m = (len(terms) + 1) // 2
    return "(%s + %s)" % (_tree_sum(terms[:m]), _tree_sum(terms[m:]))


def _lincomb(coeffs, idx="i"):
    """Source of ``sum_j coeffs[j] * k<j>[i]`` over the nonzero coefficients (pairwise)."""
    terms = ["%r * k%d[%s]" % (float(c), j, idx) for j, c in enumerate(coeffs) if c != 0.0]
    return _tree_sum(terms) if terms else "0.0"


def _unroll(lines, n):
    """Replace each ``for i in range(n):`` block by ``n`` copies of its body with ``i`` a
    literal (a fixed state size lets the compiler schedule the whole stage at once: ~15% of a
    step for n = 6)."""
    out, j = [], 0
    while j < len(lines):
        if lines[j].strip() == "for i in range(n):":
            indent = lines[j][:len(lines[j]) - len(lines[j].lstrip())]
            body = []
            j += 1
            while j < len(lines) and lines[j].startswith(indent + "    "):
                body.append(indent + lines[j][len(indent) + 4:])
                j += 1
            for c in range(n):
                out += [re.sub(r"\[i\]", "[%d]" % c, b).replace("[i, ", "[%d, " % c)
                        .replace(", i]", ", %d]" % c) for b in body]
        else:
            out.append(lines[j])
            j += 1
    return out


def _stage_args():
    T = _tableau()
    return ", ".join("k%d" % j for j in range(T._N_STAGES_EXTENDED))


def step_body():
    """Lines of the step kernel's body, with loops over the state components."""
    T = _tableau()
    L = ["    n = y.shape[0]"]
    for s in range(1, T._N_STAGES):
        L.append("    for i in range(n):")
        L.append("        ytmp[i] = y[i] + (%s) * h" % _lincomb(T._A[s, :s]))
        L.append("    rhs(t + %r * h, ytmp, p, k%d)" % (float(T._C[s]), s))
    L.append("    for i in range(n):")
    L.append("        y_new[i] = y[i] + (%s) * h" % _lincomb(T._A[T._N_STAGES, :T._N_STAGES]))
    L.append("    rhs(t + h, y_new, p, k%d)" % T._N_STAGES)
    L.append("    e5sq = 0.0")
    L.append("    e3sq = 0.0")
    L.append("    for i in range(n):")
    L.append("        w = 1.0 / (atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol)")
    L.append("        e5 = (%s) * w" % _lincomb(T._E5))
    L.append("        e3 = (%s) * w" % _lincomb(T._E3))
    L.append("        e5sq += e5 * e5")
    L.append("        e3sq += e3 * e3")
    L.append("    if e5sq == 0.0 and e3sq == 0.0:")
    L.append("        return 0.0")
    L.append("    return abs(h) * e5sq / math.sqrt((e5sq + 0.01 * e3sq) * n)")
    return L


def dense_body():
    """Lines of the dense-output kernel's body (loops over the state components)."""
    T = _tableau()
    L = ["    n = y.shape[0]"]
    for s in range(T._N_STAGES + 1, T._N_STAGES_EXTENDED):
        L.append("    for i in range(n):")
        L.append("        ytmp[i] = y[i] + (%s) * h" % _lincomb(T._A[s, :s]))
        L.append("    rhs(t + %r * h, ytmp, p, k%d)" % (float(T._C[s]), s))
    L.append("    for i in range(n):")
    L.append("        dy = y_new[i] - y[i]")
    L.append("        F[0, i] = dy")
    L.append("        F[1, i] = h * k0[i] - dy")
    L.append("        F[2, i] = 2.0 * dy - h * (k%d[i] + k0[i])" % T._N_STAGES)
    for r in range(T._INTERPOLATOR_POWER - 3):
        L.append("        F[%d, i] = h * (%s)" % (3 + r, _lincomb(T._D[r])))
    return L


_BINARY_OP = re.compile(r" [-+*/] ")


class Kernel:
    """One emitted kernel: decorator, signature, docstring and body lines.  ``op_count`` is the
    number of binary arithmetic operators in its source (per state component for the loop form,
    for the whole state when unrolled)."""

    def __init__(self, name, decorator, signature, doc, body):
        self.name, self.decorator, self.signature, self.doc, self.body = (
            name, decorator, signature, doc, body)
        self.op_count = 0

    def render(self):
        self.op_count = sum(len(_BINARY_OP.findall(ln)) for ln in self.body)
        lines = [self.decorator, "def %s(%s):" % (self.name, self.signature),
                 '    """%s\n    """' % self.doc.strip()]
        return "\n".join(lines + self.body) + "\n"


def kernels():
    """[Kernel]: the loop-form step kernel, one unrolled per size in UNROLLED_SIZES, and the
    dense-output kernel."""
    ks = _stage_args()
    step_sig = "t, h, y, p, rtol, atol, %s, ytmp, y_new" % ks
    dense_sig = "t, h, y, y_new, p, %s, ytmp, F" % ks
    doc_step = ("One DOP853 trial step from (t, y) with step h: stages k1..k11 (k0 = f(t, y) "
                "given), y_new, the first-same-as-last stage k12 = f(t + h, y_new); returns "
                "the error norm (SciPy / Hairer: |h| ||e5||^2 / sqrt(n (||e5||^2 + 0.01 "
                "||e3||^2)), < 1: accept).")
    out = [Kernel("step_stages", STEP_DECORATOR, step_sig, doc_step + "  Any state size.",
                  step_body())]
    for n in UNROLLED_SIZES:
        body = [ln.replace("    n = y.shape[0]", "    n = %d" % n) for ln in step_body()]
        out.append(Kernel("step_stages_%d" % n, STEP_DECORATOR, step_sig,
                          doc_step + "  Unrolled for a state of exactly %d components." % n,
                          _unroll(body, n)))
    out.append(Kernel("dense_stages", DENSE_DECORATOR, dense_sig,
                      "The three extra stages k13..k15 of an accepted step and the "
                      "coefficients F[0..6] of its 7th-order interpolant (SciPy's "
                      "Dop853DenseOutput).", dense_body()))
    return out


def module_dop853_kernels():
    from symtop_gen.propagators import dop853_tableau
    doc = ("DOP853 step kernels with the tableau as literals (derive/dop853_kernels.py): "
           "step_stages (loops), step_stages_<n> (unrolled for n in UNROLLED_SIZES) and "
           "dense_stages.  They call a global ``rhs``: the runtime copies them into a module "
           "per right-hand side that defines it (symtop_gen/propagators/specialise.py).")
    sources = _src("dop853_kernels") + [("symtop_gen/propagators/dop853_tableau.py",
                                          Path(dop853_tableau.__file__).resolve())]
    return doc, kernels(), sources, {"UNROLLED_SIZES": UNROLLED_SIZES}
