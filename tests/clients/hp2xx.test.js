// hp2xx (Debian's HP-GL converter) reads scribble's HPGL: it must understand every command,
// and in true size (1 unit = 1/40 mm) the drawing it rasterises must sit on the page where the
// SVG of the same plot puts it, inside the margins.
// Usage: node hp2xx.test.js SCRIBBLE_BINARY
'use strict';

const path = require('path');
const lib = require('./lib');

if (!lib.have('hp2xx')) lib.skip('hp2xx is not installed (scripts/install-deps.sh --dev)');
const scribble = lib.binary();
const dir = lib.tempDir();
const kDpi = 254;  // 10 pixels per mm
const kPxPerMm = kDpi / 25.4;

// Runs hp2xx, checks that it took every command, returns its report.
function hp2xx(args, input, what) {
  const r = lib.run('hp2xx', ['-m', 'pbm', '-t', '-d', String(kDpi), ...args, input]);
  const report = r.stdout + r.stderr;
  lib.check(/HPGL command\(s\) ignored: 0\b/.test(report), `${what}: hp2xx ignored commands`);
  lib.check(/Unexpected event\(s\): +0\b/.test(report), `${what}: hp2xx unexpected events`);
  return report;
}

function near(a, b, tolerance) {
  return Math.abs(a - b) <= tolerance;
}

function nearBox(a, b, tolerance) {
  return near(a.x0, b.x0, tolerance) && near(a.y0, b.y0, tolerance) &&
      near(a.x1, b.x1, tolerance) && near(a.y1, b.y1, tolerance);
}

function plotCase(name, pageArgs, pageW, pageH, marginMm) {
  const base = ['render', '-q', '-n', '400', '--calibrate', '0', '--style', 'mst', ...pageArgs];
  const hpgl = path.join(dir, `${name}.hpgl`), svg = path.join(dir, `${name}.svg`);
  lib.run(scribble, [...base, '-o', hpgl]);
  lib.run(scribble, [...base, '-o', svg]);
  const drawing = lib.svgVertices(require('fs').readFileSync(svg, 'utf8'));
  lib.check(drawing.widthMm === pageW && drawing.heightMm === pageH,
            `${name}: SVG page ${drawing.widthMm} x ${drawing.heightMm} mm`);
  const expected = lib.boxOf(drawing.points);  // mm from the page's top left

  // The drawing's own extent, as hp2xx measures it (HP-GL units, y up from the bottom left).
  const own = hp2xx(['-f', path.join(dir, `${name}-own.pbm`)], hpgl, name);
  const range = /Coordinate range: \((-?\d+), (-?\d+)\) \.\.\. \((-?\d+), (-?\d+)\)/.exec(own);
  const size = /Width +x +height: ([0-9.]+) x ([0-9.]+) mm, true sizes/.exec(own);
  if (lib.check(range && size, `${name}: no coordinate range or true size in:\n${own}`)) {
    const read = {
      x0: Number(range[1]) / 40, x1: Number(range[3]) / 40,
      y0: pageH - Number(range[4]) / 40, y1: pageH - Number(range[2]) / 40,
    };
    lib.check(nearBox(read, expected, 0.05),
              `${name}: hp2xx reads the drawing at ${lib.formatBox(read)} mm, the SVG has ` +
                  lib.formatBox(expected));
    lib.check(near(Number(size[1]), expected.x1 - expected.x0, 0.05) &&
                  near(Number(size[2]), expected.y1 - expected.y0, 0.05),
              `${name}: hp2xx true size ${size[1]} x ${size[2]} mm`);
  }

  // Rasterised on the whole page: the ink's extent in mm.
  const pbm = path.join(dir, `${name}-page.pbm`);
  const page = hp2xx(['-x', '0', '-X', String(pageW * 40), '-y', '0', '-Y', String(pageH * 40),
                      '-f', pbm], hpgl, name);
  lib.check(page.includes(`Width  x  height: ${pageW.toFixed(2)} x ${pageH.toFixed(2)} mm`),
            `${name}: hp2xx page size in:\n${page}`);
  const image = lib.readPbm(pbm);
  const drawn = lib.ink(image);
  if (!lib.check(drawn.count > 1000, `${name}: ${drawn.count} dark pixels`)) return;
  const b = drawn.box;
  const inkMm = {
    x0: b.x0 / kPxPerMm, y0: b.y0 / kPxPerMm, x1: (b.x1 + 1) / kPxPerMm, y1: (b.y1 + 1) / kPxPerMm,
  };
  const slack = 0.3;  // hp2xx's one-dot pen and pixel rounding
  lib.check(inkMm.x0 >= marginMm - slack && inkMm.y0 >= marginMm - slack &&
                inkMm.x1 <= pageW - marginMm + slack && inkMm.y1 <= pageH - marginMm + slack,
            `${name}: ink at ${lib.formatBox(inkMm)} mm leaves the ${marginMm} mm margins of the ` +
                `${pageW} x ${pageH} mm page`);
  lib.check(nearBox(inkMm, expected, 0.5),
            `${name}: ink at ${lib.formatBox(inkMm)} mm, the SVG's drawing at ` +
                lib.formatBox(expected));
}

plotCase('a5', ['--page', 'a5'], 148, 210, 10);
// Off-centre, so a mirrored or flipped axis shows up.
plotCase('a5-landscape-top-left', ['--page', 'a5', '--landscape', '--align', 'top-left'], 210,
         148, 10);
lib.finish();
