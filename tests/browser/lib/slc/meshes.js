// The two test meshes, as flat arrays: positions (xyz), normals (xyz), texcoords (uv), indices.
import { TEAPOT_POINTS, TEAPOT_PATCHES } from './teapot_data.js';

// UV sphere of radius r; u runs around the equator, v from the south to the north pole.
export function uvSphere(r = 1.5, slices = 48, stacks = 24) {
  const position = [], normal = [], texcoord = [], index = [];
  for (let j = 0; j <= stacks; j++) {
    const v = j / stacks, theta = Math.PI * (v - 0.5);
    for (let i = 0; i <= slices; i++) {
      const u = i / slices, phi = 2 * Math.PI * u;
      const n = [Math.cos(theta) * Math.cos(phi), Math.sin(theta), -Math.cos(theta) * Math.sin(phi)];
      position.push(r * n[0], r * n[1], r * n[2]);
      normal.push(...n);
      texcoord.push(u, v);
    }
  }
  for (let j = 0; j < stacks; j++) {
    for (let i = 0; i < slices; i++) {
      const a = j * (slices + 1) + i, b = a + slices + 1;
      index.push(a, a + 1, b + 1, a, b + 1, b);
    }
  }
  return { position, normal, texcoord, index };
}

const bernstein = (t) => { const s = 1 - t; return [s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t]; };
const bernsteinDerivative = (t) => {
  const s = 1 - t;
  return [-3 * s * s, 3 * s * s - 6 * s * t, 6 * s * t - 3 * t * t, 3 * t * t];
};

// Tessellates the 32 bicubic patches, `seg` quads per patch side, and turns the result Y up,
// centred on the origin and scaled by `scale` (so object-space solid textures see a unit-size
// object, as on the sphere). Normals are the exact patch normals; at the degenerate poles of the
// lid and the base (four equal control points) the parameter is nudged off the cusp.
export function utahTeapot(seg = 10, scale = 0.6) {
  const position = [], normal = [], texcoord = [], index = [];
  const centreZ = 1.575;
  for (let p = 0; p < TEAPOT_PATCHES.length / 16; p++) {
    const cp = [];
    for (let k = 0; k < 16; k++) {
      const q = TEAPOT_PATCHES[p * 16 + k] * 3;
      cp.push([TEAPOT_POINTS[q], TEAPOT_POINTS[q + 1], TEAPOT_POINTS[q + 2]]);
    }
    const base = position.length / 3;
    for (let j = 0; j <= seg; j++) {
      for (let i = 0; i <= seg; i++) {
        const u = i / seg, v = j / seg;
        const uu = Math.min(Math.max(u, 1e-4), 1 - 1e-4), vv = Math.min(Math.max(v, 1e-4), 1 - 1e-4);
        const bu = bernstein(u), bv = bernstein(v);
        const du = bernsteinDerivative(uu), dv = bernsteinDerivative(vv);
        const bu2 = bernstein(uu), bv2 = bernstein(vv);
        const pt = [0, 0, 0], tu = [0, 0, 0], tv = [0, 0, 0];
        for (let a = 0; a < 4; a++) {
          for (let b = 0; b < 4; b++) {
            const c = cp[a * 4 + b];
            for (let k = 0; k < 3; k++) {
              pt[k] += bv[a] * bu[b] * c[k];
              tu[k] += bv2[a] * du[b] * c[k];
              tv[k] += dv[a] * bu2[b] * c[k];
            }
          }
        }
        // Rows of a patch run along v, columns along u; u x v points out of the teapot.
        let n = [tu[1] * tv[2] - tu[2] * tv[1], tu[2] * tv[0] - tu[0] * tv[2],
                 tu[0] * tv[1] - tu[1] * tv[0]];
        const len = Math.hypot(n[0], n[1], n[2]) || 1;
        n = n.map((x) => x / len);
        // Z up -> Y up: (x, y, z) -> (x, z, -y).
        position.push(scale * pt[0], scale * (pt[2] - centreZ), -scale * pt[1]);
        normal.push(n[0], n[2], -n[1]);
        texcoord.push(u, v);
      }
    }
    for (let j = 0; j < seg; j++) {
      for (let i = 0; i < seg; i++) {
        const a = base + j * (seg + 1) + i, b = a + seg + 1;
        index.push(a, a + 1, b + 1, a, b + 1, b);
      }
    }
  }
  return { position, normal, texcoord, index };
}
