#!/usr/bin/env node
// Loads every HTML answer key in headless Chromium (Debian's /usr/bin/chromium, driven by
// puppeteer-core) and checks what a reader sees:
//
//   node scripts/js/check-html.mjs [--screenshot DIR] FILE_OR_FOLDER...
//
// A folder stands for every `.html` file in it. For each page, at a phone's width (390 px)
// and a laptop's (1366 px):
//
//   - every <math> element lays out: non-zero width and height, and has an `alttext` in
//     words (letters, digits and punctuation; no LaTeX command such as `\mp` or `Rightarrow`);
//   - no visible text holds raw LaTeX (`\frac`, `\begin`, `^{`, `\left`, `\sqrt`, `$$`);
//   - nothing is wider than the page: the document is no wider than the viewport, and no
//     element outside a formula's, a table's or a figure's scrolling box reaches past the
//     page's right edge;
//   - nothing is clipped: no display, table or figure is cut at its top or bottom, and at
//     1366 px none scrolls sideways (its scrollWidth is at most its clientWidth: the column
//     is as wide as the widest display needs); at 390 px a box whose content is wider than
//     it scrolls (overflow-x auto) and shows that it does: a shadow at the edge where more
//     is hidden (gradients with `local` and `scroll` attachment) or a scrollbar that takes
//     room;
//   - a determinant (`mtable.det`) is never wider than its box, at either width, so all its
//     columns are seen at once;
//   - every figure's text is drawn at 11 px or more on the screen: the <text>'s font size
//     times the figure's scale, and its box's height; each sized <tspan> (a subscript) at
//     its own font size the same way, and subscript digit glyphs counted at 0.65 of theirs;
//   - at 1366 px, the dot accents (`mover[accent]`, the first few of a page) are legible at
//     100 % with the page's math font and with none (the formulas set in DejaVu Serif): in
//     the picture of the accented symbol the dot is ink of its own, at least 2 px by 2 px,
//     with a clear row between it and the letter;
//   - no console error and no failed page load;
//   - no request other than the file itself (every other request is refused and reported);
//   - figure text is at least 11 px as drawn (its font size times the figure's scale);
//   - every mode-shape figure (`<figure class="mode-shapes">`, its caption beginning "Mode
//     shape") animates: it has SMIL <animate>/<animateTransform> elements whose values
//     change, its moving parts are shown and are elsewhere half a period later; with
//     `prefers-reduced-motion: reduce` emulated and in print, the moving parts are hidden
//     and the still frame shown.
//
// One line per file, `ok FILE (N formulas)` or `FAIL FILE: reasons`; exit status 1 if any
// file fails, 2 on bad usage or when Chromium cannot start. With --screenshot DIR, a PNG of
// the first screen of each page at phone width is written there for a reviewer.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const WIDTHS = [390, 1366];
/** The widest a page is seen on a phone: boxes may scroll below this width, never above. */
const PHONE = 600;
/** The least size of a figure's text as drawn on the screen, in CSS pixels. */
const LEAST_TEXT = 11;
/** Accents looked at on each page, with each font. */
const ACCENTS = 4;
/** The formulas without a math font: a text serif with no MATH table. */
const NO_MATH_FONT = 'math { font-family: "DejaVu Serif", serif !important; }';

function usage(message) {
  console.error(`check-html: ${message}`);
  console.error('usage: node scripts/js/check-html.mjs [--screenshot DIR] FILE_OR_FOLDER...');
  process.exit(2);
}

function pages(args) {
  const out = [];
  for (const a of args) {
    let st;
    try {
      st = fs.statSync(a);
    } catch {
      usage(`no such file or folder: ${a}`);
    }
    if (st.isDirectory()) {
      for (const f of fs.readdirSync(a).sort()) {
        if (f.endsWith('.html')) out.push(path.join(a, f));
      }
    } else {
      out.push(a);
    }
  }
  return out;
}

