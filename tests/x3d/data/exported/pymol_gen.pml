load caffeine.sdf, caf
hide everything
show sticks
show spheres
set sphere_scale, 0.25
save pymol_caffeine_ballstick.wrl
load 1CRN.pdb, crn
hide everything
show cartoon, crn
disable caf
save pymol_1crn_cartoon.wrl
show sticks, crn and resi 1-10
save pymol_1crn_cartoon_sticks.wrl
hide everything
show surface, crn
save pymol_1crn_surface.wrl
hide everything
show lines, crn
save pymol_1crn_lines.wrl
hide everything
show spheres, crn
save pymol_1crn_spheres.wrl
