"""Base class of every railvib model object (pydantic v2, frozen, strict about keys)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationError

from .errors import FieldProblems, ModelError


def _location(loc: tuple[Any, ...], data: Any = None) -> str:
    """Field path such as ``train[0].mass`` from a pydantic error location.

    pydantic puts the tag of a discriminated union (``sprung_mass``) into the location; it is
    recognised by walking ``data`` (the input) alongside the location, and dropped.
    """
    text, node = "", data
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
            node = node[part] if isinstance(node, list | tuple) and part < len(node) else None
            continue
        if part in {"function-after", "function-before"} or "[" in str(part):
            continue  # pydantic's internal validator names
        if isinstance(node, Mapping) and part not in node and node.get("type") == part:
            continue  # the tag of a discriminated union, not a field
        text += f".{part}" if text else str(part)
        node = node.get(part) if isinstance(node, Mapping) else None
    return text


def _joined(where: str, path: str) -> str:
    """The field path ``where`` followed by ``path``, a path relative to it."""
    if not where or not path:
        return where or path
    return where + path if path.startswith("[") else f"{where}.{path}"


def _names(problem: str, where: str) -> bool:
    """Whether ``problem`` starts with the field path ``where`` (or a path below it)."""
    return not where or (problem.startswith(where) and problem[len(where) : len(where) + 1] in
                         {":", ".", "["})  # fmt: skip


def _shown(value: Any, limit: int = 200) -> str:
    """``repr(value)`` cut to ``limit`` characters (an input may be a long list)."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 5] + " ...]"


def problems_of(error: ValidationError, data: Any = None) -> list[str]:
    """One line per pydantic error: field path, offending value, what is valid.

    ``data`` is the validated input; with it, union tags are left out of the field paths.
    """
    lines = []
    for item in error.errors():
        message = item["msg"].removeprefix("Value error, ")
        where = _location(item["loc"], data)
        field = f"{where}: " if where else ""
        tag = f"{where}.type" if where else "type"
        nested = (item.get("ctx") or {}).get("error")
        if isinstance(nested, FieldProblems):
            # a model validator's own problems, each at a path relative to the model
            for path, text in nested.fields:
                at = _joined(where, path)
                lines.append(f"{at}: {text}" if at else text)
        elif isinstance(nested, ModelError):
            # a ModelError raised inside a validator (a catalogue look-up) already names its
            # problems, often by this very field: its lines, with the path once, not its title
            lines += [p if _names(p, where) else f"{field}{p}" for p in nested.problems]
        elif item["type"] == "extra_forbidden":
            lines.append(f"{field}unknown field (check the spelling); got {_shown(item['input'])}")
        elif item["type"] == "missing":
            lines.append(f"{field}required field is missing")
        elif item["type"] == "union_tag_invalid":
            ctx = item["ctx"]
            lines.append(
                f"{tag}: unknown type {ctx['tag']!r}; expected one of {ctx['expected_tags']}"
            )
        elif item["type"] == "union_tag_not_found":
            lines.append(f"{tag}: required field is missing (it selects the kind of model)")
        elif isinstance(item["input"], dict | list):
            lines.append(f"{field}{message}")
        else:
            lines.append(f"{field}{message} (got {_shown(item['input'])})")
    return lines


class _RaisesModelError(type(BaseModel)):
    """Calling a model class with bad input raises ModelError (nested validation is untouched)."""

    def __call__(cls, *args: Any, **kwargs: Any) -> Any:
        try:
            return super().__call__(*args, **kwargs)
        except ValidationError as error:
            raise ModelError(problems_of(error, kwargs), title=f"invalid {cls.__name__}") from None


class Model(BaseModel, metaclass=_RaisesModelError):
    """Frozen, keyword-only, validated model; bad input raises :class:`ModelError`."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)

    @classmethod
    def validate_input(cls, data: Any) -> Any:
        """``model_validate`` that raises :class:`ModelError` listing every problem."""
        try:
            return cls.model_validate(data)
        except ValidationError as error:
            raise ModelError(problems_of(error, data), title=f"invalid {cls.__name__}") from None
