// The page side of the browser benchmark, shared by every viewer's page. A page builds one
// adapter for its viewer and calls installBench(adapter); the runner (tests/browser/bench/run.js)
// then drives window.bench:
//   await bench.ready                      the viewer is created (or bench.error says why not)
//   await bench.fetchFile(url)             the file's bytes into memory, not timed
//   await bench.load({name, format, style}) time from those bytes to the first finished frame
//   await bench.rotate({minMs, minFrames, maxMs}) frames drawn per second while rotating
//
// An adapter is {name, version, init(), prepare?(bytes, opts), load(bytes, opts), rotateStep(radians),
// stopRotation?(), onFrame(callback), gl(), memoryBytes?()}. load must resolve only once a frame showing the new molecule has been
// drawn (the adapter forces or waits for it); bench.load then reads one pixel back, which waits
// for the GPU (SwiftShader here) to finish that frame, so the figure is bytes-to-finished-frame.
// onFrame(callback) calls back once per frame the viewer really draws; rotate counts those, so a
// viewer that skips frames is not credited for them.

const nextAnimationFrame = () => new Promise((resolve) => requestAnimationFrame(resolve));

// Blocks until the GPU has executed everything queued on gl, including the frame just drawn.
export function finishFrame(gl) {
  if (!gl) return false;
  const pixel = new Uint8Array(4);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  return true;
}

// The WebGL context a viewer already made on this canvas (getContext returns the same object).
export function contextOf(canvas) {
  if (!canvas) return null;
  return canvas.getContext('webgl2') || canvas.getContext('webgl');
}

export function installBench(adapter) {
  let bytes = null;
  const state = { name: adapter.name, version: adapter.version, error: null, loaded: false };
  const bench = {
    state,
    ready: (async () => {
      try {
        await adapter.init();
        state.version = adapter.version ?? state.version;
        state.ready = true;
      } catch (error) {
        state.error = `init: ${error && error.message || error}`;
        console.warn(error);
      }
      return state;
    })(),

    async fetchFile(url) {
      const response = await fetch(url);
      if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
      bytes = new Uint8Array(await response.arrayBuffer());
      return bytes.byteLength;
    },

    async load({ name, format, style }) {
      if (!bytes) throw new Error('fetchFile first');
      // prepare (untimed) may move the bytes where the viewer takes them, e.g. into its frame.
      const input = adapter.prepare ? adapter.prepare(bytes, { name, format, style }) : bytes;
      bytes = null;  // the viewer may keep its own copy; the page keeps none
      const t0 = performance.now();
      const info = await adapter.load(input, { name, format, style });
      const gl = adapter.gl();
      const finished = finishFrame(gl);
      const firstFrameMs = performance.now() - t0;
      state.loaded = true;
      // The size drawn: every page asks for 800x600; a viewer may still choose otherwise.
      const drawingBuffer = gl ? [gl.drawingBufferWidth, gl.drawingBufferHeight] : null;
      return { firstFrameMs, finished, drawingBuffer, ...info };
    },

    // Rotates a little every animation frame and counts the frames the viewer draws; stops at the
    // first drawn frame after minMs once minFrames are drawn, or at maxMs.
    async rotate({ minMs = 5000, minFrames = 3, maxMs = 30000, radiansPerFrame = 0.02 } = {}) {
      let frames = 0, last = 0;
      const stop = adapter.onFrame(() => { frames++; last = performance.now(); });
      const t0 = performance.now();
      try {
        for (;;) {
          adapter.rotateStep(radiansPerFrame);
          await nextAnimationFrame();
          const now = performance.now();
          if ((now - t0 >= minMs && frames >= minFrames) || now - t0 >= maxMs) break;
        }
      } finally {
        adapter.stopRotation?.();
        stop();
      }
      // The window ends at the last frame drawn when enough were drawn, else at the cap: one
      // early frame must not pass for a high rate.
      const capped = frames < minFrames;
      const ms = (capped ? performance.now() : last) - t0;
      return { frames, ms, fps: frames / (ms / 1000), capped };
    },

    // Where the view is on the page, in CSS pixels, for the runner's screenshot.
    canvasRect() {
      const r = adapter.canvasRect ? adapter.canvasRect()
        : document.getElementById('stage').getBoundingClientRect();
      return { x: r.left + window.scrollX, y: r.top + window.scrollY, width: r.width, height: r.height };
    },

    // Bytes the viewer itself reports (our wasm memory), and the JS heap as the page sees it.
    memory() {
      const m = performance.memory;
      return { viewerBytes: adapter.memoryBytes ? adapter.memoryBytes() : null,
               jsHeapUsed: m ? m.usedJSHeapSize : null };
    },
  };
  window.bench = bench;
  return bench;
}

export { nextAnimationFrame };
