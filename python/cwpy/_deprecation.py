"""Old spellings of the public API, kept for one release (docs/conventions.md).

One decorator, :func:`old_spellings`, covers both kinds of change:

- a renamed keyword (``radii=`` -> ``hbr=``): the old keyword is accepted, moved to the new one, and a
  :class:`DeprecationWarning` names the new spelling;
- a changed positional order (``stm(n, t)`` -> ``stm(t, n=n)``): in the new order the reference
  orbit (``n``, and ``e``, ``nu0``) is keyword-only, so a call with more positional arguments than
  the new signature takes can only be the old layout. Those positional arguments are then read by
  their old names -- the call keeps its old meaning -- and the warning shows the new spelling. A
  new-order call never takes this path, so an old call is never silently misread.

Every message starts with ``"cwpy."`` (the test suite turns exactly those warnings into errors).
"""

from __future__ import annotations

import functools
import warnings
from typing import Any, Callable, Dict, Optional, Sequence, TypeVar, cast

F = TypeVar("F", bound=Callable[..., Any])

#: The release in which the old spellings go away.
REMOVED_IN = "0.3"


def warn(message: str, stacklevel: int = 3) -> None:
    """Emit a :class:`DeprecationWarning` for the caller of a public function."""
    warnings.warn(f"cwpy.{message} (the old spelling is removed in cwpy {REMOVED_IN}; see "
                  "docs/conventions.md)", DeprecationWarning, stacklevel=stacklevel)


def old_spellings(*, positional: Optional[Sequence[str]] = None, new_positional: int = 0,
                  renamed: Optional[Dict[str, str]] = None, new_call: str = "") -> Callable[[F], F]:
    """Accept the old positional layout and the old keyword names of a function.

    Parameters
    ----------
    positional : sequence of str, optional
        The old positional parameter names, in the old order (e.g. ``("n", "t")`` for
        ``stm(n, t)``). Used when a call passes more than ``new_positional`` positional arguments.
    new_positional : int
        How many positional arguments the new signature takes (those before its ``*``).
    renamed : dict, optional
        Old keyword -> new keyword.
    new_call : str
        The new spelling shown in the warning, e.g. ``"stm(t, n=n)"``.
    """
    renamed = dict(renamed or {})

    def decorate(func: F) -> F:
        name = func.__name__

        @functools.wraps(func)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            for old, new in renamed.items():
                if old in kwargs:
                    if new in kwargs:
                        raise TypeError(f"{name}() got both {old!r} (deprecated) and {new!r}")
                    warn(f"{name}({old}=...) is deprecated: use {new}=...")
                    kwargs[new] = kwargs.pop(old)
            if positional is not None and len(args) > new_positional:
                if len(args) > len(positional):
                    raise TypeError(f"{name}() takes at most {len(positional)} positional "
                                    f"arguments in its deprecated order ({len(args)} given)")
                old_names = tuple(positional[:len(args)])
                for key in old_names:
                    if key in kwargs or renamed.get(key, key) in kwargs:
                        raise TypeError(f"{name}() got multiple values for argument {key!r}")
                warn(f"{name}({', '.join(old_names)}): this positional order is deprecated; "
                     f"use {new_call or name + '(...)'}")
                kwargs.update((renamed.get(k, k), v) for k, v in zip(old_names, args))
                args = ()
            return func(*args, **kwargs)

        return cast(F, wrapper)

    return decorate
