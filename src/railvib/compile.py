"""Compile railvib's numba kernels ahead of their first use.

``railvib compile`` (or ``python -m railvib.compile``) after installing; otherwise the first run
compiles them (25 s to 2 min) and later runs load them from numba's on-disk cache
(:func:`railvib._kernels.cache_is_cold` says whether that cache is still empty).
"""

from __future__ import annotations

COMPILING = "compiling the time-stepping kernels (first run only, 30 s to 2 min)…"
LOADING = "checking the compiled kernels in numba's cache…"


def message() -> str:
    """What :func:`compile_kernels` is about to do: compile (a cold cache) or load."""
    from ._kernels import cache_is_cold

    return COMPILING if cache_is_cold() else LOADING


def compile_kernels() -> None:
    """Compile (or load from the on-disk cache) the compiled kernels by running the built-in
    default scenario and a two-speed batched moving-force sweep of its bridge."""
    from .io import default_scenario
    from .scenario import Scenario
    from .simulate import simulate
    from .studies.batched import batched_speed_summary

    model = default_scenario()
    simulate(model)
    moving = Scenario.model_validate(
        model.model_dump() | {"train": [{"type": "moving_force", "load": 100e3}]}
    )
    batched_speed_summary(moving, [model.speed, 1.5 * model.speed])


def main() -> None:
    import sys
    import time

    start = time.perf_counter()
    print(message(), file=sys.stderr)
    compile_kernels()
    print(f"kernels ready ({time.perf_counter() - start:.1f} s)", file=sys.stderr)


if __name__ == "__main__":
    main()
