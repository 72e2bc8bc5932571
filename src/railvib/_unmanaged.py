"""Contracts without reference counts inside the step kernel.

numba reference-counts an array through its *meminfo*: a compiled call that is too large for
LLVM to inline increments and decrements, with locked instructions, the count of every array
of every named tuple it is passed, used or not (~8 ns an array on this project's machines;
``perf``: 58 % of a sprung-mass residual evaluation, which is passed 74 arrays). An array
whose meminfo is null is not counted (``NRT_incref`` skips a null pointer).

:func:`unmanaged` returns its named tuple unchanged in Python; in compiled code it returns
the same tuple with every array member a view of the same data with a null meminfo. The
views own nothing: they are valid while the caller holds the tuple it passed, which is the
case for the kernel's arguments over the whole call (``railvib._kernels.advance_block``
takes them from Python and returns nothing that holds them).
"""

from __future__ import annotations

_REGISTERED = []


def unmanaged(contract):
    """``contract`` (a named tuple of arrays and scalars); compiled: its array members as
    views without a reference count (see the module docstring)."""
    return contract


def register() -> None:
    """Register the compiled :func:`unmanaged` with numba (once; called by
    ``railvib._jit.register`` before any kernel compiles)."""
    if _REGISTERED:
        return
    from numba import types
    from numba.core import cgutils
    from numba.core.errors import TypingError
    from numba.extending import intrinsic, overload

    @intrinsic
    def _views(typingctx, contract):
        if not isinstance(contract, types.BaseNamedTuple):
            raise TypingError(f"unmanaged: a named tuple, not {contract}")
        for member in contract.types:
            if not isinstance(member, types.Array | types.Number | types.Boolean):
                raise TypingError(f"unmanaged: arrays and scalars only, not {member}")

        def codegen(context, builder, signature, args):
            value = args[0]
            for i, member in enumerate(signature.args[0].types):
                if isinstance(member, types.Array):
                    view = context.make_array(member)(context, builder,
                                                      builder.extract_value(value, i))
                    view.meminfo = cgutils.get_null_value(view.meminfo.type)
                    value = builder.insert_value(value, view._getvalue(), i)
            return value  # (no count to take: its arrays are not counted)

        return contract(contract), codegen

    @overload(unmanaged)
    def _unmanaged(contract):
        return lambda contract: _views(contract)

    _REGISTERED.append(True)
