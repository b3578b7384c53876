#include "sim/Wall.h"

#include <cmath>

#include "core/Error.h"

namespace petiolab::sim {

Wall Wall::plane(std::string name, const Vec3& point, const Vec3& normal, int material) {
    if (normal.norm() == 0.0) throw Error("plane wall '" + name + "' needs a non-zero normal");
    Wall w;
    w.name = std::move(name);
    w.shape = WallShape::Plane;
    w.point = point;
    w.direction = normal.normalized();
    w.material = material;
    return w;
}

Wall Wall::cylinder(std::string name, const Vec3& centre, const Vec3& axis, double radius, double halfLength,
                    int material) {
    if (axis.norm() == 0.0 || !(radius > 0.0) || !(halfLength > 0.0))
        throw Error("cylinder '" + name + "' needs an axis, a radius and a length");
    Wall w;
    w.name = std::move(name);
    w.shape = WallShape::Cylinder;
    w.point = centre;
    w.direction = axis.normalized();
    w.radius = radius;
    w.halfLength = halfLength;
    w.material = material;
    return w;
}

Wall Wall::fromMesh(std::string name, const Vec3& origin, TriangleMesh mesh, int material) {
    if (mesh.triangles.empty()) throw Error("mesh wall '" + name + "' has no triangles");
    for (const auto& t : mesh.triangles)
        for (int v : t)
            if (v < 0 || v >= static_cast<int>(mesh.vertices.size()))
                throw Error("mesh wall '" + name + "' names a missing vertex " + std::to_string(v));
    Wall w;
    w.name = std::move(name);
    w.shape = WallShape::Mesh;
    w.point = origin;
    w.material = material;
    w.meshReach = mesh.boundingRadius();
    w.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
    return w;
}

WallContactGeometry wallContact(const Wall& wall, const Vec3& x, double r) {
    WallContactGeometry g;
    if (wall.shape == WallShape::Mesh) {
        const Vec3 rel = x - wall.point;
        if (rel.norm() > wall.meshReach + r) return g;
        const TriangleMesh& m = *wall.mesh;
        double best = r * r;
        ClosestPoint nearest;
        for (const auto& t : m.triangles) {
            const ClosestPoint q = closestPointOnTriangle(rel, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]);
            const double d2 = (rel - q.point).squaredNorm();
            if (d2 < best) {
                best = d2;
                nearest = q;
                g.touching = true;
            }
        }
        if (!g.touching) return g;
        const double dist = std::sqrt(best);
        if (dist == 0.0) {  // centre on the surface: no direction to push it
            g.touching = false;
            return g;
        }
        g.overlap = r - dist;
        g.normal = (rel - nearest.point) / dist;
        g.region = nearest.region;
        return g;
    }
    if (wall.shape == WallShape::Plane) {
        const double dist = (x - wall.point).dot(wall.direction);
        if (dist >= r || dist <= -r) return g;  // far side: a sphere through the plane is not held
        g.touching = true;
        g.overlap = r - dist;
        g.normal = wall.direction;
        return g;
    }
    const Vec3 rel = x - wall.point;
    const double s = rel.dot(wall.direction);
    if (std::abs(s) > wall.halfLength) return g;
    const Vec3 radial = rel - s * wall.direction;
    const double dist = radial.norm();
    if (dist >= wall.radius + r || dist == 0.0) return g;
    g.touching = true;
    g.overlap = wall.radius + r - dist;
    g.normal = radial / dist;
    g.wallCurvatureRadius = wall.radius;
    return g;
}

}  // namespace petiolab::sim
