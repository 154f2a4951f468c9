// The runtime in the browser draws what the native runtime draws: the 4 styles x 4 molecules of
// the contact sheet rendered by the WebAssembly build in chromium-headless-shell (WebGL 2 on
// ANGLE + SwiftShader) and by jcf-render (EGL, Mesa llvmpipe) at the same size and view, compared
// pixel by pixel; plus mouse orbit and the error paths of the page's API.
//
//   node pixel_agreement.mjs --root REPO --web DIR --jcf-render BIN --out DIR [--chromium BIN]
//
// Writes OUT/pixel_agreement.{md,json} and the browser's images (OUT/web-STYLE-MOLECULE.png).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync, copyFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';

import pngjs from 'pngjs';

import { launchChromium } from './browser.mjs';
import { check, failures, summary } from './checks.mjs';
import { compare } from './image_compare.mjs';
import { serve } from './static_server.mjs';

const { values: args } = parseArgs({
  options: {
    root: { type: 'string' }, web: { type: 'string' }, 'jcf-render': { type: 'string' },
    out: { type: 'string' }, single: { type: 'string' }, chromium: { type: 'string', default: '/usr/bin/chromium-headless-shell' },
  },
});
const W = 256, H = 256;
// The stated bounds (docs/runtime.md "In the browser"): the measured worst cases (9.5/255,
// 2.0 %) with margin. The RMSE is large for a few pixels' sake: silhouette and outline pixels
// that flip between object and background (up to 255/255); elsewhere the two agree within 2/255.
const MAX_RMSE = 12;         // per colour channel, in 1/255
const MAX_OFF_SHARE = 0.03;  // share of pixels with a channel off by more than 2/255
// The shipped (multisampled) bundles: edges may differ, since sample positions and alpha-to-
// coverage masks are the implementation's; off the edges they agree as the single-sampled do
// (measured worst: RMSE 12.2, 2.9 % of pixels off away from edges, Future, whose DoF blurs the
// edges' differences into their neighbours).
const MAX_RMSE_MSAA = 16;
const MAX_OFF_INSIDE_SHARE_MSAA = 0.04;
// The depth-of-field styles blur in linear light (sRGB storage): where a blurred bright edge
// fades into a dark background, sRGB's steep slope in the darks turns the implementations'
// small differences in filtering (sub-texel positions, the half-resolution upsample, sample
// positions spread by the blur, llvmpipe's sRGB writes within one level where SwiftShader's are
// exact: tests/gles/srgb_storage_test.cpp) into several levels, up to 5 in the red halos of
// Future over its dark blue background. Measured worst: single-sampled 3.2 % of pixels off
// (Future, 1A8O), shipped 10.4 % off away from edges (Future, 1A8O), RMSE 6.7.
const DOF_STYLES = new Set(['advertisement', 'future']);
const MAX_OFF_SHARE_DOF = 0.05;
const MAX_OFF_INSIDE_SHARE_MSAA_DOF = 0.14;

const styles = ['advertisement', 'education', 'scientific', 'future'];
const avogadro = '/usr/share/avogadro2/molecules';
// The contact sheet's molecules (scripts/render-styles). The web build reads no CML (no XML
// parser there), so C60 and anthracene go to the browser as SDF converted by Open Babel; native
// renders of both files tell the conversion's share of any difference.
const molecules = [
  { name: 'C60', file: `${avogadro}/fullerenes/C60-buckminsterfullerene.cml`, convert: true },
  { name: 'Anthracene', file: `${avogadro}/aromatics/anthracene.cml`, convert: true },
  { name: 'Mg (hcp)', file: join(args.root, 'data/molecules/mg-hcp-cluster.xyz') },
  { name: '1A8O (mmCIF)', file: '/usr/share/doc/python-biopython-doc/Tests/PDB/1A8O.cif.gz' },
];

const out = args.out;
const served = join(out, 'molecules');
mkdirSync(served, { recursive: true });
const slug = (s) => s.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/-$/, '');

