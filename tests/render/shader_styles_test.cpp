// The shader-style table (render/shader_styles.h): defaults from the manifests, element
// colours, clamping, loaded shaders' sliders, selection looks on a real protein, and what a
// frame draws.
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "base/io.h"
#include "chem/molecule.h"
#include "chem/selection.h"
#include "render/shader_styles.h"
#include "render/surface_program.h"
#include "x3d/molecule_scene.h"
#include "x3d/x3d_test_util.h"
#include "x3d/x3d_xml.h"

namespace sx3d::render {
namespace {

chem::Molecule crambin() {
  std::string bytes = read_input(std::string(SHADERX3D_DATA_DIR) + "/pdb/1CRN.pdb");
  return chem::load_molecule(bytes, "1CRN.pdb");
}

TEST(ShaderStyles, EveryLibraryShaderIsAStyle) {
  ShaderStyles styles;
  std::vector<StyleName> names = style_names(styles);
  ASSERT_EQ(names.size(), library_shaders().size());
  for (const StyleName& n : names) {
    const SurfaceShader& s = surface_shader(styles, n.name);
    EXPECT_FALSE(s.code.empty()) << n.name;
    EXPECT_EQ(s.params.size(), find_library_shader(n.name)->uniforms.size()) << n.name;
  }
  EXPECT_THROW(surface_shader(styles, "marble"), Error);
}

TEST(ShaderStyles, DefaultsAreTheManifestsWithTheElementsColour) {
  ShaderStyles styles;
  Look toon = default_look(styles, "toon", chem::ElementClass::Oxygen);
  const chem::Rgb& red = chem::element_class_info(chem::ElementClass::Oxygen).colour;
  EXPECT_EQ(toon.values["baseColor"], (std::vector<float>{red.r, red.g, red.b}));
  const ManifestUniform* bands = find_uniform(*find_library_shader("toon"), "bands");
  ASSERT_NE(bands, nullptr);
  EXPECT_EQ(toon.values["bands"], std::vector<float>{float(bands->default_value[0])});
  // Clamped to the manifest's range; unknown names and wrong counts say what there is.
  set_look_value(styles, toon, "bands", {1e6f});
  EXPECT_EQ(toon.values["bands"], std::vector<float>{float(bands->max)});
  try {
    set_look_value(styles, toon, "shininess", {1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("(baseColor, bands, outline, lightPosition)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(set_look_value(styles, toon, "baseColor", {1, 2}), Error);
}

TEST(ShaderStyles, LoadedShadersGetSlidersFromTheirUniforms) {
  ShaderStyles styles;
  const char* glsl =
      "#version 300 es\nprecision highp float;\nin vec3 vNormal;\nout vec4 c;\n"
      "uniform vec3 tintColour;\nuniform float glow;\nuniform vec3 lightPosition;\n"
      "void main() { c = vec4(tintColour * glow * max(dot(normalize(vNormal),\n"
      "  normalize(lightPosition)), 0.0), 1.0); }\n";
  slc::SurfaceResult r = load_shader(styles, "mine", glsl, slc::Language::kGlsl);
  ASSERT_TRUE(r.ok) << r.first_error();
  const SurfaceShader& s = surface_shader(styles, "mine");
  ASSERT_EQ(s.params.size(), 3u);
  EXPECT_EQ(s.params[0].name, "tintColour");
  EXPECT_EQ(s.params[0].widget, "color");
  EXPECT_EQ(s.params[1].name, "glow");
  EXPECT_EQ(s.params[1].max, 1.0f);
  const ManifestUniform* light = find_uniform(*find_library_shader("atom"), "lightPosition");
  EXPECT_EQ(s.params[2].default_value[2], float(light->default_value[2]));
  EXPECT_EQ(style_names(styles).back().name, "mine");
  // A shader that does not convert adds nothing and says where.
  slc::SurfaceResult bad =
      load_shader(styles, "broken", "float4 main() : COLOR { return x; }", slc::Language::kCg);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.first_error().substr(0, 2), "1:") << bad.first_error();
  EXPECT_THROW(surface_shader(styles, "broken"), Error);
  EXPECT_FALSE(load_shader(styles, "wood", glsl, slc::Language::kGlsl).ok);
}

TEST(ShaderStyles, SelectionLooksMarkExactlyTheirAtoms) {
  chem::Molecule mol = crambin();
  ShaderStyles styles;
  Look& cys = look_of(styles, "resname CYS", true);
  cys = default_look(styles, "metal", chem::ElementClass::Sulphur);
  look_of(styles, "name SG", true) = default_look(styles, "toon", chem::ElementClass::Sulphur);
  EXPECT_THROW(look_of(styles, "resname CYS and", true), chem::SelectionError);
  EXPECT_EQ(&look_of(styles, "Carbon", false), &styles.classes[0]);
  std::vector<AtomRecord> atoms(mol.atoms.size());
  apply_looks(styles, mol, atoms);
  std::vector<uint32_t> cys_atoms = chem::select_atoms(mol, "resname CYS and not name SG");
  std::vector<uint32_t> sg = chem::select_atoms(mol, "name SG");
  size_t first = 0, second = 0, none = 0;
  for (const AtomRecord& a : atoms) (a.look() == 1 ? first : a.look() == 2 ? second : none)++;
  EXPECT_EQ(first, cys_atoms.size());
  EXPECT_EQ(second, sg.size());
  EXPECT_EQ(second, 6u);  // crambin's three disulphides
  EXPECT_EQ(none, mol.atoms.size() - first - second);

  styles.classes[size_t(chem::ElementClass::Oxygen)] =
      default_look(styles, "transparent", chem::ElementClass::Oxygen);
  DrawPlan plan = plan_draws(styles, ShadingTable::defaults());
  uint32_t oxygen = 1u << size_t(chem::ElementClass::Oxygen);
  EXPECT_EQ(plan.builtin_classes, 0x7fu & ~oxygen);
  EXPECT_EQ(plan.occluder_classes, 0x7fu & ~oxygen);  // transparent: hides nothing
  ASSERT_EQ(plan.surfaces.size(), 3u);
  EXPECT_TRUE(plan.surfaces[0].transparent);
  EXPECT_EQ(plan.surfaces[1].look, 1);
  EXPECT_EQ(plan.surfaces[2].key, "toon");
  EXPECT_TRUE(plan.may_cull);
}

// What the page shows is what the export carries: changed values of the built-in style and a
// class's own style, as the prototypes' field defaults and ComposedShaders, in a file the X3D
// 4.0 schema takes; untouched classes are exported as before.
TEST(ShaderStyles, TheExportCarriesEachClasssStyleAndValues) {
  chem::Molecule mol = crambin();
  ShaderStyles styles;
  ShadingTable shading = ShadingTable::defaults();
  set_shader_param(shading, chem::ElementClass::Oxygen, "baseColor", {0, 1, 1});
  set_shader_param(shading, chem::ElementClass::Oxygen, "phongN", {200});
  Look& carbon = styles.classes[size_t(chem::ElementClass::Carbon)];
  carbon = default_look(styles, "toon", chem::ElementClass::Carbon);
  set_look_value(styles, carbon, "bands", {7});
  x3d::MoleculeSceneOptions options;
  options.class_looks = export_looks(styles, shading);
  EXPECT_TRUE(options.class_looks[size_t(chem::ElementClass::Oxygen)]);
  EXPECT_TRUE(options.class_looks[size_t(chem::ElementClass::Carbon)]);
  EXPECT_FALSE(options.class_looks[size_t(chem::ElementClass::Nitrogen)]);  // untouched
  std::string text = x3d::write_x3d_xml(x3d::molecule_scene(mol, options));
  EXPECT_EQ(x3d::testing::validate_x3d(text, "styled.x3d"), "");
  auto proto = [&](const std::string& name) {
    size_t at = text.find("<ProtoDeclare name='" + name + "'");
    if (at == std::string::npos) at = text.find("<ProtoDeclare name=\"" + name + "\"");
    EXPECT_NE(at, std::string::npos) << name;
    return text.substr(at, text.find("</ProtoDeclare>", at) - at);
  };
  std::string oxygen = proto("Oxygen"), carbon_proto = proto("Carbon"),
              nitrogen = proto("Nitrogen");
  EXPECT_NE(oxygen.find("name='phongN' type='SFFloat' value='200'"), std::string::npos)
      << oxygen.substr(0, 1200);
  EXPECT_NE(oxygen.find("name='baseColor' type='SFColor' value='0 1 1'"), std::string::npos);
  EXPECT_NE(carbon_proto.find("name='bands' type='SFFloat' value='7'"), std::string::npos)
      << carbon_proto.substr(0, 1200);
  EXPECT_EQ(carbon_proto.find("name='phongN'"), std::string::npos);  // toon has none
  EXPECT_NE(nitrogen.find("name='phongN' type='SFFloat' value='32'"), std::string::npos);
  // Nothing changed: the export is the one without looks, byte for byte.
  x3d::MoleculeSceneOptions plain;
  ShaderStyles fresh;
  plain.class_looks = export_looks(fresh, ShadingTable::defaults());
  EXPECT_EQ(x3d::write_x3d_xml(x3d::molecule_scene(mol, plain)),
            x3d::write_x3d_xml(x3d::molecule_scene(mol, x3d::MoleculeSceneOptions())));
}

}  // namespace
}  // namespace sx3d::render
