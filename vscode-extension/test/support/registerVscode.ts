/** Makes `require('vscode')` load the stand-in; import this first in every unit test file. */
import Module = require('module');

const moduleInternals = Module as unknown as {
  _resolveFilename(request: string, ...rest: unknown[]): string;
};
const originalResolve = moduleInternals._resolveFilename;
moduleInternals._resolveFilename = function (request: string, ...rest: unknown[]): string {
  if (request === 'vscode') return require.resolve('./vscode');
  return originalResolve.call(this, request, ...rest);
};
