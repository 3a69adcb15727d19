// The Examine camera: it orbits a centre point at a distance, the way X3D's EXAMINE
// navigation does. Pixel arguments are in the canvas's drawing-buffer pixels, y down.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace sx3d::render {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

struct Camera {
  glm::vec3 center{0.0f};             // the point orbited, world space
  float distance = 10.0f;             // from the eye to center
  glm::quat orientation{1, 0, 0, 0};  // the eye frame in world space
  // Radians across the smaller side of the canvas, as X3D's Viewpoint fieldOfView is.
  float field_of_view = glm::radians(40.0f);
  int width = 800, height = 600;  // drawing-buffer pixels
  // The scene's bounding sphere, so near and far planes enclose it at any distance.
  glm::vec3 scene_center{0.0f};
  float scene_radius = 1.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection() const;
  float near_plane() const;
  float far_plane() const;
  float aspect() const { return height > 0 ? float(width) / float(height) : 1.0f; }
  // field_of_view across the height: wider than it on a portrait canvas.
  float vertical_field_of_view() const;
  // World units per pixel in the plane through center.
  float pixel_size_at_center() const;

  // Looks at the sphere from the current orientation so that all of it is in view.
  void fit(glm::vec3 sphere_center, float sphere_radius);
  // Fit plus the initial orientation (looking down -z, y up).
  void reset(glm::vec3 sphere_center, float sphere_radius);
  // Turns the scene under the cursor: dx, dy in pixels (a drag across the height is 180°).
  void orbit(float dx, float dy);
  // Moves towards the centre: factor < 1 zooms in.
  void zoom(float factor);
  // Moves the centre with the cursor: dx, dy in pixels.
  void pan(float dx, float dy);

  // The ray through a pixel position (pixel centres at +0.5).
  Ray ray(float x, float y) const;
  // Pixel position of a world point (y down) and its eye-space depth (positive in front).
  glm::vec3 project(glm::vec3 world) const;
};

}  // namespace sx3d::render
