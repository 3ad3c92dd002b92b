// Default lights and camera for files that bring none, sized to the scene's bounds.
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "facet/render/GltfLoader.h"

namespace facet::render {

namespace {

glm::vec3 boundsCenter(const Scene& scene) { return (scene.boundsMin + scene.boundsMax) * 0.5f; }

float boundsRadius(const Scene& scene) {
    float r = glm::length(scene.boundsMax - scene.boundsMin) * 0.5f;
    return std::isfinite(r) && r > 1e-6f ? r : 1.0f;  // an empty or degenerate scene still gets a usable view
}

}  // namespace

void addDefaultLights(Scene& scene) {
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.5f, -1.0f, -0.35f));
    sun.color = {1.0f, 0.96f, 0.9f};
    sun.intensity = 2.5f;
    scene.lights.push_back(sun);

    Light ambient;
    ambient.type = Light::Type::Ambient;
    ambient.color = {0.2f, 0.22f, 0.25f};
    ambient.intensity = 1.0f;
    scene.lights.push_back(ambient);

    // A point light above the front-left of the bounds; intensity grows with distance^2 so it adds the same
    // illuminance (about 1 lux at the center) whatever the scene's units.
    float radius = boundsRadius(scene);
    Light point;
    point.type = Light::Type::Point;
    point.position = boundsCenter(scene) + glm::vec3(-0.8f, 1.2f, 0.9f) * radius;
    float d = glm::length(point.position - boundsCenter(scene));
    point.color = {1.0f, 0.9f, 0.75f};
    point.intensity = d * d;
    point.range = d * 4.0f;
    scene.lights.push_back(point);
}

Camera defaultCamera(const Scene& scene) {
    Camera cam;
    cam.name = "default";
    cam.perspective = true;
    cam.yfov = glm::radians(45.0f);
    glm::vec3 center = boundsCenter(scene);
    float radius = boundsRadius(scene);
    float distance = radius / std::sin(cam.yfov * 0.5f) * 1.05f;
    cam.position = center + glm::normalize(glm::vec3(1.0f, 0.8f, 1.0f)) * distance;
    cam.view = glm::lookAt(cam.position, center, glm::vec3(0, 1, 0));
    cam.znear = std::max(distance - radius * 1.5f, distance * 0.01f);
    cam.zfar = distance + radius * 2.0f;
    return cam;
}

}  // namespace facet::render
