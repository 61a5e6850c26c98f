// ParaView output: one VTK XML UnstructuredGrid (.vtu) per frame, and a .pvd collection that
// lists them with their times. Every file is written to "<path>.tmp" and renamed into place, so
// a run that is killed mid-write leaves the previous, complete file behind.
#pragma once

#include "model/data/frame.hpp"

#include <string>
#include <utility>
#include <vector>

namespace blunt {

// zlib (the default): appended raw data, each array compressed with zlib in blocks (VTK's
// vtkZLibDataCompressor layout, which ParaView reads), and compact types where they hold all a
// field needs: Float32 for the displacement, the velocity and every element field and tensor
// (7 digits: a displacement to a few nanometres, so the strains the figures compute from it are
// off by a few millionths), Int32 for the part and the connectivity, Float64 for the points
// (current positions, from which the reference geometry is the displacement less). base64:
// inline binary (format="binary", UInt64 size header), everything
// Float64 and Int64, uncompressed: blunt's earlier frames, kept for comparison and for tools that
// read no compressed data. ascii: human-readable, for tests and debugging (NaN is written as
// "nan", which VTK's ASCII parser does not accept).
enum class VtuEncoding { zlib, base64, ascii };

struct VtuOptions {
  VtuEncoding encoding = VtuEncoding::zlib;
  // false: frame.element_tensors (the Cauchy stress tensor) are left out of the file.
  bool element_tensors = true;
};

// Writes `frame` on `topology`:
//  points      current positions (m);
//  point data  "displacement" (current - reference, m), "velocity" (m/s; left out when
//              frame.velocities is empty);
//  cell data   "part" (Int32 part index), every element_field as a scalar, every element_tensor
//              as a 6-component array in VTK's symmetric-tensor order xx yy zz xy yz xz (the
//              order Frame stores them in);
//  field data  "TimeValue" (s), which ParaView shows as the time of a lone .vtu.
// Throws std::invalid_argument when the sizes of the frame and topology disagree, and
// std::runtime_error when the file cannot be written.
void write_vtu(const std::string& path, const FrameTopology& topology, const Frame& frame,
               VtuOptions options = {});
inline void write_vtu(const std::string& path, const FrameTopology& topology, const Frame& frame,
                      VtuEncoding encoding) {
  write_vtu(path, topology, frame, VtuOptions{encoding, true});
}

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
