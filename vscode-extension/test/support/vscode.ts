/**
 * A stand-in for the `vscode` module with just what the extension's logic uses. It records the
 * calls that tests check (opened documents, written files, messages) and lets a test decide
 * what dialogs answer.
 */
import * as path from 'path';

export class Uri {
  private constructor(
    readonly scheme: string,
    readonly path: string,
  ) {}

  static file(fsPath: string): Uri {
    return new Uri('file', fsPath.replace(/\\/g, '/'));
  }

  static parse(text: string): Uri {
    const match = /^([a-z][a-z0-9+.-]*):(?:\/\/[^/]*)?(.*)$/i.exec(text);
    if (match === null) throw new Error(`not a URI: ${text}`);
    return new Uri(match[1], decodeURIComponent(match[2]));
  }

  static joinPath(base: Uri, ...segments: string[]): Uri {
    return new Uri(base.scheme, path.posix.join(base.path, ...segments));
  }

  get fsPath(): string {
    return this.path;
  }

  with(change: { path?: string; scheme?: string }): Uri {
    return new Uri(change.scheme ?? this.scheme, change.path ?? this.path);
  }

  toString(): string {
    return `${this.scheme}://${this.path.split('/').map(encodeURIComponent).join('/')}`;
  }
}

export class Position {
  constructor(
    readonly line: number,
    readonly character: number,
  ) {}
}

export class Range {
  readonly start: Position;
  readonly end: Position;
  constructor(startLine: number, startCharacter: number, endLine: number, endCharacter: number) {
    this.start = new Position(startLine, startCharacter);
    this.end = new Position(endLine, endCharacter);
  }
}

export class Disposable {
  constructor(private readonly onDispose: () => void) {}
  dispose(): void {
    this.onDispose();
  }
}

export class EventEmitter<T> {
  private listeners: Array<(value: T) => void> = [];
  readonly event = (listener: (value: T) => void): Disposable => {
    this.listeners.push(listener);
    return new Disposable(() => (this.listeners = this.listeners.filter((l) => l !== listener)));
  };
  fire(value: T): void {
    for (const listener of [...this.listeners]) listener(value);
  }
  dispose(): void {
    this.listeners = [];
  }
}

export class ThemeColor {
  constructor(readonly id: string) {}
}

export enum ViewColumn {
  Active = -1,
  Beside = -2,
  One = 1,
  Two = 2,
}

export enum TextEditorRevealType {
  Default = 0,
  InCenter = 1,
  InCenterIfOutsideViewport = 2,
  AtTop = 3,
}

export enum StatusBarAlignment {
  Left = 1,
  Right = 2,
}

export interface FakeStatusBarItem {
  id: string;
  name?: string;
  text: string;
  tooltip?: string;
  command?: string;
  backgroundColor?: ThemeColor;
  visible: boolean;
  show(): void;
  hide(): void;
  dispose(): void;
}

/** Everything the extension did through this module, for the tests to inspect. */
export const recorded = {
  openedDocuments: [] as Uri[],
  shownDocuments: [] as Array<{ uri: Uri; options: { selection?: Range; viewColumn?: ViewColumn } }>,
  revealedRanges: [] as Array<{ range: Range; type: TextEditorRevealType }>,
  writtenFiles: [] as Array<{ uri: Uri; content: Uint8Array }>,
  messages: [] as Array<{ level: 'info' | 'warning' | 'error'; text: string; items?: string[] }>,
  statusBarItems: [] as FakeStatusBarItem[],
  saveDialogs: [] as Array<{ defaultUri?: Uri }>,
};

/** What the next save dialog answers (undefined: the user cancelled). */
export const answers = { saveDialog: undefined as Uri | undefined, messageChoice: undefined as string | undefined };

/** Settings by full key, e.g. "mcl.server.path"; unset keys give the code's fallback. */
export const settings: { [key: string]: unknown } = {};

