"""Exact rational functions of ``s`` and the conversions from Python types.

A :class:`RationalFunction` holds the library's exact ``RationalFunction<Rational>``: its
coefficients are big rationals, shown as :class:`fractions.Fraction`. It is made from

- a string, ``"(s^2 + 1)/(s*(s^2 + 2))"`` (decimal literals are exact: ``0.1`` is ``1/10``);
- two coefficient sequences or numpy arrays in descending powers, ``RationalFunction([1, 0, 1],
  [1, 2])``, of ints, Fractions, floats (each float is the exact rational of its binary value),
  numpy numbers or strings (``"2/3"``, ``"0.7527"``);
- a sympy expression in one symbol;
- any object with ``num`` and ``den`` (a python-control ``TransferFunction``, SISO);
- a number (a constant function).

numpy, sympy and python-control are imported only when such an object is converted.
"""

from . import _cauer
from ._cauer import CauerError

__all__ = ["RationalFunction", "as_function"]


def _fractions():
    """`fractions.Fraction`, imported on first use (it imports `decimal`, `re`, `numbers`: a
    third of the time of `import cauer` if done at import)."""
    global Fraction
    if Fraction is None:
        from fractions import Fraction as F

        Fraction = F
    return Fraction


Fraction = None


def _coefficient(x):
    """One coefficient as the exact text the extension reads."""
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if x != x or x in (float("inf"), float("-inf")):
            raise CauerError(f"coefficient {x}: only finite numbers have an exact value")
        n, d = x.as_integer_ratio()
        return f"{n}/{d}"
    if isinstance(x, str):
        return x
    if isinstance(x, _fractions()):
        return f"{x.numerator}/{x.denominator}"
    module = type(x).__module__ or ""
    if module.startswith("numpy"):
        kind = getattr(getattr(x, "dtype", None), "kind", "")
        if kind in "iub":
            return str(int(x))
        if kind == "f":
            return _coefficient(float(x))
        if kind == "c":
            if x.imag != 0:
                raise CauerError(f"coefficient {x}: the coefficients must be real")
            return _coefficient(float(x.real))
    if module.startswith("sympy"):
        if getattr(x, "is_Rational", False):
            return f"{int(x.p)}/{int(x.q)}"
        if getattr(x, "is_Float", False):
            return _coefficient(float(x))
        raise CauerError(f"coefficient `{x}` is not a number")
    if hasattr(x, "numerator") and hasattr(x, "denominator"):
        return f"{int(x.numerator)}/{int(x.denominator)}"
    if isinstance(x, complex):
        if x.imag != 0:
            raise CauerError(f"coefficient {x}: the coefficients must be real")
        return _coefficient(x.real)
    try:
        return _coefficient(float(x))
    except (TypeError, ValueError):
        raise CauerError(f"coefficient {x!r} ({type(x).__name__}) is not a number") from None


def _sequence(c):
    """A coefficient sequence (list, tuple, numpy array) as a list, descending."""
    if isinstance(c, (str, bytes)):
        raise CauerError("coefficients are a sequence of numbers, not a string")
    if hasattr(c, "tolist") and hasattr(c, "ndim"):
        if c.ndim != 1:
            raise CauerError(f"coefficients must be one-dimensional, got shape {c.shape}")
        if c.dtype.kind == "f":
            return c.tolist()
        if c.dtype.kind in "iu":
            return [int(v) for v in c.tolist()]
    try:
        return list(c)
    except TypeError:
        return [c]


def _from_coefficients(num, den):
    n = _sequence(num)
    d = _sequence(den)
    if all(type(v) is float for v in n) and all(type(v) is float for v in d):
        return _cauer.Function.from_floats(n, d)
    return _cauer.Function.from_strings([_coefficient(v) for v in n], [_coefficient(v) for v in d])


def _from_sympy(expr):
    import sympy

    expr = sympy.sympify(expr)
    free = sorted(expr.free_symbols, key=lambda s: s.name)
    if len(free) > 1:
        raise CauerError(
            f"a sympy expression in one symbol (s) is expected, got {', '.join(map(str, free))}"
        )
    s = free[0] if free else sympy.Symbol("s")
    n, d = sympy.fraction(sympy.together(expr))
    try:
        pn = sympy.Poly(sympy.expand(n), s).all_coeffs()
        pd = sympy.Poly(sympy.expand(d), s).all_coeffs()
    except sympy.PolynomialError as e:
        raise CauerError(f"`{expr}` is not a rational function of {s}: {e}") from None
    return _cauer.Function.from_strings([_coefficient(c) for c in pn], [_coefficient(c) for c in pd])


