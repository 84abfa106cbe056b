/** Opens the standalone preview page in headless Chromium and plays its host, for the browser tests. */
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as path from 'path';
import { pathToFileURL } from 'url';
import { chromium, Browser, Page } from 'playwright-core';
import type { HostToPage, PageToHost } from '../../src/webview/messages';

export const extensionRoot = path.resolve(__dirname, '../../..');
export const pagePath = path.join(extensionRoot, 'dist/webview/standalone.html');
export const artifacts = path.join(extensionRoot, 'test-artifacts');
const chromiumPath = process.env.MCL_CHROMIUM ?? '/usr/bin/chromium';

export interface OpenPage {
  browser: Browser;
  page: Page;
  /** Uncaught exceptions and console errors of the page. */
  errors: string[];
}

export async function openPreviewPage(): Promise<OpenPage> {
  assert.ok(fs.existsSync(pagePath), `${pagePath} is missing: run "npm run build" first`);
  assert.ok(fs.existsSync(chromiumPath), `Chromium not found at ${chromiumPath}: run scripts/setup.sh (Debian package chromium) or set MCL_CHROMIUM`);
  fs.mkdirSync(artifacts, { recursive: true });
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    ],
  });
  const page = await browser.newPage({ viewport: { width: 1000, height: 640 } });
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(pathToFileURL(pagePath).href);
  return { browser, page, errors };
}

/** Delivers a host message to the page, as VS Code would. */
export async function send(page: Page, message: HostToPage): Promise<void> {
  await page.evaluate((m) => window.postMessage(m, '*'), message);
}

export async function outboxLength(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { mclPreviewOutbox?: unknown[] }).mclPreviewOutbox?.length ?? 0);
}

/** Waits for the page's next message of `type` after the first `seen` messages. */
export async function nextOutgoing<T extends PageToHost['type']>(
  page: Page,
  type: T,
  seen: number,
): Promise<Extract<PageToHost, { type: T }> & { index: number }> {
  const handle = await page.waitForFunction(
    ({ type, seen }) => {
      const outbox = (window as unknown as { mclPreviewOutbox?: Array<{ type: string }> }).mclPreviewOutbox ?? [];
      for (let i = seen; i < outbox.length; i++) if (outbox[i].type === type) return { ...outbox[i], index: i };
      return undefined;
    },
    { type, seen },
    { timeout: 5000 },
  );
  return (await handle.jsonValue()) as Extract<PageToHost, { type: T }> & { index: number };
}

export async function waitUntilShown(page: Page, requestId: number): Promise<void> {
  await page.waitForFunction((id) => document.body.dataset.previewRequest === String(id), requestId, { timeout: 10000 });
}

/** Share of the pixels in the middle third of the canvas that are clearly red (the test vehicles' paint). */
export async function redShareInMiddle(page: Page, screenshotName: string): Promise<number> {
  const png = await page.locator('#viewport').screenshot({ path: path.join(artifacts, screenshotName) });
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext('2d')!;
    context.drawImage(image, 0, 0);
    const x0 = Math.floor(image.width / 3);
    const y0 = Math.floor(image.height / 3);
    const data = context.getImageData(x0, y0, Math.floor(image.width / 3), Math.floor(image.height / 3)).data;
    let red = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (data[i] > 60 && data[i] > 2 * data[i + 1] && data[i] > 2 * data[i + 2]) red++;
    }
    return red / (data.length / 4);
  }, png.toString('base64'));
}
