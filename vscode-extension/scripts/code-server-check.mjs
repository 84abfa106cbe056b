// The extension in a real VS Code: code-server (VS Code served to a browser) driven by
// playwright-core and Debian's Chromium, headless. It installs the .vsix, opens
// examples/hatchback/hatchback.mcl and the preview, then checks what a user would see:
//   1. the vehicle is drawn;
//   2. after "MCL: Restart Language Server" it is drawn again without a click on Generate;
//   3. after the mcl-lsp process is killed (a crash) the same;
//   4. when the preview follows another file (examples/van/van.mcl) that file's defaults apply
//      to the attributes both files have, and the label of the part picked in the hatchback is gone.
// It also reads the protocol trace: after every `initialized`, didOpen goes before mcl/attributes,
// and no request failed with "the document is not open".
// Screenshots go to test-artifacts/code-server/. Takes 1-3 minutes; not part of `npm test`.
//
// Usage: npm run test:code-server      (after ../shared/code-server/install.sh)
//   CODE_SERVER   code-server executable (default ~/.cache/mcl-code-server/node_modules/.bin/code-server)
//   MCL_VSIX      a built .vsix (default: `npm run package` builds mcl.vsix, bundling ../build/lsp/mcl-lsp)
//   MCL_CHROMIUM  Chromium (default /usr/bin/chromium)
//   KEEP=1        keep the temporary folder (user data, logs) and print where it is
import { spawn, execFileSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { homedir, tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const repo = resolve(root, '..');
const codeServer = process.env.CODE_SERVER ?? join(homedir(), '.cache/mcl-code-server/node_modules/.bin/code-server');
const chromiumPath = process.env.MCL_CHROMIUM ?? '/usr/bin/chromium';
const artifacts = join(root, 'test-artifacts', 'code-server');
const started = Date.now();
const log = (text) => console.log(`[${((Date.now() - started) / 1000).toFixed(1).padStart(5)} s] ${text}`);
const failures = [];
const check = (ok, text) => {
  log(`${ok ? 'ok  ' : 'FAIL'} ${text}`);
  if (!ok) failures.push(text);
};

if (!existsSync(codeServer)) {
  console.error(`code-server not found at ${codeServer}: run ../shared/code-server/install.sh or set CODE_SERVER.`);
  process.exit(2);
}
if (!existsSync(chromiumPath)) {
  console.error(`Chromium not found at ${chromiumPath}: install Debian's chromium or set MCL_CHROMIUM.`);
  process.exit(2);
}

let vsix = process.env.MCL_VSIX;
if (vsix === undefined) {
  log('building mcl.vsix (npm run package)');
  execFileSync('npm', ['run', '--silent', 'package'], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
  vsix = join(root, 'mcl.vsix');
}
vsix = resolve(vsix);

const work = mkdtempSync(join(tmpdir(), 'mcl-code-server-'));
const userData = join(work, 'user-data');
const extensions = join(work, 'extensions');
const workspace = join(work, 'workspace');
const env = {
  ...process.env,
  TMPDIR: join(work, 'tmp'),
  XDG_CONFIG_HOME: join(work, 'xdg-config'),
  XDG_DATA_HOME: join(work, 'xdg-data'),
  XDG_CACHE_HOME: join(work, 'xdg-cache'),
  XDG_RUNTIME_DIR: join(work, 'xdg-runtime'),
  // The marketplace at a closed local port: nothing tries the network.
  EXTENSIONS_GALLERY: JSON.stringify({
    serviceUrl: 'http://127.0.0.1:9/gallery',
    itemUrl: 'http://127.0.0.1:9/item',
    resourceUrlTemplate: 'http://127.0.0.1:9/res/{publisher}/{name}/{version}/{path}',
  }),
};
for (const dir of [env.TMPDIR, env.XDG_CONFIG_HOME, env.XDG_DATA_HOME, env.XDG_CACHE_HOME, env.XDG_RUNTIME_DIR, join(userData, 'User')]) {
  mkdirSync(dir, { recursive: true, mode: 0o700 });
}
// A copy of the examples, so that nothing is written into the repository.
cpSync(join(repo, 'examples'), workspace, { recursive: true });
writeFileSync(
  join(userData, 'User', 'settings.json'),
  JSON.stringify({
    'mcl.trace.server': 'messages',
    'workbench.startupEditor': 'none',
    'workbench.tips.enabled': false,
    'security.workspace.trust.enabled': false,
    'telemetry.telemetryLevel': 'off',
    'update.mode': 'none',
    'extensions.autoUpdate': false,
    'extensions.autoCheckUpdates': false,
    'extensions.ignoreRecommendations': true,
    'editor.minimap.enabled': false,
  }, null, 2),
);

let server;
let context;
try {
  log(`installing ${vsix}`);
  execFileSync(codeServer, ['--user-data-dir', userData, '--extensions-dir', extensions, '--install-extension', vsix], { env, stdio: 'ignore' });
  const port = await freePort();
  server = spawn(codeServer, [
    '--bind-addr', `127.0.0.1:${port}`, '--auth', 'none', '--disable-telemetry', '--disable-update-check',
    '--disable-workspace-trust', '--user-data-dir', userData, '--extensions-dir', extensions, workspace,
  ], { env, stdio: ['ignore', 'pipe', 'pipe'], detached: true });
  let serverOutput = '';
  server.stdout.on('data', (d) => (serverOutput += d));
  server.stderr.on('data', (d) => (serverOutput += d));
  await waitFor(async () => (await fetch(`http://127.0.0.1:${port}/healthz`).catch(() => undefined))?.ok, 60_000, () => `code-server did not start:\n${serverOutput}`);
  log(`code-server ${port} (pid ${server.pid})`);

  mkdirSync(artifacts, { recursive: true });
  context = await chromium.launchPersistentContext(join(work, 'chromium-profile'), {
    executablePath: chromiumPath,
    headless: true,
    viewport: { width: 1440, height: 900 },
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
    ],
  });
  const page = context.pages()[0] ?? (await context.newPage());
  await page.goto(`http://127.0.0.1:${port}/?folder=${encodeURIComponent(workspace)}`);
  await page.locator('.monaco-workbench').waitFor({ timeout: 90_000 });
  await page.locator('.explorer-folders-view, .explorer-viewlet').first().waitFor({ timeout: 60_000 }).catch(() => undefined);
  log('workbench loaded');

  await openFile(page, 'hatchback.mcl');
  await runCommand(page, 'MCL: Open Preview to the Side');
  const preview = await previewFrame(page);
  const first = await waitForVehicle(preview, 0, 'the hatchback');
  check(first.parts > 0, `the preview draws the hatchback (${first.parts} parts, request ${first.request})`);
  await page.screenshot({ path: join(artifacts, '01-hatchback.png') });

  // 2. Restart from the command palette; no click on Generate afterwards.
  const lspBefore = mclLspPids(server.pid);
  await focusEditor(page);
  await runCommand(page, 'MCL: Restart Language Server');
  const restarted = await waitOrGenerate(page, preview, first.request, 'the vehicle after the restart', '02-after-restart-not-back.png');
  const lspAfter = mclLspPids(server.pid);
  check(lspAfter.length === 1 && !lspBefore.includes(lspAfter[0]), `a new mcl-lsp runs (${lspBefore} → ${lspAfter})`);
  check(restarted.banner === '', `after the restart the vehicle is back by itself (banner "${restarted.banner}")`);
  await page.screenshot({ path: join(artifacts, '02-after-restart.png') });

  // 3. A crash: kill the server process.
  log(`killing mcl-lsp ${lspAfter[0]}`);
  if (lspAfter[0] !== undefined) process.kill(lspAfter[0], 'SIGKILL');
  const crashed = await waitOrGenerate(page, preview, restarted.request, 'the vehicle after the crash', '03-after-crash-not-back.png');
  const lspCrash = mclLspPids(server.pid);
  check(lspCrash.length === 1 && lspCrash[0] !== lspAfter[0], `mcl-lsp was restarted after the crash (${lspAfter} → ${lspCrash})`);
  check(crashed.banner === '', `after the crash the vehicle is back by itself (banner "${crashed.banner}")`);
  await page.screenshot({ path: join(artifacts, '03-after-crash.png') });

  // 4. Follow another file. Both files have `seats` and `load_capacity`, with other defaults;
  // the hatchback's values fit the van's ranges, so only the file's own defaults tell.
  const load = await preview.evaluate(() => {
    const slider = document.querySelector('[data-attribute="load_capacity"] input[type=range]');
    slider.value = slider.max;
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    return Number(slider.value);
  });
  const moved = await waitForVehicle(preview, crashed.request, 'the hatchback with the most load capacity');
  const canvas = await preview.locator('#viewport').boundingBox();
  await preview.locator('#viewport').click({ position: { x: canvas.width / 2, y: canvas.height / 2 } });
  const picked = await preview.locator('#selection').textContent();
  check(/rendered by rule/.test(picked ?? ''), `a click on the hatchback picks a part ("${picked}")`);
  await page.screenshot({ path: join(artifacts, '04-hatchback-picked.png') });
  await openFile(page, 'van.mcl');
  const van = await waitForVehicle(preview, moved.request, 'the van', 'van.mcl');
  const vanText = readFileSync(join(workspace, 'van', 'van.mcl'), 'utf8');
  for (const [name, hatchbackValue] of [['seats', 5], ['load_capacity', load]]) {
    const expected = Number(new RegExp(`attr (?:int|float) ${name} \\([^,]+, [^,]+, ([^)]+)\\)`).exec(vanText)[1]);
    const shown = await preview.evaluate((n) => Number(document.querySelector(`[data-attribute="${n}"] input[type=range]`).value), name);
    check(shown === expected, `the van's ${name} starts at its default ${expected}, not the hatchback's ${hatchbackValue} (slider ${shown})`);
  }
  const label = await preview.evaluate(() => (document.getElementById('selection').hidden ? '' : document.getElementById('selection').textContent));
  check(label === '', `no picked-part label of the hatchback on the van ("${label}")`);
  check(van.banner === '', `the van is drawn (banner "${van.banner}")`);
  await page.screenshot({ path: join(artifacts, '05-van-followed.png') });

  checkTrace(userData);
} catch (error) {
  failures.push(String(error?.stack ?? error));
  console.error(error);
  const page = context?.pages()[0];
  if (page !== undefined) await page.screenshot({ path: join(artifacts, '99-failure.png') }).catch(() => undefined);
} finally {
  await context?.close().catch(() => undefined);
  if (server?.pid !== undefined) {
    try {
      process.kill(-server.pid, 'SIGTERM'); // code-server and what it started (its process group)
    } catch {
      // already gone
    }
  }
  if (process.env.KEEP) log(`kept ${work}`);
  else rmSync(work, { recursive: true, force: true, maxRetries: 3 });
}
log(failures.length === 0 ? `all checks passed; screenshots in ${artifacts}` : `${failures.length} check(s) failed`);
process.exit(failures.length === 0 ? 0 : 1);

function freePort() {
  return new Promise((resolvePort, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolvePort(port));
    });
  });
}

