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
import { ServerLocation, SERVER_SETTING, locateServer, nodeLocatorEnvironment, restoreBundledExecutable } from './serverLocator';
import { ServerStatus } from './serverStatus';

export class ServerSupervisor implements PreviewBackend, vscode.Disposable {
  private client: LanguageClient | undefined;
  private readonly crashPolicy = new CrashPolicy();
  private readonly status = new ServerStatus();
  readonly output = vscode.window.createOutputChannel('MCL Language Server');
  /** Fires after the server (re)started, so open previews ask again. */
  private readonly startedEmitter = new vscode.EventEmitter<void>();
  readonly onDidStart = this.startedEmitter.event;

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
      documentSelector: [
        { scheme: 'file', language: 'mcl' },
        { scheme: 'untitled', language: 'mcl' },
      ],
      synchronize: { fileEvents: vscode.workspace.createFileSystemWatcher('**/*.{mcl,dae}') },
      outputChannel: this.output,
      errorHandler: {
        error: (): ErrorHandlerResult => ({ action: ErrorAction.Continue }),
        closed: (): CloseHandlerResult => this.onServerClosed(),
      },
    };
    // The id 'mcl' makes the client read the `mcl.trace.server` setting.
    const client = new LanguageClient('mcl', 'MCL Language Server', serverOptions, clientOptions);
    this.client = client;
    client.onDidChangeState((event) => {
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
    if (this.client === undefined || this.client.state !== State.Running) {
      throw new Error('mcl-lsp is not running. Run "MCL: Restart Language Server" or check the "mcl.server.path" setting.');
    }
    return this.client;
  }

  attributes(params: AttributesParams): Promise<AttributesResult> {
    return this.runningClient().sendRequest<AttributesResult>(AttributesRequestMethod, params);
  }

  preview(params: PreviewParams): Promise<PreviewResult> {
    return this.runningClient().sendRequest<PreviewResult>(PreviewRequestMethod, params);
  }

  async dispose(): Promise<void> {
    const client = this.client;
    this.client = undefined;
    this.status.dispose();
    this.startedEmitter.dispose();
    if (client !== undefined) await client.stop();
    this.output.dispose();
  }
}
