shaderx3d_part(sx3d_render sx3d_x3d sx3d_slc sx3d_chem sx3d_base)
