#!/usr/bin/env node
// `mdof serve --course` in headless Chromium (Debian's /usr/bin/chromium, puppeteer-core), as
// a student on a phone (390x844) and on a desktop (1366x900) would use it:
//
//   node scripts/js/check-course.mjs [MDOF_BINARY]      (default target/debug/mdof)
//
// In a scratch folder: a course of two sheets, a roster, `mdof serve links`, an admin token,
// and `mdof serve --course --roster --data --playground --now ...`; a second server with the
// same course and no roster. At both widths:
//
//   - axe-core (npm `axe-core`) on every page kind — index, sheet (its anchor), question,
//     feedback (no roster), attempt, key, playground, admin, the 403 page, a 404 page —
//     reports no serious or critical violation;
//   - no page is wider than the viewport; every <math> has an `alttext`; SVG text is at
//     least 11 px at phone width;
//   - the form posted through the page: the reply is the attempt's page (303 to
//     /attempts/ID), focus is on the feedback's heading inside #feedback, the role=status
//     summary and every part's verdict are in the first screen; Back and Forward show the
//     question and the attempt again, and no attempt is added by them (the count on the
//     student's page is unchanged).
//
// One line per check, `ok ...` or `FAIL ...`; exit status 1 if any fails, 2 when the server
// or Chromium cannot start.

import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const BINARY = path.resolve(ROOT, process.argv[2] || 'target/debug/mdof');
const AXE = fs.readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const ADMIN = 'lecturer-token-for-the-checks-0001';
const WIDTHS = [
  { name: 'phone', width: 390, height: 844, isMobile: true, hasTouch: true, deviceScaleFactor: 2 },
  { name: 'desktop', width: 1366, height: 900 },
];
const WRONG = [
  'mass_matrix = [["M", 0, 0], [0, "M", 0], [0, 0, "2*M"]]',
  'natural_frequencies = ["0", "sqrt(k/(2*M))", "sqrt(5*k/(2*M))"]',
].join('\n');

let failed = 0;
function report(ok, what) {
  console.log(`${ok ? 'ok' : 'FAIL'} ${what}`);
  if (!ok) failed += 1;
}

function course() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mdof-course-check-'));
  const p = path.join(ROOT, 'problems');
  fs.writeFileSync(path.join(dir, 'course.toml'), `title = "Vibrations 2030"

[[sheets]]
title = "Sheet 1: free vibration"
problems = ["${p}/three-sledges.toml", "${p}/two-masses-three-springs.toml"]
opens = 2030-01-01T09:00:00Z
due = 2030-01-08T09:00:00Z
keys = 2030-01-02T09:00:00Z
max_attempts = 10

[[sheets]]
title = "Sheet 2: forced vibration"
problems = ["${p}/forced-two-masses-dampers.toml"]
opens = 2030-02-01T09:00:00Z
`);
  fs.writeFileSync(path.join(dir, 'roster.csv'), 'id,name,email\ns01,Ada Lovelace,ada@example.org\n');
  fs.writeFileSync(path.join(dir, 'admin.token'), ADMIN + '\n');
  const links = execFileSync(BINARY, ['serve', 'links', '--course', 'course.toml', '--roster', 'roster.csv',
    '--base-url', 'http://localhost', '--data', 'data'], { cwd: dir, encoding: 'utf8' });
  const token = links.trim().split('\t')[1].split('/s/')[1];
  return { dir, token };
}

function startServer(dir, args) {
  return new Promise((resolve, reject) => {
    const child = spawn(BINARY, ['serve', '--addr', '127.0.0.1:0', '--course', 'course.toml',
      '--now', '2030-01-03T00:00:00Z', '--playground', ...args], { cwd: dir, stdio: ['ignore', 'ignore', 'pipe'] });
    let log = '';
    const timer = setTimeout(() => reject(new Error(`no address printed: ${log}`)), 60000);
    child.on('error', (e) => reject(e));
    child.stderr.setEncoding('utf8');
    child.stderr.on('data', (chunk) => {
      log += chunk;
      const m = log.match(/listening on (http:\/\/127\.0\.0\.1:\d+)/);
      if (m) {
        clearTimeout(timer);
        resolve({ child, origin: m[1] });
      }
    });
  });
}

