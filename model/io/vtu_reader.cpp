// A small tag scanner over blunt's own VTU layout (model/io/vtu_writer.cpp): each <DataArray> is
// decoded where it stands and filed under the section (FieldData, PointData, CellData, Points,
// Cells) opened last. Inline binary arrays are one base64 stream of a UInt64 byte count and the
// raw values in the byte order the file names; appended arrays point into the raw data after the
// XML, uncompressed (a UInt64 byte count and the values) or zlib-compressed in blocks (VTK's
// vtkZLibDataCompressor layout). Only the XML before <AppendedData> is scanned for tags: the raw
// data may hold any byte.
#include "model/io/vtu_reader.hpp"

#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <zlib.h>

namespace blunt {
namespace {

struct RawArray {
  std::string type; // Float64, Int64, Int32, UInt8
  int components = 1;
  std::vector<double> values; // every VTK type blunt writes fits a double exactly
};

struct Sections {
  std::map<std::string, RawArray> field, point, cell, points, cells;
  std::vector<std::string> cell_order; // cell arrays in file order
};

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw VtuReadError("cannot open '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string attribute(const std::string& tag, const std::string& key) {
  const std::string needle = " " + key + "=\"";
  const std::size_t at = tag.find(needle);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + needle.size();
  const std::size_t end = tag.find('"', begin);
  return end == std::string::npos ? "" : tag.substr(begin, end - begin);
}

std::string xml_unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static const std::pair<const char*, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool matched = false;
    for (const auto& [entity, c] : kEntities)
      if (s.compare(i, std::strlen(entity), entity) == 0) {
        out += c;
        i += std::strlen(entity) - 1;
        matched = true;
        break;
      }
    if (!matched) out += '&';
  }
  return out;
}

std::vector<unsigned char> base64_decode(const std::string& text, const std::string& where) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::vector<unsigned char> out;
  out.reserve(text.size() * 3 / 4);
  unsigned accumulator = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=' || std::isspace(static_cast<unsigned char>(c))) continue;
    const int v = value(c);
    if (v < 0) throw VtuReadError(where + ": a character that is not base64 in binary data");
    accumulator = (accumulator << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((accumulator >> bits) & 0xFF));
    }
  }
  return out;
}

template <typename T> T load(const unsigned char* p, bool swap) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
      std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return v;
}

std::size_t type_size(const std::string& type, const std::string& where) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Int32" || type == "Float32") return 4;
  if (type == "UInt8") return 1;
  throw VtuReadError(where + ": data type '" + type + "' is not one blunt writes");
}

double element(const unsigned char* p, const std::string& type, bool swap) {
  if (type == "Float64") return load<double>(p, swap);
  if (type == "Float32") return load<float>(p, swap);
  if (type == "Int64") return static_cast<double>(load<std::int64_t>(p, swap));
  if (type == "UInt64") return static_cast<double>(load<std::uint64_t>(p, swap));
  if (type == "Int32") return load<std::int32_t>(p, swap);
  return *p;
}

std::vector<double> decode_binary(const std::string& text, const std::string& type, bool swap,
                                  const std::string& where) {
  const std::vector<unsigned char> bytes = base64_decode(text, where);
  if (bytes.size() < 8) throw VtuReadError(where + ": binary data shorter than its header");
  const std::uint64_t count = load<std::uint64_t>(bytes.data(), swap);
  const std::size_t size = type_size(type, where);
  if (count % size != 0 || bytes.size() < 8 + count)
    throw VtuReadError(where + ": binary data is truncated (header says " + std::to_string(count) +
                       " bytes)");
  std::vector<double> values(count / size);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = element(bytes.data() + 8 + i * size, type, swap);
  return values;
}

// The values of an appended array whose data starts at `at` in `text`.
std::vector<double> decode_appended(const std::string& text, std::size_t at,
                                    const std::string& type, bool swap, bool compressed,
                                    const std::string& where) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const auto need = [&](std::size_t end) {
    if (end > text.size()) throw VtuReadError(where + ": appended data is truncated");
  };
  const auto word = [&](std::size_t k) {
    need(at + 8 * (k + 1));
    return load<std::uint64_t>(bytes + at + 8 * k, swap);
  };
  const std::size_t size = type_size(type, where);
  std::vector<unsigned char> raw;
  if (!compressed) {
    const std::uint64_t count = word(0);
    need(at + 8 + count);
    raw.assign(bytes + at + 8, bytes + at + 8 + count);
  } else {
    const std::uint64_t blocks = word(0), block = word(1), last = word(2);
    if (blocks > text.size() || block == 0)
      throw VtuReadError(where + ": appended data has a damaged compression header");
    std::size_t data = at + 8 * (3 + blocks);
    need(data);
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t packed = word(3 + b);
      const std::uint64_t expected = b + 1 == blocks && last != 0 ? last : block;
      need(data + packed);
      const std::size_t begin = raw.size();
      raw.resize(begin + expected);
      uLongf unpacked = static_cast<uLongf>(expected);
      if (uncompress(raw.data() + begin, &unpacked, bytes + data, static_cast<uLong>(packed)) !=
              Z_OK ||
          unpacked != expected)
        throw VtuReadError(where + ": a compressed block does not inflate to its size");
      data += packed;
    }
  }
  if (raw.size() % size != 0)
    throw VtuReadError(where + ": appended data is not a whole number of values");
  std::vector<double> values(raw.size() / size);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = element(raw.data() + i * size, type, swap);
  return values;
}

