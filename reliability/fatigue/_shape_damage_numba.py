"""Compiled (numba) front end of the shape-scaled long-term fatigue damage rate.

:func:`weighted_damage_rate_numba` has exactly the semantics of
:func:`reliability.fatigue._shape_damage.weighted_damage_rate` (read its module docstring:
the shape-scaled representation, the shape-level coefficients, the Weibull laws, the
two-slope closed forms; REFERENCES.md §3.2 for every formula) and shares its validation and
warning texts. It is an optional accelerator (extra ``shipstrength[fast]``): this module
imports without numba (``AVAILABLE`` is then False and the function raises RuntimeError);
callers fall back to the numpy kernel.

Algorithm (one compiled pass, ``numba.prange`` over the points, no per-point arrays):

* per (point, shape): rates ν0, ν_p and bandwidths α1, α2 from the unscaled shape moments
  by the operations of :func:`reliability.fatigue.spectral_methods._parameters` (moment
  inequalities included; a violation is reported back and raised in Python with the
  message of :func:`~reliability.fatigue.spectral_parameters`), then the method's Weibull
  laws (h, scale factor K, rate weights A1, A2) by the formulas of
  ``_shape_damage._method_laws``: Dirlik (1985) D1, D2, D3, Q, R (exponential law 2σQ,
  Rayleigh laws 2√2σ|R| and 2√2σ; narrow-band limit at ν0), Tovo–Benasciutti (2005) weight
  b, Wirsching–Light (1980) λ per slope, narrow band (Miles 1954). Out-of-range Dirlik
  coefficients / TB weights are counted here and warned about in Python.
* per (point, condition) of each law, c = K·s_c, u = Δσ_sw/c, x = u^h: conditions are
  sorted by decreasing s_c within each shape (``_shape_damage._conditions``), so u
  increases along a group, and the loop stops at the first u ≥ x_cut^(1/h)
  (``spectral_methods._negligible_x``: Q(a1) = 0, P(a2) = 1 beyond, the neglected parts
  < 1e-17 of the damage); the rest of the group is Γ(a2) K2 (K/Δσ_sw)^m2 times a suffix sum
  of w_c s_c^m2. Before the cut each pair is evaluated directly,

      d = Γ(a1) K1 v^m Q(a1, x) + Γ(a2) K2 v^m2 P(a2, x),   v = 1/u,  K_i = Δσ_sw^m_i / ā_i,

  (SNCurve.weibull_damage_per_cycle, §3.2(c)) with Q by the finite sums of
  ``spectral_methods._gamma_qp_sums`` in the same order (A&S 6.5.13; 6.5.22 with the
  recurrence 6.5.21: Q(n, x) = e^-x Σ_{j<n} x^j/j!, Q(n+½, x) = erfc(√x) + e^-x Σ_{j<n}
  x^{j+½}/Γ(j+3/2), math.erfc / math.exp), P(a2) = 1 − Q(a2) for x ≥ x_th and, below x_th
  where that difference cancels, by the convergent power series (A&S 6.5.29)
  P(a, x) = x^a e^-x / Γ(a+1) Σ_k x^k / ((a+1)…(a+k)), stopped when a term is below 1e-17
  of the sum (the per-condition code takes scipy.special.gammainc there, which numba
  cannot call). Integer powers are products, half-integer ones one √ more.
* one-slope curves: the closed form Γ(a1)/ā1 A K^m Σ_c w_c s_c^m per (point, shape).

Curves whose a = 1 + m/h of a needed law are not both integer or both half-integer (e.g.
m = 2.7, or m = 3.5 with h = 2), are evaluated by the numpy kernel itself (the fallback
of that kernel is the per-condition scipy code; compiling scipy's incomplete gamma
functions is not worth it for curves no rule uses).

Accuracy: equal to the numpy kernel (and to the per-condition functions on the expanded
moments) to ~1e-14 relative: both evaluate the same closed forms; the differences are
rounding — c^m as products of v = 1/u instead of exp(m ln c − ln ā) (both a few ulp of a
~50-size exponent, ~1e-14), the numpy kernel's split into a suffix sum and a remainder
(≤ 4 ulp-level amplification, its _full_threshold), libm erfc/exp instead of scipy's/numpy's
(≤ 1 ulp each) and the summation order over ~7000 positive terms per point (random-walk
~√n ulp ≈ 1e-14). Tested to 1e-13 (tests/reliability/test_fatigue_shape_damage_numba.py).
The exceptions are those of the numpy kernel (Wirsching–Light at exactly α2 = 1, see there)
and Dirlik coefficients outside the fitted range (D2 < 0 gives terms of both signs, whose
cancellation amplifies the same rounding; warned about).

Threads: ``numba.prange`` over points, scalars only inside (reentrant, nothing shared but
the output rows); the caller chooses the thread count with ``numba.set_num_threads``. Call
it from one Python thread at a time (numba's default "workqueue" threading layer is not
thread safe). The first call compiles (cached on disk by ``cache=True``).
"""

