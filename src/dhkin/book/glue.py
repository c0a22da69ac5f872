"""Values for the book's text, glued by myst-nb where the book is built, ignored elsewhere.

Exercise solutions quote computed values with MyST's ``{glue:text}`` role; the value comes
from ``myst_nb.glue`` in a hidden cell. myst-nb belongs to the book build (the ``book``
extra), not to the environments readers run the notebooks in: Binder installs only
``binder/requirements.txt``, Colab only dhkin. :func:`glue` is myst-nb's glue where myst-nb
is installed and does nothing otherwise (``display=False`` glue shows nothing in Jupyter
either), so the same notebook runs in all of them.
"""

from __future__ import annotations

from IPython.display import display as _show

try:
    from myst_nb import glue as _myst_glue
except ImportError:  # Binder, Colab, a plain Jupyter: nothing reads glued values there
    _myst_glue = None

__all__ = ["glue"]


def glue(name: str, value, display: bool = False) -> None:
    """Store ``value`` under ``name`` for ``{glue:text}`name``` (myst-nb); else do nothing.

    >>> glue("answer", 42)  # shows nothing, with or without myst-nb
    """
    if _myst_glue is not None:
        _myst_glue(name, value, display=display)
    elif display:
        _show(value)
