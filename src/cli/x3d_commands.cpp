// shaderx3d cml2x3d, x3d2vrml and convert: the dissertation's PDB -> CML -> X3D -> VRML
// pipeline on the X3D core.
#include <filesystem>
#include <iostream>

#include "base/error.h"
#include "base/file_kinds.h"
#include "base/io.h"
#include "chem/molecule.h"
#include "cli/command.h"
#include "render/representation.h"
#include "x3d/molecule_scene.h"
#include "x3d/vrml.h"
#include "x3d/x3d_xml.h"

namespace sx3d::cli {
namespace {

std::string extension_of(const std::string& path) {
  std::string name = input_name_lower(path);  // lower case, as if not compressed
  size_t dot = name.rfind('.');
  return dot == std::string::npos ? "" : name.substr(dot);
}

x3d::MoleculeSceneOptions scene_options(Args& args) {
  x3d::MoleculeSceneOptions o;
  std::vector<std::string> styles;
  for (chem::Style s : chem::kStyles) styles.emplace_back(chem::style_name(s));
  if (auto s = args.choice("--style", styles)) o.style = *x3d::parse_style(*s);
  if (auto p = args.choice("--profile", {"auto", "classic", "instanced"}))
    o.profile = *x3d::parse_profile(*p);
  if (auto t = args.integer("--instanced-above", 0, 1 << 30))
    o.instanced_threshold = static_cast<size_t>(*t);
  o.labels = args.flag("--labels");
  o.loq = args.flag("--loq");
  if (o.profile == x3d::Profile::kInstanced && (o.labels || o.loq))
    throw UsageError(std::string(o.labels ? "--labels" : "--loq") +
                     " needs the classic profile (per-atom nodes); with --profile instanced "
                     "there are none");
  if (auto t = args.option("--title")) o.title = *t;
  return o;
}

// Reads files relative to the input's folder, for ExternProtoDeclare / EXTERNPROTO.
x3d::ReadOptions x3d_read_options(const std::string& path) {
  x3d::ReadOptions o;
  o.name = path;
  std::filesystem::path dir =
      path == "-" ? std::filesystem::current_path() : std::filesystem::path(path).parent_path();
  o.resolve = [dir](const std::string& url) -> std::optional<std::string> {
    std::string file = url.rfind("file://", 0) == 0 ? url.substr(7) : url;
    std::filesystem::path p = std::filesystem::path(file);
    if (!p.is_absolute()) p = dir / p;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
    return read_input(p.string());
  };
  return o;
}

x3d::Scene read_scene(const std::string& path, std::string_view bytes) {
  x3d::ReadOptions o = x3d_read_options(path);
  return x3d::read_scene(bytes, o);
}

void print_warnings(const x3d::Scene& scene) {
  for (const std::string& w : scene.warnings) std::cerr << "warning: " << w << "\n";
}

// The contract with xsl/cml2x3d.xsl: CML in, the bonds the CML states are the bonds drawn
// (the XSLT cannot perceive bonds), so both give the same scene. --perceive-bonds adds
// perceived bonds to a CML that states none.
chem::Molecule read_cml_file(const std::string& path, std::string_view bytes, bool perceive) {
  chem::Molecule mol = chem::read_molecule(bytes, input_name_lower(path));
  if (perceive && mol.bonds.empty()) chem::perceive_bonds(mol);
  return mol;
}

std::string write_scene(const x3d::Scene& scene, const std::string& ext, bool bs_contact) {
  if (bs_contact && ext != ".wrl")
    throw UsageError("--bs-contact is a VRML97 form of the shaders: the output must be .wrl");
  if (ext == ".x3d") return x3d::write_x3d_xml(scene);
  if (ext == ".x3dv") return x3d::write_x3dv(scene);
  if (ext == ".wrl") {
    // Said, not refused: VRML97 browsers that know X3D nodes (BS Contact, X_ITE, FreeWRL)
    // read them; the others do not.
    std::vector<std::string> missing = x3d::vrml97_missing_nodes(scene, {bs_contact});
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
      std::cerr << "warning: VRML97 has no " << list
                << ": written as X3D has them, which a VRML97-only browser does not read"
                << (bs_contact ? "" : " (--bs-contact writes the shaders in BS Contact's form)")
                << "\n";
    }
    return x3d::write_vrml97(scene, {bs_contact});
  }
  throw UsageError("output must end in .x3d, .x3dv or .wrl (or .cml for convert)");
}

int run_cml2x3d(Args& args) {
  std::string out = args.option("-o").value_or("-");
  x3d::MoleculeSceneOptions o = scene_options(args);
  bool bs = args.flag("--bs-contact");
  auto in = args.positionals(1, 1);
  std::string ext = out == "-" ? ".x3d" : extension_of(out);
  bool perceive = args.flag("--perceive-bonds");
  std::string bytes = read_input(in[0]);
  chem::Molecule mol = read_cml_file(in[0], bytes, perceive);
  x3d::Scene scene = render::representation_scene(mol, o, {}, render::ShadingTable::defaults());
  write_output(out, write_scene(scene, ext, bs));
  return kOk;
}

int run_x3d2vrml(Args& args) {
  std::string out = args.option("-o").value_or("-");
  bool bs = args.flag("--bs-contact");
  bool x3dv = args.flag("--x3dv");
  auto in = args.positionals(1, 1);
  std::string bytes = read_input(in[0]);
  x3d::Scene scene = read_scene(in[0], bytes);
  print_warnings(scene);
  std::string out_ext = out == "-" ? "" : extension_of(out);
  if (!out_ext.empty() && out_ext != ".wrl" && out_ext != ".x3dv")
    throw UsageError("x3d2vrml writes .wrl or .x3dv, not " + out_ext +
                     " (convert IN -o OUT picks any format by extension)");
  if (x3dv && out_ext == ".wrl") throw UsageError("--x3dv with a .wrl output: pick one");
  std::string ext = x3dv || out_ext == ".x3dv" ? ".x3dv" : ".wrl";
  write_output(out, write_scene(scene, ext, bs));
  return kOk;
}

int run_convert(Args& args) {
  auto out = args.option("-o");
  if (!out) throw UsageError("convert needs -o OUT (its extension picks the format)");
  x3d::MoleculeSceneOptions o = scene_options(args);
  bool bs = args.flag("--bs-contact");
  auto in = args.positionals(1, 1);
  bool perceive = args.flag("--perceive-bonds");
  std::string out_ext = extension_of(*out);
  std::string bytes = read_input(in[0]);
  FileKind in_kind = file_kind(in[0]);
  if (in_kind == FileKind::kX3d || in_kind == FileKind::kX3dClassic) {
    if (out_ext == ".cml") throw UsageError("X3D and VRML cannot be converted to CML");
    x3d::Scene scene = read_scene(in[0], bytes);
    print_warnings(scene);
    write_output(*out, write_scene(scene, out_ext, bs));
    return kOk;
  }
  if (!is_molecule(in_kind))
    throw UsageError("input must end in one of " + extension_list() + " (or .gz of them)");
  chem::Molecule mol = in_kind == FileKind::kCml
                           ? read_cml_file(in[0], bytes, perceive)
                           : chem::load_molecule(bytes, input_name_lower(in[0]));
  if (out_ext == ".cml") {
    write_output(*out, chem::write_cml(mol));
    return kOk;
  }
  x3d::Scene scene = render::representation_scene(mol, o, {}, render::ShadingTable::defaults());
  write_output(*out, write_scene(scene, out_ext, bs));
  return kOk;
}

const char* kSceneOptions =
    "  --style S           ball-and-stick (default), spacefill, sticks, wireframe,\n"
    "                      cartoon (polymers as a cartoon by chain, ligands as\n"
    "                      ball-and-stick), surface (a molecular surface per chain)\n"
    "  --profile P         auto (default: instanced above 5000 atoms), classic, instanced\n"
    "  --instanced-above N the atom count above which auto picks instanced\n"
    "  --labels            element labels (Text) on the atoms (classic profile: auto\n"
    "                      picks it whatever the size)\n"
    "  --loq               levels of quality: LOD with shader / Material / points\n"
    "                      (classic profile, as --labels)\n"
    "  --title T           the scene's title\n"
    "  --bs-contact        VRML97 output: shaders as BS Contact ShaderAppearance nodes\n"
    "  --perceive-bonds    CML input without bonds: perceive them (default: the CML's own\n"
    "                      bonds only, as xsl/cml2x3d.xsl does)\n";

const CommandRegistration cml2x3d{{
    "cml2x3d",
    "CML to shaded X3D (per-element shader prototypes)",
    std::string("shaderx3d cml2x3d IN.cml [-o OUT.x3d|.x3dv|.wrl|.x3dz|.x3dvz|.wrz] [options]\n") +
        kSceneOptions,
    run_cml2x3d,
}};

const CommandRegistration x3d2vrml{{
    "x3d2vrml",
    "X3D (XML or classic) to VRML97 (or .x3dv)",
    "shaderx3d x3d2vrml IN.x3d [-o OUT.wrl|.x3dv|.wrz|.x3dvz] [--bs-contact] [--x3dv]\n"
    "  --bs-contact  write shaders as BS Contact ShaderAppearance/VertexShader/FragmentShader\n"
    "  --x3dv        write the X3D classic encoding instead of VRML97\n",
    run_x3d2vrml,
}};

const CommandRegistration convert{{
    "convert",
    "the whole pipeline, formats by extension (.pdb/.ent/.cif/.cml -> .cml/.x3d/.x3dv/.wrl)",
    std::string("shaderx3d convert IN -o OUT [options]\n"
                "  IN:  .pdb .ent .cif .cml .sdf .mol, or .x3d .x3dv .wrl (all also gzip: .gz,\n"
                "       .x3dz .x3dvz .wrz)\n"
                "  OUT: .cml .x3d .x3dv .wrl; gzip when named so (.x3dz .x3dvz .wrz .gz)\n") +
        kSceneOptions,
    run_convert,
}};

}  // namespace
}  // namespace sx3d::cli
