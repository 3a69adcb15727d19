#version 300 es
// Atom shader, vertex stage for X_ITE's InstancedShape (GLSL ES 3.00). The same lighting as
// the SLC's conversion of shaders/atom/atom_vert.cg, with X_ITE's per-instance attribute
// x3d_InstanceMatrix (translations, rotations, scales of the instance) applied first. Its
// outputs are the ones the SLC's fragment stage reads (semantics TEXCOORD0 and TEXCOORD1).
in vec4 x3d_Vertex;
in vec3 x3d_Normal;
in mat4 x3d_InstanceMatrix;
uniform mat4 x3d_ModelViewMatrix;
uniform mat4 x3d_ProjectionMatrix;
uniform mat3 x3d_NormalMatrix;
out vec4 v_TEXCOORD0;  // eye-space position
out vec4 v_TEXCOORD1;  // eye-space normal, not normalised

void main() {
  vec4 eye = x3d_ModelViewMatrix * (x3d_InstanceMatrix * x3d_Vertex);
  // Bond instances scale non-uniformly (length along y): normals take the inverse transpose.
  mat3 instance_normal = transpose(inverse(mat3(x3d_InstanceMatrix)));
  v_TEXCOORD0 = vec4(eye.xyz, 1.0);
  v_TEXCOORD1 = vec4(x3d_NormalMatrix * (instance_normal * x3d_Normal), 1.0);
  gl_Position = x3d_ProjectionMatrix * eye;
}
