// `jcfc serve --lan --bind ADDR` from outside, run by lan_test.sh in a network namespace of its
// own. Without the token every path and method gets 403 and nothing of the served files; 1,000
// wrong tokens leave it answering; a foreign Host is refused on the LAN address and, on a
// loopback server beside it, still without a token. The QR code printed in the terminal decodes
// (zbarimg) to the printed URL. With the token, Chromium draws Avogadro's anthracene.cml (CML,
// which the browser build cannot parse: the server hands over what its reader parsed), measures
// its frame time and posts it; the page and the terminal show it beside the budget's estimate
// and --record keeps it as a JSON line.
//
//   node lan_preview.mjs --jcfc BIN --root REPO --web DIR --out DIR --chromium BIN --address A
import { execFileSync } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import http from 'node:http';
import { join } from 'node:path';
import { parseArgs } from 'node:util';

import { PNG } from 'pngjs';

import { launchChromium } from './browser.mjs';
import { check, failures, summary } from './checks.mjs';
import { coveredShare, loggedPage, startServe } from './serve_harness.mjs';

const { values: args } = parseArgs({
  options: {
    jcfc: { type: 'string' }, root: { type: 'string' }, web: { type: 'string' },
    out: { type: 'string' }, chromium: { type: 'string' }, address: { type: 'string' },
  },
});
const TIMEOUT = 120000;  // generous: two shared cores, SwiftShader

const work = join(args.out, 'lan');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const config = join(work, 'edu.json');
copyFileSync(join(args.root, 'configs/education.json'), config);
const molecule = '/usr/share/avogadro2/molecules/aromatics/anthracene.cml';
const record = join(work, 'record.jsonl');

// jcfc serve on this test's config and molecule, with `extra` options.
async function serve(extra, pattern) {
  const started = await startServe(args.jcfc, [config, '--molecule', molecule, '--port', '0',
                                               '--web-root', args.web,
                                               '--cache-dir', join(work, 'cache'), ...extra],
                                   pattern, TIMEOUT);
  return { ...started, url: started.match[0] };
}

// One request, its status and body; `host` overrides the Host header.
function request(port, path, { method = 'GET', host, body, address = args.address } = {}) {
  return new Promise((resolve, reject) => {
    const headers = host ? { Host: host } : {};
    if (body) headers['Content-Type'] = 'application/json';
    const req = http.request({ host: address, port, path, method, headers, agent: false },
                             (res) => {
      let data = '';
      res.on('data', (d) => { data += d; });
      res.on('end', () => resolve({ status: res.statusCode, body: data }));
    });
    req.setTimeout(20000, () => req.destroy(new Error(`${method} ${path}: no answer in 20 s`)));
    req.on('error', reject);
    req.end(body);
  });
}

// The terminal's QR code (half blocks, dark = ink) back into modules, as a PNG zbarimg reads.
function decodeTerminalQr(log) {
  const lines = log.split('\n');
  const start = lines.findIndex((l) => l.includes('scan the code')) + 1;
  const rows = [];
  for (let i = start; i < lines.length && /^[ \u2580\u2584\u2588]+$/u.test(lines[i]); ++i) {
    const cells = [...lines[i]];
    rows.push(cells.map((c) => c === '\u2588' || c === '\u2580'));
    rows.push(cells.map((c) => c === '\u2588' || c === '\u2584'));
  }
  if (!rows.length) return '';
  const scale = 8, side = rows[0].length;
  const png = new PNG({ width: side * scale, height: rows.length * scale });
  for (let y = 0; y < png.height; ++y)
    for (let x = 0; x < png.width; ++x) {
      const v = rows[Math.floor(y / scale)][Math.floor(x / scale)] ? 0 : 255;
      png.data.set([v, v, v, 255], (y * png.width + x) * 4);
    }
  const file = join(work, 'qr.png');
  writeFileSync(file, PNG.sync.write(png));
  try {
    return execFileSync('zbarimg', ['--raw', '-q', file], { encoding: 'utf8' }).trim();
  } catch (e) {
    return `zbarimg failed: ${e.message}`;
  }
}

// The line after the QR code: the output up to it is whole.
const lan = await serve(['--lan', '--bind', args.address, '--record', record],
                        /token are served.*Ctrl-C stops/);
lan.url = new RegExp(`http://${args.address.replace(/\./g, '\\.')}:\\d+/[0-9a-f]+/`)
  .exec(lan.log())[0];
const url = new URL(lan.url);
const port = Number(url.port);
const token = url.pathname.split('/')[1];
check(/^[0-9a-f]{32}$/.test(token), `the URL carries a 128-bit token: ${lan.url}`);
const qr = decodeTerminalQr(lan.log());
check(qr === lan.url, `the terminal's QR code decodes to the URL (${qr})`);