/** Runs in the page: the problems a reader would see, `phone` when the window is a phone's. */
function inspect(phone, leastText) {
  const problems = [];
  /** At most three of a kind named, then their count. */
  const kinds = new Map();
  const report = (kind, text) => {
    const n = (kinds.get(kind) || 0) + 1;
    kinds.set(kind, n);
    if (n <= 3) problems.push(text);
  };
  const shown = (e) => e.textContent.trim().replace(/\s+/g, ' ').slice(0, 60);
  const maths = [...document.querySelectorAll('math')];
  // LaTeX's names that are not English words, as a speech form would leak them
  const latex = new Set(['mp', 'pm', 'Rightarrow', 'rightarrow', 'Leftrightarrow', 'implies', 'iff',
    'cdot', 'cdots', 'ldots', 'frac', 'dfrac', 'tfrac', 'sqrt', 'mathrm', 'mathbf', 'mathit',
    'operatorname', 'textrm', 'left', 'right', 'quad', 'qquad', 'vmatrix', 'bmatrix', 'pmatrix',
    'Bmatrix', 'approx', 'neq', 'leq', 'geq', 'infty', 'lvert', 'rvert', 'langle', 'rangle',
    'displaystyle', 'overline', 'ddot', 'hat', 'tilde', 'vec', 'boldsymbol', 'propto', 'equiv',
    'simeq', 'mathcal', 'hbar', 'nabla']);
  for (const m of maths) {
    const r = m.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) report('empty', `a <math> with no size: ${m.textContent.slice(0, 60)}`);
    const alt = (m.getAttribute('alttext') || '').trim();
    const leak = alt.split(/[\s,;:()]+/).find((w) => latex.has(w));
    if (!/[A-Za-z0-9]/.test(alt)) {
      report('alt', `a <math> without an alttext in words: ${shown(m)}`);
    } else if (!/^[A-Za-z0-9 ,.;:()'%/-]+$/.test(alt) || leak) {
      report('alt', `an alttext not in words (${leak || 'symbols'}): "${alt.slice(0, 80)}"`);
    }
  }
  // visible text: the annotations (for copying) and the stylesheet are not shown
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  const raw = ['\\frac', '\\begin', '^{', '\\left', '\\sqrt', '$$'];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (n.parentElement.closest('annotation, style')) continue;
    const text = n.textContent;
    const hit = raw.find((r) => text.includes(r));
    if (hit) {
      // visible means laid out
      const range = document.createRange();
      range.selectNodeContents(n);
      if (range.getBoundingClientRect().width > 0) {
        problems.push(`raw LaTeX ${hit} in the text: ${text.trim().slice(0, 80)}`);
      }
    }
  }
  const width = document.documentElement.clientWidth;
  if (document.documentElement.scrollWidth > width) {
    problems.push(`the page is ${document.documentElement.scrollWidth} px wide in a ${width} px window`);
  }
  // outside the scrolling boxes nothing reaches past the right edge
  const boxes = '.display, .table, figure, .wide';
  for (const e of document.body.querySelectorAll('*')) {
    if (e.closest(boxes)) continue;
    const r = e.getBoundingClientRect();
    if (r.right > width + 1) report('wide', `<${e.localName}> reaches ${Math.round(r.right)} px in a ${width} px page: ${shown(e)}`);
  }
  for (const box of document.querySelectorAll(boxes)) {
    const style = getComputedStyle(box);
    if (box.scrollHeight > box.clientHeight + 1 && style.overflowY !== 'visible') {
      report('cut', `a ${box.className || box.localName} cut at its foot (${box.scrollHeight} px in ${box.clientHeight}): ${shown(box)}`);
    }
    if (box.scrollWidth <= box.clientWidth + 1) continue;
    if (!phone) {
      report('scrolls', `a ${box.className || box.localName} scrolls (${box.scrollWidth} px in ${box.clientWidth}): ${shown(box)}`);
      continue;
    }
    const scrolls = style.overflowX === 'auto' || style.overflowX === 'scroll';
    const shadow = /gradient/.test(style.backgroundImage) && /local/.test(style.backgroundAttachment) && /scroll/.test(style.backgroundAttachment);
    const bar = box.offsetHeight - box.clientHeight - parseFloat(style.borderTopWidth) - parseFloat(style.borderBottomWidth) > 2;
    if (!scrolls) {
      report('clipped', `a ${box.className || box.localName} clipped (${box.scrollWidth} px in ${box.clientWidth}, overflow-x ${style.overflowX}): ${shown(box)}`);
    } else if (!shadow && !bar) {
      report('cue', `a ${box.className || box.localName} scrolls without a sign that it does (no edge shadow, no scrollbar): ${shown(box)}`);
    }
  }
  // a determinant seen whole at both widths: never wider than its box (on a phone its
  // entries are stacked and it starts its own line), and on the screen with all its
  // columns before any scrolling
  for (const det of document.querySelectorAll('mtable.det')) {
    const box = det.closest(boxes);
    if (!box) continue;
    box.scrollLeft = 0;
    const d = det.getBoundingClientRect();
    if (!(d.width > 0)) continue;
    const b = box.getBoundingClientRect();
    const left = b.left + box.clientLeft;
    if (d.width <= box.clientWidth + 1) {
      if (d.left < left - 1 || d.right > left + box.clientWidth + 1) {
        report('det', `a determinant ${Math.round(d.width)} px wide in a ${box.clientWidth} px box shown from ${Math.round(d.left - left)} px to ${Math.round(d.right - left)} px, its columns not all on the screen: ${shown(det)}`);
      }
    } else {
      report('det', `a determinant ${Math.round(d.width)} px wide in a ${box.clientWidth} px box, its columns not all visible at once: ${shown(det)}`);
    }
  }
  // figure text as drawn: the font size times the scale of the drawing on the screen
  let smallest = Infinity;
  // a subscript or superscript is a <tspan> of its own size, measured as its text is; a
  // font's own subscript digits (U+2080-2089) are drawn at about 0.65 of the size
  for (const t of document.querySelectorAll('svg text, svg text tspan[font-size]')) {
    const r = t.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) continue;
    const m = t.getScreenCTM();
    const scale = m ? Math.sqrt(Math.abs(m.a * m.d - m.b * m.c)) : 1;
    const glyphs = t.localName === 'text' && /[\u2080-\u2089]/.test(t.textContent) ? 0.65 : 1;
    const drawn = parseFloat(getComputedStyle(t).fontSize) * scale * glyphs;
    // the box's height across the line of text: its width when the text is turned (a
    // tspan's box is its line's, so its own font size alone)
    const turned = m && Math.abs(m.b) > Math.abs(m.a);
    const size = t.localName === 'tspan' ? drawn : Math.min(drawn, turned ? r.width : r.height);
    smallest = Math.min(smallest, size);
    if (size < leastText - 0.01) {
      report('text', `figure text drawn at ${drawn.toFixed(1)} px (box ${r.height.toFixed(1)} px high), under ${leastText} px: "${shown(t)}"`);
    }
  }
  for (const [kind, n] of kinds) {
    if (n > 3) problems.push(`${n} such (${kind}) in all`);
  }
  return { problems, formulas: maths.length, smallest };
}

