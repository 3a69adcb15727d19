#version 300 es
// Noise bump (GLSL ES 3.00): normal perturbed by a value-noise gradient (hash noise, no textures).
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 baseColor;
uniform float bumpScale;
uniform float bumpFrequency;
uniform vec3 lightPosition;

float hash(vec3 p) {
  return fract(sin(dot(p, vec3(12.9898, 78.233, 37.719))) * 43758.5453);
}

// trilinear value noise
float noise(vec3 p) {
  vec3 i = floor(p);
  vec3 f = fract(p);
  f = f * f * (3.0 - 2.0 * f);
  float a = mix(hash(i), hash(i + vec3(1.0, 0.0, 0.0)), f.x);
  float b = mix(hash(i + vec3(0.0, 1.0, 0.0)), hash(i + vec3(1.0, 1.0, 0.0)), f.x);
  float c = mix(hash(i + vec3(0.0, 0.0, 1.0)), hash(i + vec3(1.0, 0.0, 1.0)), f.x);
  float d = mix(hash(i + vec3(0.0, 1.0, 1.0)), hash(i + vec3(1.0, 1.0, 1.0)), f.x);
  return mix(mix(a, b, f.y), mix(c, d, f.y), f.z);
}

void main() {
  vec3 p = vObjectPos * bumpFrequency;
  float e = 0.05;
  float n0 = noise(p);
  vec3 grad = vec3(noise(p + vec3(e, 0.0, 0.0)), noise(p + vec3(0.0, e, 0.0)),
                   noise(p + vec3(0.0, 0.0, e))) - n0;
  vec3 N = normalize(normalize(vNormal) - bumpScale * grad / e * 0.1);
  vec3 L = normalize(lightPosition - vPosition);
  vec3 H = normalize(L - normalize(vPosition));
  float nl = max(dot(N, L), 0.0);
  float spec = pow(max(dot(N, H), 0.0), 30.0) * step(0.0, nl);
  fragColor = vec4(baseColor * (0.2 + 0.8 * nl) + vec3(0.3 * spec), 1.0);
}
