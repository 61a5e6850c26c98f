// Central-difference time loop (see docs/time_loop.md for the order of phases):
//   v(n+1/2) = v(n-1/2) + dt_avg f(n)/m ; constraints ; x(n+1) = x(n) + dt v(n+1/2) ;
//   f(n+1) from the elements ; dt(n+1) = safety * min over elements.
// run_model reads as the list of phases; TimeLoop holds what they share, and its clock books
// the wall time of each phase (RunStatistics::phases).
#include "model/contact/kinematic_contact.hpp"
#include "model/contact/penalty_contact.hpp"
#include "model/contact/tied_contact.hpp"
#include "model/solver/assembled_step.hpp"
#include "model/solver/contact_outcome.hpp"
#include "model/solver/energy_balance.hpp"
#include "model/solver/outputs.hpp"
#include "model/solver/rate_bins.hpp"
#include "model/solver/run.hpp"
#include "model/solver/step_phases.hpp"
#include "model/solver/stop_diagnostics.hpp"
#include "model/solver/wait_policy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <omp.h>
#include <sstream>

namespace blunt {

namespace {

std::string format_time(real t) {
  std::ostringstream o;
  o << t;
  return o.str();
}

struct OutputClock { // due times for history rows and frames: the multiples of the interval
  real interval = 0;
  real next = 0;
  bool due(real t, real end) const {
    return interval <= 0 || t >= next * (1 - 1e-12) || t >= end * (1 - 1e-12);
  }
  // The next due time is the first multiple of the interval past t, found in one step: an
  // interval far below the time step (1e-12 s) must not cost a loop over every multiple passed.
  void advance(real t) {
    if (interval <= 0) return;
    const real passed = std::floor(t * (1 + 1e-12) / interval);
    next = std::max(next, (passed + 1) * interval);
    if (next <= t * (1 + 1e-12)) next += interval; // the product rounded down onto t
  }
};

// With neither the case (threads = 0) nor OMP_NUM_THREADS naming a count, a run takes one
// thread per this many elements, up to the processor's: below it a second thread costs more
// in wake-ups and in node data moved between the cores than it saves. Measured on the liver
// drop (docs/time_loop.md, 2-vCPU EPYC VM, passive waiting): 5,974 tets 0.45 s on one thread
// and 0.53 s on two, quiet or beside a busy process; 17,227 tets 1.59-1.74 s on one and
// 1.35-1.48 s on two.
constexpr long elements_per_thread = 10000;

// The case's thread count holds for this run only; the caller's setting is restored after.
struct ThreadCount {
  int saved = omp_get_max_threads();
  ThreadCount(int wanted, long elements) {
    if (wanted > 0) {
      omp_set_num_threads(wanted);
    } else if (!std::getenv("OMP_NUM_THREADS")) {
      const long by_size = std::max(1L, elements / elements_per_thread);
      omp_set_num_threads(static_cast<int>(std::min<long>(saved, by_size)));
    }
  }
  ~ThreadCount() { omp_set_num_threads(saved); }
};

class TimeLoop {
public:
  TimeLoop(const Model& m, Observer& observer)
      : m_(m), observer_(observer),
        threads_(m.run.threads, static_cast<long>(m.topology.tets.size())), s_(initial_state(m)),
        end_(m.run.end_time), history_clock_{m.run.history_interval, 0},
        frame_clock_{m.run.frame_interval > 0 ? m.run.frame_interval : m.run.end_time, 0},
        settings_{0, m.run.bulk_viscosity_quadratic, m.run.bulk_viscosity_linear, true} {
    stats_.threads = omp_get_max_threads();
    stats_.wait_policy = omp_wait_policy();
    stats_.min_dt = std::numeric_limits<real>::infinity();
    stats_.min_stable_dt = std::numeric_limits<real>::infinity();
    if (m.run.mass_scaling_dt > 0 && m.run.assembled_step) {
      // Mass scaling lifts many elements to the same step, where the element estimate's
      // margin is thinnest: check it against the assembled model once (docs/time_loop.md).
      const double start = wall_seconds();
      stats_.assembled_step = estimate_assembled_step(m, m.summary.initial_dt);
      stats_.assembled_step_seconds = wall_seconds() - start;
    }
    clock_.skip(); // set-up is no phase
    observer_.on_start(m.topology, history_columns(m));
    clock_.lap(&PhaseSeconds::outputs);
    compute_forces(0);
    last_progress_ = wall_seconds();
  }

