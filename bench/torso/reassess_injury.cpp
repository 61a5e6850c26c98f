// Re-runs the liver's injury criteria on a finished run's saved frames with other strain
// averagings, to compare them without running the solver again (docs/injury.md, "Averaged
// strain"). The organ, threshold, measure and volume guard come from the run's report.json.
//
// Sample runs:
//   build/bench/blunt_reassess_injury out/default 0 10mm:sphere 15mm:bell
//   (each argument after the folder: a radius in mm, 0 for element-wise, and :sphere or :bell)
#include "app/figures/result_dir.hpp"
#include "injury/injury_observer.hpp"

#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  using namespace blunt;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RESULT_DIR RADIUS_MM[:sphere|:bell]...\n", argv[0]);
    return 2;
  }
  const ResultDir dir = open_result_dir(argv[1]);
  const auto& in = dir.report.at("input").at("injury");
  const auto value = [&](const char* key) { return in.at(key).at("value").get<double>(); };
  std::vector<InjuryObserver> observers;
  std::vector<std::string> names;
  for (int a = 2; a < argc; ++a) {
    InjuryCase c;
    c.organ = dir.organ;
    c.strain_threshold = value("strain_threshold");
    if (in.contains("element_strain_threshold"))
      c.element_strain_threshold = value("element_strain_threshold");
    c.measure = dir.strain_measure;
    c.min_injured_volume = value("min_injured_volume");
    const std::string spec = argv[a];
    c.averaging_radius = std::stod(spec) * 1e-3;
    c.averaging_weight =
        spec.find(":bell") != std::string::npos ? AveragingWeight::bell : AveragingWeight::sphere;
    observers.emplace_back(c);
    names.push_back(spec);
  }
  for (std::size_t i = 0; i < dir.frames.size(); ++i) {
    const VtuFrame f = dir.read_frame(i);
    for (InjuryObserver& o : observers) {
      if (i == 0) o.on_start(f.topology, {"time"});
      o.on_frame(f.frame);
    }
  }
  std::printf("averaging | injured | injury ms | guarded ms | peak MPS | element: injury ms | "
              "guarded ms | peak\n");
  const auto ms = [](bool happened, double t) { return happened ? t * 1e3 : -1.0; };
  for (std::size_t k = 0; k < observers.size(); ++k) {
    const OrganOutcome o = observers[k].outcome().organ;
    const ElementStrainOutcome& e = o.element_wise;
    std::printf("%s | %d | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f\n", names[k].c_str(), o.injured,
                ms(o.injured, o.injury_time), ms(o.guarded_injured, o.guarded_injury_time),
                o.peak_strain, ms(e.injured, e.injury_time),
                ms(e.guarded_injured, e.guarded_injury_time), e.peak_strain);
  }
  return 0;
}
