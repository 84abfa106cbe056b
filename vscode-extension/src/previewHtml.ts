/**
 * The preview page's HTML. Used by the extension (with a content security policy and webview
 * URIs) and by the build, which writes a standalone copy for testing the page in a browser.
 */
export interface PreviewHtmlOptions {
  scriptUri: string;
  styleUri: string;
  /** Content-Security-Policy source of the webview; absent for the standalone page. */
  cspSource?: string;
  nonce?: string;
}

function escapeAttribute(value: string): string {
  return value.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

export function renderPreviewHtml(options: PreviewHtmlOptions): string {
  const nonceAttribute = options.nonce !== undefined ? ` nonce="${escapeAttribute(options.nonce)}"` : '';
  const csp =
    options.cspSource !== undefined
      ? `<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src ${options.cspSource} blob: data:; ` +
        `style-src ${options.cspSource} 'unsafe-inline'; script-src 'nonce-${escapeAttribute(options.nonce ?? '')}'; ` +
        `connect-src blob: data:;">`
      : '';
  return `<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="UTF-8">
${csp}
<meta name="viewport" content="width=device-width, initial-scale=1.0">
<link rel="stylesheet" href="${escapeAttribute(options.styleUri)}">
<title>MCL Preview</title>
</head>
<body>
<div id="app">
  <aside id="panel" aria-label="Attributes">
    <header><span id="document-name">MCL Preview</span></header>
    <div id="controls"><p class="hint">Waiting for the language server…</p></div>
    <fieldset id="appearance">
      <legend>Generation</legend>
      <label class="row"><span>seed</span><input id="seed" type="number" min="0" max="4294967295" step="1" value="1"></label>
      <label class="row"><span>primary colour</span><input id="primary-color" type="color" value="#c23b22"></label>
      <label class="row"><span>secondary colour</span><input id="secondary-color" type="color" value="#2b2b2b"></label>
      <label class="row"><span>use original colours</span><input id="original-colors" type="checkbox"></label>
    </fieldset>
    <div class="buttons">
      <button id="generate" type="button">Generate</button>
      <button id="randomize" type="button" class="secondary">Randomize</button>
    </div>
    <fieldset id="view">
      <legend>View</legend>
      <label class="row"><span>container boxes</span><input id="show-containers" type="checkbox"></label>
      <label class="row"><span>wireframe</span><input id="wireframe" type="checkbox"></label>
      <div class="buttons">
        <button id="fit" type="button" class="secondary">Fit to view</button>
        <button id="export" type="button" class="secondary">Export glTF…</button>
      </div>
    </fieldset>
  </aside>
  <main id="stage">
    <div id="banner" role="alert" hidden></div>
    <div id="selection" hidden></div>
    <div id="status" aria-live="polite"></div>
    <canvas id="viewport"></canvas>
  </main>
</div>
<script${nonceAttribute} src="${escapeAttribute(options.scriptUri)}"></script>
</body>
</html>
`;
}