async function waitFor(condition, timeoutMs, describe) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    if (await condition()) return;
    if (Date.now() > deadline) throw new Error(typeof describe === 'function' ? describe() : describe);
    await new Promise((r) => setTimeout(r, 250));
  }
}

async function focusEditor(page) {
  await page.locator('.editor-group-container .monaco-editor .view-lines').first().click();
}

/**
 * Types `text` into the quick open (Control+P) or the command palette (F1) and runs the row
 * `pick`. Right after a file opens, the palette may not list a command whose `when` clause needs
 * that editor yet; then it closes the palette, focuses the editor and tries again.
 */
async function quickInput(page, prefix, text, pick) {
  const input = page.locator('.quick-input-widget input');
  const row = page.locator('.quick-input-widget .monaco-list-row', { hasText: pick }).first();
  for (let attempt = 1; ; attempt++) {
    await page.keyboard.press(prefix);
    await input.waitFor({ timeout: 10_000 });
    await input.fill(text);
    try {
      await row.waitFor({ timeout: 5_000 });
      break;
    } catch (error) {
      if (attempt === 6) throw error;
      await page.keyboard.press('Escape');
      await focusEditorOrWorkbench(page);
    }
  }
  await page.keyboard.press('Enter');
}

async function openFile(page, name) {
  await focusEditorOrWorkbench(page);
  await quickInput(page, 'Control+P', name, name);
  await page.locator('.tab', { hasText: name }).first().waitFor({ timeout: 20_000 });
  log(`opened ${name}`);
}

