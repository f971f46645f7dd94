#!/usr/bin/env node
// Loads every HTML answer key in headless Chromium (Debian's /usr/bin/chromium, driven by
// puppeteer-core) and checks what a reader sees:
//
//   node scripts/js/check-html.mjs [--screenshot DIR] FILE_OR_FOLDER...
//
// A folder stands for every `.html` file in it. For each page:
//
//   - every <math> element lays out: non-zero width and height;
//   - no visible text holds raw LaTeX (`\frac`, `\begin`, `^{`, `\left`, `\sqrt`, `$$`);
//   - nothing is wider than the page: the document is no wider than the viewport (phone
//     width, 390 px, and a desktop width, 1000 px), and no element outside a formula's or a
//     table's scrolling box reaches past the page's right edge;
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
import { pathToFileURL } from 'node:url';
import puppeteer from 'puppeteer-core';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const WIDTHS = [390, 1000];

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

/** Runs in the page: the problems a reader would see. */
function inspect() {
  const problems = [];
  const maths = [...document.querySelectorAll('math')];
  let empty = 0;
  for (const m of maths) {
    const r = m.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) {
      empty += 1;
      if (empty <= 3) problems.push(`a <math> with no size: ${m.textContent.slice(0, 60)}`);
    }
  }
  if (empty > 3) problems.push(`${empty} <math> elements with no size in all`);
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
  let wide = 0;
  for (const e of document.body.querySelectorAll('*')) {
    if (e.closest('.display, .table, figure, .wide')) continue;
    const r = e.getBoundingClientRect();
    if (r.right > width + 1) {
      wide += 1;
      if (wide <= 3) problems.push(`<${e.localName}> reaches ${Math.round(r.right)} px in a ${width} px page: ${e.textContent.trim().slice(0, 60)}`);
    }
  }
  // figure text as drawn: the font size times the scale of its figure
  let smallest = Infinity;
  for (const svg of document.querySelectorAll('figure svg')) {
    const box = svg.viewBox.baseVal;
    const shown = svg.getBoundingClientRect().width;
    if (!box || !box.width || !shown) continue;
    for (const t of svg.querySelectorAll('text')) {
      if (t.closest('.mdof-still')) continue;
      const size = parseFloat(getComputedStyle(t).fontSize) * (shown / box.width);
      smallest = Math.min(smallest, size);
    }
  }
  if (smallest < 11) problems.push(`figure text ${smallest.toFixed(1)} px as drawn`);
  return { problems, formulas: maths.length };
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
        const seen = await page.evaluate(inspect);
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
