// VTK XML PolyData reader (vtp_file.hpp). VTK's layout of binary data, which its format
// notes leave implicit: every array's bytes are preceded by a header of UInt32 (or, with
// header_type="UInt64", UInt64) words — the byte count, or with zlib compression
// [#blocks, block size, last partial block size, compressed size of each block] — and in base64
// the header is encoded as its own group(s) ahead of the data; decoding the groups in turn
// gives the same bytes either way. Appended offsets count bytes from the '_' for raw data and
// characters for base64.
#include "msk/io/vtp_file.hpp"

#include <tinyxml2.h>
#include <zlib.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "msk/io/base64.hpp"
#include "msk/core/error.hpp"

namespace msk {
namespace {
using tinyxml2::XMLElement;

struct Layout {
  std::string file;
  int header_bytes = 4;
  bool compressed = false;
  bool swap = false;  ///< the file is big-endian
  std::string appended;  ///< the appended section after '_', as stored (raw bytes or base64 text)
  bool appended_base64 = false;
};

[[noreturn]] void Fail(const Layout& L, const XMLElement* e, const std::string& message) {
  throw ParseError(L.file, e ? e->GetLineNum() : 0, 0, message);
}

void Swap(std::uint8_t* p, int width) { std::reverse(p, p + width); }

std::uint64_t HeaderWord(const Layout& L, const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint8_t w[8] = {0};
  std::memcpy(w, b.data() + at, static_cast<std::size_t>(L.header_bytes));
  if (L.swap) Swap(w, L.header_bytes);
  if (L.header_bytes == 4) {
    std::uint32_t v;
    std::memcpy(&v, w, 4);
    return v;
  }
  std::uint64_t v;
  std::memcpy(&v, w, 8);
  return v;
}

// Header + data bytes (decoded from base64 when needed) → the array's uncompressed bytes.
std::vector<std::uint8_t> Unpack(const Layout& L, const XMLElement* e, const std::vector<std::uint8_t>& b) {
  const std::size_t hb = static_cast<std::size_t>(L.header_bytes);
  // `count` bytes from `at` must lie inside b. The counts come from the file, so the test is
  // written without `at + count`, which a header word near 2^64 wraps round to a small number.
  auto need = [&](std::uint64_t at, std::uint64_t count) {
    if (count > b.size() || at > b.size() - count)
      Fail(L, e,
           "binary data truncated: " + std::to_string(b.size()) + " bytes where the header needs " + std::to_string(count) + " from byte " +
               std::to_string(at));
  };
  need(0, hb);
  if (!L.compressed) {
    const std::uint64_t n = HeaderWord(L, b, 0);
    need(hb, n);
    return {b.begin() + static_cast<std::ptrdiff_t>(hb), b.begin() + static_cast<std::ptrdiff_t>(hb + n)};
  }
  need(0, 3 * hb);
  const std::uint64_t blocks = HeaderWord(L, b, 0), block_size = HeaderWord(L, b, hb), last = HeaderWord(L, b, 2 * hb);
  if (blocks > (1u << 24) || block_size > (1u << 30)) Fail(L, e, "implausible compression header (" + std::to_string(blocks) + " blocks)");
  need(0, (3 + blocks) * hb);
  std::vector<std::uint8_t> out;
  std::size_t at = (3 + blocks) * hb;
  for (std::uint64_t k = 0; k < blocks; ++k) {
    const std::uint64_t csize = HeaderWord(L, b, (3 + k) * hb);
    const std::uint64_t usize = (k + 1 == blocks && last != 0) ? last : block_size;
    need(at, csize);  // from here on csize < b.size(), so 1032 * csize cannot wrap
    // zlib expands at most ~1032:1: a block that claims more is corrupt (and not allocated).
    if (usize > 1032 * csize + 64) Fail(L, e, "zlib block " + std::to_string(k + 1) + " claims " + std::to_string(usize) + " bytes from " + std::to_string(csize));
    const std::size_t start = out.size();
    out.resize(start + usize);
    uLongf got = static_cast<uLongf>(usize);
    if (uncompress(out.data() + start, &got, b.data() + at, static_cast<uLong>(csize)) != Z_OK || got != usize)
      Fail(L, e, "zlib block " + std::to_string(k + 1) + " of " + std::to_string(blocks) + " does not decompress to " + std::to_string(usize) + " bytes");
    at += csize;
  }
  return out;
}

int TypeWidth(const std::string& t) {
  if (t == "Int8" || t == "UInt8") return 1;
  if (t == "Int16" || t == "UInt16") return 2;
  if (t == "Int32" || t == "UInt32" || t == "Float32") return 4;
  if (t == "Int64" || t == "UInt64" || t == "Float64") return 8;
  return 0;
}

template <class T>
double Load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

double Element(const std::string& t, std::uint8_t* p, bool swap) {
  if (swap) Swap(p, TypeWidth(t));
  if (t == "Float32") return Load<float>(p);
  if (t == "Float64") return Load<double>(p);
  if (t == "Int8") return Load<std::int8_t>(p);
  if (t == "UInt8") return Load<std::uint8_t>(p);
  if (t == "Int16") return Load<std::int16_t>(p);
  if (t == "UInt16") return Load<std::uint16_t>(p);
  if (t == "Int32") return Load<std::int32_t>(p);
  if (t == "UInt32") return Load<std::uint32_t>(p);
  if (t == "Int64") return Load<std::int64_t>(p);
  return Load<std::uint64_t>(p);
}

// The values of a <DataArray>, whatever its format, as doubles (exact for the indices VTK
// stores: below 2^53).
std::vector<double> ReadArray(const Layout& L, const XMLElement* e) {
  const std::string type = e->Attribute("type") ? e->Attribute("type") : "";
  const int width = TypeWidth(type);
  if (width == 0) Fail(L, e, "DataArray type '" + type + "' is not a VTK numeric type");
  const std::string format = e->Attribute("format") ? e->Attribute("format") : "ascii";
  std::vector<double> values;
  if (format == "ascii") {
    const char* text = e->GetText() ? e->GetText() : "";
    const char* p = text;
    while (true) {
      while (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t') ++p;
      if (!*p) break;
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) Fail(L, e, std::string("not a number in ascii DataArray: '") + std::string(p, std::min<std::size_t>(std::strlen(p), 20)) + "'");
      if (!std::isfinite(v)) Fail(L, e, "non-finite value in ascii DataArray");
      values.push_back(v);
      p = end;
    }
    return values;
  }
  std::vector<std::uint8_t> packed;
  if (format == "binary") {
    const char* text = e->GetText() ? e->GetText() : "";
    if (!DecodeBase64(text, std::strlen(text), packed)) Fail(L, e, "binary DataArray is not valid base64");
  } else if (format == "appended") {
    const std::int64_t offset = e->Int64Attribute("offset", -1);
    if (offset < 0 || static_cast<std::size_t>(offset) > L.appended.size())
      Fail(L, e, "appended DataArray offset " + std::to_string(offset) + " is outside the AppendedData section");
    const char* start = L.appended.data() + offset;
    const std::size_t n = L.appended.size() - static_cast<std::size_t>(offset);
    if (L.appended_base64) {
      // Every array is whole base64 groups, so decoding from this offset to the section's end
      // gives this array's header and data first (the arrays after it are decoded and ignored).
      std::size_t m = n;
      while (m > 0 && (start[m - 1] == ' ' || start[m - 1] == '\n' || start[m - 1] == '\r' || start[m - 1] == '\t')) --m;
      if (!DecodeBase64(start, m, packed)) Fail(L, e, "appended base64 data is not valid base64");
    } else {
      packed.assign(reinterpret_cast<const std::uint8_t*>(start), reinterpret_cast<const std::uint8_t*>(start) + n);
    }
  } else {
    Fail(L, e, "DataArray format '" + format + "' is not ascii, binary or appended");
  }
  std::vector<std::uint8_t> bytes = Unpack(L, e, packed);
  if (bytes.size() % static_cast<std::size_t>(width) != 0)
    Fail(L, e, std::to_string(bytes.size()) + " bytes is not a whole number of " + type + " values");
  values.resize(bytes.size() / static_cast<std::size_t>(width));
  for (std::size_t i = 0; i < values.size(); ++i) {
    values[i] = Element(type, bytes.data() + i * static_cast<std::size_t>(width), L.swap);
    if (!std::isfinite(values[i])) Fail(L, e, "non-finite value in DataArray at index " + std::to_string(i));
  }
  return values;
}

const XMLElement* NamedArray(const XMLElement* parent, const char* name) {
  for (const XMLElement* a = parent->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray"))
    if (a->Attribute("Name") && std::strcmp(a->Attribute("Name"), name) == 0) return a;
  return nullptr;
}

// Cells (polygons or strips) of a piece as triangles, indices shifted by `base`.
void ReadCells(const Layout& L, const XMLElement* cells, bool strips, std::size_t num_points, std::uint32_t base, TriangleMesh& mesh) {
  const XMLElement* conn = NamedArray(cells, "connectivity");
  const XMLElement* offs = NamedArray(cells, "offsets");
  if (!conn || !offs) Fail(L, cells, std::string("<") + cells->Name() + "> needs DataArrays named 'connectivity' and 'offsets'");
  const std::vector<double> c = ReadArray(L, conn), o = ReadArray(L, offs);
  std::size_t begin = 0;
  for (double end_d : o) {
    // Range checks in double before any cast (a value outside size_t's range is not castable).
    if (!(end_d >= static_cast<double>(begin) && end_d <= static_cast<double>(c.size())))
      Fail(L, offs, "cell offset " + std::to_string(end_d) + " out of order or beyond the connectivity");
    const std::size_t end = static_cast<std::size_t>(end_d);
    for (std::size_t k = begin; k < end; ++k)
      if (!(c[k] >= 0 && c[k] < static_cast<double>(num_points)))
        Fail(L, conn, "point index " + std::to_string(c[k]) + " is outside the piece's " + std::to_string(num_points) + " points");
    auto idx = [&](std::size_t k) { return base + static_cast<std::uint32_t>(c[k]); };
    for (std::size_t k = begin + 2; k < end; ++k) {
      if (strips) {  // strip triangle i = (v_i, v_i+1, v_i+2) with every other one flipped
        const std::size_t i = k - 2 - begin;
        if (i % 2 == 0) mesh.triangles.push_back({idx(k - 2), idx(k - 1), idx(k)});
        else mesh.triangles.push_back({idx(k - 1), idx(k - 2), idx(k)});
      } else {  // a fan from the polygon's first vertex
        mesh.triangles.push_back({idx(begin), idx(k - 1), idx(k)});
      }
    }
    begin = end;
  }
}

}  // namespace

TriangleMesh ReadVtpFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "cannot open mesh file");
  return ParseVtp(path, std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
}

TriangleMesh ParseVtp(const std::string& path, std::string text) {
  Layout L;
  L.file = path;
  // A raw appended section is not XML: cut it off before parsing and keep its bytes.
  if (const std::size_t a = text.find("<AppendedData"); a != std::string::npos) {
    const std::size_t close = text.find('>', a), underscore = text.find('_', a);
    if (close == std::string::npos || underscore == std::string::npos) throw ParseError(path, "malformed <AppendedData> section");
    const std::string tag = text.substr(a, close - a);
    L.appended_base64 = tag.find("\"base64\"") != std::string::npos;
    std::size_t end = text.rfind("</AppendedData>");
    if (end == std::string::npos || end < underscore) end = text.size();
    L.appended = text.substr(underscore + 1, end - underscore - 1);
    text = text.substr(0, a) + "</VTKFile>";
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw ParseError(path, doc.ErrorLineNum(), 0, std::string("not a VTK XML file: ") + doc.ErrorStr());
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "VTKFile") != 0) throw ParseError(path, 1, 0, "not a VTK XML file: the root element must be <VTKFile>");
  if (!root->Attribute("type") || std::strcmp(root->Attribute("type"), "PolyData") != 0)
    Fail(L, root, std::string("VTK file type '") + (root->Attribute("type") ? root->Attribute("type") : "") + "' is not PolyData");
  const std::string order = root->Attribute("byte_order") ? root->Attribute("byte_order") : "LittleEndian";
  L.swap = order == "BigEndian";
  const std::string header = root->Attribute("header_type") ? root->Attribute("header_type") : "UInt32";
  if (header != "UInt32" && header != "UInt64") Fail(L, root, "header_type '" + header + "' is not UInt32 or UInt64");
  L.header_bytes = header == "UInt64" ? 8 : 4;
  if (const char* c = root->Attribute("compressor")) {
    if (std::strcmp(c, "vtkZLibDataCompressor") == 0) L.compressed = true;
    else if (*c) Fail(L, root, std::string("compressor '") + c + "' is not supported (only vtkZLibDataCompressor)");
  }
  const XMLElement* poly = root->FirstChildElement("PolyData");
  if (!poly) Fail(L, root, "no <PolyData> element");
  TriangleMesh mesh;
  bool all_normals = true;
  for (const XMLElement* piece = poly->FirstChildElement("Piece"); piece; piece = piece->NextSiblingElement("Piece")) {
    const std::int64_t np = piece->Int64Attribute("NumberOfPoints", -1);
    if (np < 0) Fail(L, piece, "<Piece> has no NumberOfPoints");
    const XMLElement* points = piece->FirstChildElement("Points");
    const XMLElement* pa = points ? points->FirstChildElement("DataArray") : nullptr;
    if (np > 0 && !pa) Fail(L, piece, "<Piece> has no <Points><DataArray>");
    const std::uint32_t base = static_cast<std::uint32_t>(mesh.positions.size());
    if (pa) {
      const std::vector<double> p = ReadArray(L, pa);
      // Compared by division: np * 3 wraps for a NumberOfPoints near 2^63 and could match.
      if (p.size() % 3 != 0 || p.size() / 3 != static_cast<std::uint64_t>(np))
        Fail(L, pa, "Points hold " + std::to_string(p.size()) + " values for " + std::to_string(np) + " points (3 each)");
      for (double x : p)
        if (!(std::abs(x) <= 1e30)) Fail(L, pa, "point coordinate " + std::to_string(x) + " is beyond any mesh's size (|x| <= 1e30)");
      for (std::int64_t i = 0; i < np; ++i)
        mesh.positions.emplace_back(static_cast<float>(p[3 * i]), static_cast<float>(p[3 * i + 1]), static_cast<float>(p[3 * i + 2]));
    }
    const XMLElement* pd = piece->FirstChildElement("PointData");
    const XMLElement* na = nullptr;
    if (pd) {
      const char* wanted = pd->Attribute("Normals");
      na = NamedArray(pd, wanted ? wanted : "Normals");
    }
    if (na) {
      const std::vector<double> n = ReadArray(L, na);
      if (n.size() % 3 != 0 || n.size() / 3 != static_cast<std::uint64_t>(np))
        Fail(L, na, "Normals hold " + std::to_string(n.size()) + " values for " + std::to_string(np) + " points");
      for (double x : n)
        if (!(std::abs(x) <= 1e30)) Fail(L, na, "normal component " + std::to_string(x) + " is not a direction's (|x| <= 1e30)");
      for (std::int64_t i = 0; i < np; ++i) {
        Eigen::Vector3f v(static_cast<float>(n[3 * i]), static_cast<float>(n[3 * i + 1]), static_cast<float>(n[3 * i + 2]));
        mesh.normals.push_back(v.norm() > 0 ? v.normalized() : v);
      }
    } else {
      all_normals = false;
    }
    if (const XMLElement* polys = piece->FirstChildElement("Polys")) ReadCells(L, polys, false, static_cast<std::size_t>(np), base, mesh);
    if (const XMLElement* strips = piece->FirstChildElement("Strips")) ReadCells(L, strips, true, static_cast<std::size_t>(np), base, mesh);
  }
  if (!all_normals || mesh.normals.size() != mesh.positions.size()) ComputeVertexNormals(mesh);
  return mesh;
}

void ComputeVertexNormals(TriangleMesh& mesh) {
  std::vector<Eigen::Vector3f> n(mesh.positions.size(), Eigen::Vector3f::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const Eigen::Vector3f w = (b - a).cross(c - a);  // |w| = twice the area: the weight
    for (std::uint32_t i : t) n[i] += w;
  }
  for (auto& v : n)
    if (v.norm() > 0) v.normalize();
  mesh.normals = std::move(n);
}

}  // namespace msk
