// The live-preview page of `jcfc serve`: listens to the server's event stream (/events), loads
// each newly built bundle into the same runtime index.html uses (app.js, window.jcf), and shows
// the budget of the bundle drawn, the diagnostics of the latest save with their JCF lines, and
// the frame time the browser measures. A save with errors keeps the last bundle drawing.
//
// window.jcfServe is what the tests wait on: applied (events handled), last (the latest event),
// drawnVersion (bundle version on screen, per config).
'use strict';

(async () => {
  const el = (id) => document.getElementById(id);
  const state = { applied: 0, last: null, drawnVersion: {}, current: 0, budgets: {}, events: {} };
  window.jcfServe = state;
  const session = await (await fetch('/session.json')).json();
  await window.jcf.ready;

  const configSelect = el('config');
  const moleculeSelect = el('molecules');
  session.configs.forEach((file, i) => configSelect.add(new Option(file, String(i))));
  session.molecules.forEach((url) =>
    moleculeSelect.add(new Option(decodeURIComponent(url.split('/').pop()), url)));
  if (!session.molecules.length)
    window.jcf.show('no molecule: start jcfc serve with --molecule FILE', true);

  function text(tag, content, className) {
    const node = document.createElement(tag);
    node.textContent = content;
    if (className) node.className = className;
    return node;
  }

  function showDiagnostics(event) {
    const box = el('diagnostics');
    box.replaceChildren();
    for (const d of event.diagnostics) {
      const item = document.createElement('div');
      item.className = 'diagnostic';
      item.append(text('span', `${d.file}:${d.line}:${d.column}: ${d.severity}: ` +
                                   `${d.pointer ? d.pointer + ': ' : ''}${d.message}`, d.severity));
      if (d.lineText) item.append(text('code', `${String(d.line).padStart(4)} | ${d.lineText}`));
      if (d.fix) item.append(text('div', `fix: ${d.fix}`, 'note'));
      box.append(item);
    }
    if (event.internalError) box.append(text('pre', event.internalError, 'error'));
    const errors = event.diagnostics.filter((d) => d.severity === 'error').length;
    el('build').textContent = event.ok
      ? `${event.file}: built in ${Math.round(event.milliseconds)} ms` +
        (event.withinBudget ? '' : ' — OVER budget (previewed anyway)')
      : `${event.file}: ${errors} error(s); ` +
        (event.bundle ? 'the last good bundle keeps drawing' : 'nothing built yet');
    el('build').className = event.ok ? '' : 'error';
  }

  function table(headers, rows) {
    const t = document.createElement('table');
    const head = t.createTHead().insertRow();
    for (const h of headers) head.append(text('th', h));
    const body = t.createTBody();
    for (const row of rows) {
      const tr = body.insertRow();
      for (const cell of row) {
        const td = tr.insertCell();
        td.textContent = cell;
        if (cell === 'PASS' || cell === 'OVER') td.className = cell;
      }
    }
    return t;
  }

  const num = (v, digits = 1) => (v === null || v === undefined ? 'unbounded' : v.toFixed(digits));

  function showBudget(budget) {
    const box = el('budget');
    if (!budget) { box.replaceChildren(text('div', 'no bundle built yet')); return; }
    const frame = budget.frame;
    box.replaceChildren(
      text('div', `${budget.config}, profile ${budget.profile}: ${budget.verdict}`, budget.verdict),
      text('h3', 'per pass (per pixel of the output)'),
      table(['pass', 'program', 'fragments/px', 'cycles/px', 'samples/px'],
            frame.passes.map((p) => [p.pass, p.program, num(p.fragmentsPerPixel, 2),
                                     num(p.cyclesPerPixel), num(p.samplesPerPixel)])),
      text('div', `frame: ${num(frame.cyclesPerPixel)} cycles/pixel, ` +
                  `${num(frame.samplesPerPixel)} texture samples/pixel`),
      text('h3', 'per program (cycles per fragment, longest path)'),
      table(['program', 'passes', 'frag cyc', 'vert cyc', 'samples', 'uniforms v/f',
             'unspecialized', 'verdict'],
            budget.programs.map((p) => [p.program, p.passes.join(' '), num(p.fragmentCycles),
                                        num(p.vertexCycles), String(p.textureSamples),
                                        p.uniformVectors.join('/'),
                                        num(p.unspecializedFragmentCycles), p.verdict])),
      ...budget.over.map((m) => text('div', m, 'error')));
  }

  function showFrameTime() {
    const t = window.jcf.frameTime();
    const how = t.method === 'gpu' ? 'GPU time, EXT_disjoint_timer_query_webgl2'
                                   : 'CPU time around render (no EXT_disjoint_timer_query_webgl2)';
    el('frame-time').textContent = Number.isNaN(t.ms) ? `frame time: measuring (${how})`
                                                      : `frame time: ${t.ms.toFixed(2)} ms (${how})`;
  }
  el('view').addEventListener('jcf-frame', showFrameTime);
  // A GPU timer result arrives a frame late: draw once more until one is in.
  setInterval(() => {
    if (window.jcf.frameTime().method === 'gpu' && Number.isNaN(window.jcf.frameTime().ms))
      window.jcf.present();
  }, 1000);

  let moleculeLoaded = null;
  async function apply(event) {
    const i = event.index;
    state.events[i] = event;
    if (event.budget) state.budgets[i] = event.budget;
    if (i !== state.current) return;
    showDiagnostics(event);
    const molecule = moleculeSelect.value && moleculeSelect.value !== moleculeLoaded
      ? moleculeSelect.value : null;
    if (event.bundle && (state.drawnVersion[i] !== event.bundleVersion || molecule)) {
      const result = await window.jcf.load(event.bundle, molecule);
      if (result.ok) {
        if (molecule) moleculeLoaded = molecule;
        state.drawnVersion[i] = event.bundleVersion;
        window.jcf.present();
      }
    }
    showBudget(state.budgets[i]);
  }

  // Events are applied one at a time, in order: a bundle load finishes before the next begins.
  let chain = Promise.resolve();
  function enqueue(f) {
    chain = chain.then(f).catch((e) => window.jcf.show(String(e.message || e), true));
  }
  const source = new EventSource('/events');
  source.onmessage = (message) => {
    const event = JSON.parse(message.data);
    enqueue(async () => {
      await apply(event);
      state.last = event;
      state.applied += 1;
    });
  };
  source.onerror = () => el('build').textContent = 'lost the connection to jcfc serve; retrying...';

  configSelect.addEventListener('change', () => enqueue(async () => {
    state.current = Number(configSelect.value);
    delete state.drawnVersion[state.current];
    if (state.events[state.current]) await apply(state.events[state.current]);
  }));
  moleculeSelect.addEventListener('change', () => enqueue(async () => {
    if ((await window.jcf.load(null, moleculeSelect.value)).ok) {
      moleculeLoaded = moleculeSelect.value;
      window.jcf.present();
    }
  }));
})();
