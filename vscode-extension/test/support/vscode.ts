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
  messages: [] as Array<{ level: 'info' | 'warning' | 'error'; text: string }>,
  statusBarItems: [] as FakeStatusBarItem[],
  saveDialogs: [] as Array<{ defaultUri?: Uri }>,
};

/** What the next save dialog answers (undefined: the user cancelled). */
export const answers = { saveDialog: undefined as Uri | undefined };

export function resetRecorded(): void {
  recorded.openedDocuments.length = 0;
  recorded.shownDocuments.length = 0;
  recorded.revealedRanges.length = 0;
  recorded.writtenFiles.length = 0;
  recorded.messages.length = 0;
  recorded.statusBarItems.length = 0;
  recorded.saveDialogs.length = 0;
  answers.saveDialog = undefined;
  window.visibleTextEditors = [];
}

function message(level: 'info' | 'warning' | 'error') {
  return (text: string, ..._items: string[]): Promise<string | undefined> => {
    recorded.messages.push({ level, text });
    return Promise.resolve(undefined);
  };
}

export const window = {
  visibleTextEditors: [] as Array<{ document: { uri: Uri }; viewColumn?: ViewColumn }>,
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

export const workspace = {
  openTextDocument(uri: Uri) {
    recorded.openedDocuments.push(uri);
    return Promise.resolve({ uri });
  },
  fs: {
    writeFile(uri: Uri, content: Uint8Array): Promise<void> {
      if (uri.path.includes('/read-only/')) return Promise.reject(new Error('EACCES: permission denied'));
      recorded.writtenFiles.push({ uri, content });
      return Promise.resolve();
    },
  },
  getConfiguration() {
    return { get: <T>(_key: string, fallback: T) => fallback };
  },
};
