// Reads back what model/io/vtu_writer writes: blunt's own VTK XML UnstructuredGrid frames
// (zlib-compressed appended data, base64 inline binary or ASCII; tetrahedra only) and the .pvd
// collection that lists them. It is not a general VTK reader: it knows the arrays blunt writes and
// refuses anything else with a message that names the file and what it found.
#pragma once

#include "model/data/frame.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace blunt {

// A file that is missing, truncated or not in blunt's format.
class VtuReadError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct VtuFrame {
  // reference_positions = points - displacement; part_names is left empty (a .vtu stores part
  // indices only: the names are in report.json).
  FrameTopology topology;
  // time from the "TimeValue" field data; element_fields and element_tensors from the cell data
  // (everything but "part"); velocities when the file has them. deformation_gradients is empty.
  Frame frame;
};

// Throws VtuReadError.
VtuFrame read_vtu(const std::string& path);

struct PvdEntry {
  double time = 0;
  std::string file; // as written in the .pvd, relative to its folder
};

// The <DataSet timestep file/> entries of a .pvd, in the order written. Throws VtuReadError.
std::vector<PvdEntry> read_pvd(const std::string& path);

} // namespace blunt
