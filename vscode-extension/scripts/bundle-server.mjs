// Copies a built mcl-lsp into server/ so that the .vsix ships it (the client looks there after
// the mcl.server.path setting). Looks at $MCL_LSP, then $MCL_BUILD_DIR/lsp, then ../build/lsp.
// Without a built server the package is made anyway, and the client falls back to PATH.
import { copyFileSync, chmodSync, existsSync, mkdirSync, rmSync, statSync } from 'node:fs';
import { execFileSync } from 'node:child_process';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const name = process.platform === 'win32' ? 'mcl-lsp.exe' : 'mcl-lsp';
const candidates = [
  process.env.MCL_LSP,
  process.env.MCL_BUILD_DIR && join(process.env.MCL_BUILD_DIR, 'lsp', name),
  join(root, '..', 'build', 'lsp', name),
].filter(Boolean).map((p) => resolve(p));

const target = join(root, 'server', name);
rmSync(join(root, 'server'), { recursive: true, force: true });
const found = candidates.find((p) => existsSync(p));
if (found === undefined) {
  console.warn(`bundle-server: no built ${name} (looked at ${candidates.join(', ')}); the package will use mcl.server.path or PATH.`);
} else {
  mkdirSync(dirname(target), { recursive: true });
  copyFileSync(found, target);
  chmodSync(target, 0o755);
  // Debug symbols are most of a build's size; the shipped copy does not need them.
  try {
    execFileSync('strip', [target], { stdio: 'ignore' });
  } catch {
    console.warn('bundle-server: strip is not available; shipping the server unstripped.');
  }
  console.log(`bundle-server: shipping ${found} (${(statSync(target).size / 1e6).toFixed(1)} MB)`);
}
