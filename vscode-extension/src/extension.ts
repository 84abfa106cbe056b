/** Entry point: the language client, the preview, and the commands. */
import * as vscode from 'vscode';
import { ServerSupervisor } from './client';
import { PreviewManager, isMclDocument } from './previewPanel';

let supervisor: ServerSupervisor | undefined;

function activeMclDocument(): vscode.Uri | undefined {
  const editor = vscode.window.activeTextEditor;
  return editor !== undefined && isMclDocument(editor.document) ? editor.document.uri : undefined;
}

export async function activate(context: vscode.ExtensionContext): Promise<void> {
  const server = new ServerSupervisor(context.extensionPath);
  supervisor = server;
  const previews = new PreviewManager(context.extensionUri, server);
  context.subscriptions.push(previews, server.onDidStart(() => previews.refresh()));

  const openPreview = (column: vscode.ViewColumn) => (uri?: vscode.Uri) => {
    const target = uri instanceof vscode.Uri ? uri : activeMclDocument();
    if (target === undefined) {
      void vscode.window.showWarningMessage('MCL: open a .mcl file to preview it.');
      return;
    }
    previews.show(target, column);
  };

  context.subscriptions.push(
    vscode.commands.registerCommand('mcl.preview.openToSide', openPreview(vscode.ViewColumn.Beside)),
    vscode.commands.registerCommand('mcl.preview.open', openPreview(vscode.ViewColumn.Active)),
    vscode.commands.registerCommand('mcl.preview.exportGltf', async () => {
      if (!(await previews.exportGltf())) {
        void vscode.window.showWarningMessage('MCL: open the preview first ("MCL: Open Preview to the Side").');
      }
    }),
    vscode.commands.registerCommand('mcl.server.restart', () => server.restart()),
    vscode.commands.registerCommand('mcl.server.showOutput', () => server.output.show()),
    vscode.workspace.onDidChangeConfiguration((event) => {
      if (event.affectsConfiguration('mcl.server')) void server.restart();
    }),
  );
  await server.start();
}

export async function deactivate(): Promise<void> {
  await supervisor?.dispose();
  supervisor = undefined;
}
