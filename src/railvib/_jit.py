"""Lazy ``numba.extending.register_jitable``: mark at import, register at compile time.

``register_jitable`` returns the function unchanged after registering a numba overload for it,
but it imports numba (about a second). :func:`jitable` only records the function and its options
and returns it unchanged, so the plain-NumPy path never imports numba; :func:`register`
(called by every compile step, before ``numba.njit``) registers each recorded function once.
Code of your own that calls a railvib kernel function from a ``numba.njit`` function calls
:func:`register` first.
"""

from __future__ import annotations

_RECORDED: list[tuple[object, dict]] = []
_REGISTERED: set[int] = set()


def jitable(fn=None, **options):
    """Record ``fn`` (and ``register_jitable`` options such as ``inline="always"``); return it
    unchanged. Used as ``@jitable`` or ``@jitable(inline="always")``."""

    def mark(function):
        _RECORDED.append((function, dict(options)))
        return function

    return mark if fn is None else mark(fn)


def register() -> None:
    """Register every recorded function with ``numba.extending.register_jitable`` (once each)."""
    from numba.extending import register_jitable

    from . import _unmanaged

    _unmanaged.register()
    for function, options in list(_RECORDED):
        if id(function) in _REGISTERED:
            continue
        if options:
            register_jitable(**options)(function)
        else:
            register_jitable(function)
        _REGISTERED.add(id(function))
