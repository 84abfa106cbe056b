/**
 * Starts mcl-lsp through vscode-languageclient, restarts it after a crash (within limits),
 * keeps the status bar item current, and sends the preview's custom requests.
 */
import * as vscode from 'vscode';
import {
  CloseAction,
  CloseHandlerResult,
  ErrorAction,
  ErrorHandlerResult,
  LanguageClient,
  LanguageClientOptions,
  ServerOptions,
  State,
  TransportKind,
} from 'vscode-languageclient/node';
import { CrashPolicy } from './crashPolicy';
import {
  AttributesParams,
  AttributesRequestMethod,
  AttributesResult,
  PreviewParams,
  PreviewRequestMethod,
  PreviewResult,
} from './protocol';
import type { PreviewBackend } from './previewController';
import { ServerDocuments } from './serverDocuments';
import { ServerLocation, SERVER_SETTING, locateServer, nodeLocatorEnvironment, restoreBundledExecutable } from './serverLocator';
import { ServerStatus } from './serverStatus';

/** The documents the client keeps open on the server. */
export const DOCUMENT_SELECTOR = [
  { scheme: 'file', language: 'mcl' },
  { scheme: 'untitled', language: 'mcl' },
];

const NOT_RUNNING = 'mcl-lsp is not running. Run "MCL: Restart Language Server" or check the "mcl.server.path" setting.';

export class ServerSupervisor implements PreviewBackend, vscode.Disposable {
  private client: LanguageClient | undefined;
  private readonly crashPolicy = new CrashPolicy();
  private readonly status = new ServerStatus();
  readonly output = vscode.window.createOutputChannel('MCL Language Server');
  /** Fires after the server (re)started, so open previews ask again. */
  private readonly startedEmitter = new vscode.EventEmitter<void>();
  readonly onDidStart = this.startedEmitter.event;
  /** The documents the current server has been sent `didOpen` for. */
  private readonly documents = new ServerDocuments();

  constructor(private readonly extensionPath: string) {}

  locate(): ServerLocation {
    restoreBundledExecutable(this.extensionPath);
    const setting = vscode.workspace.getConfiguration('mcl.server').get<string>('path', '');
    return locateServer(setting, nodeLocatorEnvironment(this.extensionPath, vscode.workspace.workspaceFolders?.[0]?.uri.fsPath));
  }

  async start(): Promise<void> {
    const location = this.locate();
    if (!location.found) {
      this.status.show({ kind: 'missing', reason: location.message });
      this.output.appendLine(`${location.message} ${location.fix}`);
      void vscode.window
        .showErrorMessage(`MCL: ${location.message} ${location.fix}`, 'Open Settings', 'Retry')
        .then((choice) => {
          if (choice === 'Open Settings') void vscode.commands.executeCommand('workbench.action.openSettings', SERVER_SETTING);
          if (choice === 'Retry') void this.restart();
        });
      return;
    }
    const args = vscode.workspace.getConfiguration('mcl.server').get<string[]>('args', []);
    const serverOptions: ServerOptions = {
      run: { command: location.path, args, transport: TransportKind.stdio },
      debug: { command: location.path, args, transport: TransportKind.stdio },
    };
    const clientOptions: LanguageClientOptions = {
      documentSelector: DOCUMENT_SELECTOR,
      synchronize: { fileEvents: vscode.workspace.createFileSystemWatcher('**/*.{mcl,dae}') },
      outputChannel: this.output,
      errorHandler: {
        error: (): ErrorHandlerResult => ({ action: ErrorAction.Continue }),
        closed: (): CloseHandlerResult => this.onServerClosed(),
      },
      // Tracks what is open on the server, so that the preview's requests can wait for it.
      middleware: {
        didOpen: async (document, next) => {
          await next(document);
          if (this.client === client) this.documents.opened(document.uri.toString());
        },
        didClose: async (document, next) => {
          if (this.client === client) this.documents.closed(document.uri.toString());
          await next(document);
        },
      },
    };
    // The id 'mcl' makes the client read the `mcl.trace.server` setting.
    const client = new LanguageClient('mcl', 'MCL Language Server', serverOptions, clientOptions);
    this.client = client;
    client.onDidChangeState((event) => {
      if (this.client === client) {
        // Starting again after a crash: the new process has nothing open until the client
        // re-sends didOpen, which it does only after `initialized`.
        if (event.newState === State.Starting) this.documents.serverStarting();
        if (event.newState === State.Stopped) this.documents.serverStopped(new Error(`mcl-lsp stopped (${location.path}).`));
      }
      if (event.newState === State.Running) {
        this.status.show({ kind: 'running', path: location.path, source: location.source });
        this.startedEmitter.fire();
      } else if (event.newState === State.Starting) {
        this.status.show({ kind: 'starting', path: location.path });
      } else if (event.newState === State.Stopped && this.client === client) {
        this.status.show({ kind: 'stopped', reason: `mcl-lsp stopped (${location.path}).` });
      }
    });
    this.status.show({ kind: 'starting', path: location.path });
    try {
      await client.start();
    } catch (error) {
      const reason = `mcl-lsp could not be started from ${location.path}: ${error instanceof Error ? error.message : String(error)}`;
      this.status.show({ kind: 'stopped', reason });
      void vscode.window.showErrorMessage(`MCL: ${reason}`, 'Show Output').then((choice) => {
        if (choice === 'Show Output') this.output.show();
      });
    }
  }

