// The live-preview page of `jcfc serve`: listens to the server's event stream (/events), loads
// each newly built bundle into the same runtime index.html uses (app.js, window.jcf), and shows
// the budget of the bundle drawn, the diagnostics of the latest save with their JCF lines, and
// the frame time the browser measures. A save with errors keeps the last bundle drawing.
//
// After each new bundle is drawn the page measures the device's frame time (the median of
// kMeasureFrames frames drawn back to back: GPU timer where offered, else requestAnimationFrame
// intervals, which the display's refresh rate bounds) and posts it to the server, which puts it
// beside the budget's estimate in the line the page and the terminal show.
// Every URL is relative: behind `jcfc serve --lan` the page lives under /TOKEN/.
// The JSON it reads and posts: docs/compiler.md "The page contract".
//
// window.jcfServe is what the tests wait on: applied (events handled), last (the latest event),
// drawnVersion (bundle version on screen, per config), measured (frame times posted),
// deviceLine (the last comparison line).
'use strict';

(async () => {
  const el = (id) => document.getElementById(id);
  const state = { applied: 0, last: null, drawnVersion: {}, current: 0, budgets: {}, events: {},
                  measured: 0, deviceLine: '' };
  window.jcfServe = state;
  const session = await (await fetch('session.json')).json();
  await window.jcf.ready;

  const configSelect = el('config');
  const moleculeSelect = el('molecules');
  session.configs.forEach((file, i) => configSelect.add(new Option(file, String(i))));
  // The server hands every molecule over as what its readers parsed: NAME.jcfmol.
  session.molecules.forEach((url) => moleculeSelect.add(
    new Option(decodeURIComponent(url.split('/').pop()).replace(/\.jcfmol$/, ''), url)));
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

  const kMeasureFrames = 30;
  const median = (values) => {
    const sorted = [...values].sort((a, b) => a - b);
    return sorted[Math.floor(sorted.length / 2)];
  };
  const nextFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));
  function deviceBox() {
    let box = el('device-fps');
    if (!box) {
      box = document.createElement('div');
      box.id = 'device-fps';
      el('frame-time').after(box);
    }
    return box;
  }

  // Draws kMeasureFrames frames back to back and posts their median time.
  let measuring = false;
  async function measure(index, bundleVersion) {
    if (measuring) return;
    measuring = true;
    try {
      window.jcf.takeGpuSamples();
      const intervals = [];
      let previous = await nextFrame();
      for (let i = 0; i < kMeasureFrames; ++i) {
        window.jcf.present();
        const now = await nextFrame();
        intervals.push(now - previous);
        previous = now;
      }
      // The last GPU results arrive a frame or two late.
      for (let i = 0; i < 3 && window.jcf.frameTime().method === 'gpu'; ++i) {
        await nextFrame();
        window.jcf.present();
      }
      const gpu = window.jcf.takeGpuSamples();
      const useGpu = gpu.length >= kMeasureFrames / 2;
      const view = el('view');
      const body = {
        config: index, bundleVersion, renderer: window.jcf.deviceRenderer(),
        width: view.width, height: view.height,
        method: useGpu ? 'gpu-timer' : 'raf-interval',
        frames: useGpu ? gpu.length : intervals.length,
        frameMs: Math.max(1e-3, median(useGpu ? gpu : intervals)),
      };
      const response = await fetch('frame-time', {
        method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify(body) });
      const reply = await response.json();
      state.deviceLine = reply.line || `frame time not compared: ${reply.error}`;
      deviceBox().textContent = state.deviceLine;
      deviceBox().className = reply.line ? '' : 'warning';
      state.measured += 1;
    } finally {
      measuring = false;
    }
    // A bundle drawn while this one was measured is measured next.
    const now = state.drawnVersion[state.current];
    if (now && (state.current !== index || now !== bundleVersion)) measure(state.current, now);
  }
  el('measure')?.addEventListener('click', () => {
    const i = state.current;
    if (state.drawnVersion[i]) measure(i, state.drawnVersion[i]);
  });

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
        // Not awaited: the next event is applied meanwhile.
        measure(i, event.bundleVersion).catch((e) => { deviceBox().textContent = String(e); });
      }
    }
    showBudget(state.budgets[i]);
  }

  // Events are applied one at a time, in order: a bundle load finishes before the next begins.
  let chain = Promise.resolve();
  function enqueue(f) {
    chain = chain.then(f).catch((e) => window.jcf.show(String(e.message || e), true));
  }
  const source = new EventSource('events');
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