from __future__ import annotations

import math

import numpy as np

from reliability.fatigue import _shape_damage as _sd
from reliability.fatigue import spectral_methods as _sm
from reliability.fatigue.sn_curves import SNCurve

try:
    import numba
except ImportError:  # optional: shipstrength[fast]
    numba = None

__all__ = ["AVAILABLE", "weighted_damage_rate_numba"]

#: True when numba is importable and the compiled kernel can run.
AVAILABLE = numba is not None

#: Method codes of the compiled core (names as in reliability.fatigue.METHODS).
_METHOD_CODES = {"narrowband": 0, "wirsching_light": 1, "dirlik": 2, "tovo_benasciutti": 3}
#: Most finite-sum terms of Q(a2) (a2 ≤ spectral_methods._CLOSED_FORM_MAX_A = 40).
_MAX_TERMS = 48
# Layout of one law's constants in the float64 row passed to the core (see _law_row).
_H, _HALF, _N1, _N2, _UCUT, _XTH, _K1G, _K2G, _M, _M2, _A2, _INV_G2P1, _RECIP = range(13)
_ROW = _RECIP + _MAX_TERMS


def _law_row(plan) -> np.ndarray:
    """Constants of one closed-form two-slope law (``_shape_damage._plan``) as a float row."""
    row = np.zeros(_ROW)
    n1 = round(plan.a1 - plan.frac)
    n2 = round(plan.a2 - plan.frac)
    row[[_H, _HALF, _N1, _N2, _UCUT, _XTH, _K1G, _K2G, _M, _M2, _A2]] = (
        plan.h, plan.frac, n1, n2, plan.u_cut, plan.x_th, plan.k1g, plan.k2g, plan.m, plan.m2, plan.a2)
    row[_INV_G2P1] = 1.0 / math.gamma(plan.a2 + 1.0)
    # term recurrence of _gamma_qp_sums: term_{j+1} = term_j · x · (1/(frac + j + 1))
    row[_RECIP:_RECIP + n2] = [1.0 / (plan.frac + j + 1.0) for j in range(n2)]
    return row


