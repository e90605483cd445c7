#include "flow/linear_system.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "core/error.hpp"

namespace freeboard::flow {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct LinearSolver::Backends {
  Eigen::SimplicialLDLT<SparseMatrix> cholesky;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>
      conjugate_gradient;
  Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>> bicgstab;
};

LinearSolver::LinearSolver(LinearSolverKind kind, bool is_symmetric, double tolerance)
    : m_kind(kind), m_is_symmetric(is_symmetric), m_tolerance(tolerance), m_backends(std::make_unique<Backends>()) {}
LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

void LinearSolver::solve(const LinearSystem& system, Eigen::VectorXd& solution, const std::string& what,
                         bool reuse_factorisation) {
  m_last_iterations = 0;
  if (system.n_rows == 0) return;
  const bool is_direct =
      m_kind == LinearSolverKind::direct || (m_kind == LinearSolverKind::automatic && m_is_symmetric);
  if (is_direct && reuse_factorisation && m_pattern_analysed) {
    solution = m_is_symmetric ? Eigen::VectorXd(m_backends->cholesky.solve(system.right_hand_side))
                              : Eigen::VectorXd(m_backends->lu.solve(system.right_hand_side));
    return;
  }
  m_matrix.resize(system.n_rows, system.n_rows);
  m_matrix.setFromTriplets(system.entries.begin(), system.entries.end());
  if (solution.size() != system.n_rows) solution.setZero(system.n_rows);

  if (is_direct) {
    auto factorise_and_solve = [&](auto& factorisation) {
      if (!m_pattern_analysed) factorisation.analyzePattern(m_matrix);
      m_pattern_analysed = true;
      factorisation.factorize(m_matrix);
      FREEBOARD_CHECK(factorisation.info() == Eigen::Success, SolverError,
                      what << ": the sparse factorisation failed (singular or indefinite matrix)");
      solution = factorisation.solve(system.right_hand_side);
    };
    if (m_is_symmetric) factorise_and_solve(m_backends->cholesky);
    else factorise_and_solve(m_backends->lu);
    return;
  }
  auto iterate = [&](auto& krylov) {
    krylov.setTolerance(m_tolerance);
    krylov.setMaxIterations(std::max(100, 2 * system.n_rows));
    krylov.compute(m_matrix);
    FREEBOARD_CHECK(krylov.info() == Eigen::Success, SolverError, what << ": the preconditioner could not be built");
    solution = krylov.solveWithGuess(system.right_hand_side, solution);
    m_last_iterations = static_cast<int>(krylov.iterations());
    FREEBOARD_CHECK(krylov.info() == Eigen::Success, SolverError,
                    what << ": the iterative solver did not reach the relative tolerance " << m_tolerance << " in "
                         << krylov.iterations() << " iterations (error " << krylov.error() << ")");
  };
  if (m_is_symmetric) iterate(m_backends->conjugate_gradient);
  else iterate(m_backends->bicgstab);
}

}  // namespace freeboard::flow
