// Products of the small dynamic-size matrices of the Kalman filters (n <= ~20 states and outputs):
// a column kernel without the packing and blocking of Eigen's general product, which at 14 x 14
// costs ~5 times the instructions of the arithmetic (callgrind, docs/benchmarks.md). Private to the
// filters (ekf.cpp); docs/observer.md sec. 10.6.
#pragma once

#include <Eigen/Core>

namespace moto::obs::detail {

/// C = A B, or C += A B with `accumulate` (C then already r x c). A: r x k, B: k x c (any units);
/// C is resized to r x c unless accumulating, and must not alias A or B. Each entry is the sum over
/// l = 0..k-1 of A(i, l) B(l, j) in that order (no FMA contraction), so the result does not depend
/// on the instruction set the kernel runs with.
void multiply(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Eigen::MatrixXd& C, bool accumulate = false);

}  // namespace moto::obs::detail
