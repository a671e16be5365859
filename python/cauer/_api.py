"""The functions of the package: each converts its Python arguments, makes one call into the
extension (which releases the GIL for long work) and wraps the typed result."""

from . import _cauer
from ._cauer import CauerError
from ._function import RationalFunction, _coefficient, _raw, as_function
from ._results import (
    FitResult,
    MatrixPassivityReport,
    Network,
    PartialFractions,
    PassivityReport,
    Reduction,
    TwoPort,
)

__all__ = [
    "passivity",
    "realize",
    "pfe",
    "expand",
    "twoport",
    "reduce",
    "fit",
]


def _is_matrix(z):
    if isinstance(z, TwoPort):
        return True
    if isinstance(z, (list, tuple)) and len(z) == 2 and all(
        isinstance(r, (list, tuple)) and len(r) == 2 for r in z
    ):
        return True
    return getattr(z, "shape", None) == (2, 2)


def passivity(z):
    """The exact positive-real test of ``z`` (anything :class:`RationalFunction` accepts), or of
    a 2x2 impedance matrix (nested sequences of functions, or a :class:`TwoPort`, converted to
    its ``z`` form). The report is truthy when positive real."""
    if _is_matrix(z):
        if isinstance(z, TwoPort):
            m = z.to_form("z")
            e = [[m._raw.entry(i, j) for j in range(2)] for i in range(2)]
        else:
            e = [[_raw(z[i][j]) for j in range(2)] for i in range(2)]
        return MatrixPassivityReport(_cauer.passivity_matrix(e[0][0], e[0][1], e[1][0], e[1][1]))
    return PassivityReport(_cauer.passivity(_raw(z)))


def _kt(kt):
    if kt is None:
        return None
    return _coefficient(kt)


def realize(z, form="auto", domain="electrical", kt=None, analogy=None, grounded=False, name="Z"):
    """Realizes ``z`` as a network, verified by recomputing its impedance.

    ``form``: ``foster1 foster2 cauer1 cauer2 ladder brune bott_duffin auto`` (continued
    fractions are ``cauer1``/``cauer2``). ``domain``: ``electrical``, ``translational``,
    ``rotational``. ``kt``: a motor constant (the electrical network shows ``K_T^2 / Z``);
    ``analogy``: ``force_voltage`` or ``force_current``. ``grounded``: the port's second
    terminal is the inertial frame. Raises :class:`NotPositiveReal` when no passive network
    can exist, :class:`RealizationError` when the method cannot build one.
    """
    return Network(
        _cauer.realize(_raw(z), form, domain, _kt(kt), analogy, bool(grounded), name)
    )


def pfe(z):
    """The exact partial fractions of ``z``, each term classified by the positive-real test,
    and the passive/active split (``cauer pfe``)."""
    return PartialFractions(_cauer.pfe(_raw(z)))


expand = pfe


_SECTION_KINDS = ("series", "shunt", "transformer", "gyrator")


def _section(s):
    if isinstance(s, str):
        text = s.strip()
        for kind in _SECTION_KINDS:
            if text.startswith(kind + "(") and text.endswith(")"):
                return (kind, _raw(text[len(kind) + 1 : -1]))
        raise CauerError(
            f"section `{s}` must be series(Z), shunt(Y), transformer(N) or gyrator(R)"
        )
    kind, value = s
    return (kind, _raw(value))


def twoport(*sections, form="abcd"):
    """The exact matrix of a chain of sections, port 1 first, in ``form`` (``abcd z y h g``).

    A section is a string ``"series(2*s)"`` or a pair ``("shunt", Y)``; a 2x2 nested sequence of
    functions is taken as a matrix already in ``form``.
    """
    if len(sections) == 1 and _is_matrix(sections[0]) and not isinstance(sections[0], str):
        z = sections[0]
        if isinstance(z, TwoPort):
            return z.to_form(form)
        e = [[_raw(z[i][j]) for j in range(2)] for i in range(2)]
        return TwoPort(_cauer.twoport_matrix(e, form))
    if len(sections) == 1 and isinstance(sections[0], list):
        sections = tuple(sections[0])
    return TwoPort(_cauer.twoport([_section(s) for s in sections], form))


def _array(x, name):
    import numpy as np

    if hasattr(x, "toarray"):
        x = x.toarray()
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 0:
        a = a.reshape(1, 1)
    if a.ndim != 2:
        raise CauerError(f"{name} must be a 2-D array, got shape {a.shape}")
    return a


