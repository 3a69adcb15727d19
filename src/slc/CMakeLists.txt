shaderx3d_part(sx3d_slc sx3d_base tinyxml2)
