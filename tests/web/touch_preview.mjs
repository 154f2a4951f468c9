// `jcfc serve`'s preview on a phone: chromium-headless-shell emulating a 390x844 touch screen
// (isMobile, deviceScaleFactor 2), fingers sent through the DevTools protocol
// (Input.dispatchTouchEvent). First a 1400x900 desktop: no sideways scrolling with the budget
// shown, the budget beside the picture. Then the phone: a one-finger drag orbits the molecule, a
// two-finger pinch zooms in (the molecule covers more pixels), the Move light button turns a drag
// into a light move, and the page fits the phone's width with the budget folded under the
// picture. Waits on conditions (the frame drawn shows the current view), never on fixed delays.
//
//   node touch_preview.mjs --jcfc BIN --root REPO --web DIR --out DIR [--chromium BIN]
//                          [--screenshot FILE]
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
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
const W = 512, H = 512;  // the canvas's pixels, whatever its size on the page
const TIMEOUT = 120000;  // generous: two shared cores, SwiftShader
const PHONE = { viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true,
                deviceScaleFactor: 2 };
const started = Date.now();

const work = join(args.out, 'touch');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
// future.json: toon atoms on a dark background, depth of field, a movable magenta point light.
const config = join(work, 'preview.json');
writeFileSync(config, readFileSync(join(args.root, 'configs/future.json'), 'utf8'));
const molecule = join(work, 'mg-hcp-cluster.xyz');
copyFileSync(join(args.root, 'data/molecules/mg-hcp-cluster.xyz'), molecule);

