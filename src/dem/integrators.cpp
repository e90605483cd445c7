// Particle integrators: one loop per scheme over all particles, threaded (each particle independent);
// frozen particles (Particles::is_frozen) are skipped.
#include "dem/integrators.hpp"

namespace freeboard::dem {

namespace {

Vec3 angular_acceleration(const Particles& particles, std::size_t i) {
  const double inertia = 0.4 * particles.mass[i] * particles.radius[i] * particles.radius[i];
  return (1.0 / inertia) * particles.torque[i];
}

Vec3 acceleration(const Particles& particles, std::size_t i, const Vec3& gravity) {
  return (1.0 / particles.mass[i]) * particles.force[i] + gravity;
}

// The velocity Verlet half kick of particle i: v += (dt/2) a, omega += (dt/2) alpha.
void half_kick(Particles& particles, std::size_t i, const Vec3& gravity, double time_step) {
  const double half = 0.5 * time_step;
  particles.velocity[i] += half * acceleration(particles, i, gravity);
  particles.angular_velocity[i] += half * angular_acceleration(particles, i);
}

}  // namespace

void advance_adams_bashforth(Particles& particles, const Vec3& gravity, double time_step) {
  if (particles.history.velocity[0].size() != particles.size()) particles.allocate_history();
  // Weights of f^n, f^{n-1}, f^{n-2} for the available history (Euler, AB2, AB3).
  double w0 = 1.0, w1 = 0.0, w2 = 0.0;
  if (particles.n_history_levels == 1) {
    w0 = 1.5;
    w1 = -0.5;
  } else if (particles.n_history_levels >= 2) {
    w0 = 23.0 / 12.0;
    w1 = -16.0 / 12.0;
    w2 = 5.0 / 12.0;
  }
  const double h0 = time_step * w0, h1 = time_step * w1, h2 = time_step * w2;
  auto& history = particles.history;
  const std::size_t n = particles.size();
  // The newest rates overwrite the oldest level in place and the two levels then swap roles, which
  // halves the history writes of this memory-bound loop compared with shifting every level.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (particles.is_frozen(i)) continue;
    const Vec3 v = particles.velocity[i];
    const Vec3 a = acceleration(particles, i, gravity);
    const Vec3 alpha = angular_acceleration(particles, i);
    particles.position[i] += h0 * v + h1 * history.velocity[0][i] + h2 * history.velocity[1][i];
    particles.velocity[i] += h0 * a + h1 * history.acceleration[0][i] + h2 * history.acceleration[1][i];
    particles.angular_velocity[i] +=
        h0 * alpha + h1 * history.angular_acceleration[0][i] + h2 * history.angular_acceleration[1][i];
    history.velocity[1][i] = v;
    history.acceleration[1][i] = a;
    history.angular_acceleration[1][i] = alpha;
  }
  history.velocity[0].swap(history.velocity[1]);
  history.acceleration[0].swap(history.acceleration[1]);
  history.angular_acceleration[0].swap(history.angular_acceleration[1]);
  if (particles.n_history_levels < 2) ++particles.n_history_levels;
}

void heun_predict(Particles& particles, const Vec3& gravity, double time_step) {
  if (particles.history.velocity[0].size() != particles.size()) particles.allocate_history();
  auto& history = particles.history;
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (particles.is_frozen(i)) continue;
    history.velocity[1][i] = history.velocity[0][i];
    history.velocity[0][i] = particles.velocity[i];
    history.acceleration[1][i] = history.acceleration[0][i];
    history.acceleration[0][i] = acceleration(particles, i, gravity);
    history.angular_acceleration[1][i] = history.angular_acceleration[0][i];
    history.angular_acceleration[0][i] = angular_acceleration(particles, i);
    particles.position[i] += time_step * history.velocity[0][i];
    particles.velocity[i] += time_step * history.acceleration[0][i];
    particles.angular_velocity[i] += time_step * history.angular_acceleration[0][i];
  }
}

void heun_correct(Particles& particles, const Vec3& gravity, double time_step) {
  const double half = 0.5 * time_step;
  const auto& history = particles.history;
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (particles.is_frozen(i)) continue;
    // y* = y^n + h f^n, so y^{n+1} = y* + (h/2) (f* - f^n).
    const Vec3 predicted_velocity = particles.velocity[i];
    particles.position[i] += half * (predicted_velocity - history.velocity[0][i]);
    particles.velocity[i] =
        history.velocity[0][i] + half * (history.acceleration[0][i] + acceleration(particles, i, gravity));
    particles.angular_velocity[i] += half * (angular_acceleration(particles, i) - history.angular_acceleration[0][i]);
  }
  if (particles.n_history_levels < 2) ++particles.n_history_levels;
}

void velocity_verlet_kick_drift(Particles& particles, const Vec3& gravity, double time_step) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (particles.is_frozen(i)) continue;
    half_kick(particles, i, gravity, time_step);
    particles.position[i] += time_step * particles.velocity[i];
  }
}

void velocity_verlet_kick(Particles& particles, const Vec3& gravity, double time_step) {
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (!particles.is_frozen(i)) half_kick(particles, i, gravity, time_step);
}

}  // namespace freeboard::dem
