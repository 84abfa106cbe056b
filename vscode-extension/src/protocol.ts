/**
 * The custom LSP requests that the preview sends to `mcl-lsp`, beyond standard LSP.
 *
 * This file is the contract: the server implements exactly these shapes, and docs/vscode.md
 * describes the same in prose. Positions are LSP positions (zero-based line, UTF-16 column),
 * like every other position the server sends.
 *
 * The file deliberately imports nothing, so that the webview bundle and the tests can use it
 * without pulling in the `vscode` module.
 */

/** LSP `Position`: zero-based line and UTF-16 code-unit column. */
export interface Position {
  line: number;
  character: number;
}

/** LSP `Range`: end is exclusive. */
export interface Range {
  start: Position;
  end: Position;
}

/** LSP `TextDocumentIdentifier`. */
export interface TextDocumentIdentifier {
  uri: string;
}

/** The subset of an LSP `Diagnostic` that the preview shows. The server sends full diagnostics. */
export interface Diagnostic {
  range: Range;
  /** 1 error, 2 warning, 3 information, 4 hint (LSP `DiagnosticSeverity`). */
  severity?: number;
  /** The MCL code, e.g. "MCL002". */
  code?: string | number;
  message: string;
}

// ---------------------------------------------------------------------------------------------
// mcl/attributes
// ---------------------------------------------------------------------------------------------

export const AttributesRequestMethod = 'mcl/attributes';

export interface AttributesParams {
  textDocument: TextDocumentIdentifier;
}

export type AttributeType = 'int' | 'float' | 'bool' | 'enum';

/**
 * Where an attribute comes from:
 * - `declared`: an `attr` declaration in the program (including included files);
 * - `builtin`: `width`, `height` or `length` when the program does not redeclare them;
 * - `shapeKey`: a generic attribute, the name of a shape key found in a loaded model and not
 *   declared with `attr` (float in [0, 1], default 0).
 * A redeclared built-in or shape key is `declared`.
 */
export type AttributeOrigin = 'declared' | 'builtin' | 'shapeKey';

export interface AttributeInfo {
  name: string;
  type: AttributeType;
  /** Lower bound, present exactly when the attribute has a range. Absent for bools and enums. */
  min?: number;
  /** Upper bound, present exactly when `min` is. */
  max?: number;
  /** An enum's values in declaration order (MCL 1.2 `attr enum style (a, b, c)`); only for enums. */
  values?: string[];
  /**
   * The value the generator uses when none is given: a number for int/float, a boolean for bool,
   * for an enum the name of one of its `values`.
   */
  default: number | boolean | string;
  origin: AttributeOrigin;
  /**
   * Display group. The server sends "Dimensions" for width/height/length (built-in or
   * redeclared), "Shape keys" for origin `shapeKey`, and "Attributes" for everything else.
   * The client shows groups in the order of first appearance and collapses "Shape keys".
   */
  group: string;
  /** Documentation: the comment directly above the declaration, if any (markdown allowed). */
  doc?: string;
}

export interface AttributesResult {
  /** In declaration order (includes' declarations where the include stands), then built-ins not
   * redeclared, then shape keys sorted by name. Empty when the file cannot be analysed at all. */
  attributes: AttributeInfo[];
  /** The program's current diagnostics (all files of the program), errors first. Optional: the
   * client uses them only to show the error banner early; `mcl/preview` reports errors itself. */
  diagnostics?: Diagnostic[];
}

// ---------------------------------------------------------------------------------------------
// mcl/preview
// ---------------------------------------------------------------------------------------------

export const PreviewRequestMethod = 'mcl/preview';

export interface PreviewParams {
  /** The rule file; the server uses its current (unsaved) text from the editor. */
  textDocument: TextDocumentIdentifier;
  /**
   * Attribute values by name. Attributes left out take their default. Names that are not
   * attributes of the program are ignored (the panel may be one edit behind the file). An int
   * attribute receives a whole number, a bool a boolean, an enum the name of one of its values.
   * A value outside the attribute's range, or a name the enum does not have, is an error
   * reported in `error` (not clamped), as for `mcl-gen --set`.
   */
  values: { [name: string]: number | boolean | string };
  /** Generation seed: a whole number in [0, 2^32). */
  seed: number;
  /** Replaces paint-layer white; "#rrggbb". Absent: the generator's default. */
  primaryColor?: string;
  /** Replaces paint-layer black; "#rrggbb". Absent: the generator's default. */
  secondaryColor?: string;
  /** true: keep every colour as modelled, ignore primaryColor/secondaryColor. Default false. */
  originalColors?: boolean;
}

/** One rendered part: a glTF node of the returned `.glb` and the MCL code that produced it. */
export interface PreviewNode {
  /** Index into the `.glb`'s top-level `nodes` array. */
  node: number;
  /** The model's name, e.g. "Hood". */
  name: string;
  /** Name of the rule whose `render(...)` call drew this part. */
  rule: string;
  /** Range of the `render(...)` call, in the file given by `uri` (default: the previewed file). */
  range: Range;
  /** Range of the whole rule declaration `Name -> ... ;` that contains the call. */
  ruleRange: Range;
  /** The file holding the rule, when it is not the previewed file (a rule from an include). */
  uri?: string;
}

/**
 * One container of the generated container tree (thesis fig. 4.3), for the "container boxes"
 * view. Boxes are axis-aligned in the glTF frame (metres, +Y up, +Z front, +X left).
 * Optional in the result: a server that does not send them leaves the client to show each
 * part's bounding box instead.
 */
export interface PreviewContainer {
  /** Minimum corner [x, y, z]. */
  min: [number, number, number];
  /** Maximum corner [x, y, z]. */
  max: [number, number, number];
  /** The rule that runs in this container. */
  rule: string;
  /** Depth in the container tree: 0 for the containers the start rule creates. */
  depth: number;
  /** Range of the `container`/`snap_container`/`mirror` call that created it. */
  range?: Range;
  /** The file holding that call, when it is not the previewed file. */
  uri?: string;
}

export interface PreviewError {
  /** The first error, e.g. "MCL002 unknown rule 'Wheel'" or a generation error naming the rule chain. */
  message: string;
  /** Where it is; for errors without a place (e.g. a limit), the range of the `start` declaration. */
  range: Range;
  /** The file holding the range, when it is not the previewed file. */
  uri?: string;
}

export interface PreviewResult {
  /** The binary glTF 2.0 file, base64 (RFC 4648, with padding). Absent exactly when `error` is set. */
  glb?: string;
  /** One entry per rendered part. Empty when `error` is set. */
  nodes: PreviewNode[];
  containers?: PreviewContainer[];
  /** Set when the program has errors or generation failed; then `glb` is absent. */
  error?: PreviewError;
}
