// Shared by the client tests (tests/clients/*.test.js): run the scribble binary, read what a
// client wrote (PBM, PNG), tally checks, and skip with CTest's SKIP_RETURN_CODE (77) when a
// client is not installed. Only Node's own modules: nothing is fetched at test time.
'use strict';

const childProcess = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const zlib = require('zlib');

const kSkip = 77;

function skip(why) {
  console.log(`SKIP: ${why}`);
  process.exit(kSkip);
}

// True when `tool` is on PATH.
function have(tool) {
  return childProcess.spawnSync('/bin/sh', ['-c', `command -v "${tool}"`]).status === 0;
}

// The scribble binary from argv[2] (CMake passes $<TARGET_FILE:scribble_cli>).
function binary() {
  const bin = process.argv[2];
  if (!bin || !fs.existsSync(bin)) {
    console.error(`usage: node ${path.basename(process.argv[1])} SCRIBBLE_BINARY`);
    process.exit(2);
  }
  return bin;
}

// A fresh temporary directory, removed at exit unless a check failed (then it is named).
function tempDir() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'scribble-clients-'));
  process.on('exit', () => {
    if (failed === 0) fs.rmSync(dir, {recursive: true, force: true});
    else console.log(`files kept in ${dir}`);
  });
  return dir;
}

let passed = 0;
let failed = 0;

// One check: prints a line for a failure, counts both.
function check(ok, what) {
  if (ok) {
    ++passed;
  } else {
    ++failed;
    console.log(`FAIL: ${what}`);
  }
  return ok;
}

// Prints the tally line and exits 1 when any check failed.
function finish() {
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed === 0 ? 0 : 1);
}

// Runs a program; throws with its stderr unless it exits 0. Returns {stdout, stderr}.
function run(program, args, options = {}) {
  const r = childProcess.spawnSync(program, args, {encoding: 'utf8', ...options});
  if (r.error) throw r.error;
  if (r.status !== 0) {
    throw new Error(`${program} ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
  }
  return {stdout: r.stdout, stderr: r.stderr};
}

// The plot summary scribble prints on stderr: "plot: N pen lifts (...), drawn X mm, ...".
function plotSummary(stderr) {
  const m = /plot: (\d+) pen lifts .*?drawn ([0-9.e+]+) mm/.exec(stderr);
  if (!m) throw new Error(`no plot summary in:\n${stderr}`);
  return {lifts: Number(m[1]), drawnMm: Number(m[2])};
}

// The SVG's page size in mm and its path vertices in mm (x right, y down from the top left).
function svgVertices(text) {
  const size = /<svg[^>]* width="([0-9.]+)mm" height="([0-9.]+)mm" viewBox="0 0 ([0-9.]+) /.exec(
      text);
  if (!size) throw new Error('SVG without a width and height in mm');
  const scale = Number(size[1]) / Number(size[3]);
  const points = [];
  for (const d of text.matchAll(/ d="([^"]*)"/g)) {
    let last = null;
    const tokens = d[1].match(/[MLhZ]|-?[0-9.]+(?:e[-+]?[0-9]+)?/g) || [];
    for (let i = 0; i < tokens.length;) {
      const t = tokens[i];
      if (t === 'M' || t === 'L' || t === 'Z') {
        ++i;
      } else if (t === 'h') {
        last = {x: last.x + Number(tokens[i + 1]) * scale, y: last.y};
        points.push(last);
        i += 2;
      } else {
        last = {x: Number(t) * scale, y: Number(tokens[i + 1]) * scale};
        points.push(last);
        i += 2;
      }
    }
  }
  return {widthMm: Number(size[1]), heightMm: Number(size[2]), points};
}

function boxOf(points) {
  const box = {x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity};
  for (const p of points) {
    box.x0 = Math.min(box.x0, p.x);
    box.y0 = Math.min(box.y0, p.y);
    box.x1 = Math.max(box.x1, p.x);
    box.y1 = Math.max(box.y1, p.y);
  }
  return box;
}

function formatBox(b) {
  return `(${b.x0.toFixed(2)}, ${b.y0.toFixed(2)})..(${b.x1.toFixed(2)}, ${b.y1.toFixed(2)})`;
}

// A raster as {width, height, dark(x, y)}: binary PBM (P4), 1 = ink.
function readPbm(file) {
  const data = fs.readFileSync(file);
  const m = /^P4\s+(?:#[^\n]*\n\s*)*(\d+)\s+(\d+)\s/.exec(data.toString('latin1', 0, 200));
  if (!m) throw new Error(`${file}: not a binary PBM`);
  const width = Number(m[1]), height = Number(m[2]), offset = m[0].length;
  const rowBytes = Math.ceil(width / 8);
  return {
    width,
    height,
    dark: (x, y) => (data[offset + y * rowBytes + (x >> 3)] >> (7 - (x & 7))) & 1,
  };
}

// A raster as {width, height, dark(x, y)}: 8-bit grey, grey+alpha, RGB or RGBA PNG, not
// interlaced (what rsvg-convert writes); dark = luma under half on a white background.
function readPng(file) {
  const data = fs.readFileSync(file);
  if (data.toString('latin1', 1, 4) !== 'PNG') throw new Error(`${file}: not a PNG`);
  let width = 0, height = 0, channels = 0;
  const idat = [];
  for (let at = 8; at < data.length;) {
    const length = data.readUInt32BE(at), type = data.toString('latin1', at + 4, at + 8);
    const body = data.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const depth = body[8], colour = body[9], interlace = body[12];
      channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour];
      if (depth !== 8 || !channels || interlace !== 0) {
        throw new Error(`${file}: PNG depth ${depth} colour ${colour} not read here`);
      }
    } else if (type === 'IDAT') {
      idat.push(body);
    }
    at += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, pixels = Buffer.alloc(stride * height);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = pixels.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? row[i - channels] : 0, b = up[i];
      const c = i >= channels ? up[i - channels] : 0;
      let v = src[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      row[i] = v & 0xff;
    }
  }
  return {
    width,
    height,
    dark: (x, y) => {
      const i = (y * width + x) * channels;
      const alpha = channels === 2 || channels === 4 ? pixels[i + channels - 1] / 255 : 1;
      const luma = channels >= 3 ?
          0.299 * pixels[i] + 0.587 * pixels[i + 1] + 0.114 * pixels[i + 2] :
          pixels[i];
      return luma * alpha + 255 * (1 - alpha) < 128 ? 1 : 0;
    },
  };
}

// The raster's ink: how many dark pixels, and their bounding box in pixels (null if none).
function ink(image) {
  let count = 0;
  const box = {x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity};
  for (let y = 0; y < image.height; ++y) {
    for (let x = 0; x < image.width; ++x) {
      if (!image.dark(x, y)) continue;
      ++count;
      box.x0 = Math.min(box.x0, x);
      box.y0 = Math.min(box.y0, y);
      box.x1 = Math.max(box.x1, x);
      box.y1 = Math.max(box.y1, y);
    }
  }
  return {count, box: count > 0 ? box : null};
}

module.exports = {
  skip, have, binary, tempDir, check, finish, run, plotSummary, svgVertices, boxOf, formatBox,
  readPbm, readPng, ink,
};
