/**
 * Messages between the extension (the host) and the preview page. The page owns the control
 * values; the host owns the document and the connection to mcl-lsp.
 */
import type { AttributeInfo, Diagnostic, PreviewParams, PreviewResult, Range } from '../protocol';

/** What the page asks the generator for; the host adds the document. */
export interface GenerateParams {
  values: PreviewParams['values'];
  seed: number;
  primaryColor: string;
  secondaryColor: string;
  originalColors: boolean;
}

export interface ViewOptions {
  showContainers: boolean;
  wireframe: boolean;
  autoGenerate: boolean;
}

export type HostToPage =
  /** The program's attributes changed (file opened or edited): rebuild the controls, then generate. */
  | { type: 'attributes'; documentUri: string; documentName: string; attributes: AttributeInfo[]; diagnostics?: Diagnostic[] }
  /** The answer to the page's `generate` with the same `requestId`. */
  | { type: 'preview'; requestId: number; result: PreviewResult }
  /** The server could not be asked (not running, request failed). */
  | { type: 'unavailable'; message: string }
  | { type: 'options'; options: ViewOptions };

export type PageToHost =
  | { type: 'ready' }
  | { type: 'generate'; requestId: number; params: GenerateParams }
  /** A part was clicked: show the call that rendered it. */
  | { type: 'reveal'; range: Range; ruleRange?: Range; uri?: string }
  | { type: 'exportGltf' };
