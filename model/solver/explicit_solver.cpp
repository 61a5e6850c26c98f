// Central-difference time loop (see docs/time_loop.md for the order of phases):
//   v(n+1/2) = v(n-1/2) + dt_avg f(n)/m ; constraints ; x(n+1) = x(n) + dt v(n+1/2) ;
//   f(n+1) from the elements ; dt(n+1) = safety * min over elements.
#include "model/contact/penalty_contact.hpp"
#include "model/elements/tet4.hpp"
#include "model/solver/energy_balance.hpp"
#include "model/solver/outputs.hpp"
#include "model/solver/rigid_bodies.hpp"
#include "model/solver/run.hpp"
#include "model/solver/step_phases.hpp"

#include <chrono>
#include <cmath>
#include <omp.h>
#include <sstream>

namespace blunt {

namespace {

std::string format_time(real t) {
  std::ostringstream o;
  o << t;
  return o.str();
}

std::string describe_inversion(const Model& m, const SolverState& s, index_t global_e) {
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    if (global_e >= block.size()) {
      global_e -= block.size();
      continue;
    }
    const auto& c = block.nodes[global_e];
    const Mat3 F =
        tet4::nodal_gradient({s.x[c[0]], s.x[c[1]], s.x[c[2]], s.x[c[3]]}, block.grad_N0[global_e]);
    std::ostringstream msg;
    msg << "element " << global_e << " of part '" << m.parts[block.part].name
        << "' inverted at t = " << s.time << " s (J = " << F.determinant()
        << "); reduce dt_safety, refine the mesh there, or use formulation = \"tet4_anp\"";
    return msg.str();
  }
  return "an element inverted";
}

// The element with the smallest altitude: the one a collapsing time step points at.
std::string describe_collapse(const Model& m, const SolverState& s, real first_dt, real dt) {
  real smallest = std::numeric_limits<real>::infinity();
  index_t which = 0, topo = 0;
  int part = -1;
  for (size_t b = 0; b < m.blocks.size(); ++b) {
    const TetBlock& block = m.blocks[b];
    for (index_t e = 0; e < block.size(); ++e, ++topo) {
      if (!s.blocks[b].alive[e]) continue;
      const auto& c = block.nodes[e];
      const std::array<Vec3, 4> x{s.x[c[0]], s.x[c[1]], s.x[c[2]], s.x[c[3]]};
      const real h = tet4::min_altitude(x, std::abs(tet4::signed_volume(x[0], x[1], x[2], x[3])));
      if (h < smallest) smallest = h, which = topo, part = block.part;
    }
  }
  std::ostringstream msg;
  msg << "the time step collapsed from " << first_dt << " s to " << dt << " s at t = " << s.time
      << " s: element " << which << " of part '" << (part >= 0 ? m.parts[part].name : "?")
      << "' is crushed to an altitude of " << smallest
      << " m; refine the mesh there, use formulation = \"tet4_anp\" or reduce the loading rate";
  return msg.str();
}

struct OutputClock { // due times for history rows and frames
  real interval = 0;
  real next = 0;
  bool due(real t, real end) const {
    return interval <= 0 || t >= next * (1 - 1e-12) || t >= end * (1 - 1e-12);
  }
  void advance(real t) {
    if (interval <= 0) return;
    while (next <= t * (1 + 1e-12))
      next += interval;
  }
};

} // namespace