for (const m of molecules) {
  const base = m.file.split('/').pop();
  if (m.convert) {
    m.webFile = join(served, base.replace(/\.cml$/, '.sdf'));
    execFileSync('obabel', [m.file, '-O', m.webFile], { stdio: 'pipe' });
  } else {
    m.webFile = join(served, base);
    copyFileSync(m.file, m.webFile);
  }
  m.url = `/molecules/${encodeURIComponent(m.webFile.split('/').pop())}`;
}

function readPng(file) {
  const png = pngjs.PNG.sync.read(readFileSync(file));
  return new Uint8Array(png.data.buffer, png.data.byteOffset, png.data.length);
}
function writePng(file, rgba) {
  const png = new pngjs.PNG({ width: W, height: H });
  png.data = Buffer.from(rgba);
  writeFileSync(file, pngjs.PNG.sync.write(png));
}
function jcfRender(bundle, molecule, file) {
  execFileSync(args['jcf-render'], ['--bundle', bundle, '--molecule', molecule, '-o', file, '--size',
                                `${W}x${H}`], { stdio: 'pipe' });
  return readPng(file);
}


const server = await serve({ '/web/': args.web, '/generated/': join(args.root, 'generated'),
                             '/single/': args.single, '/molecules/': served });
const browser = await launchChromium(args.chromium);
const rows = [];
try {
  const page = await browser.newPage({ viewport: { width: 800, height: 700 } });
  const logs = [];
  page.on('console', (m) => logs.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => logs.push(`pageerror: ${e.message}`));
  await page.goto(`${server.url}/web/index.html?size=${W}x${H}`);
  await page.evaluate(() => window.jcf.ready);
  const context = await page.evaluate(() => window.jcf.info());
  console.log(`browser: ${browser.version()}, ${context}`);

  // Loads and renders in the page; the pixels come back base64-encoded.
  const renderInPage = (bundleUrl, moleculeUrl) => page.evaluate(async ([b, m, w, h]) => {
    const loaded = await window.jcf.load(b, m);
    if (!loaded.ok) return loaded;
    const drawn = window.jcf.render(w, h);
    if (!drawn.ok) return drawn;
    const px = window.jcf.readPixels();
    let s = '';
    for (let i = 0; i < px.length; i += 0x8000) s += String.fromCharCode(...px.subarray(i, i + 0x8000));
    return { ok: true, pixels: btoa(s) };
  }, [bundleUrl, moleculeUrl, W, H]);

  const sets = [{ name: 'single', dir: args.single, url: '/single/', msaa: false },
                { name: 'shipped', dir: join(args.root, 'generated'), url: '/generated/', msaa: true }];
  for (const set of sets) {
    for (const m of molecules) {
      for (const style of styles) {
        const what = `${style} x ${m.name} (${set.name})`;
        const bundle = join(set.dir, `${style}.bundle`);
        const web = await renderInPage(`${set.url}${style}.bundle`, m.url);
        check(web.ok, `browser renders ${what}${web.ok ? '' : ': ' + web.error}`);
        if (!web.ok) continue;
        const webPixels = new Uint8Array(Buffer.from(web.pixels, 'base64'));
        const tag = `${set.name}-${style}-${slug(m.name)}`;
        writePng(join(out, `web-${tag}.png`), webPixels);
        const native = jcfRender(bundle, m.file, join(out, `native-${tag}.png`));
        const row = { set: set.name, style, molecule: m.name, ...compare(native, webPixels, W, H) };
        if (m.convert) {
          const nativeSdf = jcfRender(bundle, m.webFile, join(out, `native-sdf-${tag}.png`));
          row.conversion = compare(native, nativeSdf, W, H);
        }
        rows.push(row);
        const figures = `RMSE ${row.rmse.map((v) => v.toFixed(3)).join('/')}, ` +
          `${(100 * row.offShare).toFixed(3)} % pixels > 2/255, ` +
          `${(100 * row.offOnEdgeShare).toFixed(1)} % of those on edges, ` +
          `${(100 * row.offInteriorShare).toFixed(3)} % off away from edges`;
        const dof = DOF_STYLES.has(style);
        const insideBound = dof ? MAX_OFF_INSIDE_SHARE_MSAA_DOF : MAX_OFF_INSIDE_SHARE_MSAA;
        const offBound = dof ? MAX_OFF_SHARE_DOF : MAX_OFF_SHARE;
        if (set.msaa)
          check(row.rmseMax < MAX_RMSE_MSAA && row.offInteriorShare < insideBound,
                `${what}: ${figures} (< ${MAX_RMSE_MSAA}, < ${100 * insideBound} % away from edges)`);
        else
          check(row.rmseMax < MAX_RMSE && row.offShare < offBound,
                `${what}: ${figures} (< ${MAX_RMSE}, < ${100 * offBound} %)`);
      }
    }
  }

  // Mouse orbit: a drag across the view changes the picture, and a drag back undoes it.
  const first = molecules[1];
  await page.evaluate(async (m) => { await window.jcf.load('/generated/education.bundle', m); }, first.url);
  await page.evaluate(() => { window.jcf.orbit(0, 0); window.jcf.render(256, 256); });
  const before = await page.evaluate(() => Array.from(window.jcf.readPixels()));
  const box = await page.locator('#view').boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y + 25, { steps: 6 });
  await page.mouse.up();
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const after = await page.evaluate(() => Array.from(window.jcf.readPixels()));
  const orbit = compare(before, after, W, H);
  check(orbit.offShare > 0.05, `a mouse drag orbits: ${(100 * orbit.offShare).toFixed(1)} % of pixels change`);
  const shown = await page.evaluate(() => {
    const c = document.getElementById('view');
    return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data);
  });
  check(compare(after, shown, W, H).offShare === 0, 'the view shows the rendered frame');

  // Errors come back to JS and onto the page; the previous bundle and molecule keep working.
  const bad = await page.evaluate(() => window.jcf.load('/web/app.js', null));
  check(!bad.ok && /bad bundle/.test(bad.error), `a bad bundle is refused: ${bad.error}`);
  const missing = await page.evaluate(() => window.jcf.load(null, '/molecules/none.pdb'));
  check(!missing.ok && /404/.test(missing.error), `a missing molecule is refused: ${missing.error}`);
  const cml = await page.evaluate((u) => window.jcf.load(null, u), '/molecules/none.cml');
  check(!cml.ok, `an unreadable molecule is refused: ${cml.error}`);
  const text = await page.locator('#status').textContent();
  check(text === missing.error || text === cml.error, `the page shows the error: ${text}`);
  const still = await page.evaluate(() => window.jcf.render(256, 256));
  check(still.ok, 'after refused loads the previous bundle and molecule still render');
  if (failures.length) console.log(logs.join('\n'));
} finally {
  await browser.close();
  await server.close();
}

