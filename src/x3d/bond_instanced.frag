#version 300 es
// Bond shader, fragment stage (GLSL ES 3.00): the atom shader's Blinn-Phong (the SLC's
// conversion of shaders/atom/atom_frag.cg, eye space, viewer at the origin) with two base
// colours: baseColorA on the cylinder's half towards atom A (y < 0), baseColorB on atom B's.
precision highp float;
in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
in float v_side;
uniform vec3 lightPosition;
uniform vec3 baseColorA;
uniform vec3 baseColorB;
uniform float Ka;
uniform float Kd;
uniform float Ks;
uniform float phongN;
uniform float transparency;
out vec4 fragColor;

void main() {
  vec3 worldPos = v_TEXCOORD0.xyz;
  vec3 N = normalize(v_TEXCOORD1.xyz);
  vec3 L = normalize(lightPosition - worldPos);
  vec3 V = normalize(-worldPos);
  vec3 H = normalize(L + V);
  vec3 baseColor = v_side < 0.0 ? baseColorA : baseColorB;
  float diffuse = max(dot(N, L), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), phongN) : 0.0;
  vec3 color = baseColor * (Ka + Kd * diffuse) + Ks * specular;
  fragColor = vec4(color, 1.0 - transparency);
}
