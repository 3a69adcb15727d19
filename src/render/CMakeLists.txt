shaderx3d_part(sx3d_render sx3d_x3d)