  // Phase 1-2: an invalid element pass stops the run; failed elements erode.
  void check_element_pass() {
    if (pass_.inverted != std::numeric_limits<index_t>::max())
      failure_ = describe_inversion(m_, s_, pass_.inverted);
    else if (pass_.non_finite)
      failure_ = "non-finite stress at t = " + format_time(s_.time) + " s: the run went unstable";
    if (pass_.inverted_eroded > 0 && inverted_eroded_ == 0) {
      // "element E of part 'P' inverted at t = T s", without the advice for a stopped run.
      const std::string what = describe_inversion(m_, s_, pass_.first_inverted_eroded);
      first_inverted_eroded_ = "the first: " + what.substr(0, what.find(" (J"));
    }
    inverted_eroded_ += pass_.inverted_eroded;
    if (pass_.failed > 0) {
      erode_failed_elements(m_, s_);
      refresh_contact_surfaces(m_, s_);
    }
  }

  // Phase 3: dt(n) from the element pass, cut to land on the end time. Multi-rate: the fine
  // step, renewed with the bins at the start of each cycle and cut so that the last cycle ends
  // on the end time.
  real next_step() {
    SubcycleState& sub = s_.subcycle;
    if (sub.on() && sub.cycle_step != 0) {
      lower_pending_nodes(m_, s_);
      return sub.fine_dt;
    }
    if (s_.step == 0 && stats_.assembled_step)
      stats_.step_factor = assembled_step_factor(stats_.assembled_step->critical_dt, pass_.min_dt);
    const real dt_stable = m_.run.dt_safety * pass_.min_dt * stats_.step_factor;
    const real ratio = m_.run.step_collapse_ratio;
    const bool erode = m_.run.step_collapse == RunCase::StepCollapse::erode;
    // The smallest stable step and when (min_dt also counts a last step cut to the end time).
    if (std::isfinite(dt_stable) && !(dt_stable >= stats_.min_stable_dt))
      stats_.min_stable_dt = dt_stable, stats_.min_stable_dt_time = s_.time;
    if (s_.step == 0) {
      first_dt_ = dt_stable;
      // Erosion acts on each element's own step, before the safety and assembled factors.
      if (erode && std::isfinite(pass_.min_dt)) settings_.collapse_dt = ratio * pass_.min_dt;
    }
    // A collapsing step is an event, never a silent slow-down: some element is being crushed
    // (Laghos stops the same way when its step "crashes"). With erosion the crushed elements
    // have gone at the pass; a step that still falls a thousand times lower stops the run.
    if (failure_.empty() && s_.step > 0 && dt_stable < (erode ? 1e-3 : 1) * ratio * first_dt_)
      failure_ = describe_collapse(m_, s_, first_dt_, dt_stable);
    // Without deformable elements nothing limits the step: take a thousandth of the run, so
    // that rigid bodies rotate accurately and every output interval gets its rows and frames.
    const real dt_limit = std::isfinite(dt_stable) ? dt_stable : 1e-3 * end_;
    const real left = std::max(end_ - s_.time, 0.0);
    if (m_.run.subcycling && failure_.empty()) {
      bin_by_stable_step(m_, m_.run.dt_safety * stats_.step_factor, dt_limit,
                         m_.run.subcycling_levels, s_);
      const real cycle_steps = real(1L << (sub.levels - 1));
      if (s_.time + cycle_steps * dt_limit > end_ * (1 - 1e-12)) sub.fine_dt = left / cycle_steps;
      return sub.fine_dt;
    }
    return std::min(dt_limit, left);
  }

