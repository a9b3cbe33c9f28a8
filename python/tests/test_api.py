"""The Python API: shapes and dtypes, the stages' invariants, equal ink, errors, and the round
trip render -> save -> evaluate. Tolerances, never exact bytes."""
import ast
import os
import pathlib

import numpy as np
import pytest

import scribble

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def test_render_tsp_is_one_closed_line_that_saves_to_svg(photo, tmp_path):
    d = scribble.render(photo, style="tsp", points=2000, seed=1)
    assert isinstance(d, scribble.Drawing)
    assert len(d.lines) == 1 and d.closed == [True]
    line = d.lines[0]
    assert line.dtype == np.float64 and line.ndim == 2 and line.shape[1] == 2
    assert line.shape[0] >= 2000
    assert (line[:, 0] >= 0).all() and (line[:, 0] <= d.width).all()
    assert (line[:, 1] >= 0).all() and (line[:, 1] <= d.height).all()
    assert (d.width, d.height) == (160, 120) and d.style == "tsp"
    path = tmp_path / "tsp.svg"
    stats = d.save(path)
    text = path.read_text()
    assert text.startswith("<?xml") and "<path" in text
    assert stats["pen_lifts"] == 1 and stats["drawn_mm"] > 0


def test_render_reports_equal_ink(photo):
    d = scribble.render(photo, style="mst", points=800, calibrate=0)
    assert d.ink["ratio"] == pytest.approx(1.0, abs=0.05)
    assert d.ink["image_ink"] == pytest.approx(scribble.darkness(photo).sum(), rel=1e-6)
    assert d.line_width == pytest.approx(d.ink["width"])
    assert d.points == 800


def test_render_dots_and_density_division(photo):
    dots = scribble.render(photo, style="stipples", points=500, calibrate=0)
    assert dots.dots.shape == (500, 2) and dots.lines == [] and dots.dot_diameter > 0
    assert dots.ink["ratio"] == pytest.approx(1.0, abs=0.05)
    loop = scribble.render(photo, style="rd-loop", points=300, calibrate=0)
    assert len(loop.lines) == 1 and loop.closed == [True] and loop.stats()["pen_lifts"] == 1


def test_stipple_is_n_points_inside_the_frame(photo):
    pts = scribble.stipple(photo, points=1000)
    assert pts.shape == (1000, 2) and pts.dtype == np.float64
    assert (pts >= 0).all() and (pts[:, 0] <= 160).all() and (pts[:, 1] <= 120).all()
    # Denser where the image is darker: the disc (darkness ~0.88) against the light right edge.
    disc = ((pts[:, 0] - 60) ** 2 + (pts[:, 1] - 60) ** 2 < 30**2).mean()
    right = (pts[:, 0] > 140).mean()
    assert disc / (np.pi * 30**2) > 3 * right / (20 * 120)


def test_image_kinds_convert_alike(photo):
    as_float = photo / 255.0
    rgb = np.repeat(photo[:, :, None], 3, axis=2)
    rgba = np.concatenate([rgb, np.full_like(photo, 255)[:, :, None]], axis=2)
    ref = scribble.stipple(photo, points=300, seed=3)
    for image in (as_float, as_float.astype(np.float32), rgb, rgba, np.asfortranarray(photo)):
        np.testing.assert_allclose(scribble.stipple(image, points=300, seed=3), ref, atol=1e-3)
    # A path loads as the decoders do: the sample file and the built-in sample agree.
    camera = SOURCE / "data" / "camera.png"
    np.testing.assert_allclose(scribble.stipple(camera, points=200),
                               scribble.stipple(scribble.sample_image(), points=200), atol=1e-9)


def test_seed_decides_the_points(photo):
    a = scribble.stipple(photo, points=200, seed=1)
    assert np.array_equal(a, scribble.stipple(photo, points=200, seed=1))
    assert not np.allclose(a, scribble.stipple(photo, points=200, seed=2))


def test_tsp_is_a_permutation(photo):
    pts = scribble.stipple(photo, points=500)
    order = scribble.tsp(pts, time=0.5)
    assert order.dtype == np.int64 and order.shape == (500,)
    assert sorted(order.tolist()) == list(range(500))
    # Far shorter than a random order, and no longer than stipple order.
    def length(p):
        return np.linalg.norm(p - np.roll(p, 1, axis=0), axis=1).sum()

    shuffled = pts[np.random.default_rng(1).permutation(500)]
    assert length(pts[order]) < 0.2 * length(shuffled)
    assert length(pts[order]) <= length(pts)