const serve = await startServe(args.jcfc, [config, '--molecule', molecule, '--port', '0',
                                           '--web-root', args.web,
                                           '--cache-dir', join(work, 'cache')],
                               /http:\/\/127\.0\.0\.1:\d+\//, TIMEOUT);
const server = serve.child;
const url = serve.match[0];

const percent = (share) => `${(100 * share).toFixed(1)} %`;

// A page of the preview, drawn and with its budget shown; it records the view of every frame
// drawn, so a test can wait until the picture shows the view the events left.
async function openPreview(context) {
  const page = await loggedPage(context, logs);
  await page.goto(url);
  await page.waitForFunction(() => window.jcfServe && window.jcfServe.drawnVersion[0] === 1 &&
                                   document.querySelector('#budget table'),
                             null, { timeout: TIMEOUT });
  await page.evaluate(() => {
    const record = () => {
      window.drawnState = JSON.stringify([window.jcf.view(), window.jcf.lights()]);
    };
    document.getElementById('view').addEventListener('jcf-frame', record);
    record();
  });
  return page;
}
// Until the last frame drawn shows the current view and lights.
const drawnCurrent = (page) => page.waitForFunction(
  () => window.drawnState === JSON.stringify([window.jcf.view(), window.jcf.lights()]), null,
  { timeout: TIMEOUT });
const pixels = (page) => page.evaluate(() => Array.from(window.jcf.readPixels()));
const noSideScroll = (page) => page.evaluate(() => ({
  scrollWidth: document.documentElement.scrollWidth, innerWidth: window.innerWidth,
  viewRight: document.getElementById('view').getBoundingClientRect().right,
  viewBottom: document.getElementById('view').getBoundingClientRect().bottom,
  viewWidth: document.getElementById('view').getBoundingClientRect().width,
  budgetTop: document.getElementById('budget').getBoundingClientRect().top,
  budgetLeft: document.getElementById('budget').getBoundingClientRect().left,
}));

// Fingers: each gesture is a touchStart with all its fingers, `steps` touchMoves that take
// every finger linearly from `from` to `to` (CSS pixels in the viewport), and a touchEnd.
async function touchGesture(cdp, from, to, steps = 8) {
  const at = (t) => from.map((p, id) => ({ id, x: p.x + (to[id].x - p.x) * t,
                                            y: p.y + (to[id].y - p.y) * t }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
  for (let s = 1; s <= steps; ++s)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(s / steps) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

const browser = await launchChromium(args.chromium);
const logs = [];
try {
  // A desktop, the budget table shown: no sideways scrolling, the budget right of the picture.
  const desktop = await browser.newContext({ viewport: { width: 1400, height: 900 } });
  const deskPage = await openPreview(desktop);
  const wide = await noSideScroll(deskPage);
  check(wide.scrollWidth <= wide.innerWidth,
        `no horizontal scrolling at 1400 px: scrollWidth ${wide.scrollWidth}`);
  check(wide.budgetLeft >= wide.viewRight && Math.abs(wide.viewWidth - 514) < 1,
        `the budget is beside the picture (left ${wide.budgetLeft.toFixed(0)} px, picture ` +
        `${wide.viewWidth.toFixed(0)} px wide, right edge at ${wide.viewRight.toFixed(0)})`);
  // The wheel zooms on a desktop, and the page does not scroll under it.
  const deskBox = await deskPage.locator('#view').boundingBox();
  await deskPage.mouse.move(deskBox.x + deskBox.width / 2, deskBox.y + deskBox.height / 2);
  await deskPage.mouse.wheel(0, -500);
  await deskPage.waitForFunction(() => window.jcf.view().zoom > 1.5, null, { timeout: TIMEOUT });
  const wheeled = await deskPage.evaluate(() => ({ zoom: window.jcf.view().zoom,
                                                   scrollY: window.scrollY }));
  check(wheeled.zoom > 1.5 && wheeled.scrollY === 0,
        `the wheel zooms (500 px of wheel: zoom ${wheeled.zoom.toFixed(2)}), the page stays put`);
  await desktop.close();

  const phone = await browser.newContext(PHONE);
  const page = await openPreview(phone);
  const cdp = await page.context().newCDPSession(page);
  const screen = await page.evaluate(() => ({ innerWidth: window.innerWidth,
                                              dpr: window.devicePixelRatio,
                                              touch: navigator.maxTouchPoints,
                                              coarse: matchMedia('(pointer: coarse)').matches }));
  // Without the viewport meta tag a mobile browser lays the page out 980 px wide and shrinks it.
  check(screen.innerWidth === 390 && screen.dpr === 2 && screen.touch > 0,
        `a phone: ${JSON.stringify(screen)} (the page is laid out at the device's width)`);

  const box = await page.locator('#view').boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  const first = await pixels(page);
  const covered = coveredShare(first);
  check(covered > 0.05, `the molecule is drawn: ${percent(covered)} of pixels`);

  // One finger across 60 % of the picture's width on the page: about 0.6 of a half turn.
  await touchGesture(cdp, [{ x: cx - 0.3 * box.width, y: cy }],
                     [{ x: cx + 0.3 * box.width, y: cy }]);
  await drawnCurrent(page);
  const orbited = await pixels(page);
  const orbit = compare(first, orbited, W, H);
  const turned = await page.evaluate(() => window.jcf.view());
  check(orbit.offShare > 0.05, `a one-finger drag orbits: ${percent(orbit.offShare)} of pixels ` +
        'change');
  check(Math.abs(turned.yaw - 0.6 * Math.PI) < 0.05 && turned.zoom === 1,
        `by a half turn per picture width: yaw ${turned.yaw.toFixed(3)} ` +
        `(${(0.6 * Math.PI).toFixed(3)} expected), zoom ${turned.zoom}`);

  // Two fingers moving apart, from 30 % to 60 % of the width between them: zoom 2.
  await touchGesture(cdp, [{ x: cx - 0.15 * box.width, y: cy }, { x: cx + 0.15 * box.width, y: cy }],
                     [{ x: cx - 0.3 * box.width, y: cy }, { x: cx + 0.3 * box.width, y: cy }]);
  await drawnCurrent(page);
  const zoomed = await pixels(page);
  const pinch = compare(orbited, zoomed, W, H);
  const pinched = await page.evaluate(() => window.jcf.view());
  const coveredZoomed = coveredShare(zoomed);
  check(pinch.offShare > 0.05, `a pinch changes ${percent(pinch.offShare)} of pixels`);
  check(Math.abs(pinched.zoom - 2) < 0.05 && Math.abs(pinched.yaw - turned.yaw) < 1e-9,
        `the fingers' distance doubled, the zoom is ${pinched.zoom.toFixed(3)}, the yaw unchanged`);
  check(coveredZoomed > 1.5 * coveredShare(orbited),
        `zoomed in, the molecule covers ${percent(coveredZoomed)} of pixels ` +
        `(${percent(coveredShare(orbited))} before)`);
  const clamped = await page.evaluate(() => [window.jcf.zoom(100), window.jcf.zoom(0),
                                             window.jcf.zoom(2)]);
  check(JSON.stringify(clamped) === '[8,0.25,2]', `zoom(100), zoom(0) clamp: ${clamped}`);

  // Move light: the same finger drag now moves the movable light right, and orbits no more.
  const button = page.locator('#move-light');
  check(await button.isEnabled(), 'the bundle has a movable light: Move light is enabled');
  await button.tap();
  check((await button.getAttribute('aria-pressed')) === 'true', 'Move light is pressed');
  const [light] = await page.evaluate(() => window.jcf.lights());
  await touchGesture(cdp, [{ x: cx - 0.3 * box.width, y: cy }],
                     [{ x: cx + 0.3 * box.width, y: cy }]);
  await drawnCurrent(page);
  const [moved] = await page.evaluate(() => window.jcf.lights());
  const lit = compare(zoomed, await pixels(page), W, H);
  const still = await page.evaluate(() => window.jcf.view());
  check(moved.position[0] > light.position[0] + 2 && still.yaw === pinched.yaw,
        `with Move light a drag moves the light: x ${light.position[0].toFixed(2)} -> ` +
        `${moved.position[0].toFixed(2)}, ${percent(lit.offShare)} of pixels change, ` +
        'the molecule does not turn');
  await button.tap();
  check((await button.getAttribute('aria-pressed')) === 'false', 'a second tap releases it');

  // The layout: nothing wider than the phone, the picture inside it, the budget under it.
  const fit = await noSideScroll(page);
  // A mobile browser widens the layout viewport to fit content wider than the device: then
  // innerWidth grows past 390 instead of scrollWidth.
  check(fit.innerWidth === 390 && fit.scrollWidth <= fit.innerWidth &&
        fit.viewRight <= fit.innerWidth,
        `no horizontal scrolling at 390 px: innerWidth ${fit.innerWidth}, scrollWidth ` +
        `${fit.scrollWidth}, picture ` +
        `${fit.viewWidth.toFixed(0)} px wide, right edge at ${fit.viewRight.toFixed(0)}`);
  check(fit.budgetTop >= fit.viewBottom, `the budget folds under the picture (top ` +
        `${fit.budgetTop.toFixed(0)} px, picture bottom ${fit.viewBottom.toFixed(0)} px)`);
  if (args.screenshot) await page.screenshot({ path: args.screenshot, fullPage: true });
  await phone.close();

  if (failures.length) console.log(logs.join('\n'));
} finally {
  await browser.close();
}
const exitCode = await stopServe(server);
check(exitCode === 0, `jcfc serve stops on SIGTERM with status 0 (${exitCode})`);
console.log(`${summary()} in ${((Date.now() - started) / 1000).toFixed(1)} s`);
if (failures.length) console.log(serve.log());
process.exit(failures.length ? 1 : 0);