  private onServerClosed(): CloseHandlerResult {
    if (this.crashPolicy.shouldRestartAfterCrash()) {
      this.output.appendLine(`mcl-lsp exited unexpectedly; restarting (crash ${this.crashPolicy.recentCrashes}).`);
      return { action: CloseAction.Restart, handled: true };
    }
    return {
      action: CloseAction.DoNotRestart,
      message:
        `mcl-lsp crashed ${this.crashPolicy.recentCrashes} times in 3 minutes and will not be restarted. ` +
        'See the "MCL Language Server" output, then run "MCL: Restart Language Server".',
    };
  }

  async restart(): Promise<void> {
    this.crashPolicy.reset();
    const old = this.client;
    this.client = undefined;
    this.documents.serverStopped(new Error('mcl-lsp was restarted.'));
    if (old !== undefined) {
      try {
        await old.stop();
      } catch {
        // A server that already died cannot be stopped; starting a new one is all that matters.
      }
    }
    await this.start();
  }

  private runningClient(): LanguageClient {
    if (this.client === undefined || this.client.state !== State.Running) throw new Error(NOT_RUNNING);
    return this.client;
  }

  /**
   * The client to ask about `uri`, once the server has the document open. The server answers
   * only for open documents (else error -32602 "the document is not open"). Right after a
   * (re)start the client reports itself running before it has re-sent didOpen, so a request
   * for a document the editor has open waits for that didOpen (or fails when the server stops
   * first). A document the client will not open on the server is asked about at once and the
   * server's error says why.
   */
  private async clientFor(uri: string): Promise<LanguageClient> {
    const client = this.client;
    if (client === undefined || client.state === State.Stopped) throw new Error(NOT_RUNNING);
    if (!this.documents.isOpen(uri) && this.willOpenOnServer(uri)) await this.documents.whenOpen(uri);
    return this.runningClient();
  }

  private willOpenOnServer(uri: string): boolean {
    const document = vscode.workspace.textDocuments.find((d) => d.uri.toString() === uri);
    return document !== undefined && vscode.languages.match(DOCUMENT_SELECTOR, document) > 0;
  }

  async attributes(params: AttributesParams): Promise<AttributesResult> {
    const client = await this.clientFor(params.textDocument.uri);
    return client.sendRequest<AttributesResult>(AttributesRequestMethod, params);
  }

  async preview(params: PreviewParams): Promise<PreviewResult> {
    const client = await this.clientFor(params.textDocument.uri);
    return client.sendRequest<PreviewResult>(PreviewRequestMethod, params);
  }

  async dispose(): Promise<void> {
    const client = this.client;
    this.client = undefined;
    this.status.dispose();
    this.startedEmitter.dispose();
    this.documents.serverStopped(new Error('mcl-lsp was shut down.'));
    if (client !== undefined) await client.stop();
    this.output.dispose();
  }
}
