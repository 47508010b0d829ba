// Headless Chromium for the browser tests and the race: Debian's chromium
// driven by puppeteer-core, software WebGL (SwiftShader), a fresh profile,
// nothing that reaches the network.
import { mkdtempSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer from 'puppeteer-core';

export const chromiumPath = process.env.CHROMIUM ?? '/usr/bin/chromium';

export function haveChromium() {
  return existsSync(chromiumPath);
}

export async function launchChromium() {
  const profile = mkdtempSync(join(tmpdir(), 'web-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: chromiumPath,
    headless: true,
    userDataDir: profile,
    args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
      '--headless', '--no-first-run', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--disable-quic', '--disable-extensions', '--disable-default-apps',
      '--window-size=960,640'],
  });
  const close = browser.close.bind(browser);
  browser.close = async () => {
    await close();
    rmSync(profile, { recursive: true, force: true });
  };
  return browser;
}

// A page of the server, failing the test on page errors.
export async function openPage(browser, url, errors) {
  const page = await browser.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await page.setViewport({ width: 960, height: 640 });
  await page.goto(url, { waitUntil: 'load' });
  return page;
}