export const registeredCommands = new Map<string, (...args: unknown[]) => unknown>();
export const executedCommands: Array<{ command: string; args: unknown[] }> = [];

export const events = {
  changeTextDocument: new EventEmitter<unknown>(),
  saveTextDocument: new EventEmitter<unknown>(),
  changeConfiguration: new EventEmitter<{ affectsConfiguration(section: string): boolean }>(),
  changeActiveTextEditor: new EventEmitter<unknown>(),
};

export interface FakeOutputChannel {
  name: string;
  lines: string[];
  shown: boolean;
  appendLine(line: string): void;
  show(): void;
  dispose(): void;
}

export function resetRecorded(): void {
  recorded.openedDocuments.length = 0;
  recorded.shownDocuments.length = 0;
  recorded.revealedRanges.length = 0;
  recorded.writtenFiles.length = 0;
  recorded.messages.length = 0;
  recorded.statusBarItems.length = 0;
  recorded.saveDialogs.length = 0;
  answers.saveDialog = undefined;
  answers.messageChoice = undefined;
  window.visibleTextEditors = [];
  window.activeTextEditor = undefined;
  for (const key of Object.keys(settings)) delete settings[key];
  registeredCommands.clear();
  panels.length = 0;
  panelSerializers.clear();
  executedCommands.length = 0;
  workspace.workspaceFolders = undefined;
  workspace.textDocuments.length = 0;
}

function message(level: 'info' | 'warning' | 'error') {
  return (text: string, ...items: string[]): Promise<string | undefined> => {
    recorded.messages.push({ level, text, items });
    return Promise.resolve(answers.messageChoice !== undefined && items.includes(answers.messageChoice) ? answers.messageChoice : undefined);
  };
}

export interface FakeWebviewPanel {
  viewType: string;
  title: string;
  column: ViewColumn;
  options: { enableScripts?: boolean; localResourceRoots?: Uri[] };
  iconPath?: Uri;
  revealedIn: ViewColumn[];
  disposed?: boolean;
  webview: {
    options?: unknown;
    html: string;
    cspSource: string;
    posted: unknown[];
    asWebviewUri(uri: Uri): Uri;
    postMessage(message: unknown): Promise<boolean>;
    onDidReceiveMessage: (listener: (message: unknown) => void) => Disposable;
    /** Test side: a message from the page. */
    receive(message: unknown): void;
  };
  onDidDispose: (listener: () => void) => Disposable;
  reveal(column: ViewColumn): void;
  dispose(): void;
}

export const panels: FakeWebviewPanel[] = [];
export const panelSerializers = new Map<string, { deserializeWebviewPanel(panel: FakeWebviewPanel, state: unknown): Promise<void> }>();

