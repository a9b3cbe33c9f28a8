"""Type stub of scribble (the module _scribble): the API as editors complete it."""

import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
STYLES: Tuple[str, ...]

# A path, or an (H, W) / (H, W, 1..4) uint8 (0..255) or float (0..1) array.
ImageLike = Union[str, os.PathLike, npt.NDArray[Any]]
# A length: a number in mm, or text with a unit: "0.3mm", "1cm", "0.5in", "12pt", "96px".
Length = Union[float, str]
# progress(report) gets {"stage", "fraction", "job", "points"}; returning False cancels.
ProgressFn = Callable[[Dict[str, Any]], Optional[bool]]

class Error(Exception):
    """A failure of the library: bad input, a resource limit, a failed write."""

class Cancelled(Error):
    """A progress callback returned False."""

class Drawing:
    """Line art over a width x height frame in source pixels (see help(scribble.Drawing))."""

    def __init__(
        self,
        width: float,
        height: float,
        lines: Sequence[npt.ArrayLike] = (),
        dots: Optional[npt.ArrayLike] = None,
        line_width: float = 1.0,
        dot_diameter: float = 0.0,
        closed: Union[bool, Sequence[bool]] = False,
    ) -> None: ...
    @property
    def width(self) -> float: ...
    @property
    def height(self) -> float: ...
    line_width: float
    dot_diameter: float
    @property
    def lines(self) -> List[npt.NDArray[np.float64]]:
        """The polylines, each a (k, 2) float64 array (a copy)."""
    @property
    def closed(self) -> List[bool]: ...
    @property
    def dots(self) -> npt.NDArray[np.float64]: ...
    @property
    def style(self) -> str: ...
    @property
    def points(self) -> int: ...
    @property
    def ink(self) -> Optional[Dict[str, float]]:
        """ratio, nominal_ratio, width, nominal_width, length, segments, image_ink."""
    def stats(self, **page: Any) -> Dict[str, float]:
        """pen_lifts, pen_lifts_lower_bound, pen_lifts_before, drawn_mm, travel_mm,
        travel_mm_before, vertices, segments, seconds, width_mm."""
    def save(
        self,
        path: Union[str, os.PathLike],
        format: Optional[str] = None,
        *,
        page: Optional[str] = ...,
        landscape: bool = ...,
        margin: Union[Length, Sequence[Length]] = ...,
        align: str = ...,
        rotate: int = ...,
        width: Length = ...,
        pen_width: Optional[Length] = ...,
        dot_size: Length = ...,
        optimize: bool = ...,
        pen_circles: bool = ...,
        speed: float = ...,
        travel_speed: float = ...,
        pen_lift: float = ...,
        layer_split_length: Length = ...,
        dpi: float = ...,
        pen_name: str = ...,
        gcode_dialect: str = ...,
        gcode_pen_up: str = ...,
        gcode_pen_down: str = ...,
        gcode_dwell: float = ...,
        gcode_feed: float = ...,
        gcode_travel_feed: float = ...,
        gcode_origin: str = ...,
        gcode_mirror: str = ...,
        gcode_park: Union[str, Tuple[Length, Length]] = ...,
        svg_unit: str = ...,
    ) -> Dict[str, float]:
        """Writes SVG, EPS, PDF, PNG, HPGL or G-code (by extension); returns stats()."""
    def to_svg(self, **page: Any) -> str: ...
    def plotted(self, **page: Any) -> "Drawing":
        """On the page in mm, strokes merged and ordered, as the plotter draws it."""

def render(
    image: ImageLike,
    *,
    style: str = "tsp",
    points: int = 5000,
    seed: int = 1,
    preprocess: Optional[bool] = None,
    contrast: float = float("inf"),
    exponent: float = 2.0,
    method: str = "cccvt",
    iterations: int = 20,
    threads: int = 0,
    time: float = 30.0,
    kicks: int = -1,
    line_width: float = 0.0,
    compensate: bool = True,
    calibrate: int = 2,
    tone_space: str = "linear",
    page: Optional[str] = None,
    landscape: bool = False,
    margin: Union[Length, Sequence[Length]] = "10mm",
    align: str = "centre",
    rotate: int = 0,
    width: Length = ...,
    pen_width: Optional[Length] = None,
    dot_size: Length = ...,
    optimize: bool = True,
    pen_circles: bool = False,
    speed: float = 20.0,
    travel_speed: float = 60.0,
    pen_lift: float = 0.2,
    layer_split_length: Length = ...,
    dpi: float = ...,
    pen_name: str = "black",
    gcode_dialect: str = "grbl-z",
    gcode_pen_up: str = ...,
    gcode_pen_down: str = ...,
    gcode_dwell: float = ...,
    gcode_feed: float = ...,
    gcode_travel_feed: float = ...,
    gcode_origin: str = "bottom-left",
    gcode_mirror: str = "none",
    gcode_park: Union[str, Tuple[Length, Length]] = ...,
    svg_unit: str = "mm",
    progress: Optional[ProgressFn] = None,
) -> Drawing:
    """The whole pipeline, as `scribble render`."""

def preprocess(
    image: ImageLike,
    *,
    contrast: float = float("inf"),
    exponent: float = 2.0,
    tone_space: str = "linear",
) -> npt.NDArray[np.float64]:
    """The paper's pre-processed density, (H, W) in 0..1 (1 = black)."""

def darkness(image: ImageLike, *, tone_space: str = "linear") -> npt.NDArray[np.float64]:
    """1 - the grey's linear light ("linear") or 1 - grey ("pixel"), (H, W); its sum is the
    image's ink (pixels^2)."""

def stipple(
    image: ImageLike,
    *,
    points: int = 10000,
    method: str = "cccvt",
    iterations: int = 20,
    seed: int = 1,
    threads: int = 0,
    preprocess: Optional[bool] = False,
    contrast: float = float("inf"),
    exponent: float = 2.0,
    tone_space: str = "linear",
    progress: Optional[ProgressFn] = None,
) -> npt.NDArray[np.float64]:
    """Equal-ink stipples, an (n, 2) array of x, y in pixels."""

def connect(
    points: npt.ArrayLike,
    width: Optional[float] = None,
    height: Optional[float] = None,
    *,
    style: str = "delaunay",
    time: float = 30.0,
    kicks: int = -1,
    seed: int = 1,
    line_width: float = 0.0,
    ink: float = 0.0,
    compensate: bool = True,
    progress: Optional[ProgressFn] = None,
) -> Drawing:
    """Connects points into a Drawing; ink= (e.g. darkness(image).sum()) sets equal ink."""

def tsp(
    points: npt.ArrayLike,
    *,
    time: float = 1.0,
    kicks: int = -1,
    seed: int = 1,
    progress: Optional[ProgressFn] = None,
) -> npt.NDArray[np.int64]:
    """A closed tour: a permutation of 0..n-1."""

def evaluate(
    image: ImageLike,
    drawing: Union[Drawing, str, os.PathLike],
    *,
    sigmas: Optional[Sequence[float]] = None,
    points: Optional[int] = None,
    bins: int = 16,
    supersample: int = 4,
    tone_space: Optional[str] = None,
    progress: Optional[ProgressFn] = None,
) -> Dict[str, Any]:
    """ink_ratio, target_ink, rendered_ink, point_count, spacing, per_sigma: [{sigma, gamma,
    mae, rmse, psnr, ssim, fit_r2, curve: {lo, hi, count, target, rendered}}]."""

def sample_image() -> npt.NDArray[np.float32]:
    """The built-in sample photograph, (H, W) grey in 0..1."""