def test_preprocess_and_darkness(photo):
    d = scribble.darkness(photo, tone_space="pixel")
    assert d.shape == (120, 160) and d.dtype == np.float64
    np.testing.assert_allclose(d, 1 - photo / 255.0, atol=1e-6)
    np.testing.assert_allclose(scribble.preprocess(photo, tone_space="pixel"), d**2, atol=1e-6)
    v = photo / 255.0  # the default: 1 - the sRGB value decoded to linear light
    light = np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)
    np.testing.assert_allclose(scribble.darkness(photo), 1 - light, atol=1e-6)
    np.testing.assert_allclose(scribble.preprocess(photo), (1 - light) ** 2, atol=1e-6)
    with pytest.raises(ValueError, match="tone_space"):
        scribble.darkness(photo, tone_space="gamma")
    p = scribble.preprocess(photo, contrast=4)
    assert p.min() >= (1 / 4) ** 2 - 1e-9 and p.max() <= 1 + 1e-9


def test_connect_with_ink_is_equal_ink(photo):
    pts = scribble.stipple(photo, points=600, preprocess=True)
    ink = scribble.darkness(photo).sum()
    for style in ("tsp", "delaunay", "voronoi"):
        d = scribble.connect(pts, 160, 120, style=style, ink=ink)
        assert d.ink["ratio"] == pytest.approx(1.0, abs=0.05), style
    fixed = scribble.connect(pts, 160, 120, style="mst", line_width=0.5)
    assert fixed.line_width == 0.5
    extent = scribble.connect(pts, style="delaunay")  # no frame: the points' extent
    assert (extent.width, extent.height) == tuple(np.ceil(pts.max(axis=0)))


def test_render_save_evaluate_round_trip(photo, tmp_path):
    d = scribble.render(photo, style="tsp", points=1500, calibrate=1)
    path = tmp_path / "a5.svg"
    stats = d.save(path, page="a5", margin="1cm")
    assert stats["width_mm"] == pytest.approx(148.0)
    on_page = scribble.evaluate(photo, path)  # taken off the page, measured on the photo
    direct = scribble.evaluate(photo, d)
    assert on_page["ink_ratio"] == pytest.approx(1.0, abs=0.06)
    assert on_page["ink_ratio"] == pytest.approx(direct["ink_ratio"], abs=0.02)
    for s in direct["per_sigma"]:
        assert 0.8 < s["gamma"] < 1.25 and 0 <= s["mae"] < 0.1
        curve = s["curve"]
        assert curve["count"].sum() == 160 * 120 and len(curve["target"]) == 16
    assert len(direct["per_sigma"]) == 2 and direct["point_count"] == 1500


def test_the_tone_space_travels_with_the_drawing(photo, tmp_path):
    # Drawn for pixel darkness: the file records it and evaluate measures in it again, so
    # the ink holds; measured against linear darkness the same drawing is far too light.
    d = scribble.render(photo, points=800, calibrate=0, tone_space="pixel")
    d.save(tmp_path / "p.svg", page="a6")
    assert 'data-scribble-tone-space="pixel"' in (tmp_path / "p.svg").read_text()
    for drawing in (d, tmp_path / "p.svg"):
        assert scribble.evaluate(photo, drawing)["ink_ratio"] == pytest.approx(1.0, abs=0.06)
    lin = scribble.evaluate(photo, d, tone_space="linear")["ink_ratio"]
    ink = {s: scribble.darkness(photo, tone_space=s).sum() for s in ("pixel", "linear")}
    assert lin == pytest.approx(ink["pixel"] / ink["linear"], rel=0.06) and lin < 0.95


def test_drawing_from_lines_and_the_writers(tmp_path):
    square = np.array([[10, 10], [90, 10], [90, 90], [10, 90]], float)
    d = scribble.Drawing(100, 100, lines=[square], closed=True, line_width=2,
                         dots=[[50, 50]], dot_diameter=4)
    assert d.dots.shape == (1, 2) and d.closed == [True]
    svg = d.to_svg()
    d.save(tmp_path / "sq.svg")
    assert svg == (tmp_path / "sq.svg").read_text()
    for ext in ("eps", "pdf", "png", "hpgl", "gcode"):
        d.save(tmp_path / f"sq.{ext}", page="a6")
        assert (tmp_path / f"sq.{ext}").stat().st_size > 0
    assert d.save(tmp_path / "x.out", format="svg")["pen_lifts"] == 2  # the square and the dot
    assert "G0 Z2" in (tmp_path / "sq.gcode").read_text()
    servo = tmp_path / "servo.gcode"
    d.save(servo, page="a6", gcode_dialect="grbl-servo", gcode_feed=900)
    assert "M3" in servo.read_text() and "F900" in servo.read_text()
    flipped = tmp_path / "flipped.gcode"
    d.save(flipped, page="a6", gcode_origin="top-left", gcode_mirror="x", gcode_park=(5, "1cm"))
    assert "G0 X5 Y10" in flipped.read_text()  # parked at the end
    assert 'width="396.85' in d.to_svg(page="a6", svg_unit="px")  # 105 mm at 96 px/in
    stats = d.stats(page="a4", pen_width="0.3mm")
    assert stats["pen_lifts"] >= stats["pen_lifts_lower_bound"] and stats["seconds"] > 0