// The tables for docs/runtime.md: molecules x styles, RMSE (worst channel) / % pixels > 2/255
// (shipped: / % away from edges), single-sampled then shipped.
const cell = (r) => `${r.rmseMax.toFixed(3)} / ${(100 * r.offShare).toFixed(2)} %` +
  (r.set === 'shipped' ? ` / ${(100 * r.offInteriorShare).toFixed(2)} %` : '');
let md = '';
for (const set of ['single', 'shipped']) {
  md += `\n${set}:\n\n| molecule | ${styles.join(' | ')} |\n|---|${styles.map(() => '---').join('|')}|\n`;
  for (const m of molecules) {
    md += `| ${m.name} | ${styles.map((s) => { const r = rows.find((x) => x.set === set && x.style === s && x.molecule === m.name); return r ? cell(r) : 'failed'; }).join(' | ')} |\n`;
  }
}
writeFileSync(join(out, 'pixel_agreement.md'), md);
writeFileSync(join(out, 'pixel_agreement.json'), JSON.stringify({ size: [W, H], maxRmse: MAX_RMSE, maxOffShare: MAX_OFF_SHARE, maxRmseMsaa: MAX_RMSE_MSAA, maxOffInsideShareMsaa: MAX_OFF_INSIDE_SHARE_MSAA, rows }, null, 2) + '\n');
console.log(md);
console.log(summary());
process.exit(failures.length ? 1 : 0);
