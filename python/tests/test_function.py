"""Rational functions: every way in and out, exactly."""

from fractions import Fraction
import pickle

import numpy as np
import pytest

import cauer
from cauer import RationalFunction as RF


def test_parse_is_exact_and_normalized():
    f = RF("(2*s^2 + 2)/(2*s)")
    assert f.num == (Fraction(1), Fraction(0), Fraction(1))
    assert f.den == (Fraction(1), Fraction(0))
    assert RF("0.1").num == (Fraction(1, 10),)
    assert str(RF("(s^2+1)/(s+2)")) == "(s^2 + 1)/(s + 2)"


def test_coefficients_of_every_type():
    expected = RF("(s + 1/3)/(s^2 + 0.5*s + 2)")
    assert RF([1, Fraction(1, 3)], [1, 0.5, 2]) == expected
    assert RF(["1", "1/3"], ["1", "0.5", "2"]) == expected
    assert RF(np.array([3, 1]), np.array([3, 1.5, 6])) == expected
    assert RF([np.int64(3), np.int64(1)], [np.float64(3), 1.5, 6]) == expected


def test_floats_are_the_rationals_they_denote():
    f = RF([0.1], [1.0])
    assert f.num[0] == Fraction(0.1) != Fraction(1, 10)
    with pytest.raises(cauer.CauerError):
        RF([float("nan")], [1.0])
    with pytest.raises(cauer.CauerError):
        RF([1.0], [float("inf")])


def test_numpy_round_trip():
    n, d = np.array([2.0, 3.5, 1.25]), np.array([1.0, 0.75, 0.5, 0.125])
    f = RF(n, d)
    n2, d2 = f.to_numpy()
    assert n2.dtype == np.float64 and np.array_equal(n2, n) and np.array_equal(d2, d)
    assert RF(*f.to_numpy()) == f


def test_fraction_round_trip():
    f = RF("(3*s^3 + s/7 + 2/9)/(s^2 + 5/11)")
    assert RF(f.num, f.den) == f
    assert all(isinstance(c, Fraction) for c in f.num + f.den)


def test_sympy_round_trip():
    sympy = pytest.importorskip("sympy")
    s = sympy.Symbol("s")
    e = (s**2 + sympy.Rational(1, 3)) / (s * (s + 2))
    f = RF(e)
    assert f == RF("(s^2 + 1/3)/(s^2 + 2*s)")
    assert sympy.simplify(f.to_sympy(s) - e) == 0


class FakeTransferFunction:
    """What python-control's TransferFunction looks like to cauer: SISO `num[0][0]`."""

    def __init__(self, num, den):
        self.num = [[np.array(num, dtype=float)]]
        self.den = [[np.array(den, dtype=float)]]
        self.dt = 0


def test_objects_with_num_and_den():
    f = RF(FakeTransferFunction([1, 2], [1, 3, 5]))
    assert f == RF("(s + 2)/(s^2 + 3*s + 5)")


def test_to_control_when_installed():
    control = pytest.importorskip("control")
    f = RF("(s + 2)/(s^2 + 3*s + 5)")
    g = f.to_control()
    assert RF(g) == f


def test_arithmetic_and_values():
    z = RF("1/(s + 1)")
    assert z + 1 == RF("(s + 2)/(s + 1)")
    assert 1 / z == RF("s + 1")
    assert z * z == RF("1/(s^2 + 2*s + 1)")
    assert (z - z) == 0
    assert z ** 2 == z * z
    assert z(1) == Fraction(1, 2)
    assert abs(z(1j) - 1 / (1 + 1j)) < 1e-15
    assert abs(z.at_jw(1.0) - 1 / (1 + 1j)) < 1e-15
    r = z.response(np.array([0.0, 1.0]))
    assert r.shape == (2,) and abs(r[0] - 1) < 1e-15
    with pytest.raises(cauer.CauerError):
        z / 0
    with pytest.raises(cauer.CauerError):
        RF("1/s").at_jw(0.0)


def test_pickle_and_hash():
    f = RF("(s^2 + 1/3)/(s + 2)")
    g = pickle.loads(pickle.dumps(f))
    assert g == f and hash(g) == hash(f)


def test_latex_and_repr():
    f = RF("(s^2 + 1/3)/(2*s + 4)")
    assert f.latex() == r"\frac{\tfrac{1}{2}\,s^{2} + \tfrac{1}{6}}{s + 2}"
    assert f._repr_latex_().startswith("$$")
    assert repr(f) == "RationalFunction('(0.5*s^2 + 0.166667)/(s + 2)')" or "RationalFunction(" in repr(f)


def test_poles_and_zeros():
    f = RF("(s^2 + 4)/((s + 1)*(s + 3))")
    assert sorted(p.real for p in f.poles()) == pytest.approx([-3, -1])
    assert sorted(z.imag for z in f.zeros()) == pytest.approx([-2, 2])


def test_to_dict_is_the_cli_tf_document(cli):
    text = "(s^2+1)*(s^2+3)/(s*(s^2+2))"
    assert RF(text).to_dict() == cli("tf", text)


def test_parse_error_is_located():
    with pytest.raises(cauer.ParseError) as e:
        RF("(s + 1")
    assert e.value.line == 1 and e.value.column >= 1
    assert e.value.rendered
    with pytest.raises(cauer.ParseError) as e:
        RF("s + x")
    assert "unknown name" in str(e.value) and e.value.column == 5


def test_limits_are_errors_not_hangs():
    with pytest.raises(cauer.CauerError):
        RF("s^100000")
    with pytest.raises(cauer.LimitExceeded):
        RF([1] * 5000, [1])


def test_exceptions_are_cauer_errors_and_pickle():
    with pytest.raises(cauer.ParseError) as e:
        RF("s +* 1")
    assert isinstance(e.value, cauer.CauerError) and isinstance(e.value, ValueError)
    assert type(e.value).__module__ == "cauer"
    again = pickle.loads(pickle.dumps(e.value))
    assert type(again) is cauer.ParseError and again.column == e.value.column
    assert str(again) == str(e.value)
