#pragma once
// Test support: static obstacles written the short way.

#include <utility>
#include <vector>

#include "engine/scenario.h"

namespace mrcov::test {

inline engine::StaticObstacleDef Disc(engine::Vec2 centre, double radius) {
  engine::StaticObstacleDef o;
  o.centre = centre;
  o.radius = radius;
  return o;
}

inline engine::StaticObstacleDef Polygon(std::vector<engine::Vec2> vertices) {
  engine::StaticObstacleDef o;
  o.shape = engine::StaticShape::kPolygon;
  o.vertices = std::move(vertices);
  return o;
}

}  // namespace mrcov::test
