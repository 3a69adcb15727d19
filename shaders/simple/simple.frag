#version 300 es
// Simple (GLSL ES 3.00): one flat colour, no lighting: the smallest possible shader pair.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 baseColor;

void main() {
  fragColor = vec4(baseColor, 1.0);
}
