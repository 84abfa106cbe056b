/**
 * A stand-in for `vscode-languageclient/node`: records the clients the extension creates and
 * lets a test play the server (answer requests, crash, start or fail to start).
 *
 * Starting follows vscode-languageclient 9: the state turns Running when `initialize` is
 * answered, then `initialized` is written, and only when that write is done does the client
 * send `didOpen` for the editor's open documents (through the `didOpen` middleware). Every
 * message is appended to `wire` in the order it would reach the server.
 */
import { languages, workspace, FakeTextDocument } from './vscode';

export enum State {
  Stopped = 1,
  Running = 2,
  Starting = 3,
}
export enum CloseAction {
  DoNotRestart = 1,
  Restart = 2,
}
export enum ErrorAction {
  Continue = 1,
  Shutdown = 2,
}
export enum TransportKind {
  stdio = 0,
}
export interface CloseHandlerResult {
  action: CloseAction;
  message?: string;
  handled?: boolean;
}
export interface ErrorHandlerResult {
  action: ErrorAction;
}
export type ServerOptions = { run: { command: string; args?: string[] }; debug: { command: string; args?: string[] } };
type Next = (document: FakeTextDocument) => Promise<void>;
export interface LanguageClientOptions {
  documentSelector?: Array<{ scheme: string; language: string }>;
  errorHandler?: { error(): ErrorHandlerResult; closed(): CloseHandlerResult };
  middleware?: {
    didOpen?: (document: FakeTextDocument, next: Next) => Promise<void>;
    didClose?: (document: FakeTextDocument, next: Next) => Promise<void>;
  };
  [key: string]: unknown;
}

/**
 * How the next client's start() behaves. `serverNeedsOpenDocuments`: the server answers `mcl/*`
 * requests only for documents it was sent `didOpen` for, with error -32602 otherwise, as mcl-lsp.
 */
export const behaviour = {
  startError: undefined as Error | undefined,
  serverNeedsOpenDocuments: false,
  /** The `answer` of clients created from now on. */
  answer: undefined as ((method: string, params: unknown) => unknown) | undefined,
};

/** Waits until the current write to the server's pipe is done (an I/O callback, not a microtask). */
const writeDone = () => new Promise<void>((resolve) => setImmediate(resolve));

export const clients: LanguageClient[] = [];

export class LanguageClient {
  state = State.Stopped;
  stopped = false;
  readonly requests: Array<{ method: string; params: unknown }> = [];
  /** What reached the server, in order: methods, with the document for didOpen, didClose and mcl/*. */
  readonly wire: string[] = [];
  /** The documents the server process has open; a new process has none. */
  readonly serverOpen = new Set<string>();
  answer: (method: string, params: unknown) => unknown = behaviour.answer ?? (() => ({}));
  private stateListeners: Array<(e: { oldState: State; newState: State }) => void> = [];

  constructor(
    readonly id: string,
    readonly name: string,
    readonly serverOptions: ServerOptions,
    readonly clientOptions: LanguageClientOptions,
  ) {
    clients.push(this);
  }

  onDidChangeState(listener: (e: { oldState: State; newState: State }) => void) {
    this.stateListeners.push(listener);
    return { dispose: () => undefined };
  }

  setState(newState: State): void {
    const oldState = this.state;
    this.state = newState;
    for (const listener of this.stateListeners) listener({ oldState, newState });
  }

  async start(): Promise<void> {
    this.setState(State.Starting);
    if (behaviour.startError !== undefined) {
      this.setState(State.Stopped);
      throw behaviour.startError;
    }
    this.serverOpen.clear();
    this.wire.push('initialize');
    this.setState(State.Running);
    await this.sendNotification('initialized', {});
    this.openEditorDocuments();
  }

  /** The documents feature's registration: didOpen for every open document the selector matches, not awaited. */
  private openEditorDocuments(): void {
    const selector = this.clientOptions.documentSelector ?? [];
    for (const document of workspace.textDocuments) {
      if (languages.match(selector, document) === 0) continue;
      const next: Next = (d) => this.sendNotification('textDocument/didOpen', { textDocument: { uri: d.uri.toString() } });
      const middleware = this.clientOptions.middleware?.didOpen;
      void (middleware !== undefined ? middleware(document, next) : next(document));
    }
  }

  /**
   * The server process dies. As vscode-languageclient: the error handler decides; on Restart the
   * state goes to Stopped, and the same client starts a new process.
   */
  async crash(): Promise<void> {
    this.serverOpen.clear();
    const result = this.clientOptions.errorHandler!.closed();
    this.setState(State.Stopped);
    if (result.action === CloseAction.Restart) await this.start();
  }

  async stop(): Promise<void> {
    this.stopped = true;
    this.setState(State.Stopped);
  }

  async sendNotification(method: string, params: unknown): Promise<void> {
    if (this.state === State.Stopped) throw new Error('Client is not running');
    await Promise.resolve();
    const uri = (params as { textDocument?: { uri?: string } } | undefined)?.textDocument?.uri;
    this.wire.push(uri !== undefined ? `${method} ${uri}` : method);
    if (method === 'textDocument/didOpen' && uri !== undefined) this.serverOpen.add(uri);
    if (method === 'textDocument/didClose' && uri !== undefined) this.serverOpen.delete(uri);
    await writeDone();
  }

  async sendRequest<R>(method: string, params: unknown): Promise<R> {
    if (this.state === State.Stopped) throw new Error('Client is not running');
    await Promise.resolve();
    this.requests.push({ method, params });
    const uri = (params as { textDocument?: { uri?: string } } | undefined)?.textDocument?.uri;
    this.wire.push(uri !== undefined ? `${method} ${uri}` : method);
    if (behaviour.serverNeedsOpenDocuments && method.startsWith('mcl/') && uri !== undefined && !this.serverOpen.has(uri)) {
      throw Object.assign(new Error(`the document is not open: ${uri}`), { code: -32602 });
    }
    return this.answer(method, params) as R;
  }
}
