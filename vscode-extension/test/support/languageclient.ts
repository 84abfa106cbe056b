/**
 * A stand-in for `vscode-languageclient/node`: records the clients the extension creates and
 * lets a test play the server (answer requests, crash, start or fail to start).
 */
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
export interface LanguageClientOptions {
  documentSelector?: Array<{ scheme: string; language: string }>;
  errorHandler?: { error(): ErrorHandlerResult; closed(): CloseHandlerResult };
  [key: string]: unknown;
}

/** How the next client's start() behaves. */
export const behaviour = { startError: undefined as Error | undefined };

export const clients: LanguageClient[] = [];

export class LanguageClient {
  state = State.Stopped;
  stopped = false;
  readonly requests: Array<{ method: string; params: unknown }> = [];
  answer: (method: string, params: unknown) => unknown = () => ({});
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
    this.setState(State.Running);
  }

  async stop(): Promise<void> {
    this.stopped = true;
    this.setState(State.Stopped);
  }

  async sendRequest<R>(method: string, params: unknown): Promise<R> {
    this.requests.push({ method, params });
    return this.answer(method, params) as R;
  }
}
