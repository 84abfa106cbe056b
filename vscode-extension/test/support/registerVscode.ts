/**
 * Makes `require('vscode')` and `require('vscode-languageclient/node')` load the stand-ins;
 * import this first in every unit test file that loads extension code.
 */
import Module = require('module');

const moduleInternals = Module as unknown as {
  _resolveFilename(request: string, ...rest: unknown[]): string;
};
const originalResolve = moduleInternals._resolveFilename;
moduleInternals._resolveFilename = function (request: string, ...rest: unknown[]): string {
  if (request === 'vscode') return require.resolve('./vscode');
  if (request === 'vscode-languageclient/node') return require.resolve('./languageclient');
  return originalResolve.call(this, request, ...rest);
};