if AVAILABLE:
    _TWO_PI = 2.0 * math.pi
    _TWO_ROOT2 = 2.0 * math.sqrt(2.0)
    _TWO_OVER_ROOT_PI = 2.0 / math.sqrt(math.pi)
    _MOMENT_TOL = _sm._MOMENT_TOL
    _NARROW_TOL = _sm._NARROW_TOL
    _MAX_X = _sm._CLOSED_FORM_MAX_X
    _SERIES_TOL = _sm._NEGLIGIBLE  # stop the P(a, x) series when a term < 1e-17 of the sum

    _jit = numba.njit(cache=True, fastmath=False, error_model="numpy")

    @_jit
    def _pow_hi(v, p):
        """v**p for v > 0 and p ≥ 0 an integer or half-integer: binary powering (+ one √)."""
        n = int(p)
        out = 1.0
        base = v
        while n > 0:
            if n & 1:
                out *= base
            n >>= 1
            if n:
                base *= base
        if p != int(p):
            out *= math.sqrt(v)
        return out

    @_jit
    def _p_series(a, x, inv_gamma_a1):
        """Regularised lower incomplete gamma P(a, x) by its power series (A&S 6.5.29):
        x^a e^-x / Γ(a+1) · Σ_k x^k / ((a+1)…(a+k)); positive terms, for small x."""
        total = 1.0
        term = 1.0
        k = 1.0
        while True:
            term *= x / (a + k)
            total += term
            if term < _SERIES_TOL * total:
                break
            k += 1.0
        return _pow_hi(x, a) * math.exp(-x) * inv_gamma_a1 * total

    @_jit
    def _law_two_slope(law, kk, a1w, a2w, r, w, start, count, suffix_row, sw):
        """Σ over one shape's conditions of w_c [A1 first(c) + A2 second(c)] for one law.

        ``kk`` the scale factor K (c = K s_c), ``a1w``/``a2w`` the rate weights, ``r`` = 1/s_c
        ascending from ``start`` for ``count`` conditions, ``suffix_row[i]`` = Σ_{rank ≥ i}
        w_c s_c^m2 of the group. Module docstring for the formulas."""
        h = law[_H]
        half = law[_HALF] != 0.0
        n1 = int(law[_N1])
        n2 = int(law[_N2])
        u_cut = law[_UCUT]
        x_th = law[_XTH]
        k1g = law[_K1G]
        k2g = law[_K2G]
        m = law[_M]
        m2 = law[_M2]
        uk = sw / kk
        acc = 0.0
        i = 0
        while i < count:
            u = uk * r[start + i]
            if not (u < u_cut):  # Q(a1) = 0, P(a2) = 1 for this and every later condition
                break
            x = u if h == 1.0 else u * u
            xs = min(x, _MAX_X)
            e = math.exp(-xs)
            if half:  # Q(n + ½, x) = erfc(√x) + e^-x √x Σ … (A&S 6.5.22, 6.5.21)
                root = u if h == 2.0 else math.sqrt(xs)
                total = math.erfc(root)
                term = e * root * _TWO_OVER_ROOT_PI
            else:  # Q(n, x) = e^-x Σ_{j<n} x^j / j! (A&S 6.5.13)
                total = 0.0
                term = e
            q1 = 0.0
            for j in range(n2):
                total += term
                if j + 1 == n1:
                    q1 = total
                term = term * xs * law[_RECIP + j]
            if x < x_th:  # 1 − Q(a2) cancels: the series
                p2 = _p_series(law[_A2], x, law[_INV_G2P1])
            else:
                p2 = 1.0 - total
            v = 1.0 / u
            first = k1g * _pow_hi(v, m) * q1
            second = k2g * _pow_hi(v, m2) * p2
            acc += w[start + i] * (a1w * first + a2w * second)
            i += 1
        if i < count:  # the "1" of P(a2) of the negligible rest: Γ(a2) K2 (K/Δσ_sw)^m2 Σ w s^m2
            acc += a2w * k2g * _pow_hi(kk / sw, m2) * suffix_row[i]
        return acc

    @_jit
    def _wl_lambda(m, eps):
        """Wirsching & Light (1980) λ(m, ε) = a + (1 − a)(1 − ε)^b (spectral_methods._wl_lambda)."""
        a = 0.926 - 0.033 * m
        b = 1.587 * m - 2.323
        return a + (1.0 - a) * (1.0 - eps) ** b

    @numba.njit(parallel=True, cache=True, fastmath=False, error_model="numpy")
    def _core(sm, used, group_of, starts, counts, r, w, suffix, gsum, method, two_slope,
              laws, sw, m, ln_a1, gamma1_h1, gamma1_h2, m2):
        """Damage rate per point, flagged (point, shape) count per point, violation per point.

        sm (P, S, 4) moments; used (S,) shapes used by a condition with scale > 0; group_of
        (S,) group of a shape (-1: no condition with scale > 0 and weight > 0); starts,
        counts (S',); r, w (C',) sorted conditions; suffix (S', n_max + 1) suffix sums of
        w s^m2 (two slopes) ; gsum (S',) Σ w s^m per group (one slope); laws (2, _ROW) the
        h = 1 and h = 2 law constants (two slopes)."""
        n_points, n_shapes = sm.shape[0], sm.shape[1]
        out = np.zeros(n_points)
        flags = np.zeros(n_points, dtype=np.int64)
        bad = np.zeros(n_points, dtype=np.int64)
        for p in numba.prange(n_points):
            total = 0.0
            n_flag = 0
            n_bad = 0
            for j in range(n_shapes):
                m0 = sm[p, j, 0]
                m1 = sm[p, j, 1]
                mm2 = sm[p, j, 2]
                m4 = sm[p, j, 3]
                # ---- spectral_methods._parameters, scalar form (same operations)
                active = (m0 > 0.0) and (mm2 > 0.0) and (m4 > 0.0)
                if not active:
                    continue  # no cycles (and no inequality check: as the numpy code)
                alpha1 = m1 / math.sqrt(m0 * mm2)
                alpha2 = mm2 / math.sqrt(m0 * m4)
                lyap = alpha2 / alpha1 if alpha1 > 0.0 else math.inf
                if alpha1 > 1.0 + _MOMENT_TOL or alpha2 > 1.0 + _MOMENT_TOL or lyap > 1.0 + _MOMENT_TOL:
                    n_bad += 1
                    continue
                g = group_of[j]
                if not used[j]:
                    continue
                alpha1 = min(alpha1, 1.0)
                alpha2 = min(alpha2, alpha1)
                nu0 = math.sqrt(mm2 / m0) / _TWO_PI
                nu_p = math.sqrt(m4 / mm2) / _TWO_PI
                narrow = 1.0 - alpha2 < _NARROW_TOL
                sigma = math.sqrt(m0)
                # ---- the method's laws (_shape_damage._method_laws): up to 3 of (h, K, A1, A2)
                n_laws = 0
                h_a = 2.0
                k_a = 0.0
                a1_a = 0.0
                a2_a = 0.0
                h_b = 2.0
                k_b = 0.0
                r_b = 0.0
                h_c = 2.0
                k_c = 0.0
                r_c = 0.0
                if method == 0:  # narrow band, Miles (1954)
                    n_laws = 1
                    k_a = _TWO_ROOT2 * sigma
                    a1_a = nu0
                    a2_a = nu0
                elif method == 1:  # Wirsching & Light (1980), λ per branch
                    n_laws = 1
                    eps = math.sqrt(min(max(1.0 - alpha2 * alpha2, 0.0), 1.0))
                    k_a = _TWO_ROOT2 * sigma
                    a1_a = nu0 * _wl_lambda(m, eps)
                    a2_a = nu0 * _wl_lambda(m2, eps) if two_slope else a1_a
                elif method == 2:  # Dirlik (1985)
                    n_laws = 3
                    if narrow:  # narrow-band limit: the D3 law at ν0 only
                        k_c = _TWO_ROOT2 * sigma
                        r_c = nu0
                    else:  # spectral_methods._dirlik_coefficients
                        gg = alpha2
                        x_m = alpha1 * alpha2
                        g2 = gg * gg
                        d1 = 2.0 * (x_m - g2) / (1.0 + g2)
                        d1sq = d1 * d1
                        den = 1.0 - gg - d1 + d1sq
                        rr = (gg - x_m - d1sq) / den
                        d2 = den / (1.0 - rr)
                        d3 = 1.0 - d1 - d2
                        q = 1.25 * (gg - d3 - d2 * rr) / d1
                        if d2 < 0.0 or d3 < 0.0 or not (q > 0.0):
                            n_flag += 1
                        h_a = 1.0
                        if q > 0.0:
                            k_a = q * (2.0 * sigma)
                            a1_a = nu_p * d1
                            a2_a = a1_a
                        k_b = abs(rr) * (_TWO_ROOT2 * sigma)
                        r_b = nu_p * d2
                        k_c = _TWO_ROOT2 * sigma
                        r_c = nu_p * d3
                else:  # Tovo & Benasciutti (2005)
                    n_laws = 2
                    b = 1.0
                    if not narrow:
                        b = (alpha1 - alpha2) * (
                            1.112 * (1.0 + alpha1 * alpha2 - (alpha1 + alpha2)) * math.exp(2.11 * alpha2)
                            + (alpha1 - alpha2)) / (alpha2 - 1.0) ** 2
                        if b < 0.0 or b > 1.0:
                            n_flag += 1
                    k_a = _TWO_ROOT2 * sigma
                    a1_a = b * nu0
                    a2_a = a1_a
                    k_b = _TWO_ROOT2 * sigma * alpha2
                    r_b = (1.0 - b) * nu_p
                if g < 0:
                    continue
                start = starts[g]
                count = counts[g]
                for li in range(n_laws):
                    if li == 0:
                        hh, kk, aa1, aa2 = h_a, k_a, a1_a, a2_a
                    elif li == 1:
                        hh, kk, aa1, aa2 = h_b, k_b, r_b, r_b
                    else:
                        hh, kk, aa1, aa2 = h_c, k_c, r_c, r_c
                    if not (kk > 0.0) or (aa1 == 0.0 and aa2 == 0.0):
                        continue
                    if not two_slope:  # Γ(a1)/ā1 A K^m Σ_c w s^m
                        gam = gamma1_h1 if hh == 1.0 else gamma1_h2
                        total += aa1 * math.exp(m * math.log(kk) - ln_a1) * gsum[g] * gam
                    else:
                        law = laws[0] if hh == 1.0 else laws[1]
                        total += _law_two_slope(law, kk, aa1, aa2, r, w, start, count, suffix[g], sw)
            out[p] = total
            flags[p] = n_flag
            bad[p] = n_bad
        return out, flags, bad


