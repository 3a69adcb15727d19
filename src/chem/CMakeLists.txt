shaderx3d_part(sx3d_chem sx3d_base tinyxml2)