std::vector<double> decode_ascii(const std::string& text, const std::string& where) {
  std::vector<double> values;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word == "nan" || word == "-nan") {
      values.push_back(std::nan(""));
      continue;
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || end != word.data() + word.size())
      throw VtuReadError(where + ": '" + word + "' is not a number");
    values.push_back(v);
  }
  return values;
}

Sections scan(const std::string& text, const std::string& path) {
  Sections s;
  if (text.find("<VTKFile") == std::string::npos ||
      text.find("type=\"UnstructuredGrid\"") == std::string::npos)
    throw VtuReadError("'" + path + "' is not a VTK UnstructuredGrid file");
  const std::string order =
      attribute(text.substr(0, text.find('>', text.find("<VTKFile"))), "byte_order");
  const bool native_little = std::endian::native == std::endian::little;
  const bool swap = (order == "BigEndian") == native_little;
  const std::string compressor =
      attribute(text.substr(0, text.find('>', text.find("<VTKFile"))), "compressor");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw VtuReadError("'" + path + "' is compressed with " + compressor +
                       "; blunt reads zlib-compressed or uncompressed frames");
  const std::size_t xml_end = text.find("<AppendedData");
  std::size_t appended = std::string::npos; // just after the '_' that opens the raw data
  if (xml_end != std::string::npos) {
    const std::size_t underscore = text.find('_', text.find('>', xml_end));
    if (underscore != std::string::npos) appended = underscore + 1;
  }
  std::map<std::string, RawArray>* section = nullptr;
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos && pos < xml_end) {
    const std::size_t close = text.find('>', pos);
    if (close == std::string::npos || close > xml_end)
      throw VtuReadError("'" + path + "' is truncated");
    const std::string tag = text.substr(pos, close - pos + 1);
    pos = close + 1;
    for (const char* name : {"FieldData", "PointData", "CellData", "Points", "Cells"}) {
      const std::string open = std::string("<") + name;
      if (tag.compare(0, open.size(), open) == 0 &&
          (tag[open.size()] == '>' || tag[open.size()] == ' ')) {
        const std::string opened = name;
        section = opened == "FieldData"   ? &s.field
                  : opened == "PointData" ? &s.point
                  : opened == "CellData"  ? &s.cell
                  : opened == "Points"    ? &s.points
                                          : &s.cells;
      }
    }
    if (tag.compare(0, 10, "<DataArray") != 0) continue;
    const bool appended_array = attribute(tag, "format") == "appended";
    const std::size_t end = appended_array ? pos : text.find("</DataArray>", pos);
    if (end == std::string::npos || end > xml_end)
      throw VtuReadError("'" + path + "' is truncated");
    RawArray a;
    a.type = attribute(tag, "type");
    const std::string name = xml_unescape(attribute(tag, "Name"));
    const std::string components = attribute(tag, "NumberOfComponents");
    a.components = components.empty() ? 1 : std::max(1, std::atoi(components.c_str()));
    const std::string where = "'" + path + "', array '" + name + "'";
    const std::string body = text.substr(pos, end - pos);
    const std::string format = attribute(tag, "format");
    if (appended_array) {
      const std::string offset = attribute(tag, "offset");
      std::size_t at = 0;
      const auto [last, ec] = std::from_chars(offset.data(), offset.data() + offset.size(), at);
      if (appended == std::string::npos || ec != std::errc() ||
          last != offset.data() + offset.size())
        throw VtuReadError(where + ": an appended array without its data or offset");
      a.values = decode_appended(text, appended + at, a.type, swap, !compressor.empty(), where);
    } else if (format == "binary")
      a.values = decode_binary(body, a.type, swap, where);
    else if (format == "ascii")
      a.values = decode_ascii(body, where);
    else
      throw VtuReadError(where + ": format '" + format + "' is not one blunt writes");
    if (a.values.size() % static_cast<std::size_t>(a.components) != 0)
      throw VtuReadError(where + ": value count is not a multiple of its components");
    if (!section) throw VtuReadError(where + " stands outside any data section");
    if (section == &s.cell) s.cell_order.push_back(name);
    (*section)[name] = std::move(a);
    pos = appended_array ? pos : end + 12;
  }
  return s;
}

