#pragma once
// A cheap analytic stand-in for the DEM simulator in the widget tests: each
// virtual test's feature is a known quadratic of the five bond factors in
// coded units (u = (p - mid) / halfRange over the study's Table 3 ranges),
// plus seeded Gaussian noise, and its curve is a straight ramp to that peak.
// No DEM run is needed to produce a complete calibration/ folder.
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include "core/Simulator.h"

namespace petiolab::guitest {

class CalibrationStandIn : public Simulator {
public:
    // blockUntilCancelled: every run waits (checking cancel) so a test can
    // cancel a calibration in flight.
    explicit CalibrationStandIn(bool blockUntilCancelled = false) : block_(blockUntilCancelled) {}

    SimulationResult run(const SimulationRequest& q, Feedback& fb) override {
        while (block_) {
            fb.throwIfCancelled();
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        fb.throwIfCancelled();
        auto u = [&](const char* name, double lo, double hi) {
            return (q.parameters.get(name) - 0.5 * (lo + hi)) / (0.5 * (hi - lo));
        };
        const double u1 = u("bond_normal_stiffness_N_per_m3", 1.0e9, 5.0e9);
        const double u2 = u("bond_shear_stiffness_N_per_m3", 2.5e9, 7.5e9);
        const double u5 = u("bond_disk_scale", 1.0, 1.5);
        std::mt19937_64 rng(q.seed);
        const double a = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
        const double b = (static_cast<double>(rng() >> 11) + 0.5) / 9007199254740992.0;
        const double noise = 0.02 * std::sqrt(-2.0 * std::log(a)) * std::cos(2.0 * std::numbers::pi * b);
        SimulationResult r;
        double peak = 0.0, xEnd = 0.0;
        if (q.protocol.kind == TestKind::Bending) {
            peak = 6.0 + 2.0 * u1 + 0.4 * u2 + 1.2 * u5 + 0.3 * u1 * u1 + noise;  // N
            r.features["peak_force_N"] = peak;
            xEnd = 5e-3;
        } else if (q.protocol.kind == TestKind::Tension) {
            peak = 5.5 + 0.8 * u1 + 0.2 * u5 + noise;  // N
            r.features["peak_force_N"] = peak;
            xEnd = 3e-3;
        } else {
            const double torque_Nmm = 5.2 + 0.5 * u2 + 0.3 * u5 + noise;
            r.features["peak_torque_Nmm"] = torque_Nmm;
            peak = torque_Nmm * 1e-3;  // curves are SI: N·m
            xEnd = 1.0;                // rad
        }
        const bool torsion = q.protocol.kind == TestKind::Torsion;
        r.curve.xAxis = {torsion ? "angle" : "displacement", torsion ? Dimension::Angle : Dimension::Length,
                         torsion ? "rad" : "m"};
        r.curve.yAxis = {torsion ? "torque" : "force", torsion ? Dimension::Torque : Dimension::Force,
                         torsion ? "N·m" : "N"};
        for (int i = 0; i <= 600; ++i) {
            r.curve.x.push_back(xEnd * i / 600.0);
            r.curve.y.push_back(peak * i / 600.0);
        }
        r.features["broken_bond_fraction"] = 0.1;
        return r;
    }
    std::string version() const override { return "gui stand-in 1"; }

private:
    bool block_;
};

}  // namespace petiolab::guitest
