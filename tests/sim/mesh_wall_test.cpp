// Triangle-mesh fixtures (sim/TriangleMesh.h): sphere-triangle contact in the
// face, edge and vertex regions, the Hertz force on a flat mesh, and three-point
// bending with mesh supports and indenter against the analytic cylinders.
// References: Hertz sphere on a flat, F = 4/3 E* sqrt(R) d^(3/2) (Johnson 1985,
// Contact Mechanics, eq. 4.22 with R the sphere's radius); nearest points and
// normals worked by hand for the triangle (0,0,0), (1,0,0), (0,1,0) mm.
#include <gtest/gtest.h>

#include <cmath>

#include "SimTestSupport.h"
#include "core/Feedback.h"
#include "sim/DemRun.h"

using namespace petiolab;
using namespace petiolab::sim;
using namespace petiolab::sim::test;

namespace {

constexpr double kMm = 1e-3;

// Force on a resting sphere pressed `overlap` into the wall at `where` (x, y on z = 0).
double restingForce(const Wall& wall, double x, double y, double overlap) {
    const double E = 3.4e6, nu = 0.27, R = 1e-3;
    auto w = makeWorld(singleMaterial(E, nu, 862.0, 0.3, 0.5, 0.0), 1e-7);
    w->particles().add({x, y, R - overlap}, R, 862.0, 0);
    w->addWall(wall);
    w->initialize();
    return w->wallReaction(0).z();  // force ON the wall: downwards is negative
}

}  // namespace

TEST(TriangleMesh, NearestPointRegionsAndNormals) {
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    // Above the face: the foot of the perpendicular.
    ClosestPoint q = closestPointOnTriangle({0.2, 0.3, 0.5}, a, b, c);
    EXPECT_EQ(q.region, TriangleRegion::Face);
    EXPECT_NEAR((q.point - Vec3(0.2, 0.3, 0)).norm(), 0.0, 1e-15);
    // Outside edge ab: the nearest point is on the edge, at x = 0.5.
    q = closestPointOnTriangle({0.5, -0.3, 0.3}, a, b, c);
    EXPECT_EQ(q.region, TriangleRegion::Edge);
    EXPECT_NEAR((q.point - Vec3(0.5, 0, 0)).norm(), 0.0, 1e-15);
    // Outside the hypotenuse bc: nearest (0.5, 0.5, 0) for a point on its outer normal.
    q = closestPointOnTriangle({0.7, 0.7, 0.1}, a, b, c);
    EXPECT_EQ(q.region, TriangleRegion::Edge);
    EXPECT_NEAR((q.point - Vec3(0.5, 0.5, 0)).norm(), 0.0, 1e-15);
    // Beyond vertex a.
    q = closestPointOnTriangle({-0.3, -0.3, 0.4}, a, b, c);
    EXPECT_EQ(q.region, TriangleRegion::Vertex);
    EXPECT_NEAR(q.point.norm(), 0.0, 1e-15);

    // The same regions seen by a sphere through the wall: normal from the nearest point to the centre.
    TriangleMesh m;
    m.vertices = {a * kMm, b * kMm, c * kMm};
    m.triangles = {{0, 1, 2}};
    const Wall w = Wall::fromMesh("triangle", Vec3::Zero(), m, 0);
    const double r = 0.5 * kMm;
    WallContactGeometry g = wallContact(w, Vec3(0.5, -0.3, 0.3) * kMm, r);
    ASSERT_TRUE(g.touching);
    EXPECT_EQ(g.region, TriangleRegion::Edge);
    EXPECT_NEAR((g.normal - Vec3(0, -1, 1).normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(g.overlap, r - std::sqrt(0.18) * kMm, 1e-15);
    g = wallContact(w, Vec3(-0.2, -0.2, 0.1) * kMm, r);
    ASSERT_TRUE(g.touching);
    EXPECT_EQ(g.region, TriangleRegion::Vertex);
    EXPECT_NEAR((g.normal - Vec3(-2, -2, 1).normalized()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(g.overlap, r - 0.3 * kMm, 1e-15);
    EXPECT_FALSE(wallContact(w, Vec3(0.5, -0.6, 0.0) * kMm, r).touching);  // 0.6 mm from the edge
}

TEST(TriangleMesh, SphereOnFlatTwoTriangleMeshFeelsTheHertzForceOfThePlane) {
    const double E = 3.4e6, nu = 0.27, R = 1e-3, d = 2e-6;
    const double Estar = 1.0 / (2.0 * (1 - nu * nu) / E);  // sphere and wall of the same material
    const double hertz = 4.0 / 3.0 * Estar * std::sqrt(R) * std::pow(d, 1.5);
    const Wall plane = Wall::plane("floor", Vec3::Zero(), {0, 0, 1}, 0);
    const Wall mesh = Wall::fromMesh("floor mesh", Vec3::Zero(), meshSquare(10 * kMm, {0, 0, 1}), 0);
    EXPECT_NEAR(-restingForce(plane, 1 * kMm, 2 * kMm, d) / hertz, 1.0, 1e-9);
    EXPECT_NEAR(-restingForce(mesh, 1 * kMm, 2 * kMm, d) / hertz, 1.0, 1e-9);       // inside one triangle
    EXPECT_NEAR(-restingForce(mesh, 1.5 * kMm, 1.5 * kMm, d) / hertz, 1.0, 1e-9);   // on the shared diagonal
}

TEST(TriangleMesh, MeshCylinderFacetsTouchTheCircleAtTheirVertices) {
    const TriangleMesh m = meshCylinder(5 * kMm, 10 * kMm, {0, 1, 0}, 64);
    EXPECT_EQ(m.triangles.size(), 128u);
    for (const Vec3& v : m.vertices) EXPECT_NEAR(std::hypot(v.x(), v.z()), 5 * kMm, 1e-15);
    const Wall w = Wall::fromMesh("support", Vec3::Zero(), m, 0);
    // A sphere straight above the axis rests on the vertex line at the top (z = r).
    const WallContactGeometry g = wallContact(w, {0, 1 * kMm, 5.9 * kMm}, 1 * kMm);
    ASSERT_TRUE(g.touching);
    EXPECT_NEAR(g.overlap, 0.1 * kMm, 1e-12);
    EXPECT_NEAR((g.normal - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
}

TEST(TriangleMesh, BendingWithMeshFixturesGivesTheAnalyticCylinderPeak) {
    // The coarse 70 mm petiole of the calibration, with the supports and the indenter
    // as 64-facet meshes. A facet is flat where the cylinder is curved (R* = r, not
    // r R/(r + R) at the contact), so the contacts are a little stiffer; the peak is a
    // property of the beam and must agree within 3 %.
    test::StudyBendingRun run = test::coarseStudyBending();
    NullFeedback fb;
    const DemRunReport analytic = runDemTest(run.params, run.geometry, run.protocol, run.settings, fb);
    run.settings.fixtures = "mesh";
    const DemRunReport mesh = runDemTest(run.params, run.geometry, run.protocol, run.settings, fb);
    EXPECT_TRUE(mesh.meshFixtures);
    EXPECT_TRUE(mesh.test.quasiStatic);
    std::printf("bending peak: analytic cylinders %.4f N, mesh cylinders %.4f N\n",
                analytic.test.features.at("peak_force_N"), mesh.test.features.at("peak_force_N"));
    EXPECT_NEAR(mesh.test.features.at("peak_force_N") / analytic.test.features.at("peak_force_N"), 1.0, 0.03);
}
