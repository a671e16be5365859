"""A hypothesis fuzz of the entry points: any input gives a result or a `cauer.CauerError`,
never a crash, a `PanicException` or another exception type."""

import numpy as np
from hypothesis import HealthCheck, given, settings, strategies as st

import cauer

ALPHABET = "s0123456789.+-*/^() exy_,e"
exprs = st.text(alphabet=ALPHABET, max_size=40)
coeffs = st.lists(
    st.one_of(
        st.integers(-10**6, 10**6),
        st.floats(allow_nan=True, allow_infinity=True, width=64),
        st.fractions(max_denominator=10**6),
        st.text(alphabet="0123456789./-e", max_size=8),
    ),
    min_size=0,
    max_size=6,
)
FAST = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def attempt(call, *args, **kwargs):
    try:
        return call(*args, **kwargs)
    except cauer.CauerError:
        return None


@FAST
@given(exprs)
def test_expressions(text):
    f = attempt(cauer.RationalFunction, text)
    if f is not None:
        assert cauer.RationalFunction(f.num, f.den) == f
        attempt(cauer.passivity, f)
        attempt(cauer.pfe, f)


@FAST
@given(coeffs, coeffs)
def test_coefficients(num, den):
    f = attempt(cauer.RationalFunction, num, den)
    if f is not None:
        attempt(cauer.passivity, f)


@settings(max_examples=60, deadline=None)
@given(exprs, st.sampled_from(["auto", "foster1", "foster2", "cauer1", "cauer2", "brune", "bott_duffin", "ladder", "x"]),
       st.sampled_from(["electrical", "translational", "rotational", "?"]))
def test_realize(text, form, domain):
    n = attempt(cauer.realize, text, form=form, domain=domain)
    if n is not None:
        assert n.verified


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 6), st.integers(0, 8),
       st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=64, max_size=64),
       st.sampled_from(["balanced", "match_dc", "pr_balanced"]), st.booleans())
def test_reduce(n, order, values, method, stable_part):
    v = np.array(values)
    a = v[: n * n].reshape(n, n) - 2e3 * np.eye(n) * (values[0] > 0)
    b = v[n * n : n * n + n].reshape(n, 1)
    c = v[40 : 40 + n].reshape(1, n)
    d = v[63:64].reshape(1, 1)
    attempt(cauer.reduce, a, b, c, d, order=order, method=method, stable_part=stable_part)


@settings(max_examples=40, deadline=None)
@given(st.text(max_size=300))
def test_model_text(text):
    attempt(cauer.check, text)
    m = attempt(cauer.Model.from_text, "cauer 1\n" + text)
    if m is not None:
        m.run()