async function focusEditorOrWorkbench(page) {
  const editor = page.locator('.editor-group-container .monaco-editor .view-lines').first();
  if (await editor.isVisible().catch(() => false)) await editor.click();
  else await page.locator('.monaco-workbench').click({ position: { x: 700, y: 400 } });
}

async function runCommand(page, title) {
  await quickInput(page, 'F1', `>${title}`, title);
  log(`ran "${title}"`);
}

/** The frame of the preview page: the webview's inner frame with the canvas. */
async function previewFrame(page) {
  let found;
  await waitFor(async () => {
    for (const frame of page.frames()) {
      if (await frame.evaluate(() => document.getElementById('viewport') !== null).catch(() => false)) {
        found = frame;
        return true;
      }
    }
    return false;
  }, 60_000, 'the preview webview did not appear');
  return found;
}

/**
 * Waits until a preview answer newer than `afterRequest` is on screen (for the file `documentName`
 * when given); returns it. The page's CSP forbids eval, so the condition is a plain function.
 */
async function waitForVehicle(frame, afterRequest, what, documentName, timeoutMs = 60_000) {
  const handle = await frame.waitForFunction(
    ({ after, name }) => {
      const request = Number(document.body.dataset.previewRequest ?? 0);
      const banner = document.getElementById('banner');
      const parts = Number(document.getElementById('viewport').dataset.parts ?? 0);
      const shownName = document.getElementById('document-name')?.textContent;
      if (request > after && parts > 0 && (name === undefined || shownName === name)) {
        return { request, parts, banner: banner.hidden ? '' : banner.textContent };
      }
      return undefined;
    },
    { after: afterRequest, name: documentName },
    { timeout: timeoutMs, polling: 200 },
  ).catch(async (error) => {
    const banner = await frame.evaluate(() => document.getElementById('banner').textContent).catch(() => '?');
    throw new Error(`${what} did not appear (banner "${banner}"): ${error.message}`);
  });
  const result = await handle.jsonValue();
  log(`${what}: request ${result.request}, ${result.parts} parts`);
  return result;
}

