"""Generic compiled adaptive ODE integrator: Dormand–Prince 8(5,3) (DOP853).

This module is physics-free.  It integrates ``dy/dt = f(t, y; p)`` for a
numba-jitted right-hand side with the explicit Runge–Kutta method of order 8
of Dormand & Prince with the 5th- and 3rd-order embedded error estimators
("8(5,3)") and the 7th-order continuous extension (dense output), exactly as
in Hairer's Fortran code DOP853 and SciPy's ``solve_ivp(method="DOP853")``.

Method (all of it compiled with ``numba.njit``; there is no Python per step)
--------------------------------------------------------------------------
* Tableau: the 12-stage DOP853 tableau ``A, B, C``; after an accepted step the
  first-same-as-last evaluation ``f(t+h, y_new)`` is stage 13, and three extra
  stages (14-16) are evaluated *only* when the dense output of that step is
  needed (a ``t_eval`` point or an event lies in the step).  The coefficient
  values are copied verbatim from SciPy's ``dop853_coefficients.py`` (itself
  from Hairer's ``dop853.f``); a test checks they are identical.
* Error norm (SciPy / Hairer): with ``sc_i = atol_i + rtol*max(|y_i|,
  |y_new_i|)``, ``e5 = (K^T E5)/sc`` and ``e3 = (K^T E3)/sc``,
  ``err = |h| * ||e5||^2 / sqrt(n * (||e5||^2 + 0.01*||e3||^2))``, an RMS
  measure of the estimated local error relative to the tolerance.  The step is
  accepted when ``err < 1``.
* Step-size controller (SciPy's ``RungeKutta._step_impl``): new
  ``|h| *= min(10, 0.9 * err**(-1/8))`` after an accepted step (``10`` when
  ``err == 0``; not larger than 1 right after a rejection) and
  ``|h| *= max(0.2, 0.9 * err**(-1/8))`` after a rejection.  A step may not
  be smaller than ``10*ulp(t)``; the last step is clipped to hit ``t_end``.
  A trial step whose state or error estimate is not finite is rejected and the
  step shrunk by the minimum factor 0.2 (which is what SciPy ends up doing
  implicitly, since ``max(0.2, nan) == 0.2``).
* Initial step: SciPy's ``select_initial_step`` (Hairer, Nørsett & Wanner,
  Sec. II.4) with error-estimator order 7, unless ``first_step`` is given.
* Dense output: SciPy's ``Dop853DenseOutput`` (7th-order polynomial in
  nested form).
* Events: ``events(t, y, p, out)`` writes ``n_events`` values; event ``k``
  fires when ``g_k`` goes from ``> 0`` at the start of an accepted step to
  ``<= 0`` at its end.  The crossing is located on the dense output with
  Brent's method (SciPy's ``brentq`` algorithm) to
  ``|dt| <= 1e-12*max(1, |t|)``.  Events are terminal: the run stops at the
  earliest crossing and reports which event fired.  (A function that changes
  sign twice within one step is not seen, as in every step-end detector.)

With the same problem and options, the integrator therefore takes the same
steps as ``scipy.integrate.solve_ivp(method="DOP853")`` up to floating-point
round-off (SciPy sums with BLAS ``dot``; here each stage's sum is a balanced tree over its
nonzero tableau entries, written into the compiled step kernel as literals).
The error estimate is dominated by cancellation, so its round-off is far above
``eps`` and step sizes typically agree to ~1e-6 relative; an accept/reject
decision very close to ``err == 1`` can occasionally flip, after which the
step sequences differ by a step or so.
Differences from SciPy: scalar ``rtol`` only (``atol`` may be a vector);
``rtol`` is not silently raised to ``100*eps``; no ``max_step``; forward
integration only (``t_end > t0``).

References
----------
E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary Differential Equations
I: Nonstiff Problems*, 2nd ed., Springer 1993: Sec. II.4 (error norm, step
size control, initial step), II.5 (DOP853), II.6 (dense output); Hairer's
Fortran code ``dop853.f``.
SciPy, ``scipy/integrate/_ivp/rk.py`` (``DOP853``, ``RungeKutta``),
``common.py`` (``select_initial_step``) and ``dop853_coefficients.py``.
R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 4
(root finder, as in SciPy's ``brentq``).

Public API
----------
``make_solver(rhs, events=None, n_events=0, n_state=None)`` -> compiled core
(cached per ``(rhs, events, n_events, n_state)``; ``n_state`` unrolls the step
kernel over a fixed state size); ``integrate(...)`` -> :class:`IntegrationResult`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np
from numba import njit
from numba.core.dispatcher import Dispatcher

__all__ = [
    "IntegrationResult",
    "STATUS_MESSAGES",
    "make_solver",
    "integrate",
    "SUCCESS",
    "EVENT",
    "STEP_TOO_SMALL",
    "MAX_STEPS",
    "NON_FINITE",
]

# Status codes returned by the compiled core.
SUCCESS = 0          # reached t_end
EVENT = 1            # a terminal event fired
STEP_TOO_SMALL = -1  # step size fell below 10*ulp(t)
MAX_STEPS = -2       # max_steps accepted steps taken before t_end
NON_FINITE = -3      # rhs kept producing NaN/inf; step could not be reduced

STATUS_MESSAGES = {
    SUCCESS: "reached t_end",
    EVENT: "terminated by an event",
    STEP_TOO_SMALL: "step size too small",
    MAX_STEPS: "max_steps exceeded",
    NON_FINITE: "non-finite state",
}

# ---------------------------------------------------------------------------
# DOP853 coefficients, copied verbatim from SciPy's dop853_coefficients.py.
# ---------------------------------------------------------------------------
_N_STAGES = 12
_N_STAGES_EXTENDED = 16
_INTERPOLATOR_POWER = 7

_C = np.array([0.0,
              0.526001519587677318785587544488e-01,
              0.789002279381515978178381316732e-01,
              0.118350341907227396726757197510,
              0.281649658092772603273242802490,
              0.333333333333333333333333333333,
              0.25,
              0.307692307692307692307692307692,
              0.651282051282051282051282051282,
              0.6,
              0.857142857142857142857142857142,
              1.0,
              1.0,
              0.1,
              0.2,
              0.777777777777777777777777777778])

_A = np.zeros((_N_STAGES_EXTENDED, _N_STAGES_EXTENDED))
_A[1, 0] = 5.26001519587677318785587544488e-2

_A[2, 0] = 1.97250569845378994544595329183e-2
_A[2, 1] = 5.91751709536136983633785987549e-2

_A[3, 0] = 2.95875854768068491816892993775e-2
_A[3, 2] = 8.87627564304205475450678981324e-2

_A[4, 0] = 2.41365134159266685502369798665e-1
_A[4, 2] = -8.84549479328286085344864962717e-1
_A[4, 3] = 9.24834003261792003115737966543e-1

_A[5, 0] = 3.7037037037037037037037037037e-2
_A[5, 3] = 1.70828608729473871279604482173e-1
_A[5, 4] = 1.25467687566822425016691814123e-1

_A[6, 0] = 3.7109375e-2
_A[6, 3] = 1.70252211019544039314978060272e-1
_A[6, 4] = 6.02165389804559606850219397283e-2
_A[6, 5] = -1.7578125e-2

_A[7, 0] = 3.70920001185047927108779319836e-2
_A[7, 3] = 1.70383925712239993810214054705e-1
_A[7, 4] = 1.07262030446373284651809199168e-1
_A[7, 5] = -1.53194377486244017527936158236e-2
_A[7, 6] = 8.27378916381402288758473766002e-3

_A[8, 0] = 6.24110958716075717114429577812e-1
_A[8, 3] = -3.36089262944694129406857109825
_A[8, 4] = -8.68219346841726006818189891453e-1
_A[8, 5] = 2.75920996994467083049415600797e1
_A[8, 6] = 2.01540675504778934086186788979e1
_A[8, 7] = -4.34898841810699588477366255144e1

_A[9, 0] = 4.77662536438264365890433908527e-1
_A[9, 3] = -2.48811461997166764192642586468
_A[9, 4] = -5.90290826836842996371446475743e-1
_A[9, 5] = 2.12300514481811942347288949897e1
_A[9, 6] = 1.52792336328824235832596922938e1
_A[9, 7] = -3.32882109689848629194453265587e1
_A[9, 8] = -2.03312017085086261358222928593e-2

_A[10, 0] = -9.3714243008598732571704021658e-1
_A[10, 3] = 5.18637242884406370830023853209
_A[10, 4] = 1.09143734899672957818500254654
_A[10, 5] = -8.14978701074692612513997267357
_A[10, 6] = -1.85200656599969598641566180701e1
_A[10, 7] = 2.27394870993505042818970056734e1
_A[10, 8] = 2.49360555267965238987089396762
_A[10, 9] = -3.0467644718982195003823669022

_A[11, 0] = 2.27331014751653820792359768449
_A[11, 3] = -1.05344954667372501984066689879e1
_A[11, 4] = -2.00087205822486249909675718444
_A[11, 5] = -1.79589318631187989172765950534e1
_A[11, 6] = 2.79488845294199600508499808837e1
_A[11, 7] = -2.85899827713502369474065508674
_A[11, 8] = -8.87285693353062954433549289258
_A[11, 9] = 1.23605671757943030647266201528e1
_A[11, 10] = 6.43392746015763530355970484046e-1

_A[12, 0] = 5.42937341165687622380535766363e-2
_A[12, 5] = 4.45031289275240888144113950566
_A[12, 6] = 1.89151789931450038304281599044
_A[12, 7] = -5.8012039600105847814672114227
_A[12, 8] = 3.1116436695781989440891606237e-1
_A[12, 9] = -1.52160949662516078556178806805e-1
_A[12, 10] = 2.01365400804030348374776537501e-1
_A[12, 11] = 4.47106157277725905176885569043e-2

_A[13, 0] = 5.61675022830479523392909219681e-2
_A[13, 6] = 2.53500210216624811088794765333e-1
_A[13, 7] = -2.46239037470802489917441475441e-1
_A[13, 8] = -1.24191423263816360469010140626e-1
_A[13, 9] = 1.5329179827876569731206322685e-1
_A[13, 10] = 8.20105229563468988491666602057e-3
_A[13, 11] = 7.56789766054569976138603589584e-3
_A[13, 12] = -8.298e-3

_A[14, 0] = 3.18346481635021405060768473261e-2
_A[14, 5] = 2.83009096723667755288322961402e-2
_A[14, 6] = 5.35419883074385676223797384372e-2
_A[14, 7] = -5.49237485713909884646569340306e-2
_A[14, 10] = -1.08347328697249322858509316994e-4
_A[14, 11] = 3.82571090835658412954920192323e-4
_A[14, 12] = -3.40465008687404560802977114492e-4
_A[14, 13] = 1.41312443674632500278074618366e-1

_A[15, 0] = -4.28896301583791923408573538692e-1
_A[15, 5] = -4.69762141536116384314449447206
_A[15, 6] = 7.68342119606259904184240953878
_A[15, 7] = 4.06898981839711007970213554331
_A[15, 8] = 3.56727187455281109270669543021e-1
_A[15, 12] = -1.39902416515901462129418009734e-3
_A[15, 13] = 2.9475147891527723389556272149
_A[15, 14] = -9.15095847217987001081870187138


_B = _A[_N_STAGES, :_N_STAGES]

_E3 = np.zeros(_N_STAGES + 1)
_E3[:-1] = _B.copy()
_E3[0] -= 0.244094488188976377952755905512
_E3[8] -= 0.733846688281611857341361741547
_E3[11] -= 0.220588235294117647058823529412e-1

_E5 = np.zeros(_N_STAGES + 1)
_E5[0] = 0.1312004499419488073250102996e-1
_E5[5] = -0.1225156446376204440720569753e+1
_E5[6] = -0.4957589496572501915214079952
_E5[7] = 0.1664377182454986536961530415e+1
_E5[8] = -0.3503288487499736816886487290
_E5[9] = 0.3341791187130174790297318841
_E5[10] = 0.8192320648511571246570742613e-1
_E5[11] = -0.2235530786388629525884427845e-1

# First 3 coefficients are computed separately.
_D = np.zeros((_INTERPOLATOR_POWER - 3, _N_STAGES_EXTENDED))
_D[0, 0] = -0.84289382761090128651353491142e+1
_D[0, 5] = 0.56671495351937776962531783590
_D[0, 6] = -0.30689499459498916912797304727e+1
_D[0, 7] = 0.23846676565120698287728149680e+1
_D[0, 8] = 0.21170345824450282767155149946e+1
_D[0, 9] = -0.87139158377797299206789907490
_D[0, 10] = 0.22404374302607882758541771650e+1
_D[0, 11] = 0.63157877876946881815570249290
_D[0, 12] = -0.88990336451333310820698117400e-1
_D[0, 13] = 0.18148505520854727256656404962e+2
_D[0, 14] = -0.91946323924783554000451984436e+1
_D[0, 15] = -0.44360363875948939664310572000e+1

_D[1, 0] = 0.10427508642579134603413151009e+2
_D[1, 5] = 0.24228349177525818288430175319e+3
_D[1, 6] = 0.16520045171727028198505394887e+3
_D[1, 7] = -0.37454675472269020279518312152e+3
_D[1, 8] = -0.22113666853125306036270938578e+2
_D[1, 9] = 0.77334326684722638389603898808e+1
_D[1, 10] = -0.30674084731089398182061213626e+2
_D[1, 11] = -0.93321305264302278729567221706e+1
_D[1, 12] = 0.15697238121770843886131091075e+2
_D[1, 13] = -0.31139403219565177677282850411e+2
_D[1, 14] = -0.93529243588444783865713862664e+1
_D[1, 15] = 0.35816841486394083752465898540e+2

_D[2, 0] = 0.19985053242002433820987653617e+2
_D[2, 5] = -0.38703730874935176555105901742e+3
_D[2, 6] = -0.18917813819516756882830838328e+3
_D[2, 7] = 0.52780815920542364900561016686e+3
_D[2, 8] = -0.11573902539959630126141871134e+2
_D[2, 9] = 0.68812326946963000169666922661e+1
_D[2, 10] = -0.10006050966910838403183860980e+1
_D[2, 11] = 0.77771377980534432092869265740
_D[2, 12] = -0.27782057523535084065932004339e+1
_D[2, 13] = -0.60196695231264120758267380846e+2
_D[2, 14] = 0.84320405506677161018159903784e+2
_D[2, 15] = 0.11992291136182789328035130030e+2

_D[3, 0] = -0.25693933462703749003312586129e+2
_D[3, 5] = -0.15418974869023643374053993627e+3
_D[3, 6] = -0.23152937917604549567536039109e+3
_D[3, 7] = 0.35763911791061412378285349910e+3
_D[3, 8] = 0.93405324183624310003907691704e+2
_D[3, 9] = -0.37458323136451633156875139351e+2
_D[3, 10] = 0.10409964950896230045147246184e+3
_D[3, 11] = 0.29840293426660503123344363579e+2
_D[3, 12] = -0.43533456590011143754432175058e+2
_D[3, 13] = 0.96324553959188282948394950600e+2
_D[3, 14] = -0.39177261675615439165231486172e+2
_D[3, 15] = -0.14972683625798562581422125276e+3


_A = np.ascontiguousarray(_A)
_B = np.ascontiguousarray(_B)
_E3 = np.ascontiguousarray(_E3)
_E5 = np.ascontiguousarray(_E5)
_D = np.ascontiguousarray(_D)

# Step-size controller constants (SciPy rk.py).
_SAFETY = 0.9
_MIN_FACTOR = 0.2
_MAX_FACTOR = 10.0
_ERROR_ESTIMATOR_ORDER = 7
_ERROR_EXPONENT = -1.0 / (_ERROR_ESTIMATOR_ORDER + 1)
assert _ERROR_EXPONENT == -0.125   # _err_power computes err ** _ERROR_EXPONENT with square roots

# Event location: Brent's method to |dt| <= _EVENT_XTOL * max(1, |t|).
_EVENT_XTOL = 1e-12
_EVENT_MAXITER = 200


# ---------------------------------------------------------------------------
# Physics-free compiled kernels (cached to disk: they do not call user code).
# ---------------------------------------------------------------------------
@njit(cache=True)
def _all_finite(x):
    for i in range(x.shape[0]):
        if not math.isfinite(x[i]):
            return False
    return True


@njit(cache=True)
def _dense_eval(F, y_old, t_old, h, t, out):
    """Evaluate the step's interpolant at ``t`` (SciPy's ``Dop853DenseOutput``)."""
    x = (t - t_old) / h
    n = y_old.shape[0]
    for i in range(n):
        acc = 0.0
        for m in range(_INTERPOLATOR_POWER):
            acc += F[_INTERPOLATOR_POWER - 1 - m, i]
            if m % 2 == 0:
                acc *= x
            else:
                acc *= 1.0 - x
        out[i] = acc + y_old[i]


@njit(cache=True)
def _err_power(err):
    """``err ** (-1/8)`` (the controller's exponent -1/(7+1)) as three square roots: within an
    ulp or two of ``pow``, at a fraction of its cost."""
    return 1.0 / math.sqrt(math.sqrt(math.sqrt(err)))


@njit(cache=True)
def _rms_scaled(v, w, y, rtol, atol):
    """``norm((v - w) / (atol + |y| rtol))`` with SciPy's RMS ``norm``."""
    n = y.shape[0]
    ss = 0.0
    for i in range(n):
        q = (v[i] - w[i]) / (atol[i] + abs(y[i]) * rtol)
        ss += q * q
    return math.sqrt(ss) / math.sqrt(n)


@njit(cache=True)
def _append_step(ts, ys, n_kept, t, y):
    """Append ``(t, y)`` to growable step storage; returns the (new) arrays."""
    if n_kept == ts.shape[0]:
        cap = max(2 * ts.shape[0], 64)
        ts2 = np.empty(cap)
        ys2 = np.empty((cap, y.shape[0]))
        ts2[:n_kept] = ts[:n_kept]
        ys2[:n_kept, :] = ys[:n_kept, :]
        ts = ts2
        ys = ys2
    ts[n_kept] = t
    ys[n_kept, :] = y
    return ts, ys, n_kept + 1


@njit(cache=True)
def _no_events(t, y, p, out):  # pragma: no cover - placeholder, never called
    pass


# ---------------------------------------------------------------------------
# Step kernels with the tableau written in as literals.  Their source is built
# here from the arrays above (zero entries left out, terms in stage order, so the
# arithmetic is the same as SciPy's sums up to its BLAS ordering); the stages are
# separate 1-D arrays k0..k15, so no array view is made per stage and the
# first-same-as-last swap is a pointer swap.
# ---------------------------------------------------------------------------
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
    import re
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


def _kernel_source(n_state=None):
    """Source of the step kernels; loops over the state components, or unrolled for a fixed
    ``n_state``."""
    src = _kernel_source_loops()
    if n_state is None:
        return src
    # only the step kernel (every trial step); the dense-output one keeps its loops (it runs
    # only for output points and events, and unrolling it would double the compile time)
    step, dense = src.split("def dense_stages")
    lines = [ln.replace("    n = y.shape[0]", "    n = %d" % n_state) for ln in step.splitlines()]
    return "\n".join(_unroll(lines, n_state)) + "\n" + "def dense_stages" + dense


def _kernel_source_loops():
    ks = ", ".join("k%d" % j for j in range(_N_STAGES_EXTENDED))
    L = []
    # the 12 stages and the first-same-as-last evaluation, then the error norm
    L.append("def step_stages(t, h, y, p, rtol, atol, %s, ytmp, y_new):" % ks)
    L.append("    n = y.shape[0]")
    for s in range(1, _N_STAGES):
        L.append("    for i in range(n):")
        L.append("        ytmp[i] = y[i] + (%s) * h" % _lincomb(_A[s, :s]))
        L.append("    rhs(t + %r * h, ytmp, p, k%d)" % (float(_C[s]), s))
    L.append("    for i in range(n):")
    L.append("        y_new[i] = y[i] + (%s) * h" % _lincomb(_A[_N_STAGES, :_N_STAGES]))
    L.append("    rhs(t + h, y_new, p, k%d)" % _N_STAGES)
    L.append("    e5sq = 0.0")
    L.append("    e3sq = 0.0")
    L.append("    for i in range(n):")
    L.append("        w = 1.0 / (atol[i] + max(abs(y[i]), abs(y_new[i])) * rtol)")
    L.append("        e5 = (%s) * w" % _lincomb(_E5))
    L.append("        e3 = (%s) * w" % _lincomb(_E3))
    L.append("        e5sq += e5 * e5")
    L.append("        e3sq += e3 * e3")
    L.append("    if e5sq == 0.0 and e3sq == 0.0:")
    L.append("        return 0.0")
    L.append("    return abs(h) * e5sq / math.sqrt((e5sq + 0.01 * e3sq) * n)")
    L.append("")
    # the three extra stages and the interpolant's coefficients (dense output)
    L.append("def dense_stages(t, h, y, y_new, p, %s, ytmp, F):" % ks)
    L.append("    n = y.shape[0]")
    for s in range(_N_STAGES + 1, _N_STAGES_EXTENDED):
        L.append("    for i in range(n):")
        L.append("        ytmp[i] = y[i] + (%s) * h" % _lincomb(_A[s, :s]))
        L.append("    rhs(t + %r * h, ytmp, p, k%d)" % (float(_C[s]), s))
    L.append("    for i in range(n):")
    L.append("        dy = y_new[i] - y[i]")
    L.append("        F[0, i] = dy")
    L.append("        F[1, i] = h * k0[i] - dy")
    L.append("        F[2, i] = 2.0 * dy - h * (k%d[i] + k0[i])" % _N_STAGES)
    for r in range(_INTERPOLATOR_POWER - 3):
        L.append("        F[%d, i] = h * (%s)" % (3 + r, _lincomb(_D[r])))
    return "\n".join(L) + "\n"


_KERNEL_SOURCE = _kernel_source()


def _build_kernels(rhs, n_state=None):
    """``step_stages`` and ``dense_stages`` compiled for this ``rhs``.  The step kernel may
    contract ``a*b + c`` into fused multiply-adds (one rounding instead of two; ~5% of a step on
    this project's machines); nothing is reassociated, and ``rhs`` keeps its own flags."""
    ns = {"math": math, "rhs": rhs}
    src = _KERNEL_SOURCE if n_state is None else _kernel_source(n_state)
    exec(compile(src, "<symtop_gen.propagators.dop853 DOP853 kernels>", "exec"), ns)
    return njit(fastmath={"contract"})(ns["step_stages"]), njit(ns["dense_stages"])


# ---------------------------------------------------------------------------
# The compiled solver (one per rhs/events pair; closures cannot be disk-cached,
# and must not be: a cached core would silently keep an old rhs inlined).
# ---------------------------------------------------------------------------
_SOLVER_CACHE: dict = {}


def _build_core(rhs, events, n_events, n_state):
    has_events = n_events > 0
    n_ev = max(n_events, 1)
    step_stages, dense_stages = _build_kernels(rhs, n_state)
    n_fixed = -1 if n_state is None else n_state

    @njit
    def locate_event(k, ta, tb, fa, fb, t_old, h, y_old, F, p, ybuf, gbuf):
        """Root of event ``k`` on the dense output in ``[ta, tb]``.

        Brent's method in the form of SciPy's ``brentq`` (``zeros.c``) with
        ``xtol = 1e-12*max(1, |t|)`` and ``rtol = 0``: on return the root of
        the interpolated event function is within ``xtol`` of the result.
        Requires ``fa > 0 >= fb``.
        """
        if fb == 0.0:
            return tb
        if ta <= 0.0 <= tb:
            xtol = _EVENT_XTOL
        else:
            xtol = _EVENT_XTOL * max(1.0, min(abs(ta), abs(tb)))
        xpre = ta
        xcur = tb
        fpre = fa
        fcur = fb
        xblk = 0.0
        fblk = 0.0
        spre = 0.0
        scur = 0.0
        for _ in range(_EVENT_MAXITER):
            if fpre != 0.0 and fcur != 0.0 and ((fpre < 0.0) != (fcur < 0.0)):
                xblk = xpre
                fblk = fpre
                spre = xcur - xpre
                scur = spre
            if abs(fblk) < abs(fcur):
                xpre = xcur
                xcur = xblk
                xblk = xpre
                fpre = fcur
                fcur = fblk
                fblk = fpre
            delta = 0.5 * xtol
            sbis = 0.5 * (xblk - xcur)
            if fcur == 0.0 or abs(sbis) < delta:
                return xcur
            if abs(spre) > delta and abs(fcur) < abs(fpre):
                if xpre == xblk:
                    stry = -fcur * (xcur - xpre) / (fcur - fpre)
                else:
                    dpre = (fpre - fcur) / (xpre - xcur)
                    dblk = (fblk - fcur) / (xblk - xcur)
                    stry = (-fcur * (fblk * dblk - fpre * dpre)
                            / (dblk * dpre * (fblk - fpre)))
                if 2.0 * abs(stry) < min(abs(spre), 3.0 * abs(sbis) - delta):
                    spre = scur
                    scur = stry
                else:
                    spre = sbis
                    scur = sbis
            else:
                spre = sbis
                scur = sbis
            xpre = xcur
            fpre = fcur
            if abs(scur) > delta:
                xcur += scur
            else:
                xcur += delta if sbis > 0.0 else -delta
            _dense_eval(F, y_old, t_old, h, xcur, ybuf)
            events(xcur, ybuf, p, gbuf)
            fcur = gbuf[k]
        return xcur

    @njit
    def core(y0, t0, t_end, p, t_eval, rtol, atol, max_steps, first_step,
             keep_steps, y_eval, y_final):
        """Integrate from ``t0`` to ``t_end`` (> t0) with DOP853.

        Arguments: ``y0`` float64[n]; ``p`` float64[m]; ``t_eval`` sorted
        float64[k] in ``[t0, t_end]``; ``rtol`` float; ``atol`` float64[n];
        ``max_steps`` int (accepted steps); ``first_step`` float (``<= 0``:
        SciPy's automatic choice); ``keep_steps`` bool; outputs
        ``y_eval`` float64[n, k] (columns ``< n_filled`` are written) and
        ``y_final`` float64[n].

        Returns ``(status, t_final, n_filled, n_steps, n_rhs, n_rejected,
        event_index, t_event, t_steps, y_steps)``; ``t_steps``/``y_steps``
        (shape ``(s,)``/``(s, n)``, including ``t0`` and the final point) are
        empty unless ``keep_steps``.
        """
        n = y0.shape[0]
        if n_fixed >= 0 and n != n_fixed:
            raise ValueError("y0 has the wrong size for this solver (built for a fixed state size)")
        n_eval = t_eval.shape[0]
        k0 = np.empty(n)
        k1 = np.empty(n)
        k2 = np.empty(n)
        k3 = np.empty(n)
        k4 = np.empty(n)
        k5 = np.empty(n)
        k6 = np.empty(n)
        k7 = np.empty(n)
        k8 = np.empty(n)
        k9 = np.empty(n)
        k10 = np.empty(n)
        k11 = np.empty(n)
        k12 = np.empty(n)
        k13 = np.empty(n)
        k14 = np.empty(n)
        k15 = np.empty(n)
        F = np.empty((_INTERPOLATOR_POWER, n))
        y = y0.copy()
        y_new = np.empty(n)
        ytmp = np.empty(n)
        zeros = np.zeros(n)
        g_old = np.empty(n_ev)
        g_new = np.empty(n_ev)
        gbuf = np.empty(n_ev)
        ts = np.empty(0)
        ys = np.empty((0, n))
        n_kept = 0
        if keep_steps:
            ts, ys, n_kept = _append_step(ts, ys, n_kept, t0, y0)

        n_steps = 0
        n_rhs = 0
        n_rejected = 0
        j_eval = 0
        event_index = -1
        t_event = np.nan
        status = SUCCESS
        t = t0
        h_abs = 0.0

        rhs(t, y, p, k0)          # f(t, y): stage 0 of the next step (first same as last)
        n_rhs += 1
        if not _all_finite(k0):
            status = NON_FINITE
        elif first_step > 0.0:
            h_abs = first_step
        else:
            # SciPy's select_initial_step (direction +1, order 7).
            interval = abs(t_end - t0)
            d0 = _rms_scaled(y, zeros, y, rtol, atol)
            d1 = _rms_scaled(k0, zeros, y, rtol, atol)
            if d0 < 1e-5 or d1 < 1e-5:
                h0 = 1e-6
            else:
                h0 = 0.01 * d0 / d1
            h0 = min(h0, interval)
            for i in range(n):
                ytmp[i] = y[i] + h0 * k0[i]
            rhs(t + h0, ytmp, p, k1)
            n_rhs += 1
            d2 = _rms_scaled(k1, k0, y, rtol, atol) / h0
            if d1 <= 1e-15 and d2 <= 1e-15:
                h1 = max(1e-6, h0 * 1e-3)
            else:
                h1 = (0.01 / max(d1, d2)) ** (1.0 / (_ERROR_ESTIMATOR_ORDER + 1))
            h_abs = min(100.0 * h0, h1, interval)
            if not math.isfinite(h_abs):
                status = NON_FINITE

        if has_events:
            events(t, y, p, g_old)

        while status == SUCCESS and t < t_end:
            if n_steps >= max_steps:
                status = MAX_STEPS
                break
            min_step = 10.0 * abs(math.nextafter(t, math.inf) - t)
            if h_abs < min_step:
                h_abs = min_step
            rejected = False
            nonfinite = False
            accepted = False
            h = 0.0
            t_new = t
            while h_abs >= min_step:
                h = h_abs
                t_new = t + h
                if t_new > t_end:
                    t_new = t_end
                h = t_new - t
                h_abs = abs(h)

                err = step_stages(t, h, y, p, rtol, atol, k0, k1, k2, k3, k4, k5, k6, k7,
                                  k8, k9, k10, k11, k12, k13, k14, k15, ytmp, y_new)
                n_rhs += _N_STAGES

                if not (math.isfinite(err) and _all_finite(y_new)
                        and _all_finite(k12)):
                    nonfinite = True
                    rejected = True
                    n_rejected += 1
                    h_abs *= _MIN_FACTOR
                    continue
                nonfinite = False
                if err < 1.0:
                    if err == 0.0:
                        factor = _MAX_FACTOR
                    else:
                        factor = min(_MAX_FACTOR, _SAFETY * _err_power(err))
                    if rejected:
                        factor = min(1.0, factor)
                    h_abs *= factor
                    accepted = True
                    break
                h_abs *= max(_MIN_FACTOR, _SAFETY * _err_power(err))
                rejected = True
                n_rejected += 1

            if not accepted:
                status = NON_FINITE if nonfinite else STEP_TOO_SMALL
                break
            n_steps += 1

            # --- events, dense output, t_eval -------------------------------
            have_dense = False
            t_stop = t_new
            fired = -1
            if has_events:
                events(t_new, y_new, p, g_new)
                for k in range(n_events):
                    if g_old[k] > 0.0 and g_new[k] <= 0.0:
                        if not have_dense:
                            dense_stages(t, h, y, y_new, p, k0, k1, k2, k3, k4, k5, k6, k7,
                                         k8, k9, k10, k11, k12, k13, k14, k15, ytmp, F)
                            n_rhs += _N_STAGES_EXTENDED - _N_STAGES - 1
                            have_dense = True
                        tr = locate_event(k, t, t_new, g_old[k], g_new[k],
                                          t, h, y, F, p, ytmp, gbuf)
                        if fired < 0 or tr < t_stop:
                            fired = k
                            t_stop = tr

            while j_eval < n_eval and t_eval[j_eval] <= t_stop:
                if not have_dense:
                    dense_stages(t, h, y, y_new, p, k0, k1, k2, k3, k4, k5, k6, k7,
                                 k8, k9, k10, k11, k12, k13, k14, k15, ytmp, F)
                    n_rhs += _N_STAGES_EXTENDED - _N_STAGES - 1
                    have_dense = True
                _dense_eval(F, y, t, h, t_eval[j_eval], ytmp)
                for i in range(n):
                    y_eval[i, j_eval] = ytmp[i]
                j_eval += 1

            if fired >= 0:
                _dense_eval(F, y, t, h, t_stop, ytmp)
                y[:] = ytmp
                t = t_stop
                event_index = fired
                t_event = t_stop
                status = EVENT
                if keep_steps:
                    ts, ys, n_kept = _append_step(ts, ys, n_kept, t, y)
                break

            tmp = y
            y = y_new
            y_new = tmp
            tmp = k0              # f(t_new, y_new) is the next step's stage 0
            k0 = k12
            k12 = tmp
            t = t_new
            if has_events:
                tmp = g_old
                g_old = g_new
                g_new = tmp
            if keep_steps:
                ts, ys, n_kept = _append_step(ts, ys, n_kept, t, y)

        y_final[:] = y
        return (status, t, j_eval, n_steps, n_rhs, n_rejected, event_index,
                t_event, ts[:n_kept].copy(), ys[:n_kept].copy())

    return core


def make_solver(rhs, events=None, n_events=0, n_state=None):
    """Return the compiled DOP853 core for ``rhs`` (and optional ``events``).

    ``rhs(t, y, p, out)`` and ``events(t, y, p, out)`` must be
    ``numba.njit`` functions; ``events`` writes ``n_events`` values.
    ``n_state``: the state size, if fixed (the step kernels are then unrolled
    over it, and the core refuses any other size); ``None``: any size.  The
    result is cached per ``(rhs, events, n_events, n_state)``, so repeated
    calls do not recompile.  The returned function is itself ``njit``-compiled (lazily, on
    first call) and can be called from other compiled code, e.g. inside
    ``numba.prange``; see the ``core`` docstring for its signature.
    """
    _check_jitted("rhs", rhs)
    n_events = _check_n_events(events, n_events)
    if n_state is not None:
        if isinstance(n_state, bool) or not isinstance(n_state, (int, np.integer)) \
                or not 1 <= n_state <= 64:
            raise ValueError(f"n_state must be None or an integer in [1, 64]; got {n_state!r}")
        n_state = int(n_state)
    key = (rhs, events, n_events, n_state)
    solver = _SOLVER_CACHE.get(key)
    if solver is None:
        solver = _build_core(rhs, _no_events if events is None else events, n_events, n_state)
        _SOLVER_CACHE[key] = solver
    return solver


# ---------------------------------------------------------------------------
# Input validation (shared with ensemble.py).
# ---------------------------------------------------------------------------
def _check_jitted(name, fn):
    if not isinstance(fn, Dispatcher):
        raise TypeError(
            f"{name} must be a numba.njit-compiled function with signature "
            f"{name}(t, y, p, out); got {type(fn).__name__}")


def _check_n_events(events, n_events):
    if isinstance(n_events, bool) or not isinstance(n_events, (int, np.integer)):
        raise ValueError(f"n_events must be an integer >= 0; got {n_events!r}")
    n_events = int(n_events)
    if events is None:
        if n_events != 0:
            raise ValueError(
                f"n_events must be 0 when events is None; got n_events={n_events}")
    else:
        _check_jitted("events", events)
        if n_events < 1:
            raise ValueError(
                f"n_events must be >= 1 when an events function is given; "
                f"got n_events={n_events}")
    return n_events


def _event_names(event_names, n_events):
    if event_names is None:
        return tuple(f"event_{k}" for k in range(n_events))
    names = tuple(str(s) for s in event_names)
    if len(names) != n_events:
        raise ValueError(
            f"event_names must have n_events={n_events} entries; got {len(names)}")
    return names


def _float_array(name, value, ndim):
    try:
        arr = np.array(value, dtype=np.float64, order="C")
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a {ndim}-D array of real numbers") from None
    if arr.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-D array; got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must contain only finite values (no NaN/inf)")
    return arr


def _check_y0(y0):
    y0 = _float_array("y0", y0, 1)
    if y0.size == 0:
        raise ValueError("y0 must have at least one component")
    return y0


def _check_tolerances(rtol, atol, n):
    try:
        rtol_f = float(rtol)
    except (TypeError, ValueError):
        raise ValueError(f"rtol must be a real number in (0, 1); got {rtol!r}") from None
    if not (0.0 < rtol_f < 1.0):
        raise ValueError(f"rtol must be in the open interval (0, 1); got {rtol!r}")
    atol_a = np.array(atol, dtype=np.float64)
    if atol_a.ndim == 0:
        atol_a = np.full(n, float(atol_a))
    elif atol_a.shape != (n,):
        raise ValueError(
            f"atol must be a scalar or have shape ({n},) like y0; got shape {atol_a.shape}")
    if not np.all(np.isfinite(atol_a) & (atol_a > 0.0)):
        raise ValueError(f"atol must be finite and > 0 (every component); got {atol!r}")
    return rtol_f, np.ascontiguousarray(atol_a)


def _check_t_span(t_span):
    try:
        t0, t_end = (float(v) for v in t_span)
    except (TypeError, ValueError):
        raise ValueError(
            f"t_span must be a pair (t0, t_end) of finite reals; got {t_span!r}") from None
    if not (math.isfinite(t0) and math.isfinite(t_end)):
        raise ValueError(f"t_span must be finite; got {t_span!r}")
    if not t_end > t0:
        raise ValueError(
            f"t_span must be increasing (t_end > t0; backward integration is not "
            f"supported); got t0={t0!r}, t_end={t_end!r}")
    return t0, t_end


def _check_t_eval(t_eval, t0, t_end):
    if t_eval is None:
        return np.empty(0)
    t_eval = _float_array("t_eval", t_eval, 1)
    if t_eval.size and (t_eval[0] < t0 or t_eval[-1] > t_end
                        or np.any(t_eval < t0) or np.any(t_eval > t_end)):
        raise ValueError(
            f"t_eval values must lie within t_span [{t0!r}, {t_end!r}]; got range "
            f"[{t_eval.min()!r}, {t_eval.max()!r}]")
    if np.any(np.diff(t_eval) <= 0.0):
        raise ValueError("t_eval must be sorted in strictly increasing order")
    return t_eval


def _check_params(params, ndim=1):
    if params is None:
        return np.empty(0) if ndim == 1 else None
    return _float_array("params", params, ndim)


def _check_max_steps(max_steps):
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) \
            or max_steps < 1:
        raise ValueError(f"max_steps must be an integer >= 1; got {max_steps!r}")
    return int(max_steps)


