#version 300 es
// Phong plastic (GLSL ES 3.00): white Blinn-Phong highlight over a diffuse colour.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 diffuseColor;
uniform vec3 specularColor;
uniform float shininess;
uniform float ambient;
uniform vec3 lightPosition;

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(lightPosition - vPosition);
  vec3 V = normalize(-vPosition);
  vec3 H = normalize(L + V);
  float nl = max(dot(N, L), 0.0);
  float spec = nl > 0.0 ? pow(max(dot(N, H), 0.0), shininess) : 0.0;
  fragColor = vec4(diffuseColor * (ambient + nl) + specularColor * spec, 1.0);
}
