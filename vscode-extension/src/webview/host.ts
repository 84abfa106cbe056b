/**
 * The page's connection to its host. Inside VS Code that is `acquireVsCodeApi()`. Outside (a
 * browser, the tests) a small shim stands in: messages to the host are appended to
 * `window.mclPreviewOutbox` and announced as a `mcl-preview-outgoing` event; messages from the
 * host arrive as `window.postMessage(...)`, exactly as VS Code delivers them.
 */
import type { PageToHost } from './messages';

export interface HostApi {
  postMessage(message: PageToHost): void;
  getState(): unknown;
  setState(state: unknown): void;
}

declare function acquireVsCodeApi(): HostApi;

declare global {
  interface Window {
    mclPreviewOutbox?: PageToHost[];
  }
}

export function connectToHost(): HostApi {
  if (typeof acquireVsCodeApi === 'function') return acquireVsCodeApi();
  const outbox: PageToHost[] = (window.mclPreviewOutbox = window.mclPreviewOutbox ?? []);
  let state: unknown;
  return {
    postMessage(message) {
      outbox.push(message);
      window.dispatchEvent(new CustomEvent('mcl-preview-outgoing', { detail: message }));
    },
    getState: () => state,
    setState(newState) {
      state = newState;
    },
  };
}
