// VTK XML writers (format reference: "VTK File Formats", XML section, vtk.org). Uncompressed
// inline binary is base64 of (UInt64 byte count + raw bytes) encoded as ONE stream: encoding the
// header on its own would pad it with '=' in the middle of the data, which VTK cannot read.
// Compressed arrays are appended raw after the XML (<AppendedData encoding="raw">, then '_'),
// each as a UInt64 header [number of blocks, block size, size of a partial last block (0 when
// the last block is full), compressed size of each block] followed by the zlib streams of its
// blocks; a <DataArray format="appended" offset="N"/> points at its header.
#include "model/io/vtu_writer.hpp"

#include "model/io/xml_escape.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <system_error>
#include <vector>
#include <zlib.h>

namespace blunt {
namespace {

static_assert(std::endian::native == std::endian::little ||
              std::endian::native == std::endian::big);
constexpr const char* kByteOrder =
    std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
constexpr std::uint8_t kVtkTetra = 10;

// Writes through "<path>.tmp" and a rename, which is atomic on POSIX within one directory.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& body) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open '" + tmp + "' for writing");
    body(out);
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("error while writing '" + tmp + "' (disk full?)");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + reason);
  }
}

// Shortest text that reads back to the same double.
std::string to_text(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

// Base64 of a byte stream, written in blocks: a frame of the coarse torso is 11 MB, and an
// ostream::write per 4 characters made writing it most of a punch's output time.
class Base64Stream {
public:
  explicit Base64Stream(std::ostream& out) : out_(out) { buffer_.reserve(kBlock + 4); }
  void put(const void* data, std::size_t n) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; filled_ != 0 && i < n; ++i) { // complete a triple begun by the last call
      triple_[filled_++] = bytes[i];
      if (filled_ == 3) emit(3);
    }
    for (; i + 3 <= n; i += 3) {
      triple_[0] = bytes[i], triple_[1] = bytes[i + 1], triple_[2] = bytes[i + 2];
      emit(3);
    }
    for (; i < n; ++i)
      triple_[filled_++] = bytes[i];
  }
  void finish() {
    if (filled_ > 0) emit(filled_);
    flush();
  }

private:
  static constexpr std::size_t kBlock = 1 << 16; // characters
  void emit(int n) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int k = n; k < 3; ++k)
      triple_[k] = 0;
    const unsigned v = (triple_[0] << 16) | (triple_[1] << 8) | triple_[2];
    buffer_.push_back(kAlphabet[(v >> 18) & 63]);
    buffer_.push_back(kAlphabet[(v >> 12) & 63]);
    buffer_.push_back(n > 1 ? kAlphabet[(v >> 6) & 63] : '=');
    buffer_.push_back(n > 2 ? kAlphabet[v & 63] : '=');
    filled_ = 0;
    if (buffer_.size() >= kBlock) flush();
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }
  std::ostream& out_;
  std::string buffer_;
  unsigned char triple_[3] = {0, 0, 0};
  int filled_ = 0;
};

template <typename T> constexpr const char* vtk_type_name() {
  if constexpr (std::is_same_v<T, double>)
    return "Float64";
  else if constexpr (std::is_same_v<T, float>)
    return "Float32";
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return "Int64";
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return "Int32";
  else
    return "UInt8";
}

// zlib's block size: VTK writes 32 KiB blocks by default.
constexpr std::size_t kZlibBlock = 1 << 15;
// zlib level 1: levels 6 and 9 gain about 1 % on a torso frame for three and eight times the
// time (bench/torso/frame_sizes.cpp).
constexpr int kZlibLevel = 1;

// The data of one array in VTK's zlib layout (see the top of the file).
void append_compressed(std::string& appended, const std::vector<unsigned char>& raw) {
  const std::size_t blocks = (raw.size() + kZlibBlock - 1) / kZlibBlock;
  std::vector<std::uint64_t> header{blocks, kZlibBlock, raw.size() % kZlibBlock};
  std::string body;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t begin = b * kZlibBlock, size = std::min(kZlibBlock, raw.size() - begin);
    uLongf capacity = compressBound(static_cast<uLong>(size));
    const std::size_t at = body.size();
    body.resize(at + capacity);
    if (compress2(reinterpret_cast<Bytef*>(body.data() + at), &capacity, raw.data() + begin,
                  static_cast<uLong>(size), kZlibLevel) != Z_OK)
      throw std::runtime_error("zlib could not compress a frame array");
    body.resize(at + capacity);
    header.push_back(capacity);
  }
  appended.append(reinterpret_cast<const char*>(header.data()),
                  header.size() * sizeof(std::uint64_t));
  appended += body;
}

