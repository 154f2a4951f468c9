// What the tests of `jcfc serve` share: starting it and waiting for its address, and how much of
// a picture the molecule covers.
import { spawn } from 'node:child_process';

// Starts `jcfc serve ARGS...`; resolves to {child, log(), match} once `pattern` matches its
// output (match: the RegExp result), rejects if it exits first or within `timeout` ms. However
// the calling script ends, the server ends with it.
export function startServe(jcfc, args, pattern, timeout) {
  const child = spawn(jcfc, ['serve', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  process.on('exit', () => { if (child.exitCode === null) child.kill('SIGTERM'); });
  let log = '';
  child.stderr.on('data', (d) => { log += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`jcfc serve did not start:\n${log}`)), timeout);
    child.stdout.on('data', (d) => {
      log += d;
      const match = pattern.exec(log);
      if (match) { clearTimeout(timer); resolve({ child, log: () => log, match }); }
    });
    child.on('exit', (code) => reject(new Error(`jcfc serve exited ${code}:\n${log}`)));
  });
}

// Stops the server (SIGTERM); resolves to its exit status.
export function stopServe(child) {
  return new Promise((resolve) => {
    if (child.exitCode !== null) return resolve(child.exitCode);
    child.on('exit', (code) => resolve(code));
    child.kill('SIGTERM');
  });
}

// A new page of a browser or a browser context, its console messages and errors kept in `logs`.
export async function loggedPage(owner, logs, options) {
  const page = await owner.newPage(options);
  page.on('console', (m) => logs.push(`${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => logs.push(`pageerror: ${e.message}`));
  return page;
}

// Share of an RGBA picture's pixels away from the background (its top left pixel) by more than
// 24/255 in some channel: the molecule's share of the picture.
export function coveredShare(rgba) {
  let covered = 0;
  for (let i = 0; i < rgba.length; i += 4)
    if (Math.max(...[0, 1, 2].map((c) => Math.abs(rgba[i + c] - rgba[c]))) > 24) ++covered;
  return covered / (rgba.length / 4);
}
