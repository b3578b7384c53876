#include "sim/TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.h"

namespace petiolab::sim {

ClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    // Barycentric tests on the edge vectors: the point projects into a vertex
    // region when it lies behind both edges there, into an edge region when it lies
    // outside that edge but between the two perpendicular planes at its ends.
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleRegion::Vertex};
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return {b, TriangleRegion::Vertex};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, TriangleRegion::Edge};
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return {c, TriangleRegion::Vertex};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, TriangleRegion::Edge};
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleRegion::Edge};
    const double denom = 1.0 / (va + vb + vc);
    return {a + ab * (vb * denom) + ac * (vc * denom), TriangleRegion::Face};
}

double TriangleMesh::boundingRadius() const {
    double r = 0.0;
    for (const Vec3& v : vertices) r = std::max(r, v.norm());
    return r;
}

namespace {

// Two unit vectors perpendicular to the unit vector n (and to each other).
void perpendiculars(const Vec3& n, Vec3& u, Vec3& v) {
    const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    u = n.cross(helper).normalized();
    v = n.cross(u);
}

}  // namespace

TriangleMesh meshCylinder(double radius, double halfLength, const Vec3& axis, int segments) {
    if (!(radius > 0.0) || !(halfLength > 0.0) || segments < 3 || axis.norm() == 0.0)
        throw Error("a mesh cylinder needs a radius, a length, an axis and at least 3 segments");
    const Vec3 n = axis.normalized();
    Vec3 u, v;
    perpendiculars(n, u, v);
    TriangleMesh m;
    for (int s = 0; s < segments; ++s) {
        const double phi = 2.0 * std::numbers::pi * s / segments;
        const Vec3 rim = radius * (std::cos(phi) * u + std::sin(phi) * v);
        m.vertices.push_back(rim - halfLength * n);
        m.vertices.push_back(rim + halfLength * n);
    }
    for (int s = 0; s < segments; ++s) {
        const int a = 2 * s, b = 2 * s + 1, c = 2 * ((s + 1) % segments), d = c + 1;
        m.triangles.push_back({a, c, b});
        m.triangles.push_back({b, c, d});
    }
    return m;
}

TriangleMesh meshSquare(double side, const Vec3& normal) {
    if (!(side > 0.0) || normal.norm() == 0.0) throw Error("a mesh square needs a side and a normal");
    Vec3 u, v;
    perpendiculars(normal.normalized(), u, v);
    const double h = 0.5 * side;
    TriangleMesh m;
    m.vertices = {-h * u - h * v, h * u - h * v, h * u + h * v, -h * u + h * v};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

}  // namespace petiolab::sim
