// The page of tests/browser/slc_meaning.test.js: converts each case's shaders with the
// WebAssembly core (slcConvertProgram, src/wasm/slc_wasm.cpp), draws the converted program and
// its reference into a W x H RGBA32F framebuffer (a full-screen quad, or a strip drawn from
// gl_VertexID), and reads both back with readPixels. The node side compares.
import createShaderX3D from './shaderx3d.js';

let core;
const modulePromise = createShaderX3D().then((m) => { core = m; window.meaningReady = true; });

// The texture every sampler2D reads: 4 x 3 texels, each a different colour, NEAREST, REPEAT.
// Texel (x, y) = (x / 4 + 0.1, y / 3 + 0.05, (x + 4 y) / 16, 1 - x / 8), as bytes.
export const TEX_W = 4, TEX_H = 3;
function texture(gl) {
  const data = new Uint8Array(TEX_W * TEX_H * 4);
  for (let y = 0; y < TEX_H; y++)
    for (let x = 0; x < TEX_W; x++) {
      const o = (y * TEX_W + x) * 4;
      data[o] = Math.round((x / 4 + 0.1) * 255); data[o + 1] = Math.round((y / 3 + 0.05) * 255);
      data[o + 2] = Math.round((x + 4 * y) / 16 * 255); data[o + 3] = Math.round((1 - x / 8) * 255);
    }
  const t = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, t);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, TEX_W, TEX_H, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
  return t;
}

// samplerCube (unit 1): one texel a face, face f = +X, -X, +Y, -Y, +Z, -Z has the colour
// FACES[f]. sampler2DArray (unit 2): 1 x 1 texels, layer k has LAYERS[k].
export const FACES = [[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255],
                      [255, 255, 0, 255], [0, 255, 255, 255], [255, 0, 255, 255]];
export const LAYERS = [[51, 102, 153, 255], [204, 153, 102, 51], [255, 255, 255, 0]];
function moreTextures(gl) {
  gl.activeTexture(gl.TEXTURE1);
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, gl.createTexture());
  for (let f = 0; f < 6; f++)
    gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl.RGBA8, 1, 1, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                  new Uint8Array(FACES[f]));
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.activeTexture(gl.TEXTURE2);
  gl.bindTexture(gl.TEXTURE_2D_ARRAY, gl.createTexture());
  gl.texImage3D(gl.TEXTURE_2D_ARRAY, 0, gl.RGBA8, 1, 1, LAYERS.length, 0, gl.RGBA, gl.UNSIGNED_BYTE,
                new Uint8Array(LAYERS.flat()));
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D_ARRAY, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.activeTexture(gl.TEXTURE0);
}

function compile(gl, type, text) {
  const s = gl.createShader(type);
  gl.shaderSource(s, text);
  gl.compileShader(s);
  const log = gl.getShaderParameter(s, gl.COMPILE_STATUS) ? '' : gl.getShaderInfoLog(s) || 'compile failed';
  return { s, log };
}
function link(gl, vs, fs) {
  const v = compile(gl, gl.VERTEX_SHADER, vs), f = compile(gl, gl.FRAGMENT_SHADER, fs);
  if (v.log || f.log) return { log: `vertex: ${v.log}\nfragment: ${f.log}` };
  const p = gl.createProgram();
  gl.attachShader(p, v.s); gl.attachShader(p, f.s);
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) return { log: gl.getProgramInfoLog(p) || 'link failed' };
  return { program: p, log: '' };
}

// Attribute names the converted and reference programs may have, and what feeds them.
const POSITION_NAMES = ['x3d_Vertex', 'position'];
const TEXCOORD_NAMES = ['x3d_TexCoord0', 'x3d_MultiTexCoord0', 'texcoord'];

// A uniform's value: uniforms[name]; NAME_rowK is row K of the matrix uniforms[NAME] (the
// references read HLSL/Cg matrices row by row); x3d_Viewport, x3d_ModelViewMatrix and
// x3d_ProjectionMatrix default to the whole framebuffer and the identity.
function uniformValue(uniforms, name, w, h) {
  if (name in uniforms) return uniforms[name];
  const m = name.match(/^(.*)_row(\d)$/);
  if (m && Array.isArray(uniforms[m[1]]?.[0])) return uniforms[m[1]][+m[2]];
  if (name === 'x3d_Viewport') return [0, 0, w, h];
  if (name === 'x3d_ModelViewMatrix' || name === 'x3d_ProjectionMatrix')
    return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  return undefined;
}
// Matrices are given as rows (the mathematical matrix, HLSL's m[row]) and uploaded column-major,
// transpose false: GLSL's m[c][r] is the row-r, column-c element.
function columnMajor(rows) {
  const out = [];
  for (let c = 0; c < rows[0].length; c++) for (let r = 0; r < rows.length; r++) out.push(rows[r][c]);
  return out;
}

