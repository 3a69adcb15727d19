#version 300 es
// Bond shader, vertex stage for the instanced profile's bond InstancedShapes (GLSL ES 3.00):
// atom_instanced.vert (X_ITE's per-instance x3d_InstanceMatrix, the normal matrix derived
// here) plus the cylinder's own y coordinate, which the fragment stage colours by: the
// cylinder (height 1) runs from atom A at y = -0.5 to atom B at y = +0.5.
in vec4 x3d_Vertex;
in vec3 x3d_Normal;
in mat4 x3d_InstanceMatrix;
uniform mat4 x3d_ModelViewMatrix;
uniform mat4 x3d_ProjectionMatrix;
uniform mat3 x3d_NormalMatrix;
out vec4 v_TEXCOORD0;  // eye-space position
out vec4 v_TEXCOORD1;  // eye-space normal, not normalised
out float v_side;      // the cylinder's y: < 0 on atom A's half, > 0 on atom B's

void main() {
  vec4 eye = x3d_ModelViewMatrix * (x3d_InstanceMatrix * x3d_Vertex);
  // Bond instances scale non-uniformly (length along y): normals take the inverse transpose.
  mat3 instance_normal = transpose(inverse(mat3(x3d_InstanceMatrix)));
  v_TEXCOORD0 = vec4(eye.xyz, 1.0);
  v_TEXCOORD1 = vec4(x3d_NormalMatrix * (instance_normal * x3d_Normal), 1.0);
  v_side = x3d_Vertex.y;
  gl_Position = x3d_ProjectionMatrix * eye;
}