// Writes the <DataArray>s of one file: inline (base64, ascii) straight into the XML, or (zlib)
// as empty elements pointing into the appended data, which write_vtu puts after the XML.
class ArrayWriter {
public:
  ArrayWriter(std::ostream& xml, VtuEncoding encoding) : out_(xml), encoding_(encoding) {}

  // One array of `count` values of type T; value(i) gives the i-th value in flat (tuple-major)
  // order. `extra` holds additional XML attributes (already escaped).
  template <typename T, typename Value>
  void array(const std::string& name, int components, std::size_t count, const Value& value,
             const std::string& extra = "") {
    out_ << "<DataArray type=\"" << vtk_type_name<T>() << "\" Name=\"" << xml_escape(name)
         << "\" NumberOfComponents=\"" << components << "\"" << extra;
    if (encoding_ == VtuEncoding::zlib) {
      out_ << " format=\"appended\" offset=\"" << appended_.size() << "\"/>\n";
      std::vector<unsigned char> raw(count * sizeof(T));
      for (std::size_t i = 0; i < count; ++i) {
        const T v = static_cast<T>(value(i));
        std::memcpy(raw.data() + i * sizeof(T), &v, sizeof v);
      }
      append_compressed(appended_, raw);
      return;
    }
    out_ << " format=\"" << (encoding_ == VtuEncoding::base64 ? "binary" : "ascii") << "\">\n";
    if (encoding_ == VtuEncoding::base64) {
      Base64Stream b64(out_);
      const std::uint64_t bytes = count * sizeof(T);
      b64.put(&bytes, sizeof bytes);
      for (std::size_t i = 0; i < count; ++i) {
        const T v = static_cast<T>(value(i));
        b64.put(&v, sizeof v);
      }
      b64.finish();
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        if constexpr (std::is_floating_point_v<T>)
          out_ << to_text(static_cast<T>(value(i)));
        else
          out_ << static_cast<long long>(static_cast<T>(value(i)));
        out_ << ((i + 1) % static_cast<std::size_t>(components) == 0 ? '\n' : ' ');
      }
    }
    out_ << "\n</DataArray>\n";
  }

  // A field that Compact holds exactly enough (zlib), or Full (the inline encodings, which keep
  // blunt's earlier layout).
  template <typename Compact, typename Full, typename Value>
  void field(const std::string& name, int components, std::size_t count, const Value& value,
             const std::string& extra = "") {
    if (encoding_ == VtuEncoding::zlib)
      array<Compact>(name, components, count, value, extra);
    else
      array<Full>(name, components, count, value, extra);
  }

  const std::string& appended() const { return appended_; }

private:
  std::ostream& out_;
  VtuEncoding encoding_;
  std::string appended_;
};

void check_sizes(const FrameTopology& topo, const Frame& frame) {
  const std::size_t n = topo.reference_positions.size(), m = topo.tets.size();
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("write_vtu: " + what);
  };
  require(frame.positions.size() == n, "positions and reference positions differ in size");
  require(frame.velocities.empty() || frame.velocities.size() == n,
          "velocities and positions differ in size");
  require(topo.tet_part.size() == m, "tet_part and tets differ in size");
  for (const auto& tet : topo.tets)
    for (index_t node : tet)
      require(node >= 0 && static_cast<std::size_t>(node) < n, "tet node id out of range");
  for (const auto& [name, values] : frame.element_fields)
    require(values.size() == m && name != "part", "element field '" + name + "' is invalid");
  for (const auto& [name, values] : frame.element_tensors)
    require(values.size() == m && name != "part", "element tensor '" + name + "' is invalid");
}

void write_point_data(std::ostream& out, ArrayWriter& w, const FrameTopology& topo,
                      const Frame& frame) {
  const std::size_t n = frame.positions.size();
  out << "<PointData Vectors=\"displacement\">\n";
  w.field<float, double>("displacement", 3, 3 * n, [&](std::size_t i) {
    return frame.positions[i / 3][i % 3] - topo.reference_positions[i / 3][i % 3];
  });
  if (!frame.velocities.empty())
    w.field<float, double>("velocity", 3, 3 * n,
                           [&](std::size_t i) { return frame.velocities[i / 3][i % 3]; });
  out << "</PointData>\n";
}

