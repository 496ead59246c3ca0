"""Argument conversion shared by the public modules (private).

The C++ library owns every check of a value and its message (``turboflutter::InvalidArgument``
names the parameter; angles are restated in degrees with the ``_deg`` name by the exception
translator of ``_core``).  This module only turns Python objects into what the binding expects,
refusing what cannot be converted without guessing:

- every helper has the signature ``helper(value, name, ...)``; ``name`` is the caller's
  parameter name (``"stagger_deg"``, ``"strips[2]"``), used in the message;
- a value of the wrong kind is a :class:`ArgumentTypeError` (a ``TypeError`` that is also a
  ``ValueError``): ``None``, ``bool``, text (``'0.5'`` is not a number), a complex number
  with a non-zero imaginary part where a real one is meant, a non-integral count
  (``n_blades=2.5``), an object of another class, an array of the wrong number of dimensions;
- a count beyond the 32-bit range of the C++ ``int`` is a ``ValueError`` (the C++ range check
  would otherwise never see it);
- nothing else is checked here: finiteness and ranges go to C++ unchanged;
- ``n_points``: ``None`` is the default (C++ ``0``) everywhere;
- angles in degrees are converted with :func:`angle` / :func:`angle_array` (exact wrap is the
  C++ side's business).
"""

from __future__ import annotations

import numbers
import operator
from typing import Any, Sequence, Tuple

import numpy as np

__all__ = [
    "ArgumentTypeError",
    "real",
    "optional_real",
    "integer",
    "n_points",
    "seed",
    "flag",
    "text",
    "angle",
    "real_array",
    "complex_array",
    "angle_array",
    "instance",
    "instances",
    "aero",
    "broadcast",
]

_INT_MIN, _INT_MAX = -(2**31), 2**31 - 1


class ArgumentTypeError(TypeError, ValueError):
    """An argument of the wrong kind (a TypeError; also a ValueError for older callers)."""


def _describe(value) -> str:
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape} and dtype {value.dtype}"
    r = repr(value)
    return f"{type(value).__name__} {r if len(r) <= 60 else r[:57] + '...'}"


def _kind_error(name: str, what: str, value) -> ArgumentTypeError:
    return ArgumentTypeError(f"{name} must be {what}, got {_describe(value)}")


def real(value, name: str) -> float:
    """A real scalar as float (numpy scalars and 0-d arrays accepted; a complex value only with a
    zero imaginary part).  Non-finite values pass (C++ checks them)."""
    if value is None or isinstance(value, (bool, np.bool_, str, bytes)):
        raise _kind_error(name, "a real number", value)
    if isinstance(value, numbers.Real):
        try:
            return float(value)
        except OverflowError:
            raise ValueError(f"{name} must be a finite real number, got an integer beyond the double range") from None
    if isinstance(value, numbers.Complex):
        if value.imag != 0:
            raise _kind_error(name, "a real number (not complex)", value)
        return float(value.real)
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iufc":
        return real(value[()], name)
    raise _kind_error(name, "a real number", value)


def optional_real(value, name: str, default: float) -> float:
    """:func:`real`, ``None`` giving ``default``."""
    return default if value is None else real(value, name)


def integer(value, name: str) -> int:
    """An integer (a float only when integral: ``3.0`` yes, ``2.5`` no) within the C++ ``int``."""
    if value is None or isinstance(value, (bool, np.bool_, str, bytes)):
        raise _kind_error(name, "an integer", value)
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    try:
        n = operator.index(value)
    except TypeError:
        try:
            v = real(value, name)
        except TypeError:
            raise _kind_error(name, "an integer", value) from None
        if not (np.isfinite(v) and float(v).is_integer()):
            raise _kind_error(name, "an integer", value) from None
        n = int(v)
    if not _INT_MIN <= n <= _INT_MAX:
        raise ValueError(f"{name} must be an integer in [-2**31, 2**31 - 1] (32 bits), got {n}")
    return n


def seed(value, name: str = "seed") -> int:
    """A seed of a C++ ``std::uint64_t``: an integer in [0, 2**64)."""
    if value is None or isinstance(value, (bool, np.bool_, str, bytes)):
        raise _kind_error(name, "an integer", value)
    try:
        n = operator.index(value[()] if isinstance(value, np.ndarray) else value)
    except (TypeError, IndexError):
        raise _kind_error(name, "an integer", value) from None
    if not 0 <= n < 2**64:
        raise ValueError(f"{name} must be an integer in [0, 2**64) (64-bit unsigned), got {n}")
    return n


def n_points(value, name: str = "n_points") -> int:
    """Collocation points: ``None`` is the default (C++ ``0``); else :func:`integer` (an explicit
    0, the C++ sentinel, is refused: ``None`` says "default")."""
    if value is None:
        return 0
    n = integer(value, name)
    if n == 0:
        raise ValueError(f"{name} must be None (the default) or a number of points >= 2, got 0")
    return n


