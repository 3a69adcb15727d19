#version 300 es
// Environment map (GLSL ES 3.00): cube-map reflection blended over a base colour.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 baseColor;
uniform float reflectivity;
uniform samplerCube environment;

void main() {
  vec3 N = normalize(vNormal);
  vec3 R = reflect(normalize(vPosition), N);
  vec3 env = texture(environment, R).rgb;
  fragColor = vec4(mix(baseColor, env, reflectivity), 1.0);
}
