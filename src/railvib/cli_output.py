"""What the commands print: a console sized for pipes, tables that fit it, the first-run
compile status and errors without a traceback (shared by :mod:`railvib.cli` and
:mod:`railvib.cli_models`)."""

from __future__ import annotations

import os
import sys

import typer
from rich.markup import escape

from .errors import RailvibError


def _console(stderr: bool = False):
    """A console for one command. Emoji codes are off (``:100:`` in user input stays text);
    piped or redirected, lines are $COLUMNS (else 80) wide, not the terminal's width."""
    from rich.console import Console

    stream = sys.stderr if stderr else sys.stdout
    width = None
    if not (hasattr(stream, "isatty") and stream.isatty()):
        columns = os.environ.get("COLUMNS", "")
        width = int(columns) if columns.isdigit() and int(columns) > 0 else 80
    return Console(stderr=stderr, emoji=False, width=width)


def _table(title: str, columns: list[str], numbers: tuple[str, ...] = (),
           widths: list[int] | None = None):  # fmt: skip
    """A table that fits the console: numbers (right-aligned) are never broken, long text
    wraps and folds instead of being cut to "criti…"; ``widths`` fixes the columns' widths
    (:func:`_fitted_widths`)."""
    from rich.table import Table

    table = Table(title=escape(title), show_edge=False, pad_edge=False)
    for i, column in enumerate(columns):
        number = column in numbers
        table.add_column(escape(column), justify="right" if number else "left",
                         no_wrap=number, overflow="fold",
                         width=None if widths is None else widths[i])  # fmt: skip
    return table


def _fitted_widths(shortest: list[int], longest: list[int], available: int) -> list[int]:
    """Column widths within ``available`` characters of text: each column's longest cell,
    the widest column narrowed first, none below ``shortest`` (its longest word)."""
    widths = list(longest)
    while sum(widths) > available:
        slack = [w if w > s else -1 for w, s in zip(widths, shortest, strict=True)]
        widths[slack.index(max(slack))] -= 1
    return widths


def _print_table(
    console, title: str, columns: list[str], rows: list[list[str]],
    numbers: tuple[str, ...] = (), fold: bool = False,
) -> None:  # fmt: skip
    """Print ``rows`` (markup-safe text) as one table, or, where it cannot fit the console
    without cutting words, as a two-column table (column, value) per row; with ``fold`` (a
    long table of short rows) as one table whose long words fold instead."""
    from rich.text import Text

    def words(cell: str) -> list[str]:
        return Text.from_markup(cell).plain.split() or [""]

    cells = [(escape(column), *(r[i] for r in rows)) for i, column in enumerate(columns)]
    shortest = [max(len(w) for cell in column for w in words(cell)) for column in cells]
    longest = [max(Text.from_markup(cell).cell_len for cell in column) for column in cells]
    # the rule between columns and a space either side of it (the edges are not padded)
    available = console.width - 3 * (len(columns) - 1)
    fits = sum(shortest) <= available  # every column as wide as its longest word: none folded
    if fits or fold:
        widths = _fitted_widths(shortest, longest, available) if fits else None
        table = _table(title, columns, numbers, widths)
        for row in rows:
            table.add_row(*row)
        console.print(table)
        return
    for row in rows:
        one = _table(f"{title}: {row[0]}", ["", ""])
        for column, value in zip(columns[1:], row[1:], strict=True):
            one.add_row(escape(column), value)
        console.print(one)


def _first_run_status():
    """On a cold kernel cache, a status line "compiling … (first run only)" while the block
    runs (printed once where stderr is not a terminal); otherwise nothing."""
    from contextlib import nullcontext

    from ._kernels import cache_is_cold
    from .compile import COMPILING

    if not cache_is_cold():
        return nullcontext()
    stderr = _console(stderr=True)
    if not stderr.is_terminal:
        stderr.print(COMPILING, highlight=False)
        return nullcontext()
    return stderr.status(COMPILING)


def _show_warnings() -> None:
    """Print the library's warnings as ``warning: …`` lines on stderr (not Python's
    ``file:line: UserWarning`` form with the source line), once each."""
    import warnings

    def show(message, category, filename, lineno, file=None, line=None) -> None:
        _console(stderr=True).print(f"[bold yellow]warning:[/] {escape(str(message))}",
                                    highlight=False, soft_wrap=True)  # fmt: skip

    warnings.showwarning = show


def _fail(error: Exception) -> None:
    if isinstance(error, typer.Exit):
        raise error
    text = str(error)
    if not isinstance(error, RailvibError | OSError):  # never a traceback (issue 11)
        text = (f"unexpected {type(error).__name__}: {text or 'no message'} (this is a bug in "
                "railvib; please report it with the scenario)")  # fmt: skip
    # escape: messages hold brackets ("train[0]", "[mass]") that rich would take for markup
    _console(stderr=True).print(f"[bold red]error:[/] {escape(text)}", highlight=False,
                                soft_wrap=True)  # fmt: skip
    raise typer.Exit(code=2)