def _check_first_step(first_step, t0, t_end):
    if first_step is None:
        return 0.0
    h = float(first_step)
    if not (math.isfinite(h) and 0.0 < h <= t_end - t0):
        raise ValueError(
            f"first_step must be in (0, t_end - t0] = (0, {t_end - t0!r}]; "
            f"got {first_step!r}")
    return h


def _status_message(status, t_final, event_name, max_steps, t_end):
    if status == SUCCESS:
        return f"reached t_end={t_final!r}"
    if status == EVENT:
        return f"terminated by event '{event_name}' at t={t_final!r}"
    if status == STEP_TOO_SMALL:
        return (f"step size fell below 10*ulp(t) at t={t_final!r} before t_end="
                f"{t_end!r} (singular or extremely stiff problem?)")
    if status == MAX_STEPS:
        return (f"max_steps={max_steps} accepted steps taken without reaching "
                f"t_end={t_end!r}; stopped at t={t_final!r}")
    if status == NON_FINITE:
        return (f"non-finite (NaN/inf) state or derivative near t={t_final!r}; "
                f"reducing the step did not avoid it")
    return f"unknown status {status}"


# ---------------------------------------------------------------------------
# Python wrapper.
# ---------------------------------------------------------------------------
@dataclass
class IntegrationResult:
    """Result of :func:`integrate`.

    ``t``/``y``: the ``t_eval`` points that were reached and the dense-output
    states there (``y`` has shape ``(n, len(t))`` like SciPy).  Without
    ``t_eval``: the accepted step points if ``keep_steps`` else just
    ``[t0, t_final]``.  ``t_steps``/``y_steps`` (``(s,)``/``(n, s)``) hold the
    step points (incl. ``t0`` and the final point) when ``keep_steps`` is set,
    else ``None``.  ``status``: 0 reached ``t_end``, 1 terminal event,
    -1 step too small, -2 ``max_steps`` exceeded, -3 non-finite state.
    ``n_rhs`` counts every ``rhs`` evaluation (as SciPy's ``nfev``).
    """

    t: np.ndarray
    y: np.ndarray
    t_final: float
    y_final: np.ndarray
    status: int
    message: str
    event_name: Optional[str]
    n_steps: int
    n_rhs: int
    n_rejected: int
    success: bool
    event_index: int = -1
    t_event: float = math.nan
    t_steps: Optional[np.ndarray] = None
    y_steps: Optional[np.ndarray] = None


