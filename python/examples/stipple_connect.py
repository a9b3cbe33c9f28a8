"""Stipples a photograph, connects the stipples into one TSP tour at equal ink, and saves it
on an A5 page. Usage: stipple_connect.py [IMAGE [OUT.svg]] (default: the built-in sample)."""
import sys

import scribble

image = sys.argv[1] if len(sys.argv) > 1 else scribble.sample_image()
out = sys.argv[2] if len(sys.argv) > 2 else "tsp.svg"

dark = scribble.darkness(image)  # (H, W), 1 = black; its sum is the image's ink
points = scribble.stipple(image, points=3000, preprocess=True)  # (3000, 2) x, y in pixels
drawing = scribble.connect(points, dark.shape[1], dark.shape[0], style="tsp", ink=dark.sum())
stats = drawing.save(out, page="a5")
print(f"{out}: {drawing.points} points, line width {drawing.line_width:.2f} px, "
      f"ink ratio {drawing.ink['ratio']:.3f}, {stats['pen_lifts']} pen lift, "
      f"drawn {stats['drawn_mm'] / 1000:.1f} m, about {stats['seconds'] / 60:.0f} min to plot")
