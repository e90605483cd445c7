#include "flow/linear_system.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>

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

void LinearSolver::load_matrix(const LinearSystem& system) {
  const std::vector<Eigen::Triplet<double>>& entries = system.entries;
  bool same_pattern = m_matrix.rows() == system.n_rows && m_value_of_entry.size() == entries.size();
  for (std::size_t k = 0; k < entries.size() && same_pattern; ++k)
    same_pattern = entries[k].row() == m_entry_position[k].first && entries[k].col() == m_entry_position[k].second;
  if (same_pattern) {
    // Repeated entries summed in entry order, as setFromTriplets sums them: bitwise the same values.
    double* values = m_matrix.valuePtr();
    for (std::size_t k = 0; k < entries.size(); ++k) {
      double& value = values[m_value_of_entry[k]];
      value = m_is_first_at_position[k] ? entries[k].value() : value + entries[k].value();
    }
    return;
  }
  // A new pattern: built afresh, and a direct solver analyses it again.
  m_pattern_analysed = false;
  m_matrix.resize(system.n_rows, system.n_rows);
  m_matrix.setFromTriplets(entries.begin(), entries.end());
  m_matrix.makeCompressed();
  // Where each entry's coefficient lives in the compressed storage, for the next matrix of this pattern.
  m_value_of_entry.resize(entries.size());
  m_entry_position.resize(entries.size());
  m_is_first_at_position.assign(entries.size(), 0);
  std::vector<std::uint8_t> is_seen(std::size_t(m_matrix.nonZeros()), 0);
  const double* values = m_matrix.valuePtr();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::size_t position = std::size_t(&m_matrix.coeffRef(entries[k].row(), entries[k].col()) - values);
    m_value_of_entry[k] = position;
    m_entry_position[k] = {entries[k].row(), entries[k].col()};
    m_is_first_at_position[k] = is_seen[position] == 0 ? 1 : 0;
    is_seen[position] = 1;
  }
}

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
  load_matrix(system);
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
