/** The preview webview: one panel that follows the active .mcl editor. */
import * as vscode from 'vscode';
import { randomBytes } from 'crypto';
import { PageChannel, PreviewBackend, PreviewController, PreviewControllerOptions } from './previewController';
import { renderPreviewHtml } from './previewHtml';
import type { HostToPage, PageToHost } from './webview/messages';

export const PREVIEW_VIEW_TYPE = 'mcl.preview';

export function readPreviewOptions(): PreviewControllerOptions {
  const config = vscode.workspace.getConfiguration('mcl.preview');
  return {
    debounceMs: config.get<number>('debounceMs', 120),
    view: {
      showContainers: config.get<boolean>('showContainers', false),
      wireframe: config.get<boolean>('wireframe', false),
      autoGenerate: config.get<boolean>('autoGenerate', true),
    },
  };
}

export function isMclDocument(document: vscode.TextDocument): boolean {
  return document.languageId === 'mcl';
}

export class PreviewManager implements vscode.Disposable {
  private panel: vscode.WebviewPanel | undefined;
  private controller: PreviewController | undefined;
  private readonly disposables: vscode.Disposable[] = [];

  constructor(
    private readonly extensionUri: vscode.Uri,
    private readonly backend: PreviewBackend,
  ) {
    this.disposables.push(
      vscode.workspace.onDidChangeTextDocument((event) => {
        if (isMclDocument(event.document) && event.contentChanges.length > 0) this.controller?.onDocumentChanged();
      }),
      vscode.workspace.onDidSaveTextDocument((document) => {
        if (isMclDocument(document)) this.controller?.onDocumentChanged();
      }),
      vscode.window.onDidChangeActiveTextEditor((editor) => {
        const follow = vscode.workspace.getConfiguration('mcl.preview').get<boolean>('followActiveEditor', true);
        if (follow && editor !== undefined && isMclDocument(editor.document)) this.show(editor.document.uri, undefined);
      }),
      vscode.workspace.onDidChangeConfiguration((event) => {
        if (event.affectsConfiguration('mcl.preview')) this.controller?.setOptions(readPreviewOptions());
      }),
      vscode.window.registerWebviewPanelSerializer(PREVIEW_VIEW_TYPE, {
        deserializeWebviewPanel: (panel, state) => this.restore(panel, state),
      }),
    );
  }

  /** Opens the preview for `uri`, or points the open one at it. `column` undefined: keep it where it is. */
  show(uri: vscode.Uri, column: vscode.ViewColumn | undefined): void {
    if (this.panel !== undefined && this.controller !== undefined) {
      this.controller.setDocument(uri);
      this.panel.title = titleFor(uri);
      if (column !== undefined) this.panel.reveal(column, true);
      return;
    }
    if (column === undefined) return; // following editors never opens a preview by itself
    const panel = vscode.window.createWebviewPanel(
      PREVIEW_VIEW_TYPE,
      titleFor(uri),
      { viewColumn: column, preserveFocus: true },
      { enableScripts: true, retainContextWhenHidden: true, localResourceRoots: this.resourceRoots() },
    );
    this.adopt(panel, uri);
  }

  /** Brings back a preview that was open when VS Code last closed (its page saved the document). */
  async restore(panel: vscode.WebviewPanel, state: unknown): Promise<void> {
    const saved = (state as { documentUri?: unknown } | undefined)?.documentUri;
    if (typeof saved !== 'string' || this.panel !== undefined) {
      panel.dispose();
      return;
    }
    this.adopt(panel, vscode.Uri.parse(saved));
  }

  private resourceRoots(): vscode.Uri[] {
    return [vscode.Uri.joinPath(this.extensionUri, 'media'), vscode.Uri.joinPath(this.extensionUri, 'dist', 'webview')];
  }

  private adopt(panel: vscode.WebviewPanel, uri: vscode.Uri): void {
    const [mediaRoot, distRoot] = this.resourceRoots();
    panel.title = titleFor(uri);
    panel.iconPath = vscode.Uri.joinPath(this.extensionUri, 'media', 'icon.png');
    const webview = panel.webview;
    webview.options = { enableScripts: true, localResourceRoots: [mediaRoot, distRoot] };
    webview.html = renderPreviewHtml({
      scriptUri: webview.asWebviewUri(vscode.Uri.joinPath(distRoot, 'preview.js')).toString(),
      styleUri: webview.asWebviewUri(vscode.Uri.joinPath(mediaRoot, 'preview.css')).toString(),
      cspSource: webview.cspSource,
      nonce: randomBytes(16).toString('base64'),
    });
    const channel: PageChannel = {
      postMessage: (message: HostToPage) => webview.postMessage(message),
      onDidReceiveMessage: (listener: (message: PageToHost) => void) => webview.onDidReceiveMessage(listener),
    };
    this.controller = new PreviewController(uri, this.backend, channel, readPreviewOptions());
    this.panel = panel;
    panel.onDidDispose(() => {
      this.controller?.dispose();
      this.controller = undefined;
      this.panel = undefined;
    });
  }

  /** Exports the vehicle on screen; false when no preview is open. */
  async exportGltf(): Promise<boolean> {
    if (this.controller === undefined) return false;
    await this.controller.exportGltf();
    return true;
  }

  /** The server restarted: ask again. */
  refresh(): void {
    void this.controller?.refresh();
  }

  dispose(): void {
    this.panel?.dispose();
    for (const d of this.disposables) d.dispose();
  }
}

function titleFor(uri: vscode.Uri): string {
  return `Preview ${uri.path.split('/').pop() ?? ''}`;
}
