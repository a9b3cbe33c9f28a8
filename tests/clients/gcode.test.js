// An npm G-code interpreter (cncjs's gcode-toolpath, pinned in tests/clients/package-lock.json)
// reads scribble's G-code in every dialect: every move stays on the page, the pen goes down
// once per pen lift of the plot summary, and the moves drawn with the pen down add up to the
// summary's drawn length. Marlin dialects also keep to Marlin's one command per line.
// Usage: node gcode.test.js SCRIBBLE_BINARY
'use strict';

const fs = require('fs');
const path = require('path');
const lib = require('./lib');

let Toolpath;
try {
  Toolpath = require('gcode-toolpath');
} catch (e) {
  lib.skip('gcode-toolpath is not installed in tests/clients/node_modules ' +
           '(scripts/install-deps.sh --dev runs npm ci there)');
}
const {parseLine} = require('gcode-parser');
const scribble = lib.binary();
const dir = lib.tempDir();
const kPageW = 148, kPageH = 210;  // A5 portrait, mm

// How each dialect puts the pen down and lifts it, as the machine reads the commands.
const kDialects = {
  'grbl-z': {marlin: false},
  'grbl-servo': {marlin: false, M3: (a) => a.S > 0, M5: () => false},
  'marlin': {marlin: true},
  'marlin-servo': {marlin: true, M280: (a) => (a.P === 0 ? a.S === 30 : undefined)},
};

// Interprets `text`; returns the moves and the pen-down events the machine would see.
function interpret(text, dialect) {
  const rules = kDialects[dialect];
  let pen = 'unknown';  // 'up', 'down'
  const result = {moves: [], downs: 0, drawnMm: 0, penDownRapids: 0, movesPenUnknown: 0};
  const setPen = (down) => {
    if (down === undefined) return;
    if (down && pen !== 'down') ++result.downs;
    pen = down ? 'down' : 'up';
  };
  const toolpath = new Toolpath({
    addLine: (modal, v1, v2) => {
      const xy = Math.hypot(v2.x - v1.x, v2.y - v1.y);
      if (v2.z !== v1.z && xy === 0 && !rules.M3 && !rules.M280) setPen(v2.z <= 0);
      if (xy === 0) return;
      result.moves.push({motion: modal.motion, x: v2.x, y: v2.y, pen});
      if (pen === 'unknown') ++result.movesPenUnknown;
      if (pen === 'down' && modal.motion === 'G1') result.drawnMm += xy;
      if (pen === 'down' && modal.motion === 'G0') ++result.penDownRapids;
    },
    addArcCurve: () => {
      throw new Error('scribble writes no arcs');
    },
  });
  for (const code of ['M3', 'M5', 'M280']) {
    if (!rules[code]) continue;
    const own = toolpath.handlers[code];
    toolpath.handlers[code] = (args) => {
      setPen(rules[code](args));
      if (own) own(args);
    };
  }
  toolpath.loadFromStringSync(text);
  return result;
}

// Lines with more than one command word (G, M or T): Marlin's parser reads the first and takes
// the rest as its parameters (Marlin/src/gcode/parser.cpp, GCodeParser::parse).
function multiCommandLines(text) {
  return text.split('\n').filter((line) => {
    const words = parseLine(line).words || [];
    return words.filter((w) => w[0] === 'G' || w[0] === 'M' || w[0] === 'T').length > 1;
  });
}

function plotCase(name, dialect, args) {
  const file = path.join(dir, `${name}.gcode`);
  const r = lib.run(scribble, [
    'render', '--calibrate', '0', '--page', 'a5', '--gcode-dialect', dialect, ...args, '-o', file,
  ]);
  const summary = lib.plotSummary(r.stderr);
  const text = fs.readFileSync(file, 'utf8');
  const got = interpret(text, dialect);
  lib.check(got.moves.length > 0, `${name}: no moves`);
  const outside = got.moves.filter(
      (m) => !(m.x >= 0 && m.x <= kPageW && m.y >= 0 && m.y <= kPageH));
  lib.check(outside.length === 0,
            `${name}: ${outside.length} moves off the ${kPageW} x ${kPageH} mm page, first ` +
                JSON.stringify(outside[0]));
  lib.check(got.movesPenUnknown === 0,
            `${name}: ${got.movesPenUnknown} moves before a pen command`);
  lib.check(got.penDownRapids === 0, `${name}: ${got.penDownRapids} G0 moves with the pen down`);
  lib.check(got.downs === summary.lifts,
            `${name}: ${got.downs} pen-down commands, the summary says ${summary.lifts} pen lifts`);
  const tolerance = Math.max(0.01 * summary.drawnMm, 0.5);
  lib.check(Math.abs(got.drawnMm - summary.drawnMm) <= tolerance,
            `${name}: ${got.drawnMm.toFixed(1)} mm drawn with the pen down, the summary says ` +
                `${summary.drawnMm} mm`);
  if (kDialects[dialect].marlin) {
    const lines = multiCommandLines(text);
    lib.check(lines.length === 0,
              `${name}: ${lines.length} lines with two commands, which Marlin reads as one ` +
                  `(the rest as parameters), first '${lines[0]}'`);
  }
  return got;
}

const kMst = ['-n', '400', '--style', 'mst'];
const plots = {};
for (const dialect of Object.keys(kDialects)) {
  plots[dialect] = plotCase(`mst-${dialect}`, dialect, kMst);
}

// Origin at the page's top left: the same moves with y measured down from the top, but for
// the last, to the park position (machine 0, 0 in both).
const bottom = plots['grbl-z'].moves;
const top = plotCase('mst-grbl-z-top-left', 'grbl-z', [...kMst, '--gcode-origin', 'top-left'])
                .moves;
const parked = (m) => m && m.x === 0 && m.y === 0 && m.pen === 'up';
lib.check(parked(bottom.pop()) && parked(top.pop()), 'the plot does not end parked at 0, 0');
const mismatched = bottom.filter((m, i) => {
  const t = top[i];
  return !t || Math.abs(t.x - m.x) > 0.002 || Math.abs(t.y - (kPageH - m.y)) > 0.002;
});
lib.check(top.length === bottom.length && mismatched.length === 0,
          `top-left origin: ${mismatched.length} of ${bottom.length} moves are not the ` +
              'bottom-left ones flipped');

// Stipples with a pen: wide dots drawn as spirals, and dots as pen taps (nothing drawn).
plotCase('spirals-marlin', 'marlin', ['--style', 'stipples', '--pen-width', '1mm',
                                      '--dot-size', '3mm']);
plotCase('taps-grbl-servo', 'grbl-servo', ['--style', 'stipples', '--pen-width', '2.5mm']);
lib.finish();
