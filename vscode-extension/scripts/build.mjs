// Bundles the extension (Node, `vscode` left external) and the preview page (browser, three.js
// included), and writes a standalone copy of the page for testing it in a browser.
// Usage: node scripts/build.mjs [--production] [--watch]
import * as esbuild from 'esbuild';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const production = process.argv.includes('--production');
const watch = process.argv.includes('--watch');

const common = { bundle: true, sourcemap: !production, minify: production, logLevel: 'warning', absWorkingDir: root };
const builds = [
  { ...common, entryPoints: ['src/extension.ts'], outfile: 'dist/extension.js', platform: 'node', format: 'cjs',
    target: 'node18', external: ['vscode'] },
  { ...common, entryPoints: ['src/webview/main.ts'], outfile: 'dist/webview/preview.js', platform: 'browser',
    format: 'iife', target: 'chrome114' },
];

// The standalone page uses the same HTML as the webview, without the VS Code security policy.
// It is rendered by the compiled template so the two cannot drift apart.
const template = await esbuild.build({ ...common, entryPoints: ['src/previewHtml.ts'], write: false,
  platform: 'node', format: 'cjs', sourcemap: false, minify: false });
const templateModule = { exports: {} };
new Function('module', 'exports', 'require', template.outputFiles[0].text)(templateModule, templateModule.exports,
  createRequire(import.meta.url));
mkdirSync(join(root, 'dist/webview'), { recursive: true });
writeFileSync(join(root, 'dist/webview/standalone.html'),
  templateModule.exports.renderPreviewHtml({ scriptUri: 'preview.js', styleUri: '../../media/preview.css' }));

if (watch) {
  for (const options of builds) await (await esbuild.context(options)).watch();
} else {
  await Promise.all(builds.map((options) => esbuild.build(options)));
}
