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


def _table(title: str, columns: list[str], numbers: tuple[str, ...] = ()):
    """A table that fits the console: numbers (right-aligned) are never broken, long text
    wraps and folds instead of being cut to "criti…"."""
    from rich.table import Table

    table = Table(title=escape(title), show_edge=False)
    for column in columns:
        number = column in numbers
        table.add_column(escape(column), justify="right" if number else "left",
                         no_wrap=number, overflow="fold")  # fmt: skip
    return table


def _print_table(
    console, title: str, columns: list[str], rows: list[list[str]],
    numbers: tuple[str, ...] = (),
) -> None:  # fmt: skip
    """Print ``rows`` (markup-safe text) as one table, or, where it cannot fit the console
    without cutting words, as a two-column table (column, value) per row."""
    from rich.text import Text

    def longest_word(cell: str) -> int:
        return max((len(word) for word in Text.from_markup(cell).plain.split()), default=0)

    # every column at least as wide as its longest word (header or cell), plus its padding of
    # one space either side and the rule between columns: no word is folded
    needed = sum(max(longest_word(cell) for cell in (escape(column), *(r[i] for r in rows)))
                 for i, column in enumerate(columns)) + 3 * len(columns) - 1  # fmt: skip
    if needed <= console.width:
        table = _table(title, columns, numbers)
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
