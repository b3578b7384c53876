#include "imaging/SaintVenantTorsion.h"

#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <opencv2/imgproc.hpp>

#include "core/Error.h"

namespace petiolab::imaging {

namespace {

// The section's cells: its box with a one-cell frame of background, resampled
// if it has too many cells, and the size of a cell.
struct CellGrid {
    cv::Mat grid;  // CV_8U 0/255
    double cdx = 0.0, cdy = 0.0;
};

// Crop with a one-cell frame of background, then resample if too many cells.
CellGrid cropToCells(const cv::Mat& maskIn, const cv::Rect& bbox, double dx, double dy, int maxCells) {
    CellGrid cells;
    cv::Mat& grid = cells.grid;
    cv::copyMakeBorder(maskIn(bbox) != 0, grid, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    double cdx = dx, cdy = dy;
    const int count = cv::countNonZero(grid);
    if (maxCells > 0 && count > maxCells) {
        const double f = std::sqrt(static_cast<double>(maxCells) / count);
        const int w = std::max(3, static_cast<int>(std::round(bbox.width * f)));
        const int h = std::max(3, static_cast<int>(std::round(bbox.height * f)));
        cv::Mat inner = grid(cv::Rect(1, 1, bbox.width, bbox.height)), small;
        cv::resize(inner, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
        cdx = dx * bbox.width / w;
        cdy = dy * bbox.height / h;
        small = small >= 128;
        cv::copyMakeBorder(small, grid, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
    }
    cells.cdx = cdx;
    cells.cdy = cdy;
    return cells;
}

// The unknowns of the Poisson problem: one per material cell, then one per hole.
struct Unknowns {
    cv::Mat holeLabels;            // CV_32S background components of the grid
    std::vector<int> holeIndex;    // label -> hole number
    cv::Mat index;                 // CV_32S unknown of each material cell, -1 elsewhere
    int n = 0, nMaterial = 0;
    std::vector<double> holeArea;  // m², per hole
};

Unknowns numberUnknowns(const cv::Mat& grid, double cdx, double cdy) {
    Unknowns u;
    // Background regions not reaching the frame are holes (4-connected, the
    // dual of the material's 8-connectivity is what a face-based scheme sees).
    cv::Mat background = grid == 0;
    cv::Mat& holeLabels = u.holeLabels;
    const int nBg = cv::connectedComponents(background, holeLabels, 4, CV_32S);
    std::vector<int>& holeIndex = u.holeIndex;
    holeIndex.assign(static_cast<size_t>(nBg), -1);
    std::vector<char> touchesFrame(static_cast<size_t>(nBg), 0);
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c)
            if (r == 0 || c == 0 || r == grid.rows - 1 || c == grid.cols - 1)
                touchesFrame[static_cast<size_t>(holeLabels.at<int>(r, c))] = 1;

    // Unknowns: material cells first, then one per hole.
    cv::Mat& index = u.index;
    index = cv::Mat(grid.size(), CV_32S, cv::Scalar(-1));
    int n = 0;
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c)
            if (grid.at<uchar>(r, c)) index.at<int>(r, c) = n++;
    const int nMaterial = n;
    std::vector<double>& holeArea = u.holeArea;
    for (int l = 1; l < nBg; ++l)
        if (!touchesFrame[static_cast<size_t>(l)]) {
            holeIndex[static_cast<size_t>(l)] = n++;
            holeArea.push_back(0.0);
        }
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c)
            if (!grid.at<uchar>(r, c)) {
                const int hIdx = holeIndex[static_cast<size_t>(holeLabels.at<int>(r, c))];
                if (hIdx >= 0) holeArea[static_cast<size_t>(hIdx - nMaterial)] += cdx * cdy;
            }
    u.n = n;
    u.nMaterial = nMaterial;
    return u;
}

// A φ = rhs over the unknowns.
struct LinearSystem {
    Eigen::SparseMatrix<double> A;
    Eigen::VectorXd rhs;
};

// Finite-volume assembly: flux through a face = conductance × jump, with
// conductance (face length / centre distance) = dy/dx across x-faces and
// dx/dy across y-faces; a face on the boundary is half a cell away (×2).
LinearSystem assemble(const cv::Mat& grid, const Unknowns& u, double cdx, double cdy) {
    const cv::Mat& index = u.index;
    const cv::Mat& holeLabels = u.holeLabels;
    const std::vector<int>& holeIndex = u.holeIndex;
    const std::vector<double>& holeArea = u.holeArea;
    const int n = u.n, nMaterial = u.nMaterial;
    const double gx = cdy / cdx, gy = cdx / cdy, cellArea = cdx * cdy;
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(static_cast<size_t>(nMaterial) * 5 + 16);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    std::vector<double> holeDiag(holeArea.size(), 0.0);
    const int dr[4] = {0, 0, 1, -1}, dc[4] = {1, -1, 0, 0};
    for (int r = 1; r < grid.rows - 1; ++r) {
        for (int c = 1; c < grid.cols - 1; ++c) {
            const int p = index.at<int>(r, c);
            if (p < 0) continue;
            double diag = 0.0;
            for (int k = 0; k < 4; ++k) {
                const double g = (k < 2) ? gx : gy;
                const int q = index.at<int>(r + dr[k], c + dc[k]);
                if (q >= 0) {  // material neighbour
                    diag += g;
                    if (q > p) {
                        triplets.emplace_back(p, q, -g);
                        triplets.emplace_back(q, p, -g);
                    }
                    continue;
                }
                const int hIdx = holeIndex[static_cast<size_t>(holeLabels.at<int>(r + dr[k], c + dc[k]))];
                diag += 2.0 * g;
                if (hIdx >= 0) {  // face on a hole: coupled to the hole's constant
                    triplets.emplace_back(p, hIdx, -2.0 * g);
                    triplets.emplace_back(hIdx, p, -2.0 * g);
                    holeDiag[static_cast<size_t>(hIdx - nMaterial)] += 2.0 * g;
                }  // else outer boundary: φ = 0, nothing to couple
            }
            triplets.emplace_back(p, p, diag);
            rhs[p] = 2.0 * cellArea;
        }
    }
    for (size_t h = 0; h < holeArea.size(); ++h) {
        const int idx = nMaterial + static_cast<int>(h);
        triplets.emplace_back(idx, idx, holeDiag[h]);
        rhs[idx] = 2.0 * holeArea[h];
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(triplets.begin(), triplets.end());
    return {std::move(A), std::move(rhs)};
}

// Sparse Cholesky (LDLᵀ) of the symmetric positive definite system.
Eigen::VectorXd solveSystem(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& rhs, Feedback& feedback) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    solver.compute(A);
    if (solver.info() != Eigen::Success) throw Error("torsion: the sparse factorisation failed");
    feedback.throwIfCancelled();
    Eigen::VectorXd phi = solver.solve(rhs);
    if (solver.info() != Eigen::Success) throw Error("torsion: the sparse solve failed");
    return phi;
}

// φ on the grid: the cell's unknown in the material, the hole's constant in a
// hole, 0 outside.
cv::Mat stressFunction(const cv::Mat& grid, const Unknowns& u, const Eigen::VectorXd& phi) {
    cv::Mat out(grid.size(), CV_32F, cv::Scalar(0));
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.cols; ++c) {
            const int p = u.index.at<int>(r, c);
            if (p >= 0) out.at<float>(r, c) = static_cast<float>(phi[p]);
            else {
                const int hIdx = u.holeIndex[static_cast<size_t>(u.holeLabels.at<int>(r, c))];
                if (hIdx >= 0) out.at<float>(r, c) = static_cast<float>(phi[hIdx]);
            }
        }
    return out;
}

}  // namespace