  // Phase 4: v(n+1/2); at the end (dt = 0) this still brings the velocities to t_n.
  // The kinematic and tied contacts come first: they predict this update and correct it.
  void advance_velocities(real dt) {
    if (failure_.empty() && dt > 0) {
      const long searches = s_.contact.searches;
      apply_kinematic_contacts(m_, s_, 0.5 * dt_prev_, 0.5 * dt);
      apply_tied_contacts(m_, s_, 0.5 * dt_prev_, 0.5 * dt);
      if (s_.contact.searches != searches) queue_contact_nodes(m_, s_);
      if (std::string stop = contacts_.track(m_, s_); !stop.empty()) failure_ = std::move(stop);
      clock_.lap(&PhaseSeconds::contact_forces);
    }
    if (failure_.empty() && (dt_prev_ > 0 || dt > 0)) {
      update_velocities(m_, 0.5 * dt_prev_, 0.5 * dt, s_);
      contact_impulse_.add(s_, 0.5 * (dt_prev_ + dt));
    }
    clock_.lap(&PhaseSeconds::gather_update);
  }

  bool at_end() const {
    const bool rebounded =
        m_.rebound_body >= 0 && s_.rigid[m_.rebound_body].velocity_full_step.dot(
                                    m_.rigid_bodies[m_.rebound_body].velocity0) < 0;
    return s_.time >= end_ * (1 - 1e-12) || !failure_.empty() || rebounded;
  }

  // Phase 5: energy balance, history row and frame at t_n, when due.
  void write_outputs(real dt, bool at_end) {
    if (history_clock_.due(s_.time, end_) || at_end || s_.step % 200 == 0) check_energy(dt, at_end);
    if (frame_clock_.due(s_.time, end_) || at_end || !failure_.empty()) {
      observer_.on_frame(capture_frame(m_, s_));
      frame_clock_.advance(s_.time);
    }
    clock_.lap(&PhaseSeconds::outputs);
  }

  // Phase 6: x(n+1).
  void advance_positions(real dt) {
    update_positions(m_, dt, s_);
    s_.time += dt;
    ++s_.step;
    dt_prev_ = dt;
    if (SubcycleState& sub = s_.subcycle; sub.on())
      sub.cycle_step = (sub.cycle_step + 1) % (1L << (sub.levels - 1));
    stats_.min_dt = std::min(stats_.min_dt, dt);
    stats_.max_dt = std::max(stats_.max_dt, dt);
    clock_.lap(&PhaseSeconds::gather_update);
  }

  // Phases 7-8 at x(n+1): element pass and gather, contact search and forces.
  void compute_forces(real dt) {
    settings_.dt = dt;
    // Multi-rate: every evaluation stores its stress, so that a frame finds each element's
    // latest one, however long ago its bin was due.
    settings_.store_outputs = s_.step == 0 || frame_clock_.due(s_.time, end_) || s_.subcycle.on();
    if (s_.subcycle.on()) select_due_chunks(s_.subcycle);
    pass_ = compute_internal_forces(m_, s_, settings_, &clock_);
    const long searches = s_.contact.searches;
    search_contacts(m_, s_);
    if (s_.contact.searches != searches) queue_contact_nodes(m_, s_);
    clock_.lap(&PhaseSeconds::contact_search);
    apply_contact_forces(m_, s_, dt);
    clock_.lap(&PhaseSeconds::contact_forces);
  }

  void report_progress() {
    if ((s_.step & 63) != 0 || wall_seconds() - last_progress_ <= 0.5) return;
    last_progress_ = wall_seconds();
    observer_.on_progress(Progress{s_.time, end_, s_.step, last_progress_});
    clock_.lap(&PhaseSeconds::outputs);
  }

  bool stopped() const { return !failure_.empty(); }

  RunStatistics finish(bool completed) {
    contacts_.summarize(m_, s_, stats_);
    stats_.most_crushed = most_crushed_element(m_, s_);
    if (inverted_eroded_ > 0)
      stats_.warnings.push_back(
          std::to_string(inverted_eroded_) +
          " element(s) inverted within a step and eroded (step_collapse = \"erode\"), their "
          "stored energy unbooked; " +
          first_inverted_eroded_ + ". The forces after that are of a model without them.");
    stats_.completed = completed;
    stats_.stop_reason = failure_;
    stats_.steps = s_.step;
    stats_.end_time = s_.time;
    stats_.wall_seconds = wall_seconds();
    stats_.phases = clock_.seconds();
    stats_.output_seconds = stats_.phases.outputs;
    long elements = 0;
    for (const TetBlock& b : m_.blocks)
      elements += b.size();
    if (s_.step > 0 && elements > 0)
      stats_.ns_per_element_step = 1e9 * (stats_.wall_seconds - stats_.output_seconds) /
                                   (double(elements) * double(s_.step));
    if (!std::isfinite(stats_.min_dt)) stats_.min_dt = 0;
    if (!std::isfinite(stats_.min_stable_dt)) stats_.min_stable_dt = 0;
    if (s_.subcycle.on()) summarize_bins(elements);
    return stats_;
  }

private:
  double wall_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  }