/** Runs in the page: the boxes (in page pixels) of the first `n` dot accents. */
function accents(n) {
  const out = [];
  for (const m of document.querySelectorAll('mover[accent="true"]')) {
    const dot = m.lastElementChild;
    if (!dot || !/^[\u02D9\u00A8]$/.test(dot.textContent.trim())) continue;
    m.scrollIntoView({ block: 'center' });
    const r = m.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) continue;
    out.push({
      x: r.left + window.scrollX,
      y: r.top + window.scrollY,
      width: r.width,
      height: r.height,
      what: `${m.firstElementChild ? m.firstElementChild.textContent : ''} with ${dot.textContent.trim() === '\u00A8' ? 'two dots' : 'a dot'}`,
    });
    if (out.length >= n) break;
  }
  return out;
}

/** The pixels of a PNG as Chromium writes it (8-bit RGB or RGBA, not interlaced): luminance rows. */
function luminance(png) {
  const buf = Buffer.from(png);
  let at = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const data = [];
  while (at < buf.length) {
    const length = buf.readUInt32BE(at);
    const type = buf.toString('latin1', at + 4, at + 8);
    const body = buf.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error('not an 8-bit, non-interlaced PNG');
      channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[body[9]];
    } else if (type === 'IDAT') {
      data.push(body);
    }
    at += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(data));
  const stride = width * channels;
  const rows = [];
  let prev = new Uint8Array(stride);
  for (let y = 0; y < height; y += 1) {
    const filter = raw[y * (stride + 1)];
    const line = Uint8Array.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i += 1) {
      const a = i >= channels ? line[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let add = 0;
      if (filter === 1) add = a;
      else if (filter === 2) add = b;
      else if (filter === 3) add = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        add = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = (line[i] + add) & 255;
    }
    const lum = new Float64Array(width);
    for (let x = 0; x < width; x += 1) {
      const o = x * channels;
      lum[x] = channels >= 3 ? 0.2126 * line[o] + 0.7152 * line[o + 1] + 0.0722 * line[o + 2] : line[o];
    }
    rows.push(lum);
    prev = line;
  }
  return { width, height, rows };
}

