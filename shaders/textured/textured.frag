#version 300 es
// Textured (GLSL ES 3.00): an image texture modulated by diffuse light.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform sampler2D diffuseTexture;
uniform float ambient;
uniform vec3 lightPosition;

void main() {
  vec4 texel = texture(diffuseTexture, vTexCoord);
  float nl = max(dot(normalize(vNormal), normalize(lightPosition - vPosition)), 0.0);
  fragColor = vec4(texel.rgb * (ambient + (1.0 - ambient) * nl), texel.a);
}