function setUniforms(gl, program, uniforms, w, h) {
  const unset = [];
  const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
  for (let i = 0; i < n; i++) {
    const info = gl.getActiveUniform(program, i), name = info.name.replace(/\[0\]$/, '');
    const loc = gl.getUniformLocation(program, info.name);
    if (info.type === gl.SAMPLER_2D) { gl.uniform1i(loc, 0); continue; }
    if (info.type === gl.SAMPLER_CUBE) { gl.uniform1i(loc, 1); continue; }
    if (info.type === gl.SAMPLER_2D_ARRAY) { gl.uniform1i(loc, 2); continue; }
    const v = uniformValue(uniforms, name, w, h);
    if (v === undefined) { unset.push(name); continue; }
    const flat = [v].flat(2);
    switch (info.type) {
      case gl.FLOAT: gl.uniform1fv(loc, flat); break;
      case gl.FLOAT_VEC2: gl.uniform2fv(loc, flat); break;
      case gl.FLOAT_VEC3: gl.uniform3fv(loc, flat); break;
      case gl.FLOAT_VEC4: gl.uniform4fv(loc, flat); break;
      case gl.INT: case gl.BOOL: gl.uniform1iv(loc, flat); break;
      case gl.INT_VEC2: gl.uniform2iv(loc, flat); break;
      case gl.INT_VEC3: gl.uniform3iv(loc, flat); break;
      case gl.INT_VEC4: gl.uniform4iv(loc, flat); break;
      case gl.UNSIGNED_INT: gl.uniform1uiv(loc, flat); break;
      case gl.UNSIGNED_INT_VEC2: gl.uniform2uiv(loc, flat); break;
      case gl.FLOAT_MAT2: gl.uniformMatrix2fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT3: gl.uniformMatrix3fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT4: gl.uniformMatrix4fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT2x3: gl.uniformMatrix2x3fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT2x4: gl.uniformMatrix2x4fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT3x2: gl.uniformMatrix3x2fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT3x4: gl.uniformMatrix3x4fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT4x2: gl.uniformMatrix4x2fv(loc, false, columnMajor(v)); break;
      case gl.FLOAT_MAT4x3: gl.uniformMatrix4x3fv(loc, false, columnMajor(v)); break;
      default: unset.push(`${name} (type 0x${info.type.toString(16)})`);
    }
  }
  return unset;
}

// Draws one program; returns {log, unset, pixels} (pixels: W*H*4 floats, bottom row first).
function draw(gl, vs, fs, c, w, h) {
  const l = link(gl, vs, fs);
  if (!l.program) return { log: l.log };
  const p = l.program;
  gl.useProgram(p);
  gl.clearColor(0, 0, 0, 0);
  gl.clear(gl.COLOR_BUFFER_BIT);
  const unset = setUniforms(gl, p, c.uniforms || {}, w, h);
  const buffers = [];
  const na = gl.getProgramParameter(p, gl.ACTIVE_ATTRIBUTES);
  for (let i = 0; i < na; i++) {
    const a = gl.getActiveAttrib(p, i), loc = gl.getAttribLocation(p, a.name);
    if (a.name.startsWith('gl_')) continue;
    let data;
    const quad = [[-1, -1], [1, -1], [1, 1], [-1, -1], [1, 1], [-1, 1]];
    if (POSITION_NAMES.includes(a.name)) data = quad.flatMap(([x, y]) => [x, y, 0, 1]);
    else if (TEXCOORD_NAMES.includes(a.name)) data = quad.flatMap(([x, y]) => [(x + 1) / 2, (y + 1) / 2, 0, 1]);
    else { unset.push(`attribute ${a.name}`); continue; }
    const b = gl.createBuffer();
    buffers.push(b);
    gl.bindBuffer(gl.ARRAY_BUFFER, b);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(data), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, 4, gl.FLOAT, false, 0, 0);
  }
  if (c.draw === 'ids') gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, 2);
  else gl.drawArrays(gl.TRIANGLES, 0, 6);
  for (let i = 0; i < 16; i++) gl.disableVertexAttribArray(i);
  for (const b of buffers) gl.deleteBuffer(b);
  const pixels = new Float32Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, pixels);
  gl.deleteProgram(p);
  return { log: '', unset, pixels: Array.from(pixels) };
}

// cases: [{id, from, vs, fs, vsEntry, fsEntry, ref: {vs, fs}, uniforms, draw, mutants}].
// Returns [{id, conversion: {ok, error, vertex, fragment, diagnostics}, converted, reference,
// mutants: [{what, applied, result}]}] with each draw's {log, unset, pixels}.
export async function runCases(cases, w, h) {
  await modulePromise;
  const canvas = document.getElementById('gl');
  canvas.width = w; canvas.height = h;
  const gl = canvas.getContext('webgl2', { antialias: false });
  if (!gl) throw new Error('no WebGL2');
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('no EXT_color_buffer_float');
  const fb = gl.createFramebuffer(), rb = gl.createRenderbuffer();
  gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, w, h);
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, rb);
  gl.viewport(0, 0, w, h);
  gl.disable(gl.DEPTH_TEST);
  gl.disable(gl.BLEND);
  gl.activeTexture(gl.TEXTURE0);
  moreTextures(gl);
  texture(gl);
  gl.bindVertexArray(gl.createVertexArray());
  const results = [];
  for (const c of cases) {
    const r = core.slcConvertProgram(c.vs, c.fs, c.from, 'glsl-es-300', c.vsEntry || '', c.fsEntry || '');
    const conversion = {
      ok: r.ok, error: r.error || r.vertex?.error || r.fragment?.error,
      vertex: r.vertex?.code, fragment: r.fragment?.code,
      diagnostics: [...(r.vertex?.diagnostics || []), ...(r.fragment?.diagnostics || [])],
    };
    const out = { id: c.id, conversion, mutants: [] };
    out.reference = draw(gl, c.ref.vs, c.ref.fs, c, w, h);
    if (r.ok) {
      out.converted = draw(gl, conversion.vertex, conversion.fragment, c, w, h);
      for (const m of c.mutants || []) {
        const stage = m.stage || 'fragment', text = conversion[stage];
        const changed = text.replace(new RegExp(m.find, 'g'), m.replace);
        const mutant = { what: m.what, applied: changed !== text };
        if (mutant.applied)
          mutant.result = draw(gl, stage === 'vertex' ? changed : conversion.vertex,
                               stage === 'fragment' ? changed : conversion.fragment, c, w, h);
        out.mutants.push(mutant);
      }
    }
    results.push(out);
  }
  return results;
}
