#version 300 es
// Atom shader, fragment stage (GLSL ES 3.00).
// Blinn-Phong: ambient Ka and diffuse Kd scale the element's baseColor, the specular
// highlight (Ks, exponent phongN) is white, transparency is 1 - alpha.
precision highp float;

uniform vec3 baseColor;
uniform float Ka;
uniform float Kd;
uniform float Ks;
uniform float phongN;
uniform float transparency;
uniform vec3 lightPosition;  // eye space

in vec3 vPosition;
in vec3 vNormal;

out vec4 fragColor;

void main() {
  vec3 N = normalize(vNormal);
  vec3 L = normalize(lightPosition - vPosition);
  vec3 V = normalize(-vPosition);  // the eye sits at the origin of eye space
  vec3 H = normalize(L + V);
  float diffuse = max(dot(N, L), 0.0);
  // No highlight on the side facing away from the light.
  float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), phongN) : 0.0;
  vec3 color = baseColor * (Ka + Kd * diffuse) + vec3(Ks * specular);
  fragColor = vec4(color, 1.0 - transparency);
}
