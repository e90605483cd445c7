// LinearSolver's matrix reuse: a system of the same entry pattern is written straight into the stored
// matrix, which must give exactly the matrix (and so the solution) that setFromTriplets gives.
#include "flow/linear_system.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace freeboard::flow;

namespace {

// A tridiagonal, diagonally dominant, non-symmetric system whose diagonal is pushed as two entries
// (repeated entries are summed); `scale` changes every coefficient and the right-hand side.
LinearSystem tridiagonal(int n, double scale, bool with_corner) {
  LinearSystem system;
  system.reset(n);
  for (int row = 0; row < n; ++row) {
    if (row > 0) system.entries.emplace_back(row, row - 1, -1.0 * scale - 0.01 * row);
    system.entries.emplace_back(row, row, 2.5 * scale + 0.003 * row);
    if (row + 1 < n) system.entries.emplace_back(row, row + 1, -0.7 * scale);
    system.entries.emplace_back(row, row, 0.1 * scale * std::sin(row));
    system.right_hand_side[row] = std::cos(0.3 * row) * scale;
  }
  if (with_corner) system.entries.emplace_back(0, n - 1, 0.2 * scale);
  return system;
}

Eigen::VectorXd solve_fresh(LinearSolverKind kind, const LinearSystem& system) {
  LinearSolver solver(kind, false, 1e-12);
  Eigen::VectorXd solution = Eigen::VectorXd::Zero(system.n_rows);
  solver.solve(system, solution, "fresh");
  return solution;
}

}  // namespace

TEST_CASE("a matrix of a known pattern is loaded bitwise as setFromTriplets builds it", "[flow][unit]") {
  for (LinearSolverKind kind : {LinearSolverKind::direct, LinearSolverKind::automatic}) {
    LinearSolver solver(kind, false, 1e-12);
    Eigen::VectorXd solution = Eigen::VectorXd::Zero(40);
    solver.solve(tridiagonal(40, 1.0, false), solution, "first");
    // Same pattern, new values: they must replace the old ones (the solution would differ otherwise).
    const LinearSystem second = tridiagonal(40, 1.7, false);
    solution.setZero();
    solver.solve(second, solution, "second");
    const Eigen::VectorXd expected = solve_fresh(kind, second);
    CHECK((solution.array() == expected.array()).all());
    // The two systems' solutions differ by 0.55 in a norm of 5.7 (their row-dependent terms do not
    // scale), far above rounding: the check above could not pass with the first matrix left in place.
    CHECK((solution - solve_fresh(kind, tridiagonal(40, 1.0, false))).norm() > 1e-3);
    // A new pattern (one more entry) is noticed and built afresh.
    const LinearSystem third = tridiagonal(40, 0.9, true);
    solution.setZero();
    solver.solve(third, solution, "third");
    CHECK((solution.array() == solve_fresh(kind, third).array()).all());
  }
}
