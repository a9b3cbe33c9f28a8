"""scribble: photographs to pen-plotter line art with the tone right.

numpy in, numpy out: render() runs the whole pipeline; preprocess(), stipple(), connect(),
tsp() and evaluate() are its stages. Keyword arguments are named as the CLI's long options
(--pen-width -> pen_width). Errors: ValueError for a bad argument, scribble.Error for the rest;
Ctrl-C interrupts any call (KeyboardInterrupt). Reference: docs/python.md.
"""

from ._scribble import (
    STYLES,
    Cancelled,
    Drawing,
    Error,
    __version__,
    connect,
    darkness,
    evaluate,
    preprocess,
    render,
    sample_image,
    stipple,
    tsp,
)

__all__ = [
    "STYLES",
    "Cancelled",
    "Drawing",
    "Error",
    "__version__",
    "connect",
    "darkness",
    "evaluate",
    "preprocess",
    "render",
    "sample_image",
    "stipple",
    "tsp",
]
