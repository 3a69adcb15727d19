#version 300 es
// Metal (GLSL ES 3.00): Cook-Torrance-style microfacet highlight tinted by the metal colour.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 metalColor;
uniform float roughness;
uniform vec3 lightPosition;

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(lightPosition - vPosition);
  vec3 V = normalize(-vPosition);
  vec3 H = normalize(L + V);
  float nl = max(dot(N, L), 0.0);
  float nh = max(dot(N, H), 0.0);
  float nv = max(dot(N, V), 0.001);
  float a2 = roughness * roughness * roughness * roughness;
  float d = nh * nh * (a2 - 1.0) + 1.0;
  float D = a2 / (3.14159265 * d * d);
  vec3 F = metalColor + (1.0 - metalColor) * pow(1.0 - max(dot(H, V), 0.0), 5.0);
  vec3 spec = F * D * nl / (4.0 * nv + 0.001);
  fragColor = vec4(metalColor * 0.1 + spec, 1.0);
}