def _siso(c):
    """python-control's `num`/`den` are `[[array]]` for a SISO system."""
    while isinstance(c, (list, tuple)) and len(c) == 1 and isinstance(c[0], (list, tuple)) or (
        isinstance(c, (list, tuple)) and len(c) == 1 and hasattr(c[0], "ndim")
    ):
        c = c[0]
    if isinstance(c, (list, tuple)) and c and isinstance(c[0], (list, tuple)):
        raise CauerError("a single-input single-output system is expected (num and den of one entry)")
    return c


def _raw(obj, den=None):
    """The extension's `Function` for any accepted object."""
    if den is not None:
        return _from_coefficients(obj, den)
    if isinstance(obj, RationalFunction):
        return obj._f
    if isinstance(obj, _cauer.Function):
        return obj
    if isinstance(obj, str):
        return _cauer.Function.parse(obj)
    if isinstance(obj, (int, float, _fractions())) or (
        (type(obj).__module__ or "").startswith("numpy") and getattr(obj, "ndim", 1) == 0
    ):
        return _cauer.Function.from_strings([_coefficient(obj)], ["1"])
    if (type(obj).__module__ or "").startswith("sympy"):
        return _from_sympy(obj)
    if hasattr(obj, "num") and hasattr(obj, "den"):
        num, den = obj.num, obj.den
        if callable(num) or callable(den):
            raise CauerError(f"{type(obj).__name__}.num/.den are methods, not coefficients")
        if hasattr(obj, "dt") and obj.dt not in (0, None):
            raise CauerError("a continuous-time system is expected (dt = 0)")
        return _from_coefficients(_siso(num), _siso(den))
    raise CauerError(
        f"cannot make a rational function from {type(obj).__name__}: give a string, "
        "coefficients (num, den), a sympy expression or an object with num and den"
    )


def as_function(obj, den=None):
    """`obj` as a :class:`RationalFunction` (itself when it already is one)."""
    if isinstance(obj, RationalFunction) and den is None:
        return obj
    return RationalFunction(obj, den)


def _latex_poly(coeffs):
    n = len(coeffs) - 1
    terms = []
    for k, c in enumerate(coeffs):
        if c == 0:
            continue
        p = n - k
        sign = "-" if c < 0 else "+"
        a = abs(c)
        if a.denominator == 1:
            num = str(a.numerator)
        else:
            num = rf"\tfrac{{{a.numerator}}}{{{a.denominator}}}"
        if p == 0:
            body = num
        else:
            var = "s" if p == 1 else f"s^{{{p}}}"
            body = var if a == 1 else f"{num}\\,{var}"
        terms.append((sign, body))
    if not terms:
        return "0"
    out = ("-" if terms[0][0] == "-" else "") + terms[0][1]
    for sign, body in terms[1:]:
        out += f" {sign} {body}"
    return out


