#include "app/output/frame_pruning.hpp"

#include "model/io/vtu_reader.hpp"
#include "model/io/vtu_writer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace blunt {

std::vector<FrameMark> injury_frame_marks(const InjuryOutcome& o) {
  std::vector<FrameMark> marks;
  const OrganOutcome& organ = o.organ;
  if (!organ.organ.empty()) {
    marks.push_back({organ.peak_strain_time, false, organ.organ + " peak strain"});
    marks.push_back(
        {organ.element_wise.peak_strain_time, false, organ.organ + " peak element strain"});
    marks.push_back({organ.peak_pressure_time, false, organ.organ + " peak pressure"});
    if (organ.injured) marks.push_back({organ.injury_time, true, organ.organ + " injured"});
    if (organ.guarded_injured)
      marks.push_back(
          {organ.guarded_injury_time, true, organ.organ + " injured (min_injured_volume)"});
  }
  for (const FractureEvent& f : o.fractures)
    marks.push_back({f.time, true, f.part + " broke"});
  // The blow's peak: the pair with the largest force (a torso has dozens of inner pairs, each
  // with its own peak; keeping them all would keep a third of the frames).
  const auto blow = std::max_element(
      o.contacts.begin(), o.contacts.end(),
      [](const ContactPeak& a, const ContactPeak& b) { return a.force < b.force; });
  if (blow != o.contacts.end()) {
    marks.push_back({blow->time, false, blow->pair + " peak force"});
    if (blow->filter_cfc > 0)
      marks.push_back({blow->filtered_time, false, blow->pair + " peak force (CFC)"});
  }
  return marks;
}

nlohmann::ordered_json KeptFrames::json() const {
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const KeptFrame& k : kept)
    frames.push_back({{"time_s", k.time}, {"file", k.file}, {"why", k.why}});
  return {{"policy", "injury"}, {"written", written}, {"kept", kept.size()}, {"frames", frames}};
}

KeptFrames prune_frames(const std::filesystem::path& frames_dir,
                        const std::vector<FrameMark>& marks) {
  const std::filesystem::path pvd = frames_dir / "frames.pvd";
  const std::vector<PvdEntry> entries = read_pvd(pvd.string());
  KeptFrames out;
  out.written = static_cast<int>(entries.size());
  if (entries.empty()) return out;
  std::map<size_t, std::vector<std::string>> why; // entry index -> reasons, in time order
  why[0].push_back("first");
  why[entries.size() - 1].push_back("last");
  for (const FrameMark& m : marks) {
    if (!std::isfinite(m.time)) continue;
    // The first frame at or after the mark, and the one before it.
    const auto after = std::lower_bound(entries.begin(), entries.end(), m.time,
                                        [](const PvdEntry& e, double t) { return e.time < t; });
    const size_t at = std::min(static_cast<size_t>(after - entries.begin()), entries.size() - 1);
    const size_t before = at > 0 ? at - 1 : 0;
    if (m.around) {
      why[before].push_back(m.why);
      if (at != before) why[at].push_back(m.why);
    } else {
      const bool nearer_before =
          std::abs(entries[before].time - m.time) < std::abs(entries[at].time - m.time);
      why[nearer_before ? before : at].push_back(m.why);
    }
  }
  PvdWriter rewritten(frames_dir.string(), "frames.pruning");
  for (const auto& [index, reasons] : why) {
    out.kept.push_back({entries[index].time, entries[index].file, reasons});
    rewritten.add(entries[index].time, entries[index].file);
  }
  // The kept list is complete on disk before any frame goes: a failure here leaves every frame.
  std::filesystem::rename(rewritten.path(), pvd);
  for (size_t i = 0; i < entries.size(); ++i)
    if (!why.count(i)) std::filesystem::remove(frames_dir / entries[i].file);
  return out;
}

} // namespace blunt
