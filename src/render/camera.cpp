#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace sx3d::render {

glm::vec3 Camera::eye() const {
  return center + orientation * glm::vec3(0, 0, distance);
}

glm::mat4 Camera::view() const {
  glm::mat4 rotation = glm::mat4_cast(glm::conjugate(orientation));
  return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -distance)) * rotation *
         glm::translate(glm::mat4(1.0f), -center);
}

float Camera::near_plane() const {
  // Depth of the scene sphere's front along the view axis; never 0, so depth keeps precision.
  glm::vec3 forward = orientation * glm::vec3(0, 0, -1);
  float depth = glm::dot(scene_center - eye(), forward);
  return std::max(depth - scene_radius * 1.01f, std::max(scene_radius, distance) * 1e-3f);
}

float Camera::far_plane() const {
  glm::vec3 forward = orientation * glm::vec3(0, 0, -1);
  float depth = glm::dot(scene_center - eye(), forward);
  return std::max(depth + scene_radius * 1.01f, near_plane() * 2.0f);
}

float Camera::vertical_field_of_view() const {
  if (aspect() >= 1.0f) return field_of_view;
  return 2.0f * std::atan(std::tan(field_of_view * 0.5f) / aspect());
}

glm::mat4 Camera::projection() const {
  return glm::perspective(vertical_field_of_view(), aspect(), near_plane(), far_plane());
}

float Camera::pixel_size_at_center() const {
  return 2.0f * distance * std::tan(vertical_field_of_view() * 0.5f) / float(std::max(height, 1));
}

void Camera::fit(glm::vec3 sphere_center, float sphere_radius) {
  sphere_radius = std::max(sphere_radius, 1e-3f);
  center = sphere_center;
  scene_center = sphere_center;
  scene_radius = sphere_radius;
  float half_y = vertical_field_of_view() * 0.5f;
  float half_x = std::atan(std::tan(half_y) * aspect());
  float half = std::min(half_x, half_y);
  distance = sphere_radius / std::sin(half) * 1.02f;
}

void Camera::reset(glm::vec3 sphere_center, float sphere_radius) {
  orientation = glm::quat(1, 0, 0, 0);
  fit(sphere_center, sphere_radius);
}

void Camera::orbit(float dx, float dy) {
  float per_pixel = glm::pi<float>() / float(std::max(height, 1));
  glm::quat yaw = glm::angleAxis(-dx * per_pixel, glm::vec3(0, 1, 0));
  glm::quat pitch = glm::angleAxis(-dy * per_pixel, glm::vec3(1, 0, 0));
  orientation = glm::normalize(orientation * yaw * pitch);
}

void Camera::zoom(float factor) {
  float least = scene_radius * 1e-3f;
  distance = std::clamp(distance * factor, least, scene_radius * 1e3f + least);
}

void Camera::pan(float dx, float dy) {
  float s = pixel_size_at_center();
  center -= orientation * glm::vec3(dx * s, -dy * s, 0.0f);
}

Ray Camera::ray(float x, float y) const {
  float ndc_x = 2.0f * x / float(std::max(width, 1)) - 1.0f;
  float ndc_y = 1.0f - 2.0f * y / float(std::max(height, 1));
  float t = std::tan(vertical_field_of_view() * 0.5f);
  glm::vec3 eye_dir = glm::normalize(glm::vec3(ndc_x * t * aspect(), ndc_y * t, -1.0f));
  return Ray{eye(), glm::normalize(orientation * eye_dir)};
}

glm::vec3 Camera::project(glm::vec3 world) const {
  glm::vec4 eye_pos = view() * glm::vec4(world, 1.0f);
  glm::vec4 clip = projection() * eye_pos;
  float ndc_x = clip.x / clip.w, ndc_y = clip.y / clip.w;
  return {(ndc_x + 1.0f) * 0.5f * float(width), (1.0f - ndc_y) * 0.5f * float(height), -eye_pos.z};
}

}  // namespace sx3d::render
