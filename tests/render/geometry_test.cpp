// Molecule geometry, styles, levels of quality and the shading table.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "base/error.h"
#include "base/io.h"
#include "chem/elements.h"
#include "render/element_shading.h"
#include "render/molecule_geometry.h"

namespace sx3d::render {
namespace {

chem::Molecule two_atoms() {
  chem::Molecule mol;
  mol.models.push_back({1, 0, 1});
  chem::Chain chain;
  chem::set_name(chain.name, "A");
  chain.residue_begin = 0;
  chain.residue_end = 1;
  mol.chains.push_back(chain);
  chem::Residue res;
  chem::set_name(res.name, "HOH");
  res.atom_begin = 0;
  res.atom_end = 3;
  mol.residues.push_back(res);
  for (auto [sym, x] : {std::pair{"O", 0.0f}, std::pair{"H", 0.96f}, std::pair{"FE", -3.0f}}) {
    chem::Atom a;
    a.x = x;
    a.element = chem::element_from_symbol(sym);
    mol.atoms.push_back(a);
  }
  mol.bonds.push_back({0, 1, chem::BondOrder::Single, chem::BondSource::Distance, 0});
  return mol;
}

TEST(Geometry, OneRecordPerAtomAndBondWithClassAndRadius) {
  chem::Molecule mol = two_atoms();
  MoleculeGeometry g = build_geometry(mol);
  ASSERT_EQ(g.atoms.size(), 3u);
  ASSERT_EQ(g.bonds.size(), 1u);
  EXPECT_EQ(g.atoms[0].element_class(), uint8_t(chem::ElementClass::Oxygen));
  EXPECT_EQ(g.atoms[1].element_class(), uint8_t(chem::ElementClass::Hydrogen));
  EXPECT_EQ(g.atoms[2].element_class(), uint8_t(chem::ElementClass::Other));
  // The radius is kept to 1/4096 Angstrom in the packed record.
  EXPECT_NEAR(g.atoms[0].vdw_radius(), chem::element_info(chem::kOxygen).vdw_radius, 1.0 / 8192);
  EXPECT_NEAR(g.atoms[2].vdw_radius(),
              chem::element_info(chem::element_from_symbol("FE")).vdw_radius, 1.0 / 8192);
  EXPECT_FLOAT_EQ(g.atoms[1].x, 0.96f);
  EXPECT_EQ(g.bonds[0].a, 0u);
  EXPECT_EQ(g.bonds[0].b, 1u);
  EXPECT_FLOAT_EQ(g.bounds.lo.x, -3.0f);
  EXPECT_FLOAT_EQ(g.bounds.hi.x, 0.96f);
  // The bounding sphere holds every atom at its drawn radius in every style.
  for (Style s : {Style::kBallAndStick, Style::kSpacefill, Style::kSticks, Style::kWireframe}) {
    StyleParams p = style_params(s);
    for (const AtomRecord& a : g.atoms)
      EXPECT_LE(glm::length(glm::vec3(a.x, a.y, a.z) - g.bounds.center()) +
                    atom_radius(p, a.vdw_radius()),
                g.bounds.radius(p) + 1e-5f);
  }
}

TEST(Geometry, StylesByNameAndTheirRadii) {
  EXPECT_EQ(parse_style("ball-and-stick"), Style::kBallAndStick);
  EXPECT_EQ(parse_style("spacefill"), Style::kSpacefill);
  EXPECT_EQ(parse_style("sticks"), Style::kSticks);
  EXPECT_EQ(parse_style("wireframe"), Style::kWireframe);
  EXPECT_EQ(parse_style("cartoon"), Style::kCartoon);
  EXPECT_EQ(parse_style("surface"), Style::kSurface);
  EXPECT_THROW(parse_style("plaid"), Error);
  for (Style s : chem::kStyles) EXPECT_EQ(parse_style(style_name(s)), s);
  // The mesh styles draw their ligands as ball-and-stick does.
  for (Style s : {Style::kCartoon, Style::kSurface}) {
    EXPECT_NE(style_params(s).mesh, chem::MeshKind::kNone);
    EXPECT_EQ(style_params(s).atom_scale, style_params(Style::kBallAndStick).atom_scale);
  }
  float vdw = chem::element_info(chem::kCarbon).vdw_radius;
  EXPECT_FLOAT_EQ(atom_radius(style_params(Style::kSpacefill), vdw), vdw);
  EXPECT_LT(atom_radius(style_params(Style::kBallAndStick), vdw), vdw);
  EXPECT_EQ(style_params(Style::kSpacefill).bond_radius, 0.0f);
  // Sticks: atoms as wide as the bonds, so the joints are round.
  EXPECT_FLOAT_EQ(atom_radius(style_params(Style::kSticks), vdw),
                  style_params(Style::kSticks).bond_radius);
}

TEST(Quality, NearAtomsGetTheFullShaderFarAtomsTheFlatOne) {
  const float fov = 0.7f;
  const int height = 600;
  float previous = INFINITY;
  Quality last = Quality::kFull;
  for (float depth = 2.0f; depth < 5000.0f; depth *= 1.5f) {
    float px = projected_radius(1.5f, depth, fov, height);
    EXPECT_LT(px, previous);  // farther is smaller
    previous = px;
    Quality q = quality_for(px);
    EXPECT_GE(int(q), int(last));  // and never better
    last = q;
  }
  EXPECT_EQ(quality_for(projected_radius(1.5f, 5.0f, fov, height)), Quality::kFull);
  EXPECT_EQ(quality_for(projected_radius(1.5f, 4000.0f, fov, height)), Quality::kFlat);
  QualityThresholds t;
  EXPECT_EQ(quality_for(t.full_pixels), Quality::kFull);
  EXPECT_EQ(quality_for(t.full_pixels - 0.01f), Quality::kDiffuse);
  EXPECT_EQ(quality_for(t.diffuse_pixels - 0.01f), Quality::kFlat);
}

TEST(Shading, DefaultsFollowTheManifestAndTable41) {
  ShadingTable t = ShadingTable::defaults();
  const ElementShading& o = t.classes[size_t(chem::ElementClass::Oxygen)];
  chem::Rgb table = chem::element_class_info(chem::ElementClass::Oxygen).colour;
  EXPECT_FLOAT_EQ(o.base_color[0], table.r);
  EXPECT_FLOAT_EQ(o.base_color[1], table.g);
  EXPECT_FLOAT_EQ(o.ka, 0.2f);
  EXPECT_FLOAT_EQ(o.kd, 0.7f);
  EXPECT_FLOAT_EQ(o.ks, 0.5f);
  EXPECT_FLOAT_EQ(o.phong_n, 32.0f);
  EXPECT_FALSE(t.any_transparent());
}

TEST(Shading, ParametersAreTheManifestsRangesAndDefaults) {
  // Read here with a JSON parser of its own, against the table embedded at build time.
  nlohmann::json m = nlohmann::json::parse(
      sx3d::read_input(std::string(SHADERX3D_SOURCE_DIR) + "/shaders/atom/manifest.json"));
  const nlohmann::json& uniforms = m.at("uniforms");
  std::span<const ManifestUniform> params = shader_params();
  ASSERT_EQ(params.size(), uniforms.size());
  ShadingTable t = ShadingTable::defaults();
  for (size_t i = 0; i < params.size(); ++i) {
    const nlohmann::json& u = uniforms[i];
    const ManifestUniform& p = params[i];
    SCOPED_TRACE(p.name);
    EXPECT_EQ(p.name, u.at("name").get<std::string>());
    EXPECT_EQ(shader_param_names()[i], p.name);
    EXPECT_DOUBLE_EQ(p.min, u.at("min").get<double>());
    EXPECT_DOUBLE_EQ(p.max, u.at("max").get<double>());
    EXPECT_DOUBLE_EQ(p.step, u.value("step", 0.0));
    EXPECT_EQ(std::string(p.widget), u.value("widget", std::string("slider")));
    std::vector<double> def = u.at("default").is_array()
                                  ? u.at("default").get<std::vector<double>>()
                                  : std::vector<double>{u.at("default").get<double>()};
    ASSERT_EQ(p.count, def.size());
    // Every class starts at the manifest's default (baseColor: Table 4-1 per class).
    if (p.name != std::string("baseColor")) {
      std::vector<float> got = get_shader_param(t, chem::ElementClass::Nitrogen, p.name);
      for (size_t k = 0; k < def.size(); ++k) EXPECT_FLOAT_EQ(got[k], float(def[k]));
    }
    // Values are clamped to the manifest's range.
    std::vector<float> high(p.count, float(p.max) + 100.0f);
    set_shader_param(t, chem::ElementClass::Carbon, p.name, high);
    for (float v : get_shader_param(t, chem::ElementClass::Carbon, p.name))
      EXPECT_FLOAT_EQ(v, float(u.at("max").get<double>()));
  }
}

TEST(Shading, SetGetClampAndErrors) {
  ShadingTable t = ShadingTable::defaults();
  set_shader_param(t, parse_element_class("Carbon"), "phongN", {80});
  EXPECT_EQ(get_shader_param(t, chem::ElementClass::Carbon, "phongN"), std::vector<float>{80});
  EXPECT_EQ(get_shader_param(t, chem::ElementClass::Nitrogen, "phongN"), std::vector<float>{32});
  set_shader_param(t, chem::ElementClass::Oxygen, "transparency", {7});
  EXPECT_EQ(get_shader_param(t, chem::ElementClass::Oxygen, "transparency"), std::vector<float>{1});
  EXPECT_TRUE(t.any_transparent());
  set_shader_param(t, parse_element_class("Ss"), "baseColor", {0.1f, 0.2f, 0.3f});
  EXPECT_EQ(get_shader_param(t, chem::ElementClass::Sulphur, "baseColor"),
            (std::vector<float>{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(parse_element_class("sulfur"), chem::ElementClass::Sulphur);
  EXPECT_EQ(parse_element_class("Fe"), chem::ElementClass::Other);
  EXPECT_THROW(parse_element_class("Unobtainium"), Error);
  EXPECT_THROW(set_shader_param(t, chem::ElementClass::Carbon, "shininess", {1}), Error);
  EXPECT_THROW(set_shader_param(t, chem::ElementClass::Carbon, "baseColor", {1}), Error);
  EXPECT_EQ(shader_param_names().size(), 7u);
}

}  // namespace
}  // namespace sx3d::render
