#version 300 es
// Toon (GLSL ES 3.00): diffuse light quantised into bands, a hard highlight and a dark silhouette.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 baseColor;
uniform float bands;
uniform float outline;
uniform vec3 lightPosition;

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(lightPosition - vPosition);
  vec3 V = normalize(-vPosition);
  float nl = max(dot(N, L), 0.0);
  float level = floor(nl * bands + 0.5) / bands;
  float highlight = step(0.95, max(dot(N, normalize(L + V)), 0.0));
  vec3 color = baseColor * (0.3 + 0.7 * level) + vec3(highlight);
  if (dot(N, V) < outline) color = vec3(0.0);
  fragColor = vec4(color, 1.0);
}
