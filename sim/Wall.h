#pragma once
// Fixtures: an infinite plane, a finite analytic cylinder (supports and indenter
// of the bending test) or a triangle mesh (sim/TriangleMesh.h), moved as rigid
// bodies with a prescribed velocity. The reaction force on each wall is measured
// every step.
#include <memory>
#include <string>

#include "sim/TriangleMesh.h"
#include "sim/Vec3.h"

namespace petiolab::sim {

enum class WallShape { Plane, Cylinder, Mesh };

struct Wall {
    std::string name;
    WallShape shape = WallShape::Plane;
    Vec3 point{0, 0, 0};     // plane: a point on it; cylinder: centre of its axis; mesh: its frame's origin
    Vec3 direction{0, 0, 1}; // plane: unit normal towards the particles; cylinder: unit axis
    double radius = 0.0;     // cylinder radius
    double halfLength = 0.0; // cylinder half length along the axis
    Vec3 velocity{0, 0, 0};  // prescribed translation velocity
    int material = 0;
    Vec3 displacement{0, 0, 0};  // accumulated since the start
    std::shared_ptr<const TriangleMesh> mesh;  // mesh walls: vertices relative to point
    double meshReach = 0.0;                    // mesh walls: bounding radius about point

    static Wall plane(std::string name, const Vec3& point, const Vec3& normal, int material);
    static Wall cylinder(std::string name, const Vec3& centre, const Vec3& axis, double radius, double halfLength,
                         int material);
    static Wall fromMesh(std::string name, const Vec3& origin, TriangleMesh mesh, int material);
};

struct WallContactGeometry {
    bool touching = false;
    double overlap = 0.0;
    Vec3 normal{0, 0, 0};    // from the wall to the sphere centre
    double wallCurvatureRadius = 0.0;  // 0 = flat (planes and mesh facets, edges, vertices)
    TriangleRegion region = TriangleRegion::Face;  // mesh walls: where the nearest point lies
};

// Geometry of the contact of a sphere (centre x, radius r) with the wall.
WallContactGeometry wallContact(const Wall& wall, const Vec3& x, double r);

}  // namespace petiolab::sim