void write_cell_data(std::ostream& out, ArrayWriter& w, const FrameTopology& topo,
                     const Frame& frame, bool tensors) {
  const std::size_t m = topo.tets.size();
  out << "<CellData Scalars=\"part\">\n";
  w.array<std::int32_t>("part", 1, m, [&](std::size_t i) { return topo.tet_part[i]; });
  for (const auto& [name, values] : frame.element_fields)
    w.field<float, double>(name, 1, m, [&](std::size_t i) { return values[i]; });
  const std::string component_names = " ComponentName0=\"XX\" ComponentName1=\"YY\" "
                                      "ComponentName2=\"ZZ\" ComponentName3=\"XY\" "
                                      "ComponentName4=\"YZ\" ComponentName5=\"XZ\"";
  if (tensors)
    for (const auto& [name, values] : frame.element_tensors)
      w.field<float, double>(
          name, 6, 6 * m, [&](std::size_t i) { return values[i / 6][i % 6]; }, component_names);
  out << "</CellData>\n";
}

void write_cells(std::ostream& out, ArrayWriter& w, const FrameTopology& topo) {
  const std::size_t m = topo.tets.size();
  out << "<Cells>\n";
  w.field<std::int32_t, std::int64_t>("connectivity", 1, 4 * m,
                                      [&](std::size_t i) { return topo.tets[i / 4][i % 4]; });
  w.field<std::int32_t, std::int64_t>(
      "offsets", 1, m, [](std::size_t i) { return static_cast<std::int64_t>(4 * (i + 1)); });
  w.array<std::uint8_t>("types", 1, m, [](std::size_t) { return kVtkTetra; });
  out << "</Cells>\n";
}

} // namespace

void write_vtu(const std::string& path, const FrameTopology& topology, const Frame& frame,
               VtuOptions options) {
  check_sizes(topology, frame);
  // Int32 connectivity and offsets hold models up to 2^31 / 4 tetrahedra.
  if (options.encoding == VtuEncoding::zlib && topology.tets.size() > (std::size_t(1) << 29))
    options.encoding = VtuEncoding::base64;
  const bool zlib = options.encoding == VtuEncoding::zlib;
  write_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        << "byte_order=\"" << kByteOrder << "\" header_type=\"UInt64\""
        << (zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n<UnstructuredGrid>\n"
        << "<FieldData>\n";
    ArrayWriter w(out, options.encoding);
    w.array<double>(
        "TimeValue", 1, 1, [&](std::size_t) { return frame.time; }, " NumberOfTuples=\"1\"");
    out << "</FieldData>\n<Piece NumberOfPoints=\"" << frame.positions.size()
        << "\" NumberOfCells=\"" << topology.tets.size() << "\">\n";
    write_point_data(out, w, topology, frame);
    write_cell_data(out, w, topology, frame, options.element_tensors);
    out << "<Points>\n";
    w.array<double>("Points", 3, 3 * frame.positions.size(),
                    [&](std::size_t i) { return frame.positions[i / 3][i % 3]; });
    out << "</Points>\n";
    write_cells(out, w, topology);
    out << "</Piece>\n</UnstructuredGrid>\n";
    if (zlib) {
      out << "<AppendedData encoding=\"raw\">\n_";
      out.write(w.appended().data(), static_cast<std::streamsize>(w.appended().size()));
      out << "\n</AppendedData>\n";
    }
    out << "</VTKFile>\n";
  });
}

PvdWriter::PvdWriter(std::string dir, std::string basename)
    : dir_(std::move(dir)), basename_(std::move(basename)) {}

std::string PvdWriter::path() const {
  return (std::filesystem::path(dir_) / (basename_ + ".pvd")).string();
}

void PvdWriter::add(double time, const std::string& vtu_file_name) {
  if (!std::isfinite(time) || (!entries_.empty() && time <= entries_.back().first))
    throw std::invalid_argument("PvdWriter: time " + to_text(time) +
                                " is not finite or not after the previous frame's");
  entries_.emplace_back(time, vtu_file_name);
  write();
}

void PvdWriter::write() const {
  write_atomically(path(), [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\""
        << kByteOrder << "\">\n<Collection>\n";
    for (const auto& [time, file] : entries_)
      out << "  <DataSet timestep=\"" << to_text(time) << "\" group=\"\" part=\"0\" file=\""
          << xml_escape(file) << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
  });
}

} // namespace blunt