const RawArray& require(const std::map<std::string, RawArray>& m, const std::string& name,
                        const std::string& path, std::size_t count, int components) {
  const auto it = m.find(name);
  if (it == m.end()) throw VtuReadError("'" + path + "' has no array '" + name + "'");
  if (it->second.components != components || it->second.values.size() != count * components)
    throw VtuReadError("'" + path + "': array '" + name + "' has " +
                       std::to_string(it->second.values.size()) + " values, expected " +
                       std::to_string(count * components));
  return it->second;
}

} // namespace

VtuFrame read_vtu(const std::string& path) {
  const Sections s = scan(read_whole(path), path);
  const auto points_it = s.points.find("Points");
  if (points_it == s.points.end()) throw VtuReadError("'" + path + "' has no Points");
  const std::size_t n = points_it->second.values.size() / 3;
  const auto conn_it = s.cells.find("connectivity");
  if (conn_it == s.cells.end()) throw VtuReadError("'" + path + "' has no cell connectivity");
  const std::size_t m = conn_it->second.values.size() / 4;
  const RawArray& points = require(s.points, "Points", path, n, 3);
  const RawArray& connectivity = require(s.cells, "connectivity", path, 4 * m, 1);
  const RawArray& types = require(s.cells, "types", path, m, 1);
  const RawArray& displacement = require(s.point, "displacement", path, n, 3);
  const RawArray& part = require(s.cell, "part", path, m, 1);

  VtuFrame out;
  Frame& f = out.frame;
  FrameTopology& topo = out.topology;
  const auto time = s.field.find("TimeValue");
  f.time = time != s.field.end() && !time->second.values.empty() ? time->second.values[0] : 0.0;
  f.positions.resize(n);
  topo.reference_positions.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.positions[i] = Vec3(points.values[3 * i], points.values[3 * i + 1], points.values[3 * i + 2]);
    topo.reference_positions[i] =
        f.positions[i] - Vec3(displacement.values[3 * i], displacement.values[3 * i + 1],
                              displacement.values[3 * i + 2]);
  }
  if (s.point.count("velocity")) {
    const RawArray& v = require(s.point, "velocity", path, n, 3);
    f.velocities.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      f.velocities[i] = Vec3(v.values[3 * i], v.values[3 * i + 1], v.values[3 * i + 2]);
  }
  topo.tets.resize(m);
  topo.tet_part.resize(m);
  for (std::size_t e = 0; e < m; ++e) {
    if (types.values[e] != 10)
      throw VtuReadError("'" + path + "': cell " + std::to_string(e) +
                         " is not a tetrahedron (VTK type " + std::to_string(int(types.values[e])) +
                         ")");
    for (int k = 0; k < 4; ++k) {
      const double node = connectivity.values[4 * e + k];
      if (!(node >= 0 && node < static_cast<double>(n)))
        throw VtuReadError("'" + path + "': cell " + std::to_string(e) +
                           " names a node out of range");
      topo.tets[e][k] = static_cast<index_t>(node);
    }
    topo.tet_part[e] = static_cast<int>(part.values[e]);
  }
  for (const std::string& name : s.cell_order) {
    if (name == "part") continue;
    const RawArray& a = s.cell.at(name);
    if (a.components == 1) {
      f.element_fields[name] = require(s.cell, name, path, m, 1).values;
    } else if (a.components == 6) {
      const RawArray& t = require(s.cell, name, path, m, 6);
      auto& out_t = f.element_tensors[name];
      out_t.resize(m);
      for (std::size_t e = 0; e < m; ++e)
        for (int k = 0; k < 6; ++k)
          out_t[e][k] = t.values[6 * e + k];
    }
  }
  return out;
}

std::vector<PvdEntry> read_pvd(const std::string& path) {
  const std::string text = read_whole(path);
  if (text.find("type=\"Collection\"") == std::string::npos)
    throw VtuReadError("'" + path + "' is not a VTK collection (.pvd)");
  std::vector<PvdEntry> entries;
  std::size_t pos = 0;
  while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
    const std::size_t close = text.find('>', pos);
    if (close == std::string::npos) throw VtuReadError("'" + path + "' is truncated");
    const std::string tag = text.substr(pos, close - pos + 1);
    pos = close;
    PvdEntry e;
    const std::string t = attribute(tag, "timestep");
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), e.time);
    if (ec != std::errc() || end != t.data() + t.size())
      throw VtuReadError("'" + path + "': timestep '" + t + "' is not a number");
    e.file = xml_unescape(attribute(tag, "file"));
    if (e.file.empty()) throw VtuReadError("'" + path + "': a DataSet without a file");
    entries.push_back(e);
  }
  return entries;
}

} // namespace blunt