/**
 * As waitForVehicle, but the vehicle has to come by itself within 20 s; if it does not, that is
 * a failed check, and a click on Generate (what a user would do) lets the rest of the run go on.
 */
async function waitOrGenerate(page, frame, afterRequest, what, screenshot) {
  try {
    return await waitForVehicle(frame, afterRequest, what, undefined, 20_000);
  } catch (error) {
    check(false, `${what} came back by itself: ${error.message.split('\n')[0]}`);
    await page.screenshot({ path: join(artifacts, screenshot) });
    await frame.locator('#generate').click();
    const result = await waitForVehicle(frame, afterRequest, `${what}, after a click on Generate`);
    return { ...result, banner: 'came back only after a click on Generate' };
  }
}

/** The mcl-lsp processes below code-server, by walking /proc. */
function mclLspPids(rootPid) {
  const children = new Map();
  for (const entry of readdirSync('/proc')) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      const stat = readFileSync(`/proc/${entry}/stat`, 'utf8');
      const parent = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      const name = stat.slice(stat.indexOf('(') + 1, stat.lastIndexOf(')'));
      if (!children.has(parent)) children.set(parent, []);
      children.get(parent).push({ pid: Number(entry), name });
    } catch {
      // the process ended meanwhile
    }
  }
  const found = [];
  const walk = (pid) => {
    for (const child of children.get(pid) ?? []) {
      if (child.name === 'mcl-lsp') found.push(child.pid);
      walk(child.pid);
    }
  };
  walk(rootPid);
  return found;
}

/** The client's trace ("mcl.trace.server": "messages") in the extension host's output log. */
function checkTrace(userDataDir) {
  const files = [];
  const walk = (dir) => {
    for (const entry of readdirSync(dir)) {
      const path = join(dir, entry);
      if (statSync(path).isDirectory()) walk(path);
      else if (/MCL Language Server/.test(entry)) files.push(path);
    }
  };
  walk(join(userDataDir, 'logs'));
  if (files.length === 0) {
    check(false, 'found the "MCL Language Server" trace in the logs');
    return;
  }
  const text = files.map((f) => readFileSync(f, 'utf8')).join('\n');
  const events = [];
  for (const line of text.split('\n')) {
    const m = /Sending (request|notification) '([^' ]+)/.exec(line);
    if (m !== null && ['initialized', 'textDocument/didOpen', 'mcl/attributes', 'mcl/preview'].includes(m[2])) events.push(m[2]);
  }
  const starts = events.filter((e) => e === 'initialized').length;
  let ordered = true;
  for (let i = 0; i < events.length; i++) {
    if (events[i] !== 'initialized') continue;
    const next = events.slice(i + 1).find((e) => e !== 'initialized');
    if (next !== 'textDocument/didOpen') ordered = false;
  }
  check(starts >= 3, `the trace shows ${starts} server starts (start, restart, crash)`);
  check(ordered, `after every initialized the next message is didOpen: ${events.join(', ')}`);
  check(!/document is not open/.test(text), 'no request failed with "the document is not open"');
  writeFileSync(join(artifacts, 'trace.log'), text);
}
