/**
 * The host side of one preview: answers the page's messages by asking mcl-lsp, regenerates after
 * edits (debounced), reveals clicked parts and exports the current vehicle.
 * The webview itself is created in previewPanel.ts; this class only needs a message channel, so
 * tests drive it with a fake page and a fake server.
 */
import * as vscode from 'vscode';
import * as path from 'path';
import {
  AttributesParams,
  AttributesResult,
  PreviewParams,
  PreviewResult,
  Range as LspRange,
} from './protocol';
import { Debouncer } from './debounce';
import type { GenerateParams, HostToPage, PageToHost, ViewOptions } from './webview/messages';

export interface PreviewBackend {
  attributes(params: AttributesParams): Promise<AttributesResult>;
  preview(params: PreviewParams): Promise<PreviewResult>;
}

export interface PageChannel {
  postMessage(message: HostToPage): Thenable<boolean> | Promise<boolean> | void;
  onDidReceiveMessage(listener: (message: PageToHost) => void): vscode.Disposable;
}

export interface PreviewControllerOptions {
  debounceMs: number;
  view: ViewOptions;
}

interface QueuedGenerate {
  requestId: number;
  params: GenerateParams;
}

export function toVscodeRange(range: LspRange): vscode.Range {
  return new vscode.Range(range.start.line, range.start.character, range.end.line, range.end.character);
}

export class PreviewController implements vscode.Disposable {
  private readonly disposables: vscode.Disposable[] = [];
  private readonly refreshDebouncer: Debouncer;
  private inFlight = false;
  /** Only the newest request waits while one runs: dragging a slider must not queue dozens. */
  private queued: QueuedGenerate | undefined;
  private lastGlb: string | undefined;
  private refreshGeneration = 0;
  private disposed = false;

  constructor(
    private documentUri: vscode.Uri,
    private readonly backend: PreviewBackend,
    private readonly page: PageChannel,
    private options: PreviewControllerOptions,
  ) {
    this.refreshDebouncer = new Debouncer(() => void this.refresh(), options.debounceMs);
    this.disposables.push(page.onDidReceiveMessage((message) => void this.onPageMessage(message)));
  }

  get document(): vscode.Uri {
    return this.documentUri;
  }

  /** The base64 .glb of the last successful generation. */
  get currentGlb(): string | undefined {
    return this.lastGlb;
  }

  setDocument(uri: vscode.Uri): void {
    if (uri.toString() === this.documentUri.toString()) return;
    this.documentUri = uri;
    this.lastGlb = undefined;
    this.refreshDebouncer.cancel();
    void this.refresh();
  }

  setOptions(options: PreviewControllerOptions): void {
    this.options = options;
    this.refreshDebouncer.delayMs = options.debounceMs;
    void this.post({ type: 'options', options: options.view });
  }

  /** Any .mcl document changed: it may be this file or one it includes. */
  onDocumentChanged(): void {
    this.refreshDebouncer.trigger();
  }

  /** Reads the attributes again; the page answers with a `generate`. */
  async refresh(): Promise<void> {
    const generation = ++this.refreshGeneration;
    const uri = this.documentUri;
    let result: AttributesResult;
    try {
      // The server answers only for documents the editor has open; the preview may outlive the
      // file's editor, so keep the document open.
      await vscode.workspace.openTextDocument(uri);
      result = await this.backend.attributes({ textDocument: { uri: uri.toString() } });
    } catch (error) {
      // A failure of an older request (say, from before a restart) must not hide a newer answer.
      if (generation === this.refreshGeneration && !this.disposed) await this.post({ type: 'unavailable', message: describeError(error) });
      return;
    }
    // A slower answer for an older text must not overwrite a newer one.
    if (generation !== this.refreshGeneration || this.disposed) return;
    await this.post({
      type: 'attributes',
      documentUri: uri.toString(),
      documentName: path.basename(uri.path),
      attributes: result.attributes ?? [],
      diagnostics: result.diagnostics,
    });
  }

  private async onPageMessage(message: PageToHost): Promise<void> {
    switch (message.type) {
      case 'ready':
        await this.post({ type: 'options', options: this.options.view });
        await this.refresh();
        break;
      case 'generate':
        this.queued = { requestId: message.requestId, params: message.params };
        await this.drainQueue();
        break;
      case 'reveal':
        await this.reveal(message.range, message.ruleRange, message.uri);
        break;
      case 'exportGltf':
        await this.exportGltf();
        break;
    }
  }

  private async drainQueue(): Promise<void> {
    if (this.inFlight) return;
    this.inFlight = true;
    try {
      while (this.queued !== undefined && !this.disposed) {
        const { requestId, params } = this.queued;
        this.queued = undefined;
        let result: PreviewResult;
        try {
          result = await this.backend.preview({ textDocument: { uri: this.documentUri.toString() }, ...params });
        } catch (error) {
          await this.post({ type: 'unavailable', message: describeError(error) });
          continue;
        }
        if (result.glb !== undefined && result.error === undefined) this.lastGlb = result.glb;
        await this.post({ type: 'preview', requestId, result });
      }
    } finally {
      this.inFlight = false;
    }
  }

  /** Selects the call that rendered a part, scrolling so that its whole rule is in view if it fits. */
  async reveal(range: LspRange, ruleRange?: LspRange, uri?: string): Promise<void> {
    const target = uri !== undefined ? vscode.Uri.parse(uri) : this.documentUri;
    const visible = vscode.window.visibleTextEditors.find((e) => e.document.uri.toString() === target.toString());
    const editor = await vscode.window.showTextDocument(target, {
      selection: toVscodeRange(range),
      viewColumn: visible?.viewColumn ?? vscode.ViewColumn.One,
      preserveFocus: false,
    });
    if (ruleRange !== undefined) editor.revealRange(toVscodeRange(ruleRange), vscode.TextEditorRevealType.InCenterIfOutsideViewport);
  }

  async exportGltf(): Promise<vscode.Uri | undefined> {
    if (this.lastGlb === undefined) {
      void vscode.window.showWarningMessage('MCL: there is no vehicle to export yet; fix the errors the preview shows first.');
      return undefined;
    }
    const glb = this.lastGlb;
    const suggested = this.documentUri.with({ path: this.documentUri.path.replace(/\.mcl$/i, '') + '.glb' });
    const target = await vscode.window.showSaveDialog({
      defaultUri: suggested,
      filters: { 'glTF binary': ['glb'] },
      saveLabel: 'Export glTF',
    });
    if (target === undefined) return undefined;
    try {
      await vscode.workspace.fs.writeFile(target, Buffer.from(glb, 'base64'));
    } catch (error) {
      void vscode.window.showErrorMessage(`MCL: could not write ${target.fsPath}: ${describeError(error)}`);
      return undefined;
    }
    void vscode.window.showInformationMessage(`MCL: saved ${target.fsPath}`);
    return target;
  }

  private async post(message: HostToPage): Promise<void> {
    if (this.disposed) return;
    await this.page.postMessage(message);
  }

  dispose(): void {
    this.disposed = true;
    this.refreshDebouncer.cancel();
    for (const d of this.disposables) d.dispose();
  }
}

export function describeError(error: unknown): string {
  if (error instanceof Error) return error.message;
  if (typeof error === 'object' && error !== null && 'message' in error) return String((error as { message: unknown }).message);
  return String(error);
}
