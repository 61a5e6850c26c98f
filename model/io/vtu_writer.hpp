// ParaView output: one VTK XML UnstructuredGrid (.vtu) per frame, and a .pvd collection that
// lists them with their times. Every file is written to "<path>.tmp" and renamed into place, so
// a run that is killed mid-write leaves the previous, complete file behind.
#pragma once

#include "model/data/frame.hpp"

#include <string>
#include <utility>
#include <vector>

namespace blunt {

// base64: inline binary (format="binary", UInt64 size header): exact, and 10.7 characters per
// double against 18 to 24 for full-precision ASCII. ascii: human-readable, for tests and
// debugging (NaN is written as "nan", which VTK's ASCII parser does not accept).
enum class VtuEncoding { base64, ascii };

// Writes `frame` on `topology`:
//  points      current positions (m);
//  point data  "displacement" (current - reference, m), "velocity" (m/s; left out when
//              frame.velocities is empty);
//  cell data   "part" (Int32 part index), every element_field as a Float64 scalar, every
//              element_tensor as a 6-component Float64 array in VTK's symmetric-tensor order
//              xx yy zz xy yz xz (the order Frame stores them in);
//  field data  "TimeValue" (s), which ParaView shows as the time of a lone .vtu.
// Throws std::invalid_argument when the sizes of the frame and topology disagree, and
// std::runtime_error when the file cannot be written.
void write_vtu(const std::string& path, const FrameTopology& topology, const Frame& frame,
               VtuEncoding encoding = VtuEncoding::base64);

// The <basename>.pvd collection in `dir`. Each add() rewrites the file, so an interrupted run
// still has a valid collection of the frames written so far.
class PvdWriter {
public:
  PvdWriter(std::string dir, std::string basename);
  // `vtu_file_name` is relative to `dir` (it is written into the .pvd as is). Times must be
  // finite and strictly increasing (std::invalid_argument otherwise).
  void add(double time, const std::string& vtu_file_name);
  void write() const;
  std::string path() const; // dir/basename.pvd

private:
  std::string dir_;
  std::string basename_;
  std::vector<std::pair<double, std::string>> entries_;
};

} // namespace blunt