  void summarize_bins(long elements) {
    const SubcycleState& sub = s_.subcycle;
    SubcyclingSummary& out = stats_.subcycling;
    out.on = true;
    out.element_updates = sub.element_updates;
    out.elements.assign(out.element_updates.size(), 0);
    out.nodes.assign(out.element_updates.size(), 0);
    out.elements_at_start = sub.elements_at_start;
    out.elements_at_start.resize(out.elements.size(), 0);
    out.own_bins_at_start = sub.own_bins_at_start;
    out.fine_nodes_at_start = sub.fine_nodes_at_start;
    for (size_t b = 0; b < sub.element_level.size(); ++b) {
      std::vector<long> part(out.elements.size(), 0);
      for (size_t e = 0; e < sub.element_level[b].size(); ++e)
        if (s_.blocks[b].alive[e]) {
          ++out.elements[sub.element_level[b][e]];
          ++part[sub.element_level[b][e]];
        }
      out.part_elements.emplace_back(m_.parts[m_.blocks[b].part].name, std::move(part));
    }
    for (const std::uint8_t level : sub.node_level)
      ++out.nodes[level];
    out.single_rate_updates = static_cast<long long>(elements) * s_.step;
    out.rebins = sub.rebins;
    out.late_elements = sub.late_elements;
  }

  // The balance at t_n; above 50 % error the run stops, naming the part whose energy grew most
  // since the last check.
  void check_energy(real dt, bool at_end) {
    // Multi-rate: the balance is taken when every node is in step (a cycle's start); a row
    // within a cycle carries the energies of its start, at most one cycle old.
    const bool in_step = !s_.subcycle.on() || s_.subcycle.cycle_step == 0;
    if (in_step) last_energy_ = energy_report(m_, s_);
    const EnergyReport& e = last_energy_;
    if (!have_energy0_) energy0_ = e, have_energy0_ = true;
    const real err = energy_error(e, energy0_);
    stats_.energy_error = err;
    if (history_clock_.due(s_.time, end_) || at_end) {
      observer_.on_history(history_row(m_, s_, dt, e, err, contact_impulse_.take(s_)));
      history_clock_.advance(s_.time);
    }
    if (!in_step) return;
    if (failure_.empty() && s_.step > 10 && std::abs(err) > 0.5)
      failure_ = describe_energy_growth(m_, s_, err, part_energy_, part_energy_time_);
    part_energy_ = part_energies(m_, s_);
    part_energy_time_ = s_.time;
  }

  const Model& m_;
  Observer& observer_;
  ThreadCount threads_;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  PhaseClock clock_;
  SolverState s_;
  RunStatistics stats_;
  real end_;
  OutputClock history_clock_, frame_clock_;
  ElementPassSettings settings_;
  ElementPassResult pass_;
  std::string failure_;
  long inverted_eroded_ = 0;          // inverted elements eroded (step_collapse = "erode")
  std::string first_inverted_eroded_; // which and when, for the warning
  EnergyReport energy0_, last_energy_;
  bool have_energy0_ = false;
  real dt_prev_ = 0, first_dt_ = 0;
  double last_progress_ = 0;
  ContactOutcome contacts_;
  ContactImpulse contact_impulse_; // the contact forces' means over each history interval
  std::vector<real> part_energy_;  // part_energies at the last energy check
  real part_energy_time_ = 0;
};

} // namespace

RunStatistics run_model(const Model& m, Observer& observer) {
  TimeLoop loop(m, observer);
  for (;;) {
    loop.check_element_pass();
    const real dt = loop.next_step();
    loop.advance_velocities(dt);
    const bool at_end = loop.at_end();
    loop.write_outputs(dt, at_end);
    if (loop.stopped()) return loop.finish(false);
    if (at_end) return loop.finish(true);
    loop.advance_positions(dt);
    loop.compute_forces(dt);
    loop.report_progress();
  }
}

} // namespace blunt