export const window = {
  registerWebviewPanelSerializer(viewType: string, serializer: { deserializeWebviewPanel(panel: FakeWebviewPanel, state: unknown): Promise<void> }) {
    panelSerializers.set(viewType, serializer);
    return new Disposable(() => panelSerializers.delete(viewType));
  },
  createWebviewPanel(
    viewType: string,
    title: string,
    show: { viewColumn: ViewColumn },
    options: { enableScripts?: boolean; localResourceRoots?: Uri[] },
  ): FakeWebviewPanel {
    const received = new EventEmitter<unknown>();
    const disposed = new EventEmitter<void>();
    const panel: FakeWebviewPanel = {
      viewType,
      title,
      column: show.viewColumn,
      options,
      revealedIn: [],
      webview: {
        html: '',
        cspSource: 'vscode-webview:',
        posted: [],
        asWebviewUri: (uri) => uri.with({ scheme: 'vscode-webview' }),
        postMessage: (message) => {
          panel.webview.posted.push(message);
          return Promise.resolve(true);
        },
        onDidReceiveMessage: received.event,
        receive: (message) => received.fire(message),
      },
      onDidDispose: disposed.event,
      reveal: (column) => panel.revealedIn.push(column),
      dispose: () => {
        panel.disposed = true;
        disposed.fire();
      },
    };
    panels.push(panel);
    return panel;
  },
  visibleTextEditors: [] as Array<{ document: { uri: Uri }; viewColumn?: ViewColumn }>,
  activeTextEditor: undefined as { document: { uri: Uri; languageId: string } } | undefined,
  onDidChangeActiveTextEditor: events.changeActiveTextEditor.event,
  createOutputChannel(name: string): FakeOutputChannel {
    const channel: FakeOutputChannel = {
      name,
      lines: [],
      shown: false,
      appendLine: (line) => channel.lines.push(line),
      show: () => (channel.shown = true),
      dispose: () => undefined,
    };
    return channel;
  },
  showTextDocument(uri: Uri, options: { selection?: Range; viewColumn?: ViewColumn }) {
    recorded.shownDocuments.push({ uri, options });
    return Promise.resolve({
      document: { uri },
      revealRange(range: Range, type: TextEditorRevealType) {
        recorded.revealedRanges.push({ range, type });
      },
    });
  },
  showSaveDialog(options: { defaultUri?: Uri }) {
    recorded.saveDialogs.push(options);
    return Promise.resolve(answers.saveDialog);
  },
  showInformationMessage: message('info'),
  showWarningMessage: message('warning'),
  showErrorMessage: message('error'),
  createStatusBarItem(id: string): FakeStatusBarItem {
    const item: FakeStatusBarItem = {
      id,
      text: '',
      visible: false,
      show() {
        item.visible = true;
      },
      hide() {
        item.visible = false;
      },
      dispose() {
        item.visible = false;
      },
    };
    recorded.statusBarItems.push(item);
    return item;
  },
};

/** A document open in the editor (an entry of `workspace.textDocuments`). */
export interface FakeTextDocument {
  uri: Uri;
  languageId: string;
}

export const workspace = {
  /** The documents the editor has open; the fake language client opens these on its server. */
  textDocuments: [] as FakeTextDocument[],
  openTextDocument(uri: Uri) {
    recorded.openedDocuments.push(uri);
    return Promise.resolve(workspace.textDocuments.find((d) => d.uri.toString() === uri.toString()) ?? { uri });
  },
  fs: {
    writeFile(uri: Uri, content: Uint8Array): Promise<void> {
      if (uri.path.includes('/read-only/')) return Promise.reject(new Error('EACCES: permission denied'));
      recorded.writtenFiles.push({ uri, content });
      return Promise.resolve();
    },
  },
  workspaceFolders: undefined as Array<{ uri: Uri }> | undefined,
  onDidChangeTextDocument: events.changeTextDocument.event,
  onDidSaveTextDocument: events.saveTextDocument.event,
  onDidChangeConfiguration: events.changeConfiguration.event,
  createFileSystemWatcher(pattern: string) {
    return { pattern, dispose: () => undefined };
  },
  getConfiguration(section: string) {
    return { get: <T>(key: string, fallback: T): T => (`${section}.${key}` in settings ? (settings[`${section}.${key}`] as T) : fallback) };
  },
};

export const languages = {
  /** As VS Code's for selectors of `{ scheme, language }`: 10 for a match, else 0. */
  match(selector: Array<{ scheme?: string; language?: string }>, document: FakeTextDocument): number {
    const matches = selector.some(
      (s) => (s.scheme === undefined || s.scheme === document.uri.scheme) && (s.language === undefined || s.language === document.languageId),
    );
    return matches ? 10 : 0;
  },
};

export const commands = {
  registerCommand(command: string, callback: (...args: unknown[]) => unknown): Disposable {
    registeredCommands.set(command, callback);
    return new Disposable(() => registeredCommands.delete(command));
  },
  executeCommand(command: string, ...args: unknown[]): Promise<unknown> {
    executedCommands.push({ command, args });
    const callback = registeredCommands.get(command);
    return Promise.resolve(callback?.(...args));
  },
};