/** Runs in the page: its layout as a reader sees it. */
function layout() {
  const wide = document.documentElement.scrollWidth - window.innerWidth;
  const maths = [...document.querySelectorAll('math')];
  const noAlt = maths.filter((m) => !(m.getAttribute('alttext') || '').trim()).length;
  let smallest = 1e9;
  for (const t of document.querySelectorAll('svg text')) {
    const r = t.getBoundingClientRect();
    if (r.height > 0) smallest = Math.min(smallest, r.height);
  }
  return { wide, maths: maths.length, noAlt, smallest };
}

async function axe(page) {
  await page.evaluate(AXE);
  // eslint-disable-next-line no-undef
  const result = await page.evaluate(() => axe.run(document, { resultTypes: ['violations'] }));
  return result.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.id} (${v.impact}, ${v.nodes.length}: ${v.nodes[0]?.target?.join(' ')})`);
}

async function checkPage(page, url, kind, width, status, auth) {
  if (auth) await page.setExtraHTTPHeaders(auth);
  else await page.setExtraHTTPHeaders({});
  const reply = await page.goto(url, { waitUntil: 'load' });
  const problems = [];
  if (reply && reply.status() !== status) problems.push(`status ${reply.status()}, not ${status}`);
  const l = await page.evaluate(layout);
  if (l.wide > 0) problems.push(`${l.wide} px wider than the viewport`);
  if (l.noAlt) problems.push(`${l.noAlt} of ${l.maths} <math> without alttext`);
  if (width.name === 'phone' && l.smallest !== null && l.smallest < 11) problems.push(`SVG text ${l.smallest.toFixed(1)} px`);
  const v = await axe(page);
  if (v.length) problems.push(`axe: ${v.join('; ')}`);
  report(!problems.length, `${width.name} ${kind}${problems.length ? ': ' + problems.join('; ') : ''}`);
}

async function prg(page, origin, width) {
  await page.setExtraHTTPHeaders({});
  await page.goto(`${origin}/problems/three-sledges`, { waitUntil: 'load' });
  const before = await page.evaluate(() => document.body.innerText.match(/You have used (\d+)/)?.[1] ?? null);
  await page.type('textarea[name="answers"]', WRONG);
  await Promise.all([page.waitForNavigation({ waitUntil: 'load' }), page.click('form#answer button[type="submit"]')]);
  // autofocus is applied at the next rendering opportunity after load
  await page.waitForFunction(() => document.activeElement?.id === 'feedback-heading', { timeout: 3000 }).catch(() => {});
  const s = await page.evaluate(() => {
    const a = document.activeElement;
    const status = document.querySelector('#feedback [role="status"]');
    const verdicts = document.querySelector('#feedback ul.verdicts');
    return {
      path: location.pathname,
      focused: a?.id ?? null,
      inside: !!a?.closest('#feedback'),
      statusBottom: status?.getBoundingClientRect().bottom ?? 1e9,
      verdictsBottom: verdicts?.getBoundingClientRect().bottom ?? 1e9,
      parts: verdicts?.querySelectorAll('li').length ?? 0,
    };
  });
  report(/^\/attempts\/\d+$/.test(s.path), `${width.name}: the post is answered by the attempt's page (${s.path})`);
  report(s.focused === 'feedback-heading' && s.inside, `${width.name}: focus on the feedback's heading inside #feedback (${s.focused})`);
  report(s.parts >= 2 && s.verdictsBottom <= width.height && s.statusBottom <= width.height,
    `${width.name}: the total and all ${s.parts} verdicts in the first screen (bottom ${Math.round(s.verdictsBottom)} px of ${width.height})`);
  const attempt = s.path;
  await page.goBack({ waitUntil: 'load' });
  const back = await page.evaluate(() => location.pathname);
  await page.goForward({ waitUntil: 'load' });
  const forward = await page.evaluate(() => ({ path: location.pathname, feedback: !!document.querySelector('#feedback-heading') }));
  report(back === '/problems/three-sledges' && forward.path === attempt && forward.feedback,
    `${width.name}: Back shows the question (${back}), Forward the feedback again (${forward.path})`);
  await page.goto(`${origin}/problems/three-sledges`, { waitUntil: 'load' });
  const after = await page.evaluate(() => document.body.innerText.match(/You have used (\d+)/)?.[1] ?? null);
  report(Number(after) === Number(before) + 1, `${width.name}: one attempt stored (${before} then ${after}), none by Back and Forward`);
  return attempt;
}

