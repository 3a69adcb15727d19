#version 300 es
// Atom shader, vertex stage (GLSL ES 3.00, X_ITE names).
// Per-pixel Blinn-Phong for one chemical element: lighting happens in eye space,
// so this stage hands the fragment stage the eye-space position and normal.
precision highp float;

uniform mat4 x3d_ModelViewMatrix;
uniform mat4 x3d_ProjectionMatrix;
uniform mat3 x3d_NormalMatrix;

in vec4 x3d_Vertex;
in vec3 x3d_Normal;

out vec3 vPosition;  // eye space
out vec3 vNormal;    // eye space, not normalised (interpolation would undo it)

void main() {
  vec4 eye = x3d_ModelViewMatrix * x3d_Vertex;
  vPosition = eye.xyz;
  vNormal = x3d_NormalMatrix * x3d_Normal;
  gl_Position = x3d_ProjectionMatrix * eye;
}
