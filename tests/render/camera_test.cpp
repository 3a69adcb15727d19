// The Examine camera: fitting keeps a bounding sphere inside the view, navigation keeps the
// invariants a person expects, and ray() and project() are inverse to each other.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

#include "render/camera.h"

namespace sx3d::render {
namespace {

// Points on a sphere of radius r around c: every one must project inside the viewport.
void expect_sphere_in_view(const Camera& cam, glm::vec3 c, float r) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n(0.0f, 1.0f);
  for (int i = 0; i < 500; ++i) {
    glm::vec3 d = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)));
    glm::vec3 p = cam.project(c + d * r);
    EXPECT_GE(p.x, 0.0f);
    EXPECT_LE(p.x, float(cam.width));
    EXPECT_GE(p.y, 0.0f);
    EXPECT_LE(p.y, float(cam.height));
    EXPECT_GT(p.z, cam.near_plane());
    EXPECT_LT(p.z, cam.far_plane());
  }
}

TEST(Camera, FitKeepsTheSphereInViewForWideAndTallViewports) {
  for (auto [w, h] : {std::pair{800, 600}, std::pair{300, 900}, std::pair{1000, 100}}) {
    Camera cam;
    cam.width = w;
    cam.height = h;
    cam.reset({10, -4, 3}, 25.0f);
    expect_sphere_in_view(cam, {10, -4, 3}, 25.0f);
    cam.orbit(123, -45);
    expect_sphere_in_view(cam, {10, -4, 3}, 25.0f);
  }
}

TEST(Camera, FitFillsTheSmallerSide) {
  Camera cam;
  cam.width = 800;
  cam.height = 600;
  cam.reset({0, 0, 0}, 10.0f);
  // The top of the sphere's silhouette lies within a few percent of the top edge.
  float half = cam.field_of_view * 0.5f;
  glm::vec3 top = cam.project({0, 10.0f / std::cos(std::asin(10.0f / cam.distance)) * 1.0f, 0});
  EXPECT_GT(half, 0.0f);
  EXPECT_LT(top.y, 0.1f * 600.0f);
  EXPECT_GT(top.y, 0.0f);
}

// X3D: a Viewpoint's fieldOfView spans the smaller side, so on a portrait canvas it is the
// horizontal angle (X_ITE draws it so; our pictures must match).
TEST(Camera, FieldOfViewSpansTheWidthOnAPortraitCanvas) {
  Camera cam;
  cam.width = 600;
  cam.height = 800;
  cam.field_of_view = glm::pi<float>() / 4;
  cam.center = {0, 0, 0};
  cam.distance = 10.0f;
  // A point on the edge of the horizontal frustum, tan(fov / 2) * depth off axis, lies on the
  // canvas's right edge.
  glm::vec3 right = cam.project({10.0f * std::tan(glm::pi<float>() / 8), 0, 0});
  EXPECT_NEAR(right.x, 600.0f, 0.01f);
  EXPECT_NEAR(cam.vertical_field_of_view(),
              2 * std::atan(std::tan(glm::pi<float>() / 8) * 800.0f / 600.0f), 1e-6f);
  Ray r = cam.ray(600.0f, 400.0f);
  EXPECT_NEAR(r.direction.x / -r.direction.z, std::tan(glm::pi<float>() / 8), 1e-5f);
  cam.width = 800;
  cam.height = 600;
  EXPECT_EQ(cam.vertical_field_of_view(), cam.field_of_view);
}

TEST(Camera, OrbitKeepsDistanceAndCentre) {
  Camera cam;
  cam.reset({1, 2, 3}, 5.0f);
  float d = glm::length(cam.eye() - cam.center);
  cam.orbit(300, 77);
  cam.orbit(-20, 400);
  EXPECT_NEAR(glm::length(cam.eye() - cam.center), d, 1e-3f * d);
  EXPECT_NEAR(cam.center.x, 1.0f, 1e-6f);
  // A drag across the full height turns the view half round.
  Camera half;
  half.reset({0, 0, 0}, 5.0f);
  glm::vec3 before = half.eye();
  half.orbit(float(half.height), 0);
  glm::vec3 after = half.eye();
  EXPECT_NEAR(glm::dot(glm::normalize(before), glm::normalize(after)), -1.0f, 1e-4f);
}

TEST(Camera, ZoomAndPanMoveAsTheCursor) {
  Camera cam;
  cam.reset({0, 0, 0}, 5.0f);
  float d = cam.distance;
  cam.zoom(0.5f);
  EXPECT_NEAR(cam.distance, d * 0.5f, 1e-5f);
  // Panning by 100 pixels moves the centre's image by 100 pixels.
  glm::vec3 p0 = cam.project({0, 0, 0});
  cam.pan(100, 0);
  glm::vec3 p1 = cam.project({0, 0, 0});
  EXPECT_NEAR(p1.x - p0.x, 100.0f, 0.5f);
  EXPECT_NEAR(p1.y - p0.y, 0.0f, 0.5f);
}

TEST(Camera, RayGoesThroughTheProjectedPoint) {
  Camera cam;
  cam.width = 640;
  cam.height = 480;
  cam.reset({3, 3, 3}, 8.0f);
  cam.orbit(50, 30);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  for (int i = 0; i < 100; ++i) {
    glm::vec3 w(3 + u(rng), 3 + u(rng), 3 + u(rng));
    glm::vec3 s = cam.project(w);
    Ray r = cam.ray(s.x, s.y);
    glm::vec3 to = w - r.origin;
    float along = glm::dot(to, r.direction);
    float off = glm::length(to - r.direction * along);
    EXPECT_LT(off, 1e-3f * glm::length(to));
  }
}

TEST(Camera, ProjectionMatchesGlmPerspective) {
  Camera cam;
  cam.reset({0, 0, 0}, 4.0f);
  glm::mat4 expected =
      glm::perspective(cam.field_of_view, cam.aspect(), cam.near_plane(), cam.far_plane());
  glm::mat4 got = cam.projection();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(got[c][r], expected[c][r]);
  // The impostor shaders rebuild eye rays assuming a symmetric frustum.
  EXPECT_EQ(got[2][0], 0.0f);
  EXPECT_EQ(got[2][1], 0.0f);
}

}  // namespace
}  // namespace sx3d::render
