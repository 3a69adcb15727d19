#version 300 es
// Shared vertex stage of the library (GLSL ES 3.00, X_ITE names): eye-space position and
// normal for lighting, the texture coordinate, and the object-space position for solid
// (procedural) textures.
precision highp float;

uniform mat4 x3d_ModelViewMatrix;
uniform mat4 x3d_ProjectionMatrix;
uniform mat3 x3d_NormalMatrix;

in vec4 x3d_Vertex;
in vec3 x3d_Normal;
in vec4 x3d_TexCoord0;

out vec3 vPosition;
out vec3 vNormal;
out vec2 vTexCoord;
out vec3 vObjectPos;

void main() {
  vec4 eye = x3d_ModelViewMatrix * x3d_Vertex;
  vPosition = eye.xyz;
  vNormal = x3d_NormalMatrix * x3d_Normal;
  vTexCoord = x3d_TexCoord0.st;
  vObjectPos = x3d_Vertex.xyz;
  gl_Position = x3d_ProjectionMatrix * eye;
}