RunStatistics run_model(const Model& m, Observer& observer) {
  // The case's thread count holds for this run only; the caller's setting is restored after.
  struct ThreadCount {
    int saved = omp_get_max_threads();
    explicit ThreadCount(int wanted) {
      if (wanted > 0) omp_set_num_threads(wanted);
    }
    ~ThreadCount() { omp_set_num_threads(saved); }
  } thread_count(m.run.threads);
  RunStatistics stats;
  stats.threads = omp_get_max_threads();
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };

  // Observer calls are timed apart so that ns per element per step measures the solver only.
  double output_seconds = 0;
  const auto timed = [&](auto&& call) {
    const double start = wall_seconds();
    call();
    output_seconds += wall_seconds() - start;
  };
  SolverState s = initial_state(m);
  timed([&] { observer.on_start(m.topology, history_columns(m)); });
  const real end = m.run.end_time;
  OutputClock history_clock{m.run.history_interval, 0};
  OutputClock frame_clock{m.run.frame_interval > 0 ? m.run.frame_interval : end, 0};

  ElementPassSettings settings{0, m.run.bulk_viscosity_quadratic, m.run.bulk_viscosity_linear,
                               true};
  ElementPassResult pass = compute_internal_forces(m, s, settings);
  compute_contact_forces(m, s, 0);
  EnergyReport energy0;
  bool have_energy0 = false;
  real dt_prev = 0, first_dt = 0;
  long elements = 0;
  for (const TetBlock& b : m.blocks)
    elements += b.size();
  stats.min_dt = std::numeric_limits<real>::infinity();

  auto last_progress = wall_seconds();
  for (;;) {
    // Stop on an invalid state: keep what was written, push the failing frame.
    std::string failure;
    if (pass.inverted != std::numeric_limits<index_t>::max())
      failure = describe_inversion(m, s, pass.inverted);
    else if (pass.non_finite)
      failure = "non-finite stress at t = " + format_time(s.time) + " s: the run went unstable";
    if (pass.failed > 0) {
      erode_failed_elements(m, s);
      refresh_contact_surfaces(m, s);
    }

    const real dt_stable = m.run.dt_safety * pass.min_dt;
    if (s.step == 0) first_dt = dt_stable;
    // A step that has collapsed by six orders of magnitude would never reach the end time: some
    // element is being crushed (Laghos stops the same way when its step "crashes").
    if (failure.empty() && s.step > 0 && dt_stable < 1e-6 * first_dt)
      failure = describe_collapse(m, s, first_dt, dt_stable);
    // Without deformable elements nothing limits the step: take a thousandth of the run, so
    // that rigid bodies rotate accurately and every output interval gets its rows and frames.
    const real dt_limit = std::isfinite(dt_stable) ? dt_stable : 1e-3 * end;
    const real dt = std::min(dt_limit, std::max(end - s.time, 0.0));
    // At the end (dt = 0) this still brings the velocities to t_n for the last outputs.
    if (failure.empty() && (dt_prev > 0 || dt > 0))
      update_velocities(m, 0.5 * dt_prev, 0.5 * dt, s);

    const bool rebounded = m.rebound_body >= 0 && s.rigid[m.rebound_body].velocity_full_step.dot(
                                                      m.rigid_bodies[m.rebound_body].velocity0) < 0;
    const bool at_end = s.time >= end * (1 - 1e-12) || !failure.empty() || rebounded;
    const bool history_due = history_clock.due(s.time, end) || at_end || s.step % 200 == 0;
    if (history_due) {
      const EnergyReport e = energy_report(m, s);
      if (!have_energy0) energy0 = e, have_energy0 = true;
      const real err = energy_error(e, energy0);
      stats.energy_error = err;
      if (history_clock.due(s.time, end) || at_end) {
        timed([&] { observer.on_history(history_row(m, s, dt, e, err)); });
        history_clock.advance(s.time);
      }
      if (failure.empty() && s.step > 10 && std::abs(err) > 0.5)
        failure = "energy balance error " + format_time(100 * err) +
                  " % at t = " + format_time(s.time) +
                  " s: the run went unstable; reduce dt_safety";
    }
    if (frame_clock.due(s.time, end) || at_end || !failure.empty()) {
      timed([&] { observer.on_frame(capture_frame(m, s)); });
      frame_clock.advance(s.time);
    }
    if (!failure.empty()) {
      stats.stop_reason = failure;
      break;
    }
    if (at_end) {
      stats.completed = true;
      break;
    }

    update_positions(m, dt, s);
    s.time += dt;
    ++s.step;
    dt_prev = dt;
    stats.min_dt = std::min(stats.min_dt, dt);
    stats.max_dt = std::max(stats.max_dt, dt);

    settings.dt = dt;
    settings.store_outputs = frame_clock.due(s.time, end);
    pass = compute_internal_forces(m, s, settings);
    compute_contact_forces(m, s, dt);

    if ((s.step & 63) == 0 && wall_seconds() - last_progress > 0.5) {
      last_progress = wall_seconds();
      timed([&] { observer.on_progress(Progress{s.time, end, s.step, last_progress}); });
    }
  }
  stats.steps = s.step;
  stats.end_time = s.time;
  stats.wall_seconds = wall_seconds();
  stats.output_seconds = output_seconds;
  if (s.step > 0 && elements > 0)
    stats.ns_per_element_step =
        1e9 * (stats.wall_seconds - output_seconds) / (double(elements) * double(s.step));
  if (!std::isfinite(stats.min_dt)) stats.min_dt = 0;
  return stats;
}

} // namespace blunt
