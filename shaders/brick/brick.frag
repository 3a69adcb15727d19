#version 300 es
// Brick (GLSL ES 3.00): the Orange Book brick pattern on the object's xy plane.
precision highp float;

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexCoord;
in vec3 vObjectPos;

out vec4 fragColor;

uniform vec3 brickColor;
uniform vec3 mortarColor;
uniform vec2 brickSize;
uniform vec2 brickPct;
uniform vec3 lightPosition;

void main() {
  vec2 position = vObjectPos.xy / brickSize;
  // every other row is offset by half a brick
  if (fract(position.y * 0.5) > 0.5) position.x += 0.5;
  position = fract(position);
  vec2 useBrick = step(position, brickPct);
  vec3 color = mix(mortarColor, brickColor, useBrick.x * useBrick.y);
  float nl = max(dot(normalize(vNormal), normalize(lightPosition - vPosition)), 0.0);
  fragColor = vec4(color * (0.3 + 0.7 * nl), 1.0);
}