// Without the token: 403 on every path and method, and nothing served in the reply. The near
// misses differ from the token by construction (one digit changed, one dropped, one added).
const lastDigitChanged = token.slice(0, 31) + (token[31] === '0' ? '1' : '0');
const upper = token.toUpperCase() === token ? `${token}G` : token.toUpperCase();
const paths = ['/', '/serve.html', '/app.js', '/serve.js', '/jcf_web.js', '/jcf_web.wasm',
               '/session.json', '/events', '/bundle/0/edu.bundle',
               '/molecule/0/anthracene.cml.jcfmol', '/frame-time', '/nothing', '/%2e%2e/',
               `/${token.slice(0, 31)}/`, `/${token}x/`, `/x${token}/`, `/${upper}/`,
               `/${lastDigitChanged}/session.json`, `//${token}/`, `/a/${token}/session.json`];
let refused = 0;
const leaks = [];
for (const path of paths)
  for (const method of ['GET', 'HEAD', 'POST', 'OPTIONS', 'PUT', 'DELETE']) {
    const r = await request(port, path, { method, body: method === 'POST' ? '{}' : undefined });
    if (r.status === 403) ++refused;
    else leaks.push(`${method} ${path}: ${r.status}`);
    if (/<html|JCFMOL|serve\.js|"configs"/.test(r.body)) leaks.push(`${method} ${path}: body`);
  }
check(leaks.length === 0,
      `without the token all ${paths.length * 6} requests get 403 and no content ` +
      `(${refused} refused${leaks.length ? '; not: ' + leaks.slice(0, 5).join(', ') : ''})`);

const base = `/${token}`;
check((await request(port, `${base}/session.json`)).status === 200, 'with the token: served');
check((await request(port, base)).status === 303, '/TOKEN redirects to /TOKEN/');
check((await request(port, `${base}/`, { host: `evil.example:${port}` })).status === 403,
      'a foreign Host with the token is refused');
check((await request(port, `${base}/`, { host: `127.0.0.1:${port}` })).status === 403,
      'a Host other than the printed address is refused');

// 1,000 wrong tokens, four at a time: all refused, and the server still answers at once.
const started = Date.now();
let wrong = 0;
for (let i = 0; i < 250; ++i) {
  const replies = await Promise.all([0, 1, 2, 3].map(() =>
    request(port, `/${randomBytes(16).toString('hex')}/session.json`)));
  wrong += replies.filter((r) => r.status === 403).length;
}
const floodSeconds = (Date.now() - started) / 1000;
const after = Date.now();
const answered = await request(port, `${base}/session.json`);
check(wrong === 1000 && answered.status === 200,
      `1000 wrong tokens refused in ${floodSeconds.toFixed(1)} s (${wrong} got 403); a right ` +
      `one is answered after them in ${Date.now() - after} ms`);

// The default server on loopback beside it: no token, and its Host check still holds.
const loop = await serve([], /http:\/\/127\.0\.0\.1:\d+\//);
const loopPort = Number(new URL(loop.url).port);
check(!/[0-9a-f]{32}/.test(loop.url), `loopback needs no token: ${loop.url}`);
check((await request(loopPort, '/session.json', { address: '127.0.0.1' })).status === 200,
      'loopback serves the page');
check((await request(loopPort, '/', { address: '127.0.0.1', host: `evil.example:${loopPort}` }))
        .status === 403, 'a foreign Host on loopback is still refused');
loop.child.kill('SIGTERM');

const browser = await launchChromium(args.chromium);
const logs = [];
try {
  const page = await loggedPage(browser, logs, { viewport: { width: 1400, height: 900 } });
  await page.goto(lan.url);
  await page.waitForFunction(() => window.jcfServe && window.jcfServe.drawnVersion[0] === 1,
                             null, { timeout: TIMEOUT });
  const covered = coveredShare(await page.evaluate(() => Array.from(window.jcf.readPixels())));
  check(covered > 0.05, `the page draws anthracene.cml through the token: ` +
        `${(100 * covered).toFixed(1)} % of pixels covered`);
  const status = await page.locator('#status').textContent();
  check(/^24 atoms, 26 bonds/.test(status), `the page read what the server parsed: ${status}`);

  await page.waitForFunction(() => window.jcfServe.measured >= 1, null, { timeout: TIMEOUT });
  const line = await page.evaluate(() => window.jcfServe.deviceLine);
  check(/^budget: \d+ fps on mid-range \(1920x1080\); this device: [\d.]+ fps \([\d.]+ ms, .*median of \d+ frames\) at 512x512, .+/.test(line),
        `the page shows its frame time beside the budget's: ${line}`);
  check((await page.locator('#device-fps').textContent()) === line, 'in #device-fps');
  for (let i = 0; i < 100 && !lan.log().includes(line); ++i)
    await new Promise((resolve) => setTimeout(resolve, 50));
  check(lan.log().includes(`edu.json: ${line}`), 'and the terminal prints the same line');
  const recorded = readFileSync(record, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  const last = recorded[recorded.length - 1];
  check(recorded.length >= 1 && last.size[0] === 512 && last.frameMs > 0 &&
        /^[0-9a-f]{64}$/.test(last.configDigest) && last.profile === 'mid-range',
        `--record keeps it as a JSON line: ${JSON.stringify(last)}`);
  await page.screenshot({ path: join(args.out, 'lan.png') });
  if (failures.length) console.log(logs.join('\n'));
} finally {
  await browser.close();
}
lan.child.kill('SIGTERM');
console.log(summary());
if (failures.length) console.log(lan.log());
process.exit(failures.length ? 1 : 0);
