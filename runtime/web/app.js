// The page around the WebAssembly runtime (jcf_web.js): fetches a bundle and a molecule, hands
// them to the module, draws its output image on #view, orbits on mouse drag. Everything the
// picture depends on is C++ (web_app.cpp); this file is I/O and events only.
//
// Query parameters: bundle=URL, molecule=URL (the first shown), styles=URL,URL,... and
// molecules=URL,URL,... (the select lists; the 4 committed bundles by default), size=WxH.
// window.jcf is the API the tests drive: ready, load, render, readPixels, orbit, info.
'use strict';

(() => {
  const params = new URLSearchParams(location.search);
  const list = (name, fallback) => (params.get(name) ? params.get(name).split(',') : fallback);
  const styleUrls = list('styles', ['advertisement', 'education', 'scientific', 'future']
                                       .map((s) => `/generated/${s}.bundle`));
  const moleculeUrls = list('molecules', []);
  const [viewW, viewH] = (params.get('size') || '512x512').split('x').map(Number);

  const view = document.getElementById('view');
  const status = document.getElementById('status');
  const styleSelect = document.getElementById('style');
  const moleculeSelect = document.getElementById('molecule');
  view.width = viewW;
  view.height = viewH;

  function show(text, isError) {
    status.textContent = text;
    status.className = isError ? 'error' : '';
  }

  function fill(select, urls, current) {
    if (current && !urls.includes(current)) urls = [current, ...urls];
    for (const url of urls) {
      const option = document.createElement('option');
      option.value = url;
      option.textContent = decodeURIComponent(url.split('/').pop());
      select.appendChild(option);
    }
    if (current) select.value = current;
  }

  async function fetchBytes(url) {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`${url}: HTTP ${response.status} ${response.statusText}`);
    return new Uint8Array(await response.arrayBuffer());
  }

  // The module has no zlib: gzip data (a .cif.gz) is inflated here, by the browser.
  async function gunzipIfNeeded(bytes) {
    if (bytes.length < 2 || bytes[0] !== 0x1f || bytes[1] !== 0x8b) return bytes;
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  let module = null;
  let yaw = 0;
  let pitch = 0;

  // Copies bytes into the module's heap for the duration of f(pointer).
  function withHeapBytes(bytes, f) {
    const pointer = module._malloc(Math.max(1, bytes.length));
    try {
      module.HEAPU8.set(bytes, pointer);
      return f(pointer);
    } finally {
      module._free(pointer);
    }
  }

  function call(name, argTypes, args) {
    return module.ccall(name, 'string', argTypes, args);
  }

  // Loads a bundle and/or a molecule (null keeps the current one). Resolves to {ok, error, ...};
  // a failure leaves the previous bundle and molecule in place.
  async function load(bundleUrl, moleculeUrl) {
    try {
      await ready;
      const bundle = bundleUrl ? await fetchBytes(bundleUrl) : null;
      const molecule = moleculeUrl ? await gunzipIfNeeded(await fetchBytes(moleculeUrl)) : null;
      if (bundle) {
        const error = withHeapBytes(bundle, (p) =>
          call('jcf_load_bundle', ['number', 'number'], [p, bundle.length]));
        if (error) throw new Error(`${bundleUrl}: ${error}`);
      }
      if (molecule) {
        const name = decodeURIComponent(new URL(moleculeUrl, location.href).pathname
                                            .split('/').pop());
        const error = withHeapBytes(molecule, (p) =>
          call('jcf_load_molecule', ['number', 'number', 'string'], [p, molecule.length, name]));
        if (error) throw new Error(error);
      }
      const result = { ok: true, error: '', atoms: module._jcf_atoms(), bonds: module._jcf_bonds(),
                       warnings: call('jcf_warnings', [], []) };
      show(`${module._jcf_atoms()} atoms, ${module._jcf_bonds()} bonds; ` +
           `${call('jcf_context_info', [], [])}`, false);
      return result;
    } catch (e) {
      show(String(e.message || e), true);
      return { ok: false, error: String(e.message || e) };
    }
  }

  // Draws one frame at width x height; {ok, error}.
  function render(width, height) {
    module._jcf_set_orbit(yaw, pitch);
    const error = call('jcf_render', ['number', 'number'], [width, height]);
    if (error) show(error, true);
    return { ok: !error, error };
  }

  // The last frame's RGBA8 pixels, top row first (a copy).
  function readPixels() {
    const pointer = module._jcf_pixels();
    return module.HEAPU8.slice(pointer, pointer + module._jcf_pixels_size());
  }

  function present() {
    if (!render(view.width, view.height).ok) return;
    const image = new ImageData(new Uint8ClampedArray(readPixels().buffer), view.width,
                                view.height);
    view.getContext('2d').putImageData(image, 0, 0);
  }

  // Orbit: a drag across the view turns the molecule by about a half turn.
  let drag = null;
  view.addEventListener('mousedown', (e) => { drag = { x: e.clientX, y: e.clientY }; });
  window.addEventListener('mouseup', () => { drag = null; });
  window.addEventListener('mousemove', (e) => {
    if (!drag || !module) return;
    yaw += ((e.clientX - drag.x) / view.width) * Math.PI;
    pitch += ((e.clientY - drag.y) / view.height) * Math.PI;
    drag = { x: e.clientX, y: e.clientY };
    requestAnimationFrame(present);
  });

  async function choose() {
    if ((await load(styleSelect.value, moleculeSelect.value)).ok) present();
  }
  styleSelect.addEventListener('change', () => load(styleSelect.value, null).then(
    (r) => r.ok && present()));
  moleculeSelect.addEventListener('change', () => load(null, moleculeSelect.value).then(
    (r) => r.ok && present()));

  const ready = createJcfModule().then((m) => {
    module = m;
    const error = call('jcf_init', ['string'], ['#jcf-gl']);
    if (error) throw new Error(error);
  });
  ready.catch((e) => show(`cannot start: ${e.message || e}`, true));

  window.jcf = {
    ready,
    load,
    render,
    readPixels,
    orbit(newYaw, newPitch) { yaw = newYaw; pitch = newPitch; },
    info: () => call('jcf_context_info', [], []),
  };

  fill(styleSelect, styleUrls, params.get('bundle') || styleUrls[0]);
  fill(moleculeSelect, moleculeUrls, params.get('molecule'));
  if (moleculeSelect.value) ready.then(choose);
  else ready.then(() => show('no molecule: add ?molecule=URL to the address', true));
})();
