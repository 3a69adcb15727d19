// Draws a general X3D scene (the scene model of src/x3d) with WebGL2 (scene_renderer_gl.cpp,
// wasm tree only): the scene is flattened once into meshes and instanced draws
// (scene_flatten.h); drawing only walks those lists.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/element_shading.h"
#include "render/scene_events.h"
#include "render/scene_flatten.h"
#include "x3d/scene.h"

namespace sx3d::render {

class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  bool init(std::string& error);
  // Flattens and uploads the scene. Shader compile errors and unsupported nodes go to
  // `messages` ("line 12: ComposedShader: 0:3: 'foo' undeclared"); the scene still draws,
  // with the Material fallback for shapes whose shader failed.
  void load(x3d::Scene& scene, std::vector<std::string>& messages);
  const FlatScene& flat() const { return flat_; }
  // The scene's events (scene_events.h), made by load(); null before the first load.
  SceneEvents* events() { return events_.get(); }
  // Uploads what events changed (instance matrices, rebuilt meshes); the rest is read from
  // the flat scene at every draw.
  void update(const SceneUpdate& update);
  // overrides: the page's per-element parameters; touched[class] has bit k set when
  // parameter k (shader_param_names() order) was changed for that class. They act on batches
  // from atom prototypes: a Material takes baseColor as diffuseColor, transparency, and
  // phongN / 128 as shininess; a ComposedShader gets the uniforms of the same names.
  int draw(const Camera& camera, const ShadingTable* overrides = nullptr,
           const uint8_t* touched = nullptr);
  size_t gpu_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  FlatScene flat_;
  std::unique_ptr<SceneEvents> events_;  // after flat_, which it holds: destroyed first
};

}  // namespace sx3d::render
