/** The status bar item that tells whether mcl-lsp is running, and what a click does. */
import * as vscode from 'vscode';

export type ServerState =
  | { kind: 'starting'; path: string }
  | { kind: 'running'; path: string; source: string }
  | { kind: 'stopped'; reason: string }
  | { kind: 'missing'; reason: string };

export class ServerStatus implements vscode.Disposable {
  readonly item: vscode.StatusBarItem;

  constructor() {
    this.item = vscode.window.createStatusBarItem('mcl.server', vscode.StatusBarAlignment.Right, 100);
    this.item.name = 'MCL Language Server';
  }

  show(state: ServerState): void {
    const item = this.item;
    switch (state.kind) {
      case 'starting':
        item.text = '$(sync~spin) MCL';
        item.tooltip = `Starting ${state.path}`;
        item.command = 'mcl.server.showOutput';
        item.backgroundColor = undefined;
        break;
      case 'running':
        item.text = '$(check) MCL';
        item.tooltip = `mcl-lsp running (${state.source}): ${state.path}\nClick for the server output.`;
        item.command = 'mcl.server.showOutput';
        item.backgroundColor = undefined;
        break;
      case 'stopped':
      case 'missing':
        item.text = '$(error) MCL';
        item.tooltip = `${state.reason}\nClick to restart the language server.`;
        item.command = 'mcl.server.restart';
        item.backgroundColor = new vscode.ThemeColor('statusBarItem.errorBackground');
        break;
    }
    item.show();
  }

  dispose(): void {
    this.item.dispose();
  }
}
