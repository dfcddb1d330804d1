// Helpers for tests: the built-in plugins, and scenes built from inline JSON.
#pragma once

#include "glint/contract/plugin.h"
#include "glint/frontend/builder.h"
#include "glint/render/scene.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace glint::test {

Registry& plugins();  // every plugin of the build's plugin folder

// Builds a scene from JSON text; the film is small unless the text says otherwise.
std::unique_ptr<Scene> scene_from_json(const std::string& json, std::vector<std::string>* warnings = nullptr);

// The message of the SceneError that building this JSON throws ("" when it builds).
std::string scene_error(const std::string& json);

// A ray from o along d (d need not be unit length).
inline Ray ray(const Vec3& o, const Vec3& d) {
  Ray r;
  r.origin = o;
  r.direction = d;
  return r;
}

// A texture built from JSON object text (kept alive with the documents it points into).
std::shared_ptr<const Texture> make_texture(const std::string& json);

// A scene with one shape (JSON object text) and a pinhole camera, no lights.
std::unique_ptr<Scene> single_shape(const std::string& shape_json);

}  // namespace glint::test
