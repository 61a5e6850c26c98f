// The injury assessment of a run, as an observer: it reads each frame (and each history row,
// for the contact forces) while the run goes, and keeps only what the outcome needs, so it works
// the same during a run and on frames read back from disk.
//
// Strain is evaluated at frame times (report.json run.frame_interval; seed 001 wrote every
// 0.1 ms), and the injury time is interpolated between the two frames around the crossing. The
// strain compared with the threshold is each organ element's strain averaged over
// InjuryCase::averaging_radius around its centroid (injury/nonlocal_average.hpp); the same
// criteria on the unaveraged element strain are kept beside it (OrganOutcome::element_wise).
#pragma once

#include "injury/injury_outcome.hpp"
#include "injury/nonlocal_average.hpp"
#include "model/data/observer.hpp"

namespace blunt {

class InjuryObserver : public Observer {
public:
  explicit InjuryObserver(InjuryCase spec);

  // Throws std::invalid_argument when a part the spec names is not in the topology.
  void on_start(const FrameTopology& topology, const std::vector<std::string>& columns) override;
  void on_history(std::span<const real> row) override;
  void on_frame(const Frame& frame) override;

  InjuryOutcome outcome() const; // so far; complete after the last frame

private:
  struct OrganFrame {
    real time = 0, peak_strain = 0, injured_volume = 0, peak_pressure = 0;
    index_t peak_element = -1, pressure_element = -1;
    // The same on the unaveraged element strain.
    real element_peak_strain = 0, element_injured_volume = 0;
    index_t element_peak_element = -1;
  };
  OrganFrame evaluate_organ(const Frame& frame) const;
  void record_crossings(const OrganFrame& now, const Frame& frame);
  void record_element_crossings(const OrganFrame& before, const OrganFrame& now);
  void record_fractures(const Frame& frame);
  InjurySite site(index_t tet, const Frame& frame) const;

  InjuryCase spec_;
  FrameTopology topology_;
  std::vector<index_t> organ_tets_;
  std::vector<Mat3> organ_reference_inverse_; // inverse of each organ tet's reference edge matrix
  std::vector<real> organ_volume0_;
  NonlocalAverage average_; // over the organ's elements, at their reference centroids
  Box3 organ_box_;
  std::vector<int> nearest_parts_;
  std::vector<index_t> fracture_tets_;
  std::vector<char> fracture_alive_;
  std::vector<real> fracture_plastic_;
  std::vector<char> part_fractured_;
  struct PairColumns {
    std::string name;
    std::size_t fx;
  };
  std::vector<PairColumns> pairs_;
  std::vector<real> history_times_;
  std::vector<std::vector<Vec3>> pair_forces_; // per pair, per history row
  std::optional<OrganFrame> previous_;
  InjuryOutcome out_;
};

} // namespace blunt
