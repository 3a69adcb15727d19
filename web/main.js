// The page's glue: load the wasm core and let it draw into the canvas.
import createShaderX3D from './shaderx3d.js';

const status = document.getElementById('status');

async function start() {
  const core = await createShaderX3D();
  const preview = new core.Preview('#view');
  if (!preview.ok()) throw new Error(preview.error());
  let angle = 0;
  const frame = () => {
    preview.draw(angle);
    angle += 0.01;
    requestAnimationFrame(frame);
  };
  preview.draw(angle);
  window.shaderx3d = { core, ready: true, version: core.version() };
  status.textContent = `Core ${core.version()} running (WebGL2).`;
  requestAnimationFrame(frame);
}

start().catch((error) => {
  status.textContent = `Error: ${error.message}`;
  window.shaderx3d = { ready: false, error: String(error.message || error) };
  console.error(error);
});
