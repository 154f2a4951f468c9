// Headless Chromium for the browser tests: Debian's chromium-headless-shell, WebGL 2 through
// ANGLE on SwiftShader (no GPU here).
import { chromium } from 'playwright-core';

export async function launchChromium(executablePath) {
  return chromium.launch({
    executablePath,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}