async function main() {
  const { dir, token } = course();
  let roster, open;
  try {
    roster = await startServer(dir, ['--roster', 'roster.csv', '--data', 'data', '--admin-token-file', 'admin.token']);
    open = await startServer(dir, ['--admin-token-file', 'admin.token']);
  } catch (e) {
    console.error(`check-course: cannot start mdof serve (${BINARY}): ${e.message}`);
    process.exit(2);
  }
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'mdof-course-chromium-'));
  let browser;
  try {
    browser = await puppeteer.launch({
      executablePath: CHROMIUM,
      userDataDir: profile,
      headless: true,
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking',
        '--disable-component-update', '--disable-sync'],
    });
  } catch (e) {
    roster.child.kill('SIGTERM');
    open.child.kill('SIGTERM');
    console.error(`check-course: cannot start Chromium (${CHROMIUM}): ${e.message}`);
    process.exit(2);
  }
  try {
    for (const width of WIDTHS) {
      const context = await browser.createBrowserContext();
      const page = await context.newPage();
      await page.setBypassCSP(true);
      await page.setViewport(width);
      const r = roster.origin;
      await checkPage(page, `${r}/`, '403 page (no link)', width, 403);
      await page.goto(`${r}/s/${token}`, { waitUntil: 'load' });
      await checkPage(page, `${r}/`, 'index', width, 200);
      await checkPage(page, `${r}/#sheet-1`, 'sheet', width, 200);
      await checkPage(page, `${r}/problems/three-sledges`, 'question', width, 200);
      const attempt = await prg(page, r, width);
      await checkPage(page, r + attempt, 'attempt', width, 200);
      await checkPage(page, `${r}/problems/three-sledges/key`, 'key', width, 200);
      await checkPage(page, `${r}/playground`, 'playground', width, 200);
      await checkPage(page, `${r}/no-such-page`, '404 page', width, 404);
      await checkPage(page, `${r}/problems/forced-two-masses-dampers`, 'closed sheet (404)', width, 404);
      await checkPage(page, `${r}/admin`, 'admin', width, 200, { Authorization: `Bearer ${ADMIN}` });
      // the feedback without a roster: on the question page, above the form
      await page.setExtraHTTPHeaders({});
      await page.goto(`${open.origin}/problems/three-sledges`, { waitUntil: 'load' });
      await page.type('textarea[name="answers"]', WRONG);
      await Promise.all([page.waitForNavigation({ waitUntil: 'load' }), page.click('form#answer button[type="submit"]')]);
      const f = await page.evaluate(() => ({ hash: location.hash, feedback: !!document.querySelector('#feedback ul.verdicts') }));
      report(f.hash === '#feedback' && f.feedback, `${width.name}: without a roster the feedback is reached by #feedback`);
      const l = await page.evaluate(layout);
      const v = await axe(page);
      report(!v.length && l.wide <= 0 && !l.noAlt, `${width.name} feedback (no roster)${v.length ? ': axe: ' + v.join('; ') : ''}${l.wide > 0 ? `; ${l.wide} px too wide` : ''}${l.noAlt ? `; ${l.noAlt} <math> without alttext` : ''}`);
      await context.close();
    }
  } finally {
    await browser.close();
    roster.child.kill('SIGTERM');
    open.child.kill('SIGTERM');
    fs.rmSync(profile, { recursive: true, force: true });
    fs.rmSync(dir, { recursive: true, force: true });
  }
  if (failed) {
    console.log(`${failed} check(s) failed`);
    process.exit(1);
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
