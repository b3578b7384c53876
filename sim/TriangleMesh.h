#pragma once
// Triangle-mesh fixtures: a surface given as vertices and triangles, moved as a
// rigid wall (sim/Wall.h, WallShape::Mesh). A sphere touches the mesh at the
// point of the surface nearest its centre; that point lies on a triangle's face,
// on one of its edges or at a vertex (the Voronoi regions of the triangle), and
// the contact normal runs from it to the centre. Taking the one nearest point
// over all triangles counts a sphere once where it rests across an edge of a flat
// or convex mesh (the supports and the indenter).
#include <array>
#include <vector>

#include "sim/Vec3.h"

namespace petiolab::sim {

enum class TriangleRegion : unsigned char { Face, Edge, Vertex };

struct ClosestPoint {
    Vec3 point{0, 0, 0};
    TriangleRegion region = TriangleRegion::Face;
};

// Nearest point of triangle (a, b, c) to p, and the region it lies in
// (Voronoi regions of the vertices, then of the edges, else the face).
ClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

struct TriangleMesh {
    std::vector<Vec3> vertices;                 // in the wall's frame: relative to Wall::point
    std::vector<std::array<int, 3>> triangles;  // vertex indices
    double boundingRadius() const;              // of the vertices about the frame's origin
};

// The lateral surface of a cylinder of the given radius and half length, axis
// along `axis` through the origin, as `segments` flat facets (2 triangles each)
// whose vertices lie on the circle. Faceting makes it slightly smaller than the
// analytic cylinder between vertices (by r (1 - cos(pi/segments))).
TriangleMesh meshCylinder(double radius, double halfLength, const Vec3& axis, int segments);

// Two triangles: a square of side `side` centred on the origin, normal `normal`.
TriangleMesh meshSquare(double side, const Vec3& normal);

}  // namespace petiolab::sim