TorsionSolution SaintVenantTorsion::solve(const cv::Mat& maskIn, double dx, double dy, const Options& options,
                                          Feedback& feedback) {
    CV_Assert(maskIn.type() == CV_8U);
    TorsionSolution out;
    // Only the section's box is touched: a full-frame copy of a large image
    // costs more than the box itself.
    const cv::Rect bbox = maskIn.cols > 2 ? cv::boundingRect(maskIn) : cv::boundingRect(maskIn != 0);
    if (bbox.area() == 0) throw Error("torsion: the section mask is empty");

    const cv::Rect roi(bbox.x - 1, bbox.y - 1, bbox.width + 2, bbox.height + 2);
    const CellGrid cells = cropToCells(maskIn, bbox, dx, dy, options.maxCells);
    const cv::Mat& grid = cells.grid;
    const double cdx = cells.cdx, cdy = cells.cdy;
    out.cellDx = cdx;
    out.cellDy = cdy;
    out.roiPx = roi;

    const Unknowns u = numberUnknowns(grid, cdx, cdy);
    const int n = u.n, nMaterial = u.nMaterial;
    const std::vector<double>& holeArea = u.holeArea;
    out.holes = static_cast<int>(holeArea.size());
    out.cells = n;
    feedback.throwIfCancelled();

    const LinearSystem system = assemble(grid, u, cdx, cdy);
    feedback.throwIfCancelled();

    const Eigen::VectorXd phi = solveSystem(system.A, system.rhs, feedback);

    // K = 2 ∫ φ dA, each hole counting with its constant over its area.
    const double cellArea = cdx * cdy;  // the product assemble() used
    double integral = 0.0;
    for (int i = 0; i < nMaterial; ++i) integral += phi[i] * cellArea;
    for (size_t h = 0; h < holeArea.size(); ++h) integral += phi[nMaterial + static_cast<int>(h)] * holeArea[h];
    out.K = 2.0 * integral;
    out.solved = std::isfinite(out.K) && out.K > 0.0;

    if (options.keepStressFunction) out.phi = stressFunction(grid, u, phi);
    return out;
}

}  // namespace petiolab::imaging
