// The Viewer's cartoon and surface (render/representation.h): built when the style asks for
// one and the molecule or the style changed, uploaded as the renderer's mesh, its atoms
// marked so that their impostors step aside.
#include <emscripten/val.h>

#include <algorithm>
#include <chrono>

#include "base/error.h"
#include "wasm/js_result.h"
#include "wasm/viewer.h"

namespace sx3d::wasm {

using emscripten::val;

bool Viewer::refresh_representation(bool molecule_changed) {
  chem::MeshKind want = render::style_params(style_).mesh;
  bool had = representation_.kind != chem::MeshKind::kNone;
  if (!molecule_changed && want == representation_.kind) return false;
  make_current();
  auto t0 = std::chrono::steady_clock::now();
  representation_ = want == chem::MeshKind::kNone
                        ? render::Representation()
                        : render::build_representation(molecule_, want, secondary());
  mesh_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::string error;
  if (!molecule_renderer_->upload_mesh(representation_.mesh, error)) {
    representation_.mesh = render::TriangleMesh();
    representation_.mesh_atoms.clear();
    representation_.mesh.skipped.push_back(error);
    std::string unused;  // an empty mesh always fits
    molecule_renderer_->upload_mesh(representation_.mesh, unused);
  }
  if (!had && want == chem::MeshKind::kNone) return false;  // no flag was set, none to clear
  render::mark_mesh_atoms(geometry_.atoms, representation_);
  std::string unused;  // the same records as shown
  molecule_renderer_->upload(geometry_, unused);
  apply_colors();  // a cartoon's default colours are its own
  return true;
}

void Viewer::setMeshOpacity(float opacity) {
  molecule_renderer_->set_mesh_opacity(std::clamp(opacity, 0.05f, 1.0f));
}

val Viewer::meshInfo() const {
  val out = val::object();
  out.set("kind", std::string(representation_.kind == chem::MeshKind::kCartoon   ? "cartoon"
                              : representation_.kind == chem::MeshKind::kSurface ? "surface"
                                                                                 : "none"));
  out.set("vertices", double(representation_.mesh.vertices.size()));
  out.set("triangles", double(representation_.mesh.indices.size() / 3));
  out.set("atoms", double(representation_.mesh_atoms.size()));
  out.set("buildMs", mesh_ms_);
  val skipped = val::array();
  for (const std::string& line : representation_.mesh.skipped) skipped.call<void>("push", line);
  out.set("skipped", skipped);
  return out;
}

}  // namespace sx3d::wasm