def test_plotted_is_on_the_page_in_mm(photo, tmp_path):
    d = scribble.render(photo, style="delaunay", points=400, calibrate=0)
    page = d.plotted(page="a5", margin="1cm")
    assert (page.width, page.height) == pytest.approx((148, 210))
    everything = np.concatenate(page.lines)
    assert everything.min() >= 10 - 1e-6 and everything[:, 0].max() <= 138 + 1e-6
    stats = d.stats(page="a5", margin="1cm")
    assert len(page.lines) == stats["pen_lifts"]  # the strokes as the plotter draws them
    assert page.line_width == pytest.approx(d.line_width * 128 / 160)  # 128 mm across
    again = page.save(tmp_path / "again.svg")
    assert again["width_mm"] == pytest.approx(148) and again["pen_lifts"] == stats["pen_lifts"]


def test_bad_style_raises_value_error_naming_the_closest(photo):
    with pytest.raises(ValueError, match="did you mean 'voronoi'"):
        scribble.render(photo, style="voronio", points=100)
    with pytest.raises(ValueError, match="style"):
        scribble.connect([[1, 1], [2, 3], [5, 1]], style="rd-edges")


def test_bad_arguments(photo):
    with pytest.raises(ValueError, match="^points: "):
        scribble.stipple(photo, points=0)
    with pytest.raises(ValueError, match="iterations"):  # the keyword, not the library's field
        scribble.stipple(photo, iterations=-1)
    with pytest.raises(ValueError, match="pen_width"):
        scribble.render(photo, pen_width="-1mm")
    with pytest.raises(ValueError, match="page"):
        scribble.render(photo, page="a9")
    with pytest.raises(ValueError, match="align"):
        scribble.render(photo, align="sideways")  # checked before the work, page or not
    with pytest.raises(ValueError, match="dpi"):
        scribble.render(photo, dpi=1)
    with pytest.raises(ValueError, match="gcode_dialect"):
        scribble.Drawing(10, 10).save("x.gcode", gcode_dialect="foo")
    with pytest.raises(TypeError, match="did you mean 'points'"):
        scribble.stipple(photo, pionts=10)
    with pytest.raises(TypeError, match="unexpected keyword argument 'page'"):
        scribble.stipple(photo, page="a4")  # a keyword of another stage
    with pytest.raises(TypeError, match="points: expected an int"):
        scribble.stipple(photo, points="10")
    with pytest.raises(ValueError, match="uint8"):
        scribble.stipple(photo.astype(np.int32))
    with pytest.raises(ValueError, match="2-D"):
        scribble.stipple(photo[0])
    with pytest.raises(ValueError, match="outside the frame"):
        scribble.connect([[1, 1], [200, 3], [5, 1]], 100, 100)


def test_library_errors_are_scribble_errors(photo, tmp_path):
    assert issubclass(scribble.Error, Exception) and issubclass(scribble.Cancelled, scribble.Error)
    with pytest.raises(scribble.Error, match="no ink"):
        scribble.stipple(np.full((20, 20), 255, np.uint8), points=10)
    with pytest.raises(scribble.Error, match="missing.png"):
        scribble.stipple(tmp_path / "missing.png")
    with pytest.raises(scribble.Error, match="unknown output format"):
        scribble.Drawing(10, 10).save(tmp_path / "x.doc")
    with pytest.raises(scribble.Error):
        scribble.evaluate(photo, scribble.Drawing(10, 20))  # aspect ratio differs


def test_stub_declares_the_api():
    stub = (pathlib.Path(scribble.__file__).parent / "__init__.pyi").read_text()
    for name in scribble.__all__:
        assert name in stub, name
    # Each function's keyword-only parameters in the stub are the keywords it takes.
    tree = ast.parse(stub)
    functions = {f.name: f for f in tree.body if isinstance(f, ast.FunctionDef)}
    for c in (c for c in tree.body if isinstance(c, ast.ClassDef)):
        functions.update({f"{c.name}.{f.name}": f for f in c.body
                          if isinstance(f, ast.FunctionDef)})
    for name, accepted in scribble._scribble._KEYWORDS.items():
        declared = [a.arg for a in functions[name].args.kwonlyargs]
        assert sorted(declared) == sorted(accepted), name
    assert (pathlib.Path(scribble.__file__).parent / "py.typed").exists()
    assert os.path.basename(scribble._scribble.__file__).startswith("_scribble")
    assert scribble.render.__doc__ and scribble.Drawing.save.__doc__
