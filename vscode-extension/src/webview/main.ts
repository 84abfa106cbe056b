/**
 * The preview page: wires the host messages, the control panel and the 3D view together.
 * The page owns the control values and asks the host for a new vehicle whenever they change.
 */
import type { AttributeInfo, PreviewError, PreviewResult } from '../protocol';
import { ControlPanel } from './controls';
import { connectToHost } from './host';
import type { GenerateParams, HostToPage, ViewOptions } from './messages';
import { AttributeValues, randomSeed, randomValues, reconcileValues } from './attributeValues';
import { Viewer, decodeBase64 } from './viewer';

function byId<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (found === null) throw new Error(`preview page: #${id} missing`);
  return found as T;
}

const host = connectToHost();
const banner = byId<HTMLDivElement>('banner');
const status = byId<HTMLDivElement>('status');
const selection = byId<HTMLDivElement>('selection');
const documentName = byId<HTMLSpanElement>('document-name');
const seedField = byId<HTMLInputElement>('seed');
const primaryColor = byId<HTMLInputElement>('primary-color');
const secondaryColor = byId<HTMLInputElement>('secondary-color');
const originalColors = byId<HTMLInputElement>('original-colors');
const showContainers = byId<HTMLInputElement>('show-containers');
const wireframe = byId<HTMLInputElement>('wireframe');

let attributes: AttributeInfo[] = [];
let values: AttributeValues = {};
let autoGenerate = true;
let nextRequestId = 1;
/** The newest request whose answer is on screen; older answers arriving late are dropped. */
let shownRequestId = 0;
let hasVehicle = false;
/** The error in the banner; a click on the banner shows it in the editor. */
let shownError: PreviewError | undefined;
/** Saved with the page's state so that VS Code can reopen the preview for this file. */
let documentUri: string | undefined;

const panel = new ControlPanel(byId('controls'), (name, value) => {
  values[name] = value;
  if (autoGenerate) generate();
});

function hideSelection(): void {
  selection.hidden = true;
  selection.textContent = '';
}

const viewer = new Viewer(byId<HTMLCanvasElement>('viewport'), (picked) => {
  if (picked === undefined) {
    hideSelection();
    return;
  }
  const { node } = picked;
  selection.hidden = false;
  selection.textContent = `${node.name} — rendered by rule ${node.rule} (line ${node.range.start.line + 1})`;
  host.postMessage({ type: 'reveal', range: node.range, ruleRange: node.ruleRange, uri: node.uri });
});

function currentParams(): GenerateParams {
  const seed = Math.floor(Number(seedField.value));
  return {
    values: { ...values },
    seed: Number.isFinite(seed) && seed >= 0 ? seed % 0x100000000 : 0,
    primaryColor: primaryColor.value,
    secondaryColor: secondaryColor.value,
    originalColors: originalColors.checked,
  };
}

function generate(): void {
  status.textContent = 'Generating…';
  host.postMessage({ type: 'generate', requestId: nextRequestId++, params: currentParams() });
  host.setState({ documentUri, values, seed: seedField.value });
}

function showBanner(text: string | undefined): void {
  if (text === undefined) shownError = undefined;
  banner.hidden = text === undefined;
  banner.textContent = text ?? '';
}

async function showPreview(requestId: number, result: PreviewResult): Promise<void> {
  if (requestId < shownRequestId) return;
  shownRequestId = requestId;
  if (result.error !== undefined || result.glb === undefined) {
    const error = result.error;
    shownError = error;
    const file = error?.uri !== undefined ? `${decodeURIComponent(error.uri.split('/').pop() ?? '')} ` : '';
    const where = error !== undefined ? ` (${file}line ${error.range.start.line + 1})` : '';
    const kept = hasVehicle ? '\nShowing the last vehicle that generated without errors.' : '';
    showBanner(`${error?.message ?? 'The server sent no vehicle.'}${where}${kept}`);
    status.textContent = '';
    return;
  }
  const started = performance.now();
  try {
    if (!(await viewer.showGlb(decodeBase64(result.glb), result.nodes ?? [], result.containers))) return;
  } catch (error) {
    if (requestId !== shownRequestId) return; // a newer answer is already being shown
    showBanner(`The generated glTF could not be displayed: ${error instanceof Error ? error.message : String(error)}`);
    status.textContent = '';
    return;
  }
  hasVehicle = true;
  showBanner(undefined);
  document.body.dataset.previewRequest = String(requestId);
  status.textContent = `${result.nodes?.length ?? 0} parts · ${Math.round(performance.now() - started)} ms`;
}

function applyOptions(options: ViewOptions): void {
  autoGenerate = options.autoGenerate;
  showContainers.checked = options.showContainers;
  wireframe.checked = options.wireframe;
  viewer.setShowContainers(options.showContainers);
  viewer.setWireframe(options.wireframe);
}

function onAttributes(message: Extract<HostToPage, { type: 'attributes' }>): void {
  const otherDocument = message.documentUri !== documentUri;
  if (otherDocument) {
    // The preview follows another file: its controls start at that file's defaults, even for
    // attributes of the same name and type, and the part picked in the last file is gone.
    values = {};
    viewer.clearSelection();
    hideSelection();
  }
  documentName.textContent = message.documentName;
  documentUri = message.documentUri;
  const hasErrors = (message.diagnostics ?? []).some((d) => d.severity === 1);
  // A file too broken to analyse reports no attributes; keep the controls the user was using.
  const keepOld = !otherDocument && message.attributes.length === 0 && hasErrors && attributes.length > 0;
  // Most edits leave the attributes as they were: then the controls stay (and keep focus).
  if (!keepOld && (otherDocument || JSON.stringify(message.attributes) !== JSON.stringify(attributes))) {
    attributes = message.attributes;
    values = reconcileValues(attributes, values);
    panel.build(attributes, values);
  }
  generate();
}

window.addEventListener('message', (event: MessageEvent<HostToPage>) => {
  const message = event.data;
  switch (message?.type) {
    case 'attributes':
      onAttributes(message);
      break;
    case 'preview':
      void showPreview(message.requestId, message.result);
      break;
    case 'unavailable':
      showBanner(`No preview: ${message.message}`);
      shownError = undefined;
      status.textContent = '';
      break;
    case 'options':
      applyOptions(message.options);
      break;
  }
});

byId('generate').addEventListener('click', () => generate());
banner.addEventListener('click', () => {
  if (shownError !== undefined) host.postMessage({ type: 'reveal', range: shownError.range, uri: shownError.uri });
});
byId('randomize').addEventListener('click', () => {
  values = randomValues(attributes, values);
  seedField.value = String(randomSeed());
  panel.showValues(values);
  generate();
});
for (const field of [seedField, primaryColor, secondaryColor, originalColors]) {
  field.addEventListener('change', () => autoGenerate && generate());
}
showContainers.addEventListener('change', () => viewer.setShowContainers(showContainers.checked));
wireframe.addEventListener('change', () => viewer.setWireframe(wireframe.checked));
byId('fit').addEventListener('click', () => viewer.fitToView());
byId('export').addEventListener('click', () => host.postMessage({ type: 'exportGltf' }));

const saved = host.getState() as { documentUri?: string; values?: AttributeValues; seed?: string } | undefined;
documentUri = saved?.documentUri;
if (saved?.values) values = saved.values;
if (saved?.seed) seedField.value = saved.seed;
host.postMessage({ type: 'ready' });