/**
 * Whether an accent's picture shows the dot: the rows with ink (dark pixels; a rule across
 * the box left aside) fall into runs parted by clear rows; the letter is the run with the
 * most ink, and the run just above it is the dot, at least 2 px high and 2 px wide (specks
 * of a neighbour above it do not count). A reason when not, else null.
 */
function dotProblem({ width, rows }) {
  const DARK = 150;
  const ink = rows.map((r) => r.reduce((n, v) => n + (v < DARK ? 1 : 0), 0));
  const runs = [];
  let run = null;
  ink.forEach((n, y) => {
    if (n > 0 && n <= 0.8 * width) {
      if (!run) runs.push((run = { tall: 0, widest: 0, pixels: 0 }));
      run.tall += 1;
      run.widest = Math.max(run.widest, n);
      run.pixels += n;
    } else {
      run = null;
    }
  });
  if (runs.length === 0) return 'no ink at all';
  const letter = runs.reduce((best, r, i) => (r.pixels > runs[best].pixels ? i : best), 0);
  if (letter === 0) return 'the dot and the letter are one blot of ink, no clear row between them';
  const dot = runs[letter - 1];
  if (dot.tall < 2 || dot.widest < 2 || dot.pixels < 4) return `the dot is ${dot.widest} px by ${dot.tall} px of ink`;
  return null;
}

/** Runs in the page: the mode-shape figures and whether each moves (`motion`) or shows its
 * still frame (`still`). */
function motion(expect) {
  const problems = [];
  const figures = [...document.querySelectorAll('figure.mode-shapes')];
  // a figure captioned as mode shapes is one of them
  for (const f of document.querySelectorAll('figure:not(.mode-shapes)')) {
    const caption = f.querySelector('figcaption');
    if (caption && caption.textContent.trim().startsWith('Mode shape')) {
      problems.push(`a mode-shape figure without class="mode-shapes": ${caption.textContent.trim().slice(0, 60)}`);
    }
  }
  const shown = (e) => getComputedStyle(e).display !== 'none';
  for (const [k, f] of figures.entries()) {
    const name = `mode-shape figure ${k + 1}`;
    const caption = f.querySelector('figcaption');
    if (!caption || !caption.textContent.trim().startsWith('Mode shape')) {
      problems.push(`${name}: its caption does not begin "Mode shape"`);
    }
    const svg = f.querySelector('svg');
    const moving = [...f.querySelectorAll('.mdof-moving')];
    const still = [...f.querySelectorAll('.mdof-still')];
    if (!svg || moving.length === 0 || still.length === 0) {
      problems.push(`${name}: no moving parts and still frame`);
      continue;
    }
    if (expect === 'motion') {
      const anims = [...svg.querySelectorAll('animate, animateTransform')];
      const changing = anims.filter((a) => new Set((a.getAttribute('values') || '').split(';')).size > 1);
      if (changing.length === 0) problems.push(`${name}: no <animate> whose values change`);
      if (!moving.every(shown)) problems.push(`${name}: a moving part is hidden`);
      if (still.some(shown)) problems.push(`${name}: the still frame shows over the motion`);
      const boxes = () => moving.map((e) => {
        const r = e.getBoundingClientRect();
        return [r.left, r.top, r.width, r.height].map((v) => v.toFixed(1)).join(',');
      }).join(' ');
      svg.pauseAnimations();
      svg.setCurrentTime(0);
      const before = boxes();
      svg.setCurrentTime(1.2);
      const after = boxes();
      svg.unpauseAnimations();
      if (before === after) problems.push(`${name}: nothing moves over half a period`);
    } else {
      if (moving.some(shown)) problems.push(`${name}: moves with ${expect}`);
      if (!still.every(shown)) problems.push(`${name}: its still frame is hidden with ${expect}`);
    }
  }
  return { problems, figures: figures.length };
}

