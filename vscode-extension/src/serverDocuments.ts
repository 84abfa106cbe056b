/**
 * Which documents the running mcl-lsp has been sent `didOpen` for. The server answers the
 * preview's requests only for open documents. After a (re)start the language client re-sends
 * `didOpen` only after `initialized`, later than the moment the client reports itself running,
 * so a preview request made then has to wait until its document is open again on the server.
 */
export class ServerDocuments {
  private readonly open = new Set<string>();
  private waiting: Array<{ uri: string; resolve: () => void; reject: (error: Error) => void }> = [];

  isOpen(uri: string): boolean {
    return this.open.has(uri);
  }

  /** `didOpen` for `uri` went to the server; requests waiting for it go ahead. */
  opened(uri: string): void {
    this.open.add(uri);
    const ready = this.waiting.filter((w) => w.uri === uri);
    this.waiting = this.waiting.filter((w) => w.uri !== uri);
    for (const waiter of ready) waiter.resolve();
  }

  /** `didClose` for `uri` is going to the server. */
  closed(uri: string): void {
    this.open.delete(uri);
  }

  /** A new server is starting: nothing is open on it yet; waiting requests wait for it. */
  serverStarting(): void {
    this.open.clear();
  }

  /** The server went away: nothing is open any more, and requests waiting for it fail. */
  serverStopped(reason: Error): void {
    this.open.clear();
    const failed = this.waiting;
    this.waiting = [];
    for (const waiter of failed) waiter.reject(reason);
  }

  /** Resolves once `uri` is open on the server (at once if it is). */
  whenOpen(uri: string): Promise<void> {
    if (this.open.has(uri)) return Promise.resolve();
    return new Promise((resolve, reject) => this.waiting.push({ uri, resolve, reject }));
  }
}
