// Text and FontStyle laid out as X3D 4.0 15.4 defines, without GL: one textured quad per
// glyph in the Text's local XY plane facing +z, justified on the major (x) and minor (y) axes,
// lines size * spacing apart. Natively every glyph advances 0.6 em (no page to measure fonts),
// so the expected numbers are worked out by hand from that.
#include <gtest/gtest.h>

#include "render/scene_flatten.h"
#include "x3d/x3d_xml.h"

namespace sx3d::render {
namespace {

x3d::Scene parse(const std::string& body) {
  x3d::ReadOptions o;
  o.name = "text.x3d";
  return x3d::read_x3d_xml("<?xml version='1.0'?><X3D profile='Immersive' version='3.3'><Scene>" +
                               body + "</Scene></X3D>",
                           o);
}

// The first Text node's mesh.
Mesh text_of(const std::string& body) {
  x3d::Scene s = parse(body);
  for (x3d::NodeId id = 0; id < x3d::NodeId(s.nodes.size()); ++id)
    if (s.node(id).type == "Text") return text_mesh(s, s.node(id));
  ADD_FAILURE() << "no Text";
  return {};
}

TEST(SceneText, DefaultsBeginFirstSerif) {
  Mesh m = text_of("<Shape><Text string='\"AB\"'/></Shape>");
  ASSERT_EQ(m.vertex_count(), 12u);  // two glyphs, two triangles each
  EXPECT_EQ(m.texcoords.size(), 24u);
  EXPECT_EQ(m.text_font, text_font_index(0, 0));
  EXPECT_FALSE(m.solid);  // Text is two-sided unless solid TRUE
  // BEGIN: starts at x = 0; FIRST: baseline at y = 0; the cell reaches 0.4 below it.
  EXPECT_FLOAT_EQ(m.lo.x, 0.0f);
  EXPECT_FLOAT_EQ(m.hi.x, 1.2f);
  EXPECT_FLOAT_EQ(m.lo.y, -kGlyphBaselineEm);
  EXPECT_FLOAT_EQ(m.hi.y, kGlyphCellEm - kGlyphBaselineEm);
  EXPECT_FLOAT_EQ(m.lo.z, 0.0f);
  EXPECT_FLOAT_EQ(m.hi.z, 0.0f);
  for (size_t i = 0; i < m.vertex_count(); ++i) EXPECT_FLOAT_EQ(m.normals[i * 3 + 2], 1.0f);
  // Counter-clockwise seen from +z: the Text faces the Transform's +z.
  glm::vec3 a(m.positions[0], m.positions[1], 0), b(m.positions[3], m.positions[4], 0),
      c(m.positions[6], m.positions[7], 0);
  EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f);
}

TEST(SceneText, GlyphTexcoordsAreTheirAtlasCells) {
  Mesh m = text_of("<Shape><Text string='\"A\"'/></Shape>");
  ASSERT_EQ(m.vertex_count(), 6u);
  int cell = 'A' - kGlyphFirst;  // 33: column 1, row 2
  float w = float(kGlyphColumns * kGlyphCellPixels), h = float(kGlyphRows * kGlyphCellPixels);
  float u_lo = 1e9f, u_hi = -1e9f, v_lo = 1e9f, v_hi = -1e9f;
  for (size_t i = 0; i < 6; ++i) {
    u_lo = std::min(u_lo, m.texcoords[i * 2]);
    u_hi = std::max(u_hi, m.texcoords[i * 2]);
    v_lo = std::min(v_lo, m.texcoords[i * 2 + 1]);
    v_hi = std::max(v_hi, m.texcoords[i * 2 + 1]);
  }
  EXPECT_FLOAT_EQ(u_lo, (cell % kGlyphColumns) * kGlyphCellPixels / w);
  EXPECT_FLOAT_EQ(u_hi, u_lo + 0.6f * kGlyphEmPixels / w);
  EXPECT_FLOAT_EQ(v_lo, (cell / kGlyphColumns) * kGlyphCellPixels / h);
  EXPECT_FLOAT_EQ(v_hi, v_lo + kGlyphCellPixels / h);
  // The top of the quad (largest y) samples the top of the cell (smallest v: canvas rows).
  for (size_t i = 0; i < 6; ++i)
    if (m.positions[i * 3 + 1] > 0.5f) {
      EXPECT_FLOAT_EQ(m.texcoords[i * 2 + 1], v_lo);
    }
}

TEST(SceneText, SizeJustifyAndSpacing) {
  // Two lines of 3 and 1 glyphs, size 2, spacing 1.5: advances 1.2 each, lines 3 apart.
  Mesh mid = text_of(
      "<Shape><Text string='\"abc\" \"d\"'><FontStyle size='2' spacing='1.5' "
      "justify='\"MIDDLE\" \"FIRST\"'/></Text></Shape>");
  ASSERT_EQ(mid.vertex_count(), 24u);
  EXPECT_FLOAT_EQ(mid.lo.x, -1.8f);
  EXPECT_FLOAT_EQ(mid.hi.x, 1.8f);
  EXPECT_FLOAT_EQ(mid.hi.y, 2.0f * (kGlyphCellEm - kGlyphBaselineEm));
  EXPECT_FLOAT_EQ(mid.lo.y, -3.0f - 2.0f * kGlyphBaselineEm);
  // The second line's one glyph is centred: x from -0.6 to 0.6 (its vertices 18..23).
  for (size_t i = 18; i < 24; ++i) EXPECT_NEAR(std::abs(mid.positions[i * 3]), 0.6f, 1e-6f);

  Mesh end = text_of(
      "<Shape><Text string='\"abc\"'><FontStyle justify='\"END\" \"BEGIN\"'/></Text></Shape>");
  EXPECT_FLOAT_EQ(end.hi.x, 0.0f);
  EXPECT_FLOAT_EQ(end.lo.x, -1.8f);
  // BEGIN (minor): the top of the first line (ascent 0.8) at y = 0.
  EXPECT_FLOAT_EQ(end.hi.y, -kGlyphAscentEm + kGlyphCellEm - kGlyphBaselineEm);

  Mesh middle = text_of(
      "<Shape><Text string='\"a\" \"b\"'><FontStyle justify='\"BEGIN\" \"MIDDLE\"'/></Text>"
      "</Shape>");
  // Block from the first top (b0 + 0.8) to the last bottom (b0 - 1 - 0.2), centred on 0:
  // b0 = 0.2; the first line's cell top is b0 + 1.2.
  EXPECT_NEAR(middle.hi.y, 0.2f + 1.2f, 1e-5f);

  Mesh bottom = text_of(
      "<Shape><Text string='\"a\" \"b\"'><FontStyle justify='\"BEGIN\" \"END\"'/></Text>"
      "</Shape>");
  // END: the last line's descent (0.2 below its baseline) at y = 0: its cell bottom 0.4 below.
  EXPECT_NEAR(bottom.lo.y, 0.2f - 0.4f, 1e-5f);
}

TEST(SceneText, FamilyStyleLengthAndMaxExtent) {
  EXPECT_EQ(text_of("<Shape><Text string='\"x\"'><FontStyle family='\"TYPEWRITER\"' "
                    "style='BOLD'/></Text></Shape>")
                .text_font,
            text_font_index(2, 1));
  // A family we do not have falls to the next one we know.
  EXPECT_EQ(text_of("<Shape><Text string='\"x\"'><FontStyle family='\"Futura\" \"SANS\"' "
                    "style='ITALIC'/></Text></Shape>")
                .text_font,
            text_font_index(1, 2));
  // length stretches the line; maxExtent squeezes the longest.
  Mesh stretched = text_of("<Shape><Text string='\"ab\"' length='3'/></Shape>");
  EXPECT_FLOAT_EQ(stretched.hi.x, 3.0f);
  Mesh squeezed = text_of("<Shape><Text string='\"abcd\" \"ab\"' maxExtent='1.2'/></Shape>");
  EXPECT_FLOAT_EQ(squeezed.hi.x, 1.2f);
  // Spaces advance without a quad; UTF-8 outside Latin-1 draws as '?'.
  EXPECT_EQ(text_of("<Shape><Text string='\"a b\"'/></Shape>").vertex_count(), 12u);
  Mesh euro = text_of("<Shape><Text string='\"\xE2\x82\xAC\xC3\xA9\"'/></Shape>");
  EXPECT_EQ(euro.vertex_count(), 12u);  // the euro sign as '?', then e acute
  EXPECT_FLOAT_EQ(euro.hi.x, 1.2f);
}

TEST(SceneText, FlattenedAsADrawnBatch) {
  x3d::Scene s = parse(
      "<Transform translation='1 2 3'><Shape><Appearance><Material diffuseColor='1 0 0'/>"
      "</Appearance><Text string='\"Hi\"'/></Shape></Transform>");
  FlatScene flat = flatten_scene(s);
  ASSERT_EQ(flat.batches.size(), 1u);
  EXPECT_GE(flat.meshes[size_t(flat.batches[0].mesh)].text_font, 0);
  for (const std::string& m : flat.messages) EXPECT_EQ(m.find("Text"), std::string::npos) << m;
  EXPECT_FLOAT_EQ(flat.lo.x, 1.0f);
  EXPECT_FLOAT_EQ(flat.lo.z, 3.0f);
}

TEST(SceneText, AnImageTextureDrawsUntexturedWithAMessage) {
  x3d::Scene s = parse(
      "<Shape><Appearance><Material diffuseColor='1 0 0'/><ImageTexture url='\"missing.png\"'/>"
      "</Appearance><Box/></Shape>");
  FlatScene flat = flatten_scene(s);
  ASSERT_EQ(flat.batches.size(), 1u);
  EXPECT_EQ(flat.appearances[0].material.diffuse, glm::vec3(1, 0, 0));
  ASSERT_EQ(flat.messages.size(), 1u);
  EXPECT_NE(flat.messages[0].find("ImageTexture is not drawn"), std::string::npos)
      << flat.messages[0];
}

}  // namespace
}  // namespace sx3d::render