def weighted_damage_rate_numba(shape_moments, *, moment_scale, shape_index, weights, sn: SNCurve,
                               method: str = "dirlik"):
    """Compiled :func:`reliability.fatigue._shape_damage.weighted_damage_rate` (same semantics).

    D_p = Σ_c weights[c] · d_c [1/s], d_c the damage rate by ``method`` of the condition whose
    moments are ``moment_scale[c] * shape_moments[..., shape_index[c], :]`` (module docstring).

    Parameters
    ----------
    shape_moments : array_like, shape (..., S, 4)
        Moments of orders 0, 1, 2, 4 of each point's stress response to each shape [Pa²,
        Pa²/s, Pa²/s², Pa²/s⁴], finite, ≥ 0, satisfying the moment inequalities.
    moment_scale : array_like, shape (C,)
        Factor of each condition on its shape's moments [-], finite, ≥ 0.
    shape_index : array_like of int, shape (C,)
        Shape of each condition, in [0, S).
    weights : array_like, shape (C,)
        Weight of each condition, finite, ≥ 0.
    sn : SNCurve
        One- or two-slope S-N curve. Two-slope curves whose Weibull laws have no closed form
        (a = 1 + m/h not (half-)integer) are evaluated by the numpy kernel.
    method : str
        One of :data:`reliability.fatigue.METHODS`; all four are compiled.

    Returns
    -------
    ndarray, shape (...)
        Σ_c w_c d_c [1/s] per point; equal to the numpy kernel to ~1e-14 relative.

    Raises
    ------
    RuntimeError
        numba is not installed (install ``shipstrength[fast]`` or use the numpy kernel).
    ValueError
        As the numpy kernel (same checks, same messages).

    Warns
    -----
    ShipStrengthWarning
        As the numpy kernel (Dirlik coefficients / TB weight outside the fitted range at
        (point, shape) pairs used by a condition with moment_scale > 0).

    Notes
    -----
    Threads: numba.prange over points; set the count with ``numba.set_num_threads`` and call
    from one thread at a time. See docs/conventions.md.
    """
    if not AVAILABLE:
        raise RuntimeError("weighted_damage_rate_numba needs numba (pip install 'shipstrength[fast]'); "
                           "use reliability.fatigue._shape_damage.weighted_damage_rate without it")
    mom, scale, idx, w = _sd._validated(shape_moments, moment_scale, shape_index, weights, sn, method)
    lead, n_shapes = mom.shape[:-2], mom.shape[-2]
    laws = np.zeros((2, _ROW))
    if sn.two_slope:
        h_needed = (2.0,) if method in ("narrowband", "wirsching_light", "tovo_benasciutti") else (1.0, 2.0)
        plans = {h: _sd._plan(sn, h) for h in (1.0, 2.0)}
        if not all(plans[h].closed for h in h_needed):
            return _sd.weighted_damage_rate(mom, moment_scale=scale, shape_index=idx, weights=w, sn=sn,
                                            method=method)
        for row, h in enumerate((1.0, 2.0)):
            if plans[h].closed:
                laws[row] = _law_row(plans[h])
    flat = np.ascontiguousarray(mom.reshape(-1, n_shapes, 4), dtype=np.float64)
    cond = _sd._conditions(scale, idx, w, n_shapes)
    used = np.zeros(n_shapes, dtype=np.bool_)
    used[idx[scale > 0]] = True
    group_of = np.full(n_shapes, -1, dtype=np.int64)
    group_of[cond.shapes] = np.arange(cond.shapes.size)
    if cond.s.size:
        suffix = _sd._suffix_table(cond, sn.m2) if sn.two_slope else np.zeros((cond.shapes.size, 1))
        gsum = np.zeros(cond.shapes.size) if sn.two_slope else _sd._group_sums(cond, sn.m)
    else:
        suffix, gsum = np.zeros((0, 1)), np.zeros(0)
    out, flags, bad = _core(
        flat, used, group_of, cond.starts.astype(np.int64), cond.counts.astype(np.int64),
        np.ascontiguousarray(cond.r, dtype=np.float64), np.ascontiguousarray(cond.w, dtype=np.float64),
        np.ascontiguousarray(suffix, dtype=np.float64), np.ascontiguousarray(gsum, dtype=np.float64),
        _METHOD_CODES[method], bool(sn.two_slope), laws,
        float(sn.switch_range) if sn.two_slope else 1.0, float(sn.m), float(sn.ln_a1),
        float(_sd._plan(sn, 1.0).gamma_a1), float(_sd._plan(sn, 2.0).gamma_a1),
        float(sn.m2) if sn.two_slope else 0.0)
    if bad.any():
        _sm.spectral_parameters(*np.moveaxis(mom, -1, 0))  # raises the documented message
        raise AssertionError("unreachable: compiled check and spectral_parameters disagree")
    if method in ("dirlik", "tovo_benasciutti"):
        _sd._warn_flagged(method, int(flags.sum()))
    return out.reshape(lead)