def reduce(a, b=None, c=None, d=None, *, order=None, tol=None, gap=None, method="balanced",
           stable_part=False, measure=True, dense=False, adi_tol=1e-12):
    """Balanced truncation (``method``: ``balanced``, ``match_dc``, ``pr_balanced``).

    ``reduce(A, B, C, D, ...)`` on arrays (MIMO; each float64 array is read once into the
    library's matrix, with no other copy), or
    ``reduce(G, ...)`` on a transfer function (anything :class:`RationalFunction` accepts) or
    an object with ``A, B, C, D`` (a python-control ``StateSpace``). The order is ``order``,
    or the smallest whose bound is at most ``tol``, or the first gap of ratio ``gap``, or by
    default the largest gap. ``measure=False`` skips the measured error and the passivity
    verdict (the work SLICOT's AB09AD does, no more).

    A scipy sparse ``A`` takes the low-rank route (ADI to the relative Lyapunov residual
    ``adi_tol``, balanced truncation, no measured error: ``route: "sparse-lradi"``, as
    ``cauer reduce --ss`` with a sparse ``A``); ``dense=True`` densifies it instead.
    """
    if b is None and c is None and d is None:
        if all(hasattr(a, k) for k in ("A", "B", "C", "D")) and not isinstance(a, str):
            a, b, c, d = a.A, a.B, a.C, a.D
        else:
            return Reduction(
                _cauer.reduce_tf(_raw(a), order, tol, gap, method, bool(stable_part), bool(measure))
            )
    if b is None or c is None:
        raise CauerError("reduce(A, B, C, D): give B and C (D defaults to zero)")
    if hasattr(a, "tocoo") and not dense:
        if method != "balanced" or stable_part:
            raise CauerError(
                "a sparse A is reduced by balanced truncation only; give dense=True for the "
                "other methods"
            )
        coo = a.tocoo()
        if coo.shape[0] != coo.shape[1]:
            raise CauerError(f"A must be square, got shape {coo.shape}")
        B, C = _array(b, "B"), _array(c, "C")
        D = _array(d, "D") if d is not None else __import__("numpy").zeros((C.shape[0], B.shape[1]))
        text = _cauer.reduce_sparse_json(
            coo.shape[0], coo.row.tolist(), coo.col.tolist(), coo.data.astype(float).tolist(),
            B, C, D, order, tol, gap, float(adi_tol), bool(measure),
        )
        return Reduction(None, {"json": text})
    A, B, C = _array(a, "A"), _array(b, "B"), _array(c, "C")
    if d is None:
        import numpy as np

        D = np.zeros((C.shape[0], B.shape[1]))
    else:
        D = _array(d, "D")
    if order is not None:
        order = int(order)
        if order < 0:
            raise CauerError(f"order must be 0 or more, got {order}")
    return Reduction(
        _cauer.reduce_ss(A, B, C, D, order, tol, gap, method, bool(stable_part), bool(measure))
    )


def fit(freqs, values=None, *, unit="hz", parameter=None, order=None, tol=None, max_order=30,
        passive=False, realize=None, domain="electrical", analogy=None, grounded=False):
    """Vector fitting of frequency-response data.

    ``fit(freqs, values)``: ``freqs`` in Hz (``unit="rad/s"`` for rad/s), ``values`` complex,
    shape ``(N,)`` for a one-port or ``(N, p, p)``. ``fit(network)``: any object with ``f`` (Hz)
    and ``z``, ``y`` or ``s`` arrays (a scikit-rf ``Network``; ``parameter`` chooses, default
    ``z``); for arrays, ``parameter`` (``z``, ``y``, ``s``) says what they hold (unstated: an
    immittance, as a CSV file without a header). ``order`` fixes the number of poles, else the
    lowest order reaching ``tol`` (default 1e-3) up to ``max_order``. ``passive`` enforces passivity; ``realize`` (a form
    name) realizes a passive one-port fit in ``domain``.
    """
    import numpy as np

    if values is None:
        obj = freqs
        p = parameter or "z"
        if not hasattr(obj, "f") or not hasattr(obj, p):
            raise CauerError("fit(obj) needs an object with `f` and `z`/`y`/`s` arrays")
        freqs = np.asarray(obj.f, dtype=float)
        values = np.asarray(getattr(obj, p))
        unit = "hz"
        parameter = p
    # Not stated (as in a CSV file without a parameter): an immittance for the passivity test.
    parameter = parameter or "unknown"
    w = np.asarray(freqs, dtype=float).ravel()
    if unit in ("hz", "Hz"):
        w = 2.0 * np.pi * w
    elif unit not in ("rad/s", "rad_s"):
        raise CauerError(f"unit `{unit}`: expected hz or rad/s")
    v = np.asarray(values, dtype=complex)
    if v.ndim == 1:
        ports = 1
    elif v.ndim == 3 and v.shape[1] == v.shape[2]:
        ports = v.shape[1]
    else:
        raise CauerError(f"values must have shape (N,) or (N, p, p), got {v.shape}")
    if v.shape[0] != w.shape[0]:
        raise CauerError(f"{w.shape[0]} frequencies but {v.shape[0]} values")
    return FitResult(
        _cauer.fit_data(
            w.tolist(), v.ravel().tolist(), ports, parameter, order, tol, int(max_order),
            bool(passive), realize, domain, analogy, bool(grounded),
        )
    )
