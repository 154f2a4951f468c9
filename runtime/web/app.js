// The page around the WebAssembly runtime (jcf_web.js): fetches a bundle and a molecule, hands
// them to the module, draws its output image on #view, orbits on a drag (mouse or finger) and
// zooms on a pinch. Everything the picture depends on is C++ (web_app.cpp); this file is I/O and
// events only.
//
// Query parameters: bundle=URL, molecule=URL (the first shown), styles=URL,URL,... and
// molecules=URL,URL,... (the select lists; the 4 committed bundles by default), size=WxH.
// window.jcf is the API the tests drive: ready, load, render, readPixels, orbit, zoom, view,
// info, present, lights, setLight, selectLight, frameTime. Shift-drag, or a drag while the
// #move-light button is pressed, moves the movable light chosen in #light (if the page has one;
// else the first). A page without the #style select (serve.html) loads on its own.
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
  const lightSelect = document.getElementById('light');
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
      if (bundle) listLights();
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
    setZoom(zoom);
    const error = call('jcf_render', ['number', 'number'], [width, height]);
    if (error) show(error, true);
    return { ok: !error, error };
  }

  // The last frame's RGBA8 pixels, top row first (a copy).
  function readPixels() {
    const pointer = module._jcf_pixels();
    return module.HEAPU8.slice(pointer, pointer + module._jcf_pixels_size());
  }

  // The frame time: GPU time from EXT_disjoint_timer_query_webgl2 where the browser offers it,
  // else CPU time around render() (which ends by reading the frame back, so it waits for the
  // GPU). `method` says which. Each GPU result is also kept in `samples` for a measurement.
  const timing = { ms: NaN, method: 'cpu', gl: null, ext: null, pending: null, samples: [] };
  function startTiming() {
    if (!timing.gl) {
      timing.gl = document.getElementById('jcf-gl').getContext('webgl2');
      timing.ext = timing.gl && timing.gl.getExtension('EXT_disjoint_timer_query_webgl2');
      if (timing.ext) timing.method = 'gpu';
    }
    const { gl, ext } = timing;
    if (!ext) return null;
    if (timing.pending) {
      const q = timing.pending;
      if (!gl.getQueryParameter(q, gl.QUERY_RESULT_AVAILABLE)) return null;
      if (!gl.getParameter(ext.GPU_DISJOINT_EXT)) {
        timing.ms = gl.getQueryParameter(q, gl.QUERY_RESULT) / 1e6;
        timing.samples.push(timing.ms);
      }
      gl.deleteQuery(q);
      timing.pending = null;
    }
    const query = gl.createQuery();
    gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
    return query;
  }

  function present() {
    const query = startTiming();
    const start = performance.now();
    const ok = render(view.width, view.height).ok;
    if (query) {
      timing.gl.endQuery(timing.ext.TIME_ELAPSED_EXT);
      timing.pending = query;
    } else if (!timing.ext) {
      timing.ms = performance.now() - start;
    }
    if (!ok) return false;
    const image = new ImageData(new Uint8ClampedArray(readPixels().buffer), view.width,
                                view.height);
    view.getContext('2d').putImageData(image, 0, 0);
    view.dispatchEvent(new CustomEvent('jcf-frame'));
    return true;
  }

  // The bundle's movable lights (view space, bounding radii), and the one shift-drag moves.
  let lights = [];
  let selectedLight = null;
  function listLights() {
    lights = JSON.parse(call('jcf_movable_lights', [], []));
    if (!lights.some((l) => l.slot === selectedLight))
      selectedLight = lights.length ? lights[0].slot : null;
    if (moveLight) moveLight.disabled = !lights.length;
    if (!lights.length) setLightMode(false);
    if (!lightSelect) return;
    lightSelect.replaceChildren(...lights.map((l) => {
      const option = document.createElement('option');
      option.value = String(l.slot);
      option.textContent = `${l.kind} light ${l.slot}`;
      return option;
    }));
    lightSelect.disabled = !lights.length;
    if (selectedLight !== null) lightSelect.value = String(selectedLight);
  }
  if (lightSelect)
    lightSelect.addEventListener('change', () => { selectedLight = Number(lightSelect.value); });

  function setLight(slot, x, y, z) {
    const error = call('jcf_set_light', ['number', 'number', 'number', 'number'],
                       [slot, x, y, z]);
    const light = lights.find((l) => l.slot === slot);
    if (!error && light) light.position = [x, y, z];
    return { ok: !error, error };
  }

  // The zoom: the picture this many times the bundle's framing; the module clamps it (0.25..8,
  // web_app.h) and says what it took.
  let zoom = 1;
  function setZoom(factor) {
    zoom = module ? module._jcf_set_zoom(factor) : factor;
    return zoom;
  }

  // Pointer Events on #view: a mouse and fingers drive the same code. One pointer orbits: a drag
  // across the view turns the molecule by about a half turn. With Shift held when it goes down,
  // or while Move light is on, it moves the selected light across the view plane instead, 4
  // bounding radii per view width. Two pointers pinch: the zoom follows the ratio of their
  // distance to the distance when the second one went down. Sizes are the view's size on the
  // page, which CSS may shrink below its pixels.
  const moveLight = document.getElementById('move-light');
  let lightMode = false;
  function setLightMode(on) {
    lightMode = on && lights.length > 0;
    if (moveLight) moveLight.setAttribute('aria-pressed', String(lightMode));
  }
  if (moveLight) moveLight.addEventListener('click', () => setLightMode(!lightMode));

  const pointers = new Map();  // pointerId -> {x, y}, client coordinates
  let gesture = null;          // {light} with one pointer, {distance, zoom} with two
  const spread = () => {
    const [a, b] = pointers.values();
    return Math.hypot(a.x - b.x, a.y - b.y);
  };
  // A pointer more or fewer starts the gesture again from where the pointers are: no jump.
  function startGesture(shiftKey) {
    if (pointers.size === 1)
      gesture = { light: (shiftKey || lightMode) && selectedLight !== null };
    else if (pointers.size >= 2) gesture = { distance: Math.max(spread(), 1), zoom };
    else gesture = null;
  }
  // One redraw per animation frame, however many events came in it.
  let redrawQueued = false;
  function redraw() {
    if (redrawQueued) return;
    redrawQueued = true;
    requestAnimationFrame(() => { redrawQueued = false; present(); });
  }

  view.addEventListener('pointerdown', (e) => {
    if (!module) return;
    view.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    startGesture(e.shiftKey);
    e.preventDefault();
  });
  view.addEventListener('pointermove', (e) => {
    const p = pointers.get(e.pointerId);
    if (!p || !gesture) return;
    const dx = (e.clientX - p.x) / view.clientWidth;
    const dy = (e.clientY - p.y) / view.clientHeight;
    p.x = e.clientX;
    p.y = e.clientY;
    if (gesture.distance) {
      setZoom(gesture.zoom * spread() / gesture.distance);
    } else if (gesture.light) {
      const light = lights.find((l) => l.slot === selectedLight);
      if (light) {
        const [x, y, z] = light.position;
        setLight(light.slot, x + dx * 4, y - dy * 4, z);
      }
    } else {
      yaw += dx * Math.PI;
      pitch += dy * Math.PI;
    }
    redraw();
  });
  const release = (e) => {
    if (!pointers.delete(e.pointerId)) return;
    startGesture(e.shiftKey);
  };
  view.addEventListener('pointerup', release);
  view.addEventListener('pointercancel', release);
  view.addEventListener('lostpointercapture', release);
  // A desktop has no pinch: the wheel zooms, a notch (100 pixels of delta) about 1.1 times, and
  // the page does not scroll under it.
  view.addEventListener('wheel', (e) => {
    if (!module) return;
    e.preventDefault();
    const pixels = e.deltaMode === WheelEvent.DOM_DELTA_LINE ? e.deltaY * 33 : e.deltaY;
    setZoom(zoom * Math.exp(-pixels * 0.001));
    redraw();
  }, { passive: false });

  async function choose() {
    if ((await load(styleSelect.value, moleculeSelect.value)).ok) present();
  }
  if (styleSelect) {
    styleSelect.addEventListener('change', () => load(styleSelect.value, null).then(
      (r) => r.ok && present()));
    moleculeSelect.addEventListener('change', () => load(null, moleculeSelect.value).then(
      (r) => r.ok && present()));
  }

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
    zoom: setZoom,
    view: () => ({ yaw, pitch, zoom }),
    info: () => call('jcf_context_info', [], []),
    present,
    lights: () => lights.map((l) => ({ ...l })),
    setLight,
    selectLight(slot) { selectedLight = slot; if (lightSelect) lightSelect.value = String(slot); },
    frameTime: () => ({ ms: timing.ms, method: timing.method }),
    // The GPU frame times read since the last call (empty without the timer extension).
    takeGpuSamples() { return timing.samples.splice(0); },
    // The device's GL renderer: the unmasked one where the browser tells it.
    deviceRenderer() {
      const gl = document.getElementById('jcf-gl').getContext('webgl2');
      const debug = gl && gl.getExtension('WEBGL_debug_renderer_info');
      return gl ? String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER))
                : 'no WebGL 2';
    },
    show,
  };

  if (!styleSelect) return;
  fill(styleSelect, styleUrls, params.get('bundle') || styleUrls[0]);
  fill(moleculeSelect, moleculeUrls, params.get('molecule'));
  if (moleculeSelect.value) ready.then(choose);
  else ready.then(() => show('no molecule: add ?molecule=URL to the address', true));
})();
