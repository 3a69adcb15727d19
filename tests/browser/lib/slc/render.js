// Compiles, links and draws GLSL ES 3.00 programs in WebGL2 on a UV sphere and the Utah teapot,
// with a fixed camera, the X_ITE x3d_ uniforms and attributes, the manifest's uniform defaults
// and procedural textures, and reads every image back with readPixels (RGBA8, no blending).
import { uvSphere, utahTeapot } from './meshes.js';

export const CLEAR = [0.1, 0.1, 0.12, 1.0];

// Column-major 4x4 helpers.
function multiply(a, b) {
  const r = new Array(16).fill(0);
  for (let c = 0; c < 4; c++)
    for (let row = 0; row < 4; row++)
      for (let k = 0; k < 4; k++) r[c * 4 + row] += a[k * 4 + row] * b[c * 4 + k];
  return r;
}
function perspective(fovY, aspect, near, far) {
  const f = 1 / Math.tan(fovY / 2), nf = 1 / (near - far);
  return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) * nf, -1, 0, 0, 2 * far * near * nf, 0];
}
function translation(x, y, z) { return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1]; }
function rotationX(a) {
  const c = Math.cos(a), s = Math.sin(a);
  return [1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1];
}
function rotationY(a) {
  const c = Math.cos(a), s = Math.sin(a);
  return [c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1];
}
// Inverse transpose of the upper 3x3, column-major.
function normalMatrix(m) {
  const a = [m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]];
  const [a00, a01, a02, a10, a11, a12, a20, a21, a22] = a;
  const b01 = a22 * a11 - a12 * a21, b11 = -a22 * a10 + a12 * a20, b21 = a21 * a10 - a11 * a20;
  const det = a00 * b01 + a01 * b11 + a02 * b21;
  const inv = [b01, -a22 * a01 + a02 * a21, a12 * a01 - a02 * a11,
               b11, a22 * a00 - a02 * a20, -a12 * a00 + a02 * a10,
               b21, -a21 * a00 + a01 * a20, a11 * a00 - a01 * a10].map((x) => x / det);
  return [inv[0], inv[3], inv[6], inv[1], inv[4], inv[7], inv[2], inv[5], inv[8]];
}

// A fixed view: the object turned 30 degrees about Y and tipped 20 degrees towards the camera,
// 6 units in front of it, a 40 degree field of view.
export const MODEL_VIEW = multiply(translation(0, 0, -6), multiply(rotationX(0.35), rotationY(0.52)));
export const PROJECTION = perspective(40 * Math.PI / 180, 1, 0.5, 20);

// Procedural textures, the same bytes for every version of a program.
function checkerTexture(gl) {
  const n = 64, data = new Uint8Array(n * n * 4);
  for (let y = 0; y < n; y++)
    for (let x = 0; x < n; x++) {
      const o = (y * n + x) * 4, on = ((x >> 3) ^ (y >> 3)) & 1;
      data[o] = on ? 230 : 40; data[o + 1] = (x * 4) & 255; data[o + 2] = (y * 4) & 255; data[o + 3] = 255;
    }
  const t = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, n, n, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  return t;
}
// Each face a different hue with a gradient, so a wrong reflection vector shows.
function cubeTexture(gl) {
  const n = 32, t = gl.createTexture();
  const hues = [[255, 60, 60], [60, 255, 60], [60, 60, 255], [255, 255, 60], [60, 255, 255], [255, 60, 255]];
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, t);
  for (let f = 0; f < 6; f++) {
    const data = new Uint8Array(n * n * 4);
    for (let y = 0; y < n; y++)
      for (let x = 0; x < n; x++) {
        const o = (y * n + x) * 4, k = 0.4 + 0.6 * (x + y) / (2 * n);
        data[o] = hues[f][0] * k; data[o + 1] = hues[f][1] * k; data[o + 2] = hues[f][2] * k; data[o + 3] = 255;
      }
    gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA8, n, n, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
  }
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return t;
}

function compile(gl, type, source) {
  const s = gl.createShader(type);
  gl.shaderSource(s, source);
  gl.compileShader(s);
  const ok = gl.getShaderParameter(s, gl.COMPILE_STATUS);
  return { shader: s, ok, log: gl.getShaderInfoLog(s) || '' };
}

function uploadMesh(gl, mesh) {
  const buffer = (target, data) => {
    const b = gl.createBuffer();
    gl.bindBuffer(target, b);
    gl.bufferData(target, data, gl.STATIC_DRAW);
    return b;
  };
  return {
    position: buffer(gl.ARRAY_BUFFER, new Float32Array(mesh.position)),
    normal: buffer(gl.ARRAY_BUFFER, new Float32Array(mesh.normal)),
    texcoord: buffer(gl.ARRAY_BUFFER, new Float32Array(mesh.texcoord)),
    index: buffer(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(mesh.index)),
    count: mesh.index.length,
  };
}

function toBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

function setUniform(gl, loc, type, value) {
  const v = Array.isArray(value) ? value : [value];
  switch (type) {
    case 'float': gl.uniform1f(loc, v[0]); break;
    case 'vec2': gl.uniform2fv(loc, v); break;
    case 'vec3': gl.uniform3fv(loc, v); break;
    case 'vec4': gl.uniform4fv(loc, v); break;
    case 'int': case 'bool': gl.uniform1i(loc, Number(v[0])); break;
    default: throw new Error(`uniform type ${type} not handled by the test page`);
  }
}

// programs: [{id, vertex, fragment, uniforms: manifest uniforms}]. Returns, per program,
// {id, ok, log, missing: uniforms the program does not have, images: {sphere, teapot} (base64 RGBA)}.
export function renderPrograms(programs, size = 128) {
  const canvas = document.getElementById('gl');
  canvas.width = size; canvas.height = size;
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2 context');
  const fbo = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  const color = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, color);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA8, size, size);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, color);
  const depth = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, size, size);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
  gl.viewport(0, 0, size, size);
  gl.enable(gl.DEPTH_TEST);
  gl.disable(gl.BLEND);
  gl.disable(gl.CULL_FACE);

  const meshes = { sphere: uploadMesh(gl, uvSphere()), teapot: uploadMesh(gl, utahTeapot()) };
  const textures = { sampler2D: checkerTexture(gl), samplerCube: cubeTexture(gl) };
  const normal3 = normalMatrix(MODEL_VIEW);
  const pixels = new Uint8Array(size * size * 4);
  const results = [];

  for (const p of programs) {
    const vs = compile(gl, gl.VERTEX_SHADER, p.vertex);
    const fs = compile(gl, gl.FRAGMENT_SHADER, p.fragment);
    const result = { id: p.id, ok: false, log: '', missing: [], images: {} };
    results.push(result);
    if (!vs.ok || !fs.ok) {
      result.log = `vertex: ${vs.ok ? 'ok' : vs.log}\nfragment: ${fs.ok ? 'ok' : fs.log}`;
      continue;
    }
    const prog = gl.createProgram();
    gl.attachShader(prog, vs.shader);
    gl.attachShader(prog, fs.shader);
    gl.linkProgram(prog);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) {
      result.log = `link: ${gl.getProgramInfoLog(prog)}`;
      continue;
    }
    result.ok = true;
    gl.useProgram(prog);
    const u = (name) => gl.getUniformLocation(prog, name);
    gl.uniformMatrix4fv(u('x3d_ModelViewMatrix'), false, MODEL_VIEW);
    gl.uniformMatrix4fv(u('x3d_ProjectionMatrix'), false, PROJECTION);
    gl.uniformMatrix3fv(u('x3d_NormalMatrix'), false, normal3);
    let unit = 0;
    for (const uniform of p.uniforms) {
      const loc = u(uniform.name);
      if (loc === null) { result.missing.push(uniform.name); continue; }
      if (uniform.type === 'sampler2D' || uniform.type === 'samplerCube') {
        gl.activeTexture(gl.TEXTURE0 + unit);
        gl.bindTexture(uniform.type === 'sampler2D' ? gl.TEXTURE_2D : gl.TEXTURE_CUBE_MAP,
                       textures[uniform.type]);
        gl.uniform1i(loc, unit++);
      } else {
        setUniform(gl, loc, uniform.type, uniform.default);
      }
    }
    const attributes = [['x3d_Vertex', 'position', 3], ['x3d_Normal', 'normal', 3],
                        ['x3d_TexCoord0', 'texcoord', 2]];
    for (const [meshName, mesh] of Object.entries(meshes)) {
      const vao = gl.createVertexArray();
      gl.bindVertexArray(vao);
      for (const [name, key, n] of attributes) {
        const loc = gl.getAttribLocation(prog, name);
        if (loc < 0) continue;
        gl.bindBuffer(gl.ARRAY_BUFFER, mesh[key]);
        gl.enableVertexAttribArray(loc);
        gl.vertexAttribPointer(loc, n, gl.FLOAT, false, 0, 0);
      }
      const colorLoc = gl.getAttribLocation(prog, 'x3d_Color');
      if (colorLoc >= 0) gl.vertexAttrib4f(colorLoc, 1, 1, 1, 1);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, mesh.index);
      gl.clearColor(...CLEAR);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_INT, 0);
      gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      result.images[meshName] = toBase64(pixels);
      gl.bindVertexArray(null);
      gl.deleteVertexArray(vao);
    }
    const err = gl.getError();
    if (err !== gl.NO_ERROR) { result.ok = false; result.log = `WebGL error 0x${err.toString(16)}`; }
    gl.deleteProgram(prog);
  }
  return results;
}