async function main() {
  const args = process.argv.slice(2);
  let shots = null;
  const i = args.indexOf('--screenshot');
  if (i >= 0) {
    shots = args[i + 1];
    if (!shots) usage('--screenshot needs a folder');
    args.splice(i, 2);
    fs.mkdirSync(shots, { recursive: true });
  }
  if (args.length === 0) usage('no files given');
  const files = pages(args);
  if (files.length === 0) usage('no .html files found');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'mdof-chromium-'));
  let browser;
  try {
    browser = await puppeteer.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: [
        '--headless',
        '--no-sandbox',
        '--disable-gpu',
        '--disable-quic',
        '--no-first-run',
        '--disable-background-networking',
        '--disable-component-update',
        '--disable-sync',
        `--user-data-dir=${profile}`,
      ],
    });
  } catch (e) {
    console.error(`check-html: cannot start ${CHROMIUM}: ${e.message}`);
    process.exit(2);
  }
  let failed = 0;
  try {
    for (const file of files) {
      const url = pathToFileURL(path.resolve(file)).href;
      const problems = [];
      let formulas = 0;
      let moving = 0;
      for (const width of WIDTHS) {
        const page = await browser.newPage();
        await page.setViewport({ width, height: 900 });
        await page.setRequestInterception(true);
        page.on('request', (req) => {
          if (req.url() === url) {
            req.continue();
          } else {
            problems.push(`a request for ${req.url().slice(0, 100)}`);
            req.abort();
          }
        });
        page.on('console', (msg) => {
          if (msg.type() === 'error') problems.push(`console error: ${msg.text().slice(0, 120)}`);
        });
        page.on('pageerror', (e) => problems.push(`page error: ${e.message.slice(0, 120)}`));
        const response = await page.goto(url, { waitUntil: 'load' });
        if (!response || !response.ok()) problems.push(`the page did not load (${response && response.status()})`);
        const seen = await page.evaluate(inspect, width <= PHONE, LEAST_TEXT);
        formulas = seen.formulas;
        for (const p of seen.problems) problems.push(`at ${width} px: ${p}`);
        const moves = await page.evaluate(motion, 'motion');
        moving = moves.figures;
        for (const p of moves.problems) problems.push(`at ${width} px: ${p}`);
        if (width === WIDTHS[0] && moves.figures > 0) {
          await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
          for (const p of (await page.evaluate(motion, 'reduced motion')).problems) problems.push(p);
          await page.emulateMediaFeatures([]);
          await page.emulateMediaType('print');
          for (const p of (await page.evaluate(motion, 'print')).problems) problems.push(p);
          await page.emulateMediaType('screen');
        }
        if (width > PHONE) {
          for (const [font, css] of [['its math font', null], ['no math font', NO_MATH_FONT]]) {
            if (css) await page.addStyleTag({ content: css });
            for (const a of await page.evaluate(accents, ACCENTS)) {
              const clip = { x: Math.floor(a.x), y: Math.floor(a.y), width: Math.ceil(a.width) + 1, height: Math.ceil(a.height) + 1 };
              const why = dotProblem(luminance(await page.screenshot({ clip, type: 'png' })));
              if (why) problems.push(`at ${width} px with ${font}: ${a.what}: ${why}`);
            }
          }
        }
        if (shots && width === WIDTHS[0]) {
          const name = path.basename(file, '.html');
          await page.screenshot({ path: path.join(shots, `${name}.png`) });
        }
        await page.close();
      }
      const unique = [...new Set(problems)];
      if (unique.length === 0) {
        console.log(`ok ${file} (${formulas} formulas, ${moving} mode-shape figures moving)`);
      } else {
        failed += 1;
        console.log(`FAIL ${file}: ${unique.join('; ')}`);
      }
    }
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  console.log(`${files.length - failed} of ${files.length} HTML keys pass in ${CHROMIUM}`);
  process.exit(failed ? 1 : 0);
}

main();
