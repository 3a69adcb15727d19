#version 300 es
// Fog (GLSL ES 3.00): diffuse surface fading linearly into a fog colour with eye distance.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 baseColor;
uniform vec3 fogColor;
uniform float fogStart;
uniform float fogEnd;
uniform vec3 lightPosition;

void main() {
  float nl = max(dot(normalize(vNormal), normalize(lightPosition - vPosition)), 0.0);
  vec3 lit = baseColor * (0.2 + 0.8 * nl);
  float fog = clamp((fogEnd - length(vPosition)) / (fogEnd - fogStart), 0.0, 1.0);
  fragColor = vec4(mix(fogColor, lit, fog), 1.0);
}
