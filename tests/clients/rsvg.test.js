// rsvg-convert (librsvg, what GNOME and many converters render SVG with) reads scribble's SVG
// at its physical size: an A4 page is 794 x 1123 pixels at 96 dpi whether the SVG's size is in
// mm or px, and stipples drawn as a pen's taps (zero-length round-capped subpaths) show as
// much ink as the same dots written as filled circles.
// Usage: node rsvg.test.js SCRIBBLE_BINARY
'use strict';

const path = require('path');
const lib = require('./lib');

if (!lib.have('rsvg-convert')) {
  lib.skip('rsvg-convert is not installed (librsvg2-bin: scripts/install-deps.sh --dev)');
}
const scribble = lib.binary();
const dir = lib.tempDir();

function render(svg) {
  const png = svg.replace(/\.svg$/, '.png');
  lib.run('rsvg-convert', ['-d', '96', '-p', '96', '-b', 'white', '-o', png, svg]);
  return lib.readPng(png);
}

// The A4 page, its size in mm and in px.
for (const unit of ['mm', 'px']) {
  const svg = path.join(dir, `a4-${unit}.svg`);
  lib.run(scribble, ['render', '-q', '-n', '300', '--calibrate', '0', '--style', 'mst',
                     '--page', 'a4', '--svg-unit', unit, '-o', svg]);
  const image = render(svg);
  lib.check(Math.abs(image.width - 794) <= 1 && Math.abs(image.height - 1123) <= 1,
            `A4 with --svg-unit ${unit}: ${image.width} x ${image.height} px at 96 dpi, ` +
                'not 794 x 1123');
  lib.check(lib.ink(image).count > 0, `A4 with --svg-unit ${unit}: no ink`);
}

// Pen taps against filled circles of the pen's width.
const stipples = ['render', '--calibrate', '0', '--style', 'stipples', '--page', 'a5',
                  '--pen-width', '2.5mm'];
const taps = path.join(dir, 'taps.svg'), circles = path.join(dir, 'circles.svg');
const summary = lib.plotSummary(lib.run(scribble, [...stipples, '-o', taps]).stderr);
lib.run(scribble, [...stipples, '--pen-circles', '-o', circles]);
const tapInk = lib.ink(render(taps)), circleInk = lib.ink(render(circles));
const pageW = 148 * 96 / 25.4, pageH = 210 * 96 / 25.4;
// Each dot covers pi (1.25 mm)^2; overlapping dots count once, so the ink is less than that.
const dotsPx = summary.lifts * Math.PI * (1.25 * 96 / 25.4) ** 2;
lib.check(tapInk.count > 0.1 * pageW * pageH && tapInk.count > 0.5 * dotsPx,
          `taps: ${tapInk.count} dark pixels for ${summary.lifts} dots of 2.5 mm ` +
              `(${Math.round(dotsPx)} px without overlaps)`);
lib.check(Math.abs(tapInk.count - circleInk.count) <= 0.03 * circleInk.count,
          `taps: ${tapInk.count} dark pixels, the same dots as circles ${circleInk.count}`);
lib.finish();