class RationalFunction:
    """An exact rational function of ``s`` (normalized: monic denominator, no common factor)."""

    __slots__ = ("_f", "_cache")

    def __init__(self, obj, den=None):
        self._f = _raw(obj, den)
        self._cache = None

    @classmethod
    def _wrap(cls, f):
        r = cls.__new__(cls)
        r._f = f
        r._cache = None
        return r

    @classmethod
    def _from_strings(cls, num, den):
        return cls._wrap(_cauer.Function.from_strings(list(num), list(den)))

    # Coefficients.
    @property
    def num(self):
        """The numerator's coefficients, descending, as Fractions."""
        F = _fractions()
        return tuple(F(c) for c in self._f.num_exact())

    @property
    def den(self):
        """The denominator's coefficients, descending, as Fractions (monic)."""
        F = _fractions()
        return tuple(F(c) for c in self._f.den_exact())

    def to_numpy(self):
        """``(num, den)`` as float64 numpy arrays, descending."""
        import numpy as np

        return np.array(self._f.num_f64()), np.array(self._f.den_f64())

    @property
    def degree(self):
        """``(degree of num, degree of den)``."""
        return (len(self._f.num_exact()) - 1, len(self._f.den_exact()) - 1)

    def to_dict(self):
        """The document of ``cauer tf --json`` (without ``--at``: ``"at"`` is empty)."""
        import json

        d = json.loads(self._f.to_json())
        d["at"] = []
        return d

    def poles(self):
        """The poles as complex numbers (with multiplicity)."""
        return [complex(*p) for p in self.to_dict()["poles"]]

    def zeros(self):
        """The zeros as complex numbers (with multiplicity)."""
        return [complex(*z) for z in self.to_dict()["zeros"]]

    # Values.
    def at_jw(self, w):
        """``F(jw)`` (a pole on the axis raises CauerError)."""
        return self._f.at_jw(float(w))

    def response(self, w):
        """``F(jw)`` at every frequency of ``w`` (rad/s), a complex numpy array."""
        import numpy as np

        return np.array(self._f.response([float(x) for x in np.ravel(w)]), dtype=complex)

    def __call__(self, s):
        """``F(s)``: exact (a Fraction) at a rational ``s``, complex at a complex ``s``."""
        Fraction = _fractions()
        if isinstance(s, (int, Fraction)):
            s = Fraction(s)
            n = sum((c * s ** k for k, c in enumerate(reversed(self.num))), Fraction(0))
            d = sum((c * s ** k for k, c in enumerate(reversed(self.den))), Fraction(0))
            if d == 0:
                raise ZeroDivisionError(f"s = {s} is a pole")
            return n / d
        s = complex(s)

        def horner(c):
            acc = 0j
            for x in c:
                acc = acc * s + x
            return acc

        return horner(self._f.num_f64()) / horner(self._f.den_f64())

    # Arithmetic (exact).
    def __add__(self, o):
        return RationalFunction._wrap(self._f.add(_raw(o)))

    def __radd__(self, o):
        return RationalFunction._wrap(_raw(o).add(self._f))

    def __sub__(self, o):
        return RationalFunction._wrap(self._f.sub(_raw(o)))

    def __rsub__(self, o):
        return RationalFunction._wrap(_raw(o).sub(self._f))

    def __mul__(self, o):
        return RationalFunction._wrap(self._f.mul(_raw(o)))

    def __rmul__(self, o):
        return RationalFunction._wrap(_raw(o).mul(self._f))

    def __truediv__(self, o):
        return RationalFunction._wrap(self._f.div(_raw(o)))

    def __rtruediv__(self, o):
        return RationalFunction._wrap(_raw(o).div(self._f))

    def __neg__(self):
        return RationalFunction._wrap(_raw(-1).mul(self._f))

    def __pow__(self, k):
        if not isinstance(k, int):
            raise CauerError("the exponent must be an integer")
        r = RationalFunction(1)
        base = self if k >= 0 else RationalFunction(1) / self
        for _ in range(abs(k)):
            r = r * base
        return r

    def __eq__(self, o):
        if not isinstance(o, RationalFunction):
            try:
                o = RationalFunction(o)
            except (CauerError, TypeError, ValueError):
                return NotImplemented
        return self._f.equals(o._f)

    def __hash__(self):
        return hash((tuple(self._f.num_exact()), tuple(self._f.den_exact())))

    # Conversions.
    def to_control(self):
        """A python-control ``TransferFunction`` (float coefficients); needs python-control."""
        try:
            import control
        except ImportError:
            raise ImportError("to_control() needs python-control: pip install control") from None
        n, d = self.to_numpy()
        return control.tf(n, d)

    def to_sympy(self, s=None):
        """The function as a sympy expression in ``s`` (exact rationals); needs sympy."""
        import sympy

        s = s if s is not None else sympy.Symbol("s")

        def poly(c):
            k = len(c) - 1
            return sum(sympy.Rational(x.numerator, x.denominator) * s ** (k - i) for i, x in enumerate(c))

        return poly(self.num) / poly(self.den)

    def __reduce__(self):
        return (RationalFunction._from_strings, (self._f.num_exact(), self._f.den_exact()))

    # Display.
    def __str__(self):
        return str(self._f)

    def __repr__(self):
        return f"RationalFunction({str(self._f)!r})"

    def _repr_latex_(self):
        return f"$${self.latex()}$$"

    def latex(self):
        """The function as LaTeX (exact coefficients)."""
        n, d = _latex_poly(self.num), _latex_poly(self.den)
        if d == "1":
            return n
        return rf"\frac{{{n}}}{{{d}}}"