def flag(value, name: str) -> bool:
    """A bool (numpy bools accepted; 0/1 integers and other objects refused)."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise _kind_error(name, "True or False", value)


def text(value, name: str) -> str:
    """A str (the C++ side checks the choice)."""
    if not isinstance(value, str):
        raise _kind_error(name, "a str", value)
    return value


def angle(value_deg, name: str) -> float:
    """An angle in degrees (:func:`real`) as radians."""
    return float(np.deg2rad(real(value_deg, name)))


def _array(value, name: str, what: str, complex_ok: bool, ndim, shape) -> np.ndarray:
    if value is None or isinstance(value, (str, bytes)):
        raise _kind_error(name, what, value)
    try:
        a = np.asarray(value)
    except (ValueError, TypeError):  # ragged nesting
        raise _kind_error(name, what + " (not a ragged sequence)", value) from None
    if a.dtype.kind == "O" and a.size:
        # e.g. a list of Python ints beyond 64 bits: numbers only (None would become NaN)
        if not all(isinstance(v, numbers.Number) and not isinstance(v, (bool, np.bool_)) for v in a.flat):
            raise _kind_error(name, what, value)
        try:
            a = a.astype(complex if complex_ok else float)
        except (TypeError, ValueError, OverflowError):
            raise _kind_error(name, what, value) from None
    if a.dtype.kind not in "iufc":
        if not (a.size == 0 and a.dtype.kind in "fO"):
            raise _kind_error(name, what, value)
    if a.dtype.kind == "c" and not complex_ok:
        if np.any(a.imag != 0):
            raise ArgumentTypeError(f"{name} must be real, got complex entries (the imaginary part would be lost)")
        a = a.real
    out = np.asarray(a, dtype=complex if complex_ok else float, order="C")  # (keeps 0-d; ascontiguousarray would not)
    if ndim is not None:
        dims = (ndim,) if isinstance(ndim, int) else tuple(ndim)
        if out.ndim not in dims:
            want = " or ".join(f"{d}-D" for d in dims)
            raise ArgumentTypeError(f"{name} must be {want}, got shape {out.shape}")
    if shape is not None and out.shape != tuple(shape):
        raise ValueError(f"{name} must have shape {tuple(shape)}, got {out.shape}")
    return out


def real_array(value, name: str, ndim=None, shape=None, what: str = "real numbers (array_like of float)") -> np.ndarray:
    """A real float64 array (C order).  ``ndim``: allowed number(s) of dimensions; ``shape``:
    the required shape; ``what``: the expected kind, for the message.  Complex input only with
    zero imaginary parts."""
    return _array(value, name, what, False, ndim, shape)


def complex_array(value, name: str, ndim=None, shape=None, what: str = "numbers (array_like of complex)") -> np.ndarray:
    """A complex128 array (C order); see :func:`real_array`."""
    return _array(value, name, what, True, ndim, shape)


def angle_array(value_deg, name: str, ndim=None) -> np.ndarray:
    """Angles in degrees (:func:`real_array`) as radians."""
    return np.deg2rad(real_array(value_deg, name, ndim, what="real numbers (angles in degrees)"))


def instance(value, name: str, cls, what: str = None) -> Any:
    """``value`` when it is an instance of ``cls`` (a class or tuple), else ArgumentTypeError."""
    if not isinstance(value, cls):
        if what is None:
            classes = cls if isinstance(cls, tuple) else (cls,)
            what = " or ".join(f"a {c.__module__}.{c.__qualname__}" for c in classes)
        raise _kind_error(name, what, value)
    return value


def instances(values, name: str, cls) -> list:
    """A non-text sequence whose items are all instances of ``cls`` (``name[i]`` in the message)."""
    if values is None or isinstance(values, (str, bytes, cls)) or not hasattr(values, "__iter__"):
        raise _kind_error(name, f"a sequence of {cls.__module__}.{cls.__qualname__}", values)
    out = list(values)
    for i, v in enumerate(out):
        instance(v, f"{name}[{i}]", cls)
    return out


def aero(value, name: str = "aero"):
    """The ``aero`` argument of the flutter and state-space functions for the binding: None or a
    name pass (C++ checks the name); a callable ``f(strip_index, lambda, ibpa_deg)`` is wrapped
    to be called with the IBPA in radians by C++ and to receive degrees."""
    if value is None or isinstance(value, str):
        return value
    if not callable(value):
        raise _kind_error(name, "None, 'linsub', 'theodorsen', 'none' or a callable", value)
    user = value

    def rad_wrapper(index, lam, sigma):  # the user's callable sees degrees
        return np.asarray(user(index, lam, float(np.rad2deg(sigma))), dtype=complex)

    return rad_wrapper


def broadcast(arrays: Sequence[Tuple[str, np.ndarray]]) -> Tuple[tuple, list]:
    """Broadcast named arrays like numpy; returns the common shape and the flattened arrays.
    An empty argument is named (``ValueError``), as is a pair that does not broadcast."""
    for name, a in arrays:
        if a.size == 0:
            raise ValueError(f"{name} must not be empty")
    try:
        b = np.broadcast_arrays(*[a for _, a in arrays])
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in arrays if a.ndim)
        raise ValueError(f"arguments cannot be broadcast together: {shapes}") from None
    shape = b[0].shape if b else ()
    return shape, [np.ascontiguousarray(x).reshape(-1) for x in b]
