// `jcfc serve` in the browser: the live preview page served by jcfc itself (not the throwaway
// server), driven in chromium-headless-shell. Loads the page and sees the molecule drawn, edits
// the JCF on disk and sees the picture and the budget change, saves an error and sees it reported
// with its line while the last bundle keeps drawing, fixes it and sees the picture return, and
// shift-drags the movable light and sees its highlight move. Waits on conditions (events applied,
// pixels changed), never on fixed delays.
//
//   node serve_preview.mjs --jcfc BIN --root REPO --web DIR --out DIR [--chromium BIN]
//                          [--screenshot FILE]
import { copyFileSync, mkdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';


import { launchChromium } from './browser.mjs';
import { check, failures, summary } from './checks.mjs';
import { compare } from './image_compare.mjs';
import { coveredShare, loggedPage, startServe, stopServe } from './serve_harness.mjs';

const { values: args } = parseArgs({
  options: {
    jcfc: { type: 'string' }, root: { type: 'string' }, web: { type: 'string' },
    out: { type: 'string' }, screenshot: { type: 'string' },
    chromium: { type: 'string', default: '/usr/bin/chromium-headless-shell' },
  },
});
const W = 512, H = 512;
const TIMEOUT = 120000;  // generous: two shared cores, SwiftShader


const work = join(args.out, 'serve');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
// future.json: toon atoms, depth of field, a movable magenta point light.
const config = join(work, 'preview.json');
const original = readFileSync(join(args.root, 'configs/future.json'), 'utf8');
writeFileSync(config, original);
const molecule = join(work, 'mg-hcp-cluster.xyz');
copyFileSync(join(args.root, 'data/molecules/mg-hcp-cluster.xyz'), molecule);
// Saved as editors do: a new file renamed over the old one.
function save(text) {
  writeFileSync(`${config}.tmp`, text);
  renameSync(`${config}.tmp`, config);
}

const serve = await startServe(args.jcfc, [config, '--molecule', molecule, '--port', '0',
                                           '--web-root', args.web,
                                           '--cache-dir', join(work, 'cache')],
                               /http:\/\/127\.0\.0\.1:\d+\//, TIMEOUT);
const server = serve.child;
const url = serve.match[0];

const browser = await launchChromium(args.chromium);
const logs = [];
try {
  const page = await loggedPage(browser, logs, { viewport: { width: 1400, height: 900 } });
  await page.goto(url);
  const drawn = (version) => page.waitForFunction(
    (v) => window.jcfServe && window.jcfServe.drawnVersion[0] === v, version, { timeout: TIMEOUT });
  const pixels = () => page.evaluate(() => Array.from(window.jcf.readPixels()));
  const budgetText = () => page.locator('#budget').textContent();

  await drawn(1);
  const first = await pixels();
  const covered = coveredShare(first);
  check(covered > 0.05, `the molecule is drawn: ${(100 * covered).toFixed(1)} % of pixels`);
  const firstBudget = await budgetText();
  check(/dof\.compose/.test(firstBudget) && /PASS/.test(firstBudget),
        'the budget table lists the bundle\'s passes and verdict');
  const frameTime = await page.locator('#frame-time').textContent();
  check(/frame time: [\d.]+ ms \((GPU|CPU) time/.test(frameTime), `the page says: ${frameTime}`);

  // An edit: no depth of field. The picture sharpens and the budget loses the DoF passes.
  const noDof = original.replace('"post_effects": ["dof"]', '"post_effects": []');
  save(noDof);
  await drawn(2);
  const edited = await pixels();
  const sharpened = compare(first, edited, W, H);
  check(sharpened.offShare > 0.005,
        `the edit changes the picture: ${(100 * sharpened.offShare).toFixed(2)} % of pixels`);
  const editedBudget = await budgetText();
  check(editedBudget !== firstBudget && !/dof\.compose/.test(editedBudget),
        'the edit changes the budget table (the DoF passes are gone)');

  // An error: steps 0 in the toon shader.
  const broken = noDof.replace('"steps": 4', '"steps": 0');
  const errorLine = broken.split('\n').findIndex((l) => l.includes('"steps": 0')) + 1;
  const applied = await page.evaluate(() => window.jcfServe.applied);
  save(broken);
  await page.waitForFunction((n) => window.jcfServe.applied > n && !window.jcfServe.last.ok,
                             applied, { timeout: TIMEOUT });
  const diagnostics = await page.locator('#diagnostics').textContent();
  check(diagnostics.includes(`preview.json:${errorLine}:`) &&
        /expected an integer in \[1, 256\], got 0/.test(diagnostics),
        `the error is shown with its line ${errorLine}: ${diagnostics.split('\n')[0]}`);
  check(diagnostics.includes('"steps": 0'), 'the page shows the JCF line itself');
  await page.evaluate(() => window.jcf.present());
  check(compare(edited, await pixels(), W, H).offShare === 0,
        'with the error the last good bundle keeps drawing');
  check((await budgetText()) === editedBudget, 'and its budget stays on the page');

  // Fixed: the same JCF as before the error, so the same picture.
  save(noDof);
  await drawn(3);
  const fixed = compare(edited, await pixels(), W, H);
  check(fixed.offShare === 0, `the fix brings the picture back (${fixed.offShare} differ)`);
  check(!(await page.locator('#diagnostics').textContent()).includes('error'),
        'and the error is gone from the page');

  // The movable point light, shift-dragged across the view: the magenta highlight follows.
  const lights = await page.evaluate(() => window.jcf.lights());
  check(lights.length === 1 && lights[0].kind === 'point',
        `the bundle's movable light is listed: ${JSON.stringify(lights)}`);
  // Where the picture got brighter and where darker: a highlight that moves right gains on its
  // right and loses on its left.
  const shift = (a, b) => {
    const gain = { x: 0, w: 0 }, loss = { x: 0, w: 0 };
    for (let y = 0; y < H; ++y)
      for (let x = 0; x < W; ++x) {
        const i = (y * W + x) * 4;
        const d = b[i] + b[i + 1] + b[i + 2] - a[i] - a[i + 1] - a[i + 2];
        const side = d > 0 ? gain : loss;
        side.x += Math.abs(d) * x;
        side.w += Math.abs(d);
      }
    return { gained: gain.x / gain.w, lost: loss.x / loss.w };
  };
  const before = await pixels();
  const box = await page.locator('#view').boundingBox();
  const from = { x: box.x + box.width * 0.3, y: box.y + box.height * 0.5 };
  await page.keyboard.down('Shift');
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(from.x + box.width * 0.6, from.y, { steps: 8 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  await page.waitForFunction((x0) => window.jcf.lights()[0].position[0] > x0 + 1,
                             lights[0].position[0], { timeout: TIMEOUT });
  await page.evaluate(() => window.jcf.present());
  const after = await pixels();
  const moved = compare(before, after, W, H);
  const light = shift(before, after);
  check(moved.offShare > 0.01, `the light drag changes ${(100 * moved.offShare).toFixed(1)} % of pixels`);
  check(light.gained > light.lost + 10, 'the highlight moves right with the drag: light lost ' +
        `about x = ${light.lost.toFixed(0)}, gained about x = ${light.gained.toFixed(0)}`);

  if (args.screenshot) {
    save(broken);  // the picture with an error shown beside it: what the designer sees
    await page.waitForFunction(() => !window.jcfServe.last.ok, null, { timeout: TIMEOUT });
    await page.screenshot({ path: args.screenshot, fullPage: true });
  }
  if (failures.length) console.log(logs.join('\n'));
} finally {
  await browser.close();
}
const exitCode = await stopServe(server);
check(exitCode === 0, `jcfc serve stops on SIGTERM with status 0 (${exitCode})`);
console.log(summary());
if (failures.length) console.log(serve.log());
process.exit(failures.length ? 1 : 0);
