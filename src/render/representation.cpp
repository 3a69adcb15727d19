#include "render/representation.h"

#include <algorithm>

#include "chem/edit_history.h"
#include "render/cartoon.h"
#include "render/color_schemes.h"
#include "render/molecular_surface.h"

namespace sx3d::render {

namespace {

// Atoms of the first model's amino acids and nucleotides.
size_t polymer_atoms(const chem::Molecule& mol) {
  size_t n = 0;
  if (mol.models.empty()) return 0;
  const chem::Model& first = mol.models[0];
  for (uint32_t c = first.chain_begin; c < first.chain_end; ++c)
    for (uint32_t k = mol.chains[c].residue_begin; k < mol.chains[c].residue_end; ++k)
      if (chem::is_polymer(mol.residues[k])) n += mol.residues[k].atom_count();
  return n;
}

// Appends b to a, its indices moved past a's vertices.
void append(TriangleMesh& a, TriangleMesh&& b) {
  if (a.vertices.empty()) {
    std::vector<std::string> skipped = std::move(a.skipped);
    a = std::move(b);
    a.skipped.insert(a.skipped.begin(), skipped.begin(), skipped.end());
    return;
  }
  uint32_t base = uint32_t(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  a.indices.reserve(a.indices.size() + b.indices.size());
  for (uint32_t i : b.indices) a.indices.push_back(base + i);
  a.skipped.insert(a.skipped.end(), b.skipped.begin(), b.skipped.end());
}

}  // namespace

Representation build_representation(const chem::Molecule& mol, chem::MeshKind kind,
                                    std::span<const chem::Secondary> ss) {
  Representation r;
  r.kind = kind;
  if (kind == chem::MeshKind::kNone || mol.models.empty()) return r;
  const chem::Model& first = mol.models[0];
  if (kind == chem::MeshKind::kCartoon) {
    r.mesh = build_cartoon(mol, ss, cartoon_detail(mol));
    std::vector<uint8_t> drawn(mol.residues.size(), 0);
    for (const MeshVertex& v : r.mesh.vertices)
      if (v.atom < mol.atoms.size()) drawn[mol.atoms[v.atom].residue] = 1;
    for (size_t k = 0; k < mol.residues.size(); ++k)
      if (drawn[k])
        for (uint32_t a = mol.residues[k].atom_begin; a < mol.residues[k].atom_end; ++a)
          r.mesh_atoms.push_back(a);
    return r;
  }
  // One surface per Chain entry (as Mol* draws one per chain), over the polymer residues of
  // the first model: a chain's later run (its waters) holds no polymer and adds nothing.
  SurfaceOptions options = default_surface_options(polymer_atoms(mol));
  SurfaceScratch scratch;
  std::vector<uint32_t> atoms;
  for (uint32_t c = first.chain_begin; c < first.chain_end; ++c) {
    atoms.clear();
    for (uint32_t k = mol.chains[c].residue_begin; k < mol.chains[c].residue_end; ++k)
      if (chem::is_polymer(mol.residues[k]))
        for (uint32_t a = mol.residues[k].atom_begin; a < mol.residues[k].atom_end; ++a)
          atoms.push_back(a);
    if (atoms.empty()) continue;
    append(r.mesh, build_surface(mol, atoms, options, nullptr, &scratch));
    r.mesh_atoms.insert(r.mesh_atoms.end(), atoms.begin(), atoms.end());
  }
  std::sort(r.mesh_atoms.begin(), r.mesh_atoms.end());
  return r;
}

x3d::MeshShape export_mesh(const chem::Molecule& mol, const Representation& r,
                           std::span<const uint32_t> colors, const ShadingTable& shading,
                           float opacity) {
  x3d::MeshShape m;
  m.name = r.kind == chem::MeshKind::kCartoon ? "Cartoon" : "Surface";
  m.transparency = 1.0f - std::clamp(opacity, 0.0f, 1.0f);
  m.positions.reserve(r.mesh.vertices.size() * 3);
  m.normals.reserve(r.mesh.vertices.size() * 3);
  m.colors.reserve(r.mesh.vertices.size() * 3);
  for (const MeshVertex& v : r.mesh.vertices) {
    glm::vec3 n = unpack_normal(v.normal);
    m.positions.insert(m.positions.end(), {v.x, v.y, v.z});
    m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
    uint32_t c = v.atom < colors.size() ? colors[v.atom] : 0u;
    if (c >> 24) {
      m.colors.insert(m.colors.end(), {float(c & 0xff) / 255.0f, float(c >> 8 & 0xff) / 255.0f,
                                       float(c >> 16 & 0xff) / 255.0f});
    } else {
      size_t k = v.atom < mol.atoms.size() ? size_t(chem::element_class(mol.atoms[v.atom].element))
                                           : size_t(chem::ElementClass::Other);
      const float* base = shading.classes[k].base_color;
      m.colors.insert(m.colors.end(), {base[0], base[1], base[2]});
    }
  }
  m.indices.assign(r.mesh.indices.begin(), r.mesh.indices.end());
  return m;
}

chem::Molecule atoms_beside_mesh(const chem::Molecule& mol, const Representation& r) {
  chem::Molecule out = mol;
  if (r.mesh_atoms.empty()) return out;
  chem::EditHistory history;
  chem::apply(out, history, chem::delete_edit(r.mesh_atoms));
  return out;
}

x3d::Scene representation_scene(const chem::Molecule& mol, x3d::MoleculeSceneOptions options,
                                std::span<const uint32_t> colors, const ShadingTable& shading,
                                float opacity, const Representation* built) {
  chem::MeshKind kind = chem::style_params(options.style).mesh;
  if (kind == chem::MeshKind::kNone) return x3d::molecule_scene(mol, options);
  Representation made;
  if (!built) made = build_representation(mol, kind, chem::secondary_structure(mol));
  const Representation& r = built ? *built : made;
  std::vector<uint32_t> by_chain;
  if (colors.empty() && kind == chem::MeshKind::kCartoon) {
    by_chain = scheme_colors(mol, ColorScheme::kChain);
    colors = by_chain;
  }
  options.mesh = export_mesh(mol, r, colors, shading, opacity);
  return x3d::molecule_scene(atoms_beside_mesh(mol, r), options);
}

void mark_mesh_atoms(std::vector<AtomRecord>& atoms, const Representation& r) {
  for (AtomRecord& a : atoms) a.set_flag(AtomRecord::kInMesh, false);
  for (uint32_t i : r.mesh_atoms)
    if (i < atoms.size()) atoms[i].set_flag(AtomRecord::kInMesh, true);
}

chem::Style default_style(const chem::Molecule& mol) {
  return polymer_atoms(mol) > kCartoonAtoms ? chem::Style::kCartoon : chem::Style::kBallAndStick;
}

}  // namespace sx3d::render
