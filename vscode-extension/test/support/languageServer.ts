/** A real mcl-lsp over stdio for the optional tests, and the smallest part file it can load. */
import { spawn, ChildProcess } from 'child_process';
import * as fs from 'fs';
import * as os from 'os';
import * as path from 'path';
import { pathToFileURL } from 'url';
import { createMessageConnection, MessageConnection, StreamMessageReader, StreamMessageWriter } from 'vscode-jsonrpc/node';

/** One quad, Y up, metres: enough for the generator to render a part. */
export const plateCollada = `<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="quad" name="quad"><mesh>
    <source id="quad-positions">
      <float_array id="quad-positions-array" count="12">-0.5 0 -1 0.5 0 -1 0.5 0 1 -0.5 0 1</float_array>
      <technique_common><accessor source="#quad-positions-array" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common>
    </source>
    <vertices id="quad-vertices"><input semantic="POSITION" source="#quad-positions"/></vertices>
    <triangles count="2"><input semantic="VERTEX" source="#quad-vertices" offset="0"/><p>0 2 1 0 3 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="quad-node" name="quad"><instance_geometry url="#quad"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
`;

export class RunningServer {
  private versions = new Map<string, number>();

  private constructor(
    readonly process: ChildProcess,
    readonly connection: MessageConnection,
    /** A fresh folder that is the server's workspace. */
    readonly workDir: string,
  ) {}

  static async start(serverPath: string): Promise<RunningServer> {
    const workDir = fs.mkdtempSync(path.join(os.tmpdir(), 'mcl-lsp-test-'));
    const child = spawn(serverPath, [], { stdio: ['pipe', 'pipe', 'pipe'] });
    const connection = createMessageConnection(new StreamMessageReader(child.stdout!), new StreamMessageWriter(child.stdin!));
    connection.listen();
    const root = pathToFileURL(workDir).href;
    await connection.sendRequest('initialize', {
      processId: process.pid,
      rootUri: root,
      workspaceFolders: [{ uri: root, name: 'test' }],
      capabilities: { general: { positionEncodings: ['utf-16'] } },
    });
    await connection.sendNotification('initialized', {});
    return new RunningServer(child, connection, workDir);
  }

  writeFile(name: string, text: string): string {
    const file = path.join(this.workDir, name);
    fs.writeFileSync(file, text);
    return pathToFileURL(file).href;
  }

  /** Writes the file and opens it in the server, as the editor does. */
  async open(name: string, text: string): Promise<string> {
    const uri = this.writeFile(name, text);
    this.versions.set(uri, 1);
    await this.connection.sendNotification('textDocument/didOpen', { textDocument: { uri, languageId: 'mcl', version: 1, text } });
    return uri;
  }

  /** Replaces the whole text, as an unsaved edit. */
  async change(uri: string, text: string): Promise<void> {
    const version = (this.versions.get(uri) ?? 1) + 1;
    this.versions.set(uri, version);
    await this.connection.sendNotification('textDocument/didChange', { textDocument: { uri, version }, contentChanges: [{ text }] });
  }

  async stop(): Promise<void> {
    await Promise.race([this.connection.sendRequest('shutdown').catch(() => undefined), new Promise((r) => setTimeout(r, 2000))]);
    await this.connection.sendNotification('exit').catch(() => undefined);
    this.connection.dispose();
    this.process.kill();
    fs.rmSync(this.workDir, { recursive: true, force: true });
  }
}
