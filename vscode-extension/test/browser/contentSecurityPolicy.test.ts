/**
 * The page under the content security policy the webview gets: nothing it does (three.js,
 * OrbitControls, the glTF loader, the panel) may be blocked. The test writes the webview HTML
 * with a file: resource root, loads it, and shows a vehicle.
 */
import { test } from 'node:test';
import * as assert from 'node:assert/strict';
import * as fs from 'fs';
import * as path from 'path';
import { pathToFileURL } from 'url';
import { renderPreviewHtml } from '../../src/previewHtml';
import { buildBoxesGlb, testVehicle } from '../support/glb';
import { openPreviewPage, pagePath, redShareInMiddle, send, waitUntilShown } from '../support/previewPage';

test('the page works under the webview content security policy', { timeout: 60_000 }, async () => {
  const open = await openPreviewPage();
  const { page } = open;
  const policyPage = path.join(path.dirname(pagePath), 'csp-test.html');
  try {
    const violations: string[] = [];
    await page.exposeFunction('reportViolation', (text: string) => violations.push(text));
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (event) =>
        (window as unknown as { reportViolation(t: string): void }).reportViolation(`${event.violatedDirective} ${event.blockedURI}`),
      );
    });
    fs.writeFileSync(
      policyPage,
      renderPreviewHtml({ scriptUri: 'preview.js', styleUri: '../../media/preview.css', cspSource: 'file:', nonce: 'bm9uY2UtZm9yLXRlc3Q=' }),
    );
    await page.goto(pathToFileURL(policyPage).href);
    assert.match(await page.content(), /Content-Security-Policy/);

    await page.waitForFunction(() => (window as unknown as { mclPreviewOutbox?: unknown[] }).mclPreviewOutbox?.length);
    await send(page, { type: 'attributes', documentUri: 'file:///cars/car.mcl', documentName: 'car.mcl', attributes: [] });
    const boxes = testVehicle({});
    const nodes = boxes.map((b, i) => ({ node: i, name: b.name, rule: 'Car', range: { start: { line: 0, character: 0 }, end: { line: 0, character: 1 } }, ruleRange: { start: { line: 0, character: 0 }, end: { line: 0, character: 1 } } }));
    await send(page, { type: 'preview', requestId: 100, result: { glb: buildBoxesGlb(boxes).toString('base64'), nodes } });
    await waitUntilShown(page, 100);
    assert.ok((await redShareInMiddle(page, '30-under-csp.png')) > 0.05, 'the vehicle is drawn');
    // The stylesheet applied: the panel is laid out beside the canvas.
    assert.equal(await page.locator('#app').evaluate((e) => getComputedStyle(e).display), 'flex');
    assert.deepEqual(violations, []);
    assert.deepEqual(open.errors, []);
  } finally {
    fs.rmSync(policyPage, { force: true });
    await open.browser.close();
  }
});
