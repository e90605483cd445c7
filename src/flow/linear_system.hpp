// LinearSystem and LinearSolver: one sparse system A x = b of the gas solver and its solution.
//
// The assemblers push the same entries in the same order every time, so the sparsity pattern of each
// system never changes: a direct solver analyses it once (fill-reducing ordering) and only
// refactorises afterwards, and every later matrix is written straight into the stored one (a changed
// pattern is noticed, built and analysed afresh). Direct: Eigen's SimplicialLDLT for the symmetric pressure correction (its
// matrix is symmetric positive definite: a Dirichlet outlet, the compressibility term or a pinned cell
// removes the constant null space) and SparseLU for the momentum equations. Iterative: conjugate
// gradients with incomplete Cholesky, and BiCGSTAB with incomplete LU (threshold), started from the
// previous iterate; the momentum equations, diagonally dominant through the transient and drag terms,
// converge in a few Jacobi-preconditioned BiCGSTAB iterations. The automatic choice pairs those with the
// Cholesky factorisation of the pressure correction; `freeboard bench flow` measures all three.
#pragma once

#include <Eigen/Sparse>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flow/flow_settings.hpp"

namespace freeboard::flow {

struct LinearSystem {
  int n_rows = 0;
  std::vector<Eigen::Triplet<double>> entries;  // diagonal and off-diagonal coefficients
  Eigen::VectorXd right_hand_side;

  void reset(int rows) {
    n_rows = rows;
    entries.clear();
    right_hand_side.setZero(rows);
  }
};

class LinearSolver {
 public:
  LinearSolver(LinearSolverKind kind, bool is_symmetric, double tolerance);
  ~LinearSolver();
  LinearSolver(LinearSolver&&) noexcept;
  LinearSolver& operator=(LinearSolver&&) noexcept;

  // Solves `system`; `solution` holds the initial guess on entry (iterative solvers) and the answer on
  // exit. Throws SolverError naming `what` if the factorisation or the iteration fails. With
  // `reuse_factorisation` a direct solver keeps the factors of its last matrix and only its right-hand
  // side is new (iterative solvers ignore it).
  void solve(const LinearSystem& system, Eigen::VectorXd& solution, const std::string& what,
             bool reuse_factorisation = false);

  // Iterations of the last iterative solve (0 for direct solves).
  int last_iterations() const { return m_last_iterations; }

 private:
  struct Backends;
  LinearSolverKind m_kind;
  bool m_is_symmetric;
  double m_tolerance;
  int m_last_iterations = 0;
  bool m_pattern_analysed = false;
  Eigen::SparseMatrix<double> m_matrix;
  // The assemblers push the same entries in the same order every time: after the first matrix, the
  // coefficients are written straight into its storage (setFromTriplets sorts and merges them anew).
  void load_matrix(const LinearSystem& system);
  std::vector<std::size_t> m_value_of_entry;          // entry k -> its index in m_matrix's values
  std::vector<std::pair<int, int>> m_entry_position;  // entry k's (row, column), to detect a new pattern
  std::vector<std::uint8_t> m_is_first_at_position;   // entry k is the first at its position
  std::unique_ptr<Backends> m_backends;
};

}  // namespace freeboard::flow
