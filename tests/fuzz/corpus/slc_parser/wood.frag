#version 300 es
// Wood (GLSL ES 3.00): procedural rings around the object's y axis with grain noise from sines.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 lightWood;
uniform vec3 darkWood;
uniform float ringFrequency;
uniform float grain;
uniform vec3 lightPosition;

void main() {
  vec3 p = vObjectPos;
  float wobble = grain * sin(p.y * 11.0 + sin(p.x * 7.0));
  float rings = fract(length(p.xz) * ringFrequency + wobble);
  float t = smoothstep(0.2, 0.8, rings) * (1.0 - smoothstep(0.8, 1.0, rings));
  vec3 wood = mix(darkWood, lightWood, t);
  vec3 N = normalize(vNormal);
  float nl = max(dot(N, normalize(lightPosition - vPosition)), 0.0);
  fragColor = vec4(wood * (0.25 + 0.75 * nl), 1.0);
}
