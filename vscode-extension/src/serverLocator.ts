/**
 * Finds the `mcl-lsp` executable: the `mcl.server.path` setting, else the copy shipped in the
 * extension's `server/` folder, else `PATH`. Pure: the file system and environment come in
 * through `LocatorEnvironment`, so the order and the messages can be tested without VS Code.
 */
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';

export interface LocatorEnvironment {
  platform: NodeJS.Platform;
  /** The PATH variable's value. */
  searchPath: string;
  homeDir: string;
  /** Folder relative setting paths are resolved against (the first workspace folder). */
  workspaceFolder?: string;
  /** The extension's install folder. */
  extensionPath: string;
  isFile(filePath: string): boolean;
  isExecutable(filePath: string): boolean;
}

export type ServerSource = 'setting' | 'bundled' | 'path';

export interface ServerFound {
  found: true;
  path: string;
  source: ServerSource;
}

export interface ServerMissing {
  found: false;
  /** What is wrong, in one sentence. */
  message: string;
  /** How to fix it. */
  fix: string;
}

export type ServerLocation = ServerFound | ServerMissing;

export const SERVER_SETTING = 'mcl.server.path';

export function serverExecutableName(platform: NodeJS.Platform): string {
  return platform === 'win32' ? 'mcl-lsp.exe' : 'mcl-lsp';
}

const BUILD_HINT =
  'Build it with scripts/build.sh (it is written to <build>/lsp/mcl-lsp) and set "' +
  SERVER_SETTING +
  '" to that file, or put mcl-lsp on your PATH.';

/** Expands `~` and `${workspaceFolder}` and resolves a relative path against the workspace. */
export function expandSettingPath(setting: string, env: LocatorEnvironment): string {
  let expanded = setting.trim();
  if (env.workspaceFolder !== undefined) {
    expanded = expanded.split('${workspaceFolder}').join(env.workspaceFolder);
  }
  if (expanded === '~' || expanded.startsWith('~/') || expanded.startsWith('~\\')) {
    expanded = path.join(env.homeDir, expanded.slice(1));
  }
  if (!path.isAbsolute(expanded) && env.workspaceFolder !== undefined) {
    expanded = path.join(env.workspaceFolder, expanded);
  }
  return path.normalize(expanded);
}

function searchPathFor(name: string, env: LocatorEnvironment): string | undefined {
  const separator = env.platform === 'win32' ? ';' : ':';
  for (const dir of env.searchPath.split(separator)) {
    if (dir === '') continue;
    const candidate = path.join(dir, name);
    if (env.isFile(candidate) && env.isExecutable(candidate)) return candidate;
  }
  return undefined;
}

export function locateServer(setting: string | undefined, env: LocatorEnvironment): ServerLocation {
  const name = serverExecutableName(env.platform);
  if (setting !== undefined && setting.trim() !== '') {
    // An explicit setting that is wrong is reported, not silently replaced by another server:
    // the user would otherwise debug a server they did not choose.
    const configured = expandSettingPath(setting, env);
    if (!env.isFile(configured)) {
      return {
        found: false,
        message: `"${SERVER_SETTING}" is set to ${configured}, which does not exist.`,
        fix: `Correct the setting or clear it to use the bundled server or PATH. ${BUILD_HINT}`,
      };
    }
    if (!env.isExecutable(configured)) {
      return {
        found: false,
        message: `"${SERVER_SETTING}" points to ${configured}, which is not executable.`,
        fix: `Make it executable (chmod +x) or point the setting at the mcl-lsp binary.`,
      };
    }
    return { found: true, path: configured, source: 'setting' };
  }
  const bundled = path.join(env.extensionPath, 'server', name);
  if (env.isFile(bundled) && env.isExecutable(bundled)) {
    return { found: true, path: bundled, source: 'bundled' };
  }
  const onPath = searchPathFor(name, env);
  if (onPath !== undefined) return { found: true, path: onPath, source: 'path' };
  return {
    found: false,
    message: 'The MCL language server (mcl-lsp) was not found: no setting, no bundled copy, not on PATH.',
    fix: BUILD_HINT,
  };
}

/** The real file system and environment of this process. */
export function nodeLocatorEnvironment(extensionPath: string, workspaceFolder: string | undefined): LocatorEnvironment {
  return {
    platform: process.platform,
    searchPath: process.env.PATH ?? '',
    homeDir: os.homedir(),
    workspaceFolder,
    extensionPath,
    isFile: (p) => {
      try {
        return fs.statSync(p).isFile();
      } catch {
        return false;
      }
    },
    isExecutable: (p) => {
      if (process.platform === 'win32') return true;
      try {
        fs.accessSync(p, fs.constants.X_OK);
        return true;
      } catch {
        return false;
      }
    },
  };
}

/**
 * Some ways of installing a .vsix lose the execute bit of the bundled server; restore it so that
 * the bundled copy is found. Failing is harmless: the locator then reports the file as not runnable.
 */
export function restoreBundledExecutable(extensionPath: string): void {
  if (process.platform === 'win32') return;
  const bundled = path.join(extensionPath, 'server', serverExecutableName(process.platform));
  try {
    const mode = fs.statSync(bundled).mode;
    if ((mode & 0o111) === 0) fs.chmodSync(bundled, mode | 0o755);
  } catch {
    // No bundled server, or a read-only install.
  }
}
