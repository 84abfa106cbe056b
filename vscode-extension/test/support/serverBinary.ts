/** Finds built C++ tools for the optional tests: $<ENV>, then $MCL_BUILD_DIR/<dir>, then ../build/<dir>. */
import * as fs from 'fs';
import * as path from 'path';

export function findBuiltTool(envVariable: string, buildSubdir: string, name: string): string | undefined {
  const executable = process.platform === 'win32' ? `${name}.exe` : name;
  const root = path.resolve(__dirname, '../../..');
  return [
    process.env[envVariable],
    process.env.MCL_BUILD_DIR && path.join(process.env.MCL_BUILD_DIR, buildSubdir, executable),
    path.join(root, '..', 'build', buildSubdir, executable),
  ]
    .filter((p): p is string => typeof p === 'string' && p !== '')
    .find((p) => fs.existsSync(p));
}
