"""cauer: network synthesis from Python.

Exact positive-real tests with certificates, partial fractions, two-port matrices, balanced
truncation, vector fitting, and realization as verified mechanical or electrical networks; the
models of the ``.bg`` language run with :class:`Model`. Every result has ``to_dict()``, equal to
the JSON the ``cauer`` command prints with ``--json``.

``import cauer`` loads only the extension: numpy, sympy and python-control are imported when a
call first needs them.
"""

from ._cauer import (
    __version__,
    CauerError,
    FitError,
    LimitExceeded,
    ModelError,
    NotPositiveReal,
    ParseError,
    RealizationError,
    ReductionError,
)
from ._function import RationalFunction, as_function
from ._api import expand, fit, passivity, pfe, realize, reduce, twoport
from ._results import (
    Element,
    Figure,
    FitResult,
    MatrixPassivityReport,
    Network,
    PartialFractions,
    PassivityReport,
    Reduction,
    TwoPort,
)
from ._model import CheckReport, Diagnostic, Model, RunReport, check

tf = RationalFunction

__all__ = [
    "__version__",
    "CauerError",
    "FitError",
    "LimitExceeded",
    "ModelError",
    "NotPositiveReal",
    "ParseError",
    "RealizationError",
    "ReductionError",
    "RationalFunction",
    "tf",
    "as_function",
    "passivity",
    "realize",
    "pfe",
    "expand",
    "twoport",
    "reduce",
    "fit",
    "Model",
    "RunReport",
    "CheckReport",
    "Diagnostic",
    "check",
    "Element",
    "Figure",
    "FitResult",
    "MatrixPassivityReport",
    "Network",
    "PartialFractions",
    "PassivityReport",
    "Reduction",
    "TwoPort",
]
