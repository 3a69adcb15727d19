#version 300 es
// Transparent glass (GLSL ES 3.00): Fresnel-weighted opacity: edges opaque, facing parts see-through.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 baseColor;
uniform float opacity;
uniform float fresnelPower;
uniform vec3 lightPosition;

void main() {
  vec3 N = normalize(vNormal);
  vec3 V = normalize(-vPosition);
  vec3 L = normalize(lightPosition - vPosition);
  float fresnel = pow(1.0 - abs(dot(N, V)), fresnelPower);
  float spec = pow(max(dot(N, normalize(L + V)), 0.0), 60.0);
  float alpha = clamp(opacity + fresnel + spec, 0.0, 1.0);
  fragColor = vec4(baseColor * (0.4 + 0.6 * max(dot(N, L), 0.0)) + vec3(spec), alpha);
}