def integrate(rhs, y0, t_span, params, rtol=1e-10, atol=1e-12, t_eval=None,
              events=None, n_events=0, event_names=None, max_steps=10**8,
              first_step=None, keep_steps=False) -> IntegrationResult:
    """Integrate ``dy/dt = rhs(t, y, params)`` over ``t_span`` with DOP853.

    Parameters
    ----------
    rhs : numba.njit function ``rhs(t, y, p, out)`` writing dy/dt into ``out``.
    y0 : array_like, shape (n,), finite.
    t_span : (t0, t_end) with ``t_end > t0`` (forward integration only).
    params : array_like, shape (m,), finite (``None`` -> empty), passed as ``p``.
    rtol : float in (0, 1).  atol : float or array (n,), > 0.
    t_eval : sorted (strictly increasing) times within ``t_span`` at which the
        7th-order dense output is stored; ``None`` for none.
    events : optional numba.njit ``events(t, y, p, out)`` writing ``n_events``
        values; event k fires (terminally) when value k goes from > 0 to <= 0.
    event_names : names used in ``message``/``event_name`` (default ``event_k``).
    max_steps : maximum number of accepted steps.
    first_step : initial step size (default: SciPy's ``select_initial_step``).
    keep_steps : also return every accepted step point (``t_steps``, ``y_steps``).

    See the module docstring for the method, error norm and step controller;
    on the same problem it takes the same steps as
    ``solve_ivp(method="DOP853")`` up to round-off.
    """
    _check_jitted("rhs", rhs)
    n_events = _check_n_events(events, n_events)
    names = _event_names(event_names, n_events)
    y0 = _check_y0(y0)
    t0, t_end = _check_t_span(t_span)
    rtol, atol = _check_tolerances(rtol, atol, y0.size)
    p = _check_params(params)
    t_eval_a = _check_t_eval(t_eval, t0, t_end)
    max_steps = _check_max_steps(max_steps)
    h0 = _check_first_step(first_step, t0, t_end)
    keep_steps = bool(keep_steps)

    core = make_solver(rhs, events, n_events, n_state=y0.size if y0.size <= 64 else None)
    n = y0.size
    y_eval = np.full((n, t_eval_a.size), np.nan)
    y_final = np.empty(n)
    (status, t_final, n_filled, n_steps, n_rhs, n_rejected, event_index,
     t_event, ts, ys) = core(y0, t0, t_end, p, t_eval_a, rtol, atol,
                             np.int64(max_steps), h0, keep_steps, y_eval, y_final)
    status = int(status)
    event_name = names[event_index] if status == EVENT else None

    t_steps = y_steps = None
    if keep_steps:
        t_steps = ts
        y_steps = np.ascontiguousarray(ys.T)
    if t_eval is not None:
        t_out = t_eval_a[:n_filled].copy()
        y_out = y_eval[:, :n_filled].copy()
    elif keep_steps:
        t_out, y_out = t_steps, y_steps
    else:
        t_out = np.array([t0, t_final])
        y_out = np.stack([y0, y_final], axis=1)

    return IntegrationResult(
        t=t_out, y=y_out, t_final=float(t_final), y_final=y_final,
        status=status,
        message=_status_message(status, float(t_final), event_name, max_steps, t_end),
        event_name=event_name, n_steps=int(n_steps), n_rhs=int(n_rhs),
        n_rejected=int(n_rejected), success=status >= 0,
        event_index=int(event_index), t_event=float(t_event),
        t_steps=t_steps, y_steps=y_steps)
