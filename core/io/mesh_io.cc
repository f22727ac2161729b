#include "io/mesh_io.h"

#include "io/json_util.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace cogform {
namespace {

std::string Lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Extension(const std::string& path) {
  auto dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : Lower(path.substr(dot + 1));
}

Error At(const std::string& path, int line, const std::string& what) {
  return MakeError(path + ":" + std::to_string(line) + ": " + what);
}

bool AllFinite(const Eigen::Vector3d& v) { return v.allFinite(); }

Status AddPolygon(const std::vector<int>& poly, int vertex_count, const std::string& path,
                  int line, Mesh* mesh) {
  if (poly.size() < 3) return At(path, line, "face with fewer than 3 vertices");
  for (int i : poly)
    if (i < 0 || i >= vertex_count)
      return At(path, line, "face refers to vertex " + std::to_string(i + 1) + " of " +
                                std::to_string(vertex_count));
  for (size_t i = 1; i + 1 < poly.size(); ++i) mesh->triangles.push_back({poly[0], poly[i], poly[i + 1]});
  return Ok{};
}

Result<Mesh> ReadObj(const std::string& path, std::istream& in) {
  Mesh mesh;
  std::string text;
  int line = 0;
  std::vector<std::pair<std::vector<int>, int>> faces;  // resolved after all vertices are read
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      Eigen::Vector3d p;
      if (!(ls >> p.x() >> p.y() >> p.z())) return At(path, line, "vertex needs 3 numbers");
      if (!AllFinite(p)) return At(path, line, "vertex coordinate is not finite");
      mesh.vertices.push_back(p);
    } else if (tag == "f") {
      std::vector<int> poly;
      std::string tok;
      while (ls >> tok) {
        int idx = 0;
        try {
          idx = std::stoi(tok.substr(0, tok.find('/')));
        } catch (...) {
          return At(path, line, "face index '" + tok + "' is not a number");
        }
        // Negative indices count back from the vertices read so far.
        poly.push_back(idx < 0 ? static_cast<int>(mesh.vertices.size()) + idx : idx - 1);
      }
      faces.push_back({poly, line});
    }
  }
  for (const auto& [poly, l] : faces) {
    auto s = AddPolygon(poly, static_cast<int>(mesh.vertices.size()), path, l, &mesh);
    if (!s) return s.error();
  }
  return mesh;
}

Result<Mesh> ReadOff(const std::string& path, std::istream& in) {
  Mesh mesh;
  std::string text;
  int line = 0;
  auto next = [&](std::string* out) {
    while (std::getline(in, text)) {
      ++line;
      auto hash = text.find('#');
      if (hash != std::string::npos) text = text.substr(0, hash);
      if (text.find_first_not_of(" \t\r") != std::string::npos) {
        *out = text;
        return true;
      }
    }
    return false;
  };
  std::string l;
  if (!next(&l)) return At(path, line, "empty file");
  std::istringstream header(l);
  std::string magic;
  header >> magic;
  long nv = -1, nf = -1;
  // The header is [ST][C][N][4][n]OFF: texture coordinates, colours and normals follow a vertex's
  // x y z and are not needed; 4 (homogeneous) and n (other dimensions) change what a vertex is.
  size_t off = magic.size() >= 3 ? magic.size() - 3 : std::string::npos;
  std::string prefix = off == std::string::npos ? "" : magic.substr(0, off);
  bool is_off = off != std::string::npos && magic.compare(off, 3, "OFF") == 0 &&
                prefix.find_first_not_of("STCN4n") == std::string::npos;
  if (!is_off) return At(path, line, "expected an 'OFF' header (or COFF, NOFF, STOFF ...), found '" + magic + "'");
  if (prefix.find('4') != std::string::npos)
    return At(path, line, "'" + magic + "' has 4-dimensional (homogeneous) vertices: save the mesh as a plain OFF");
  if (prefix.find('n') != std::string::npos) {
    int dimension = 0;
    if (!(header >> dimension) || dimension != 3)
      return At(path, line, "'" + magic + "' vertices must have dimension 3, found " + std::to_string(dimension));
  }
  std::string rest;
  if (std::istringstream(l.substr(l.find(magic) + magic.size())) >> rest && rest == "BINARY")
    return At(path, line, "binary OFF is not read: save the mesh as a text OFF, OBJ or STL");
  if (!(header >> nv >> nf)) {
    if (!next(&l)) return At(path, line, "missing vertex and face counts");
    std::istringstream counts(l);
    counts >> nv >> nf;
  }
  if (nv < 0 || nf < 0) return At(path, line, "bad vertex or face count");
  for (long i = 0; i < nv; ++i) {
    if (!next(&l)) return At(path, line, "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
    std::istringstream ls(l);
    Eigen::Vector3d p;
    if (!(ls >> p.x() >> p.y() >> p.z())) return At(path, line, "vertex needs 3 numbers");
    if (!AllFinite(p)) return At(path, line, "vertex coordinate is not finite");
    mesh.vertices.push_back(p);
  }
  for (long i = 0; i < nf; ++i) {
    if (!next(&l)) return At(path, line, "file ends after " + std::to_string(i) + " of " + std::to_string(nf) + " faces");
    std::istringstream ls(l);
    long n = 0;
    if (!(ls >> n) || n < 0) return At(path, line, "a face must start with its number of corners");
    // Read corner by corner: the count comes from the file and must not size anything by itself.
    std::vector<int> poly;
    for (long k = 0; k < n; ++k) {
      int v;
      if (!(ls >> v)) return At(path, line, "face has fewer indices than announced (" + std::to_string(n) + ")");
      poly.push_back(v);
    }
    auto s = AddPolygon(poly, static_cast<int>(nv), path, line, &mesh);
    if (!s) return s.error();
  }
  return mesh;
}

// Welds STL corners by exact coordinates, as every STL consumer does.
struct Welder {
  std::map<std::tuple<double, double, double>, int> index;
  Mesh* mesh;
  int Add(const Eigen::Vector3d& p) {
    auto key = std::make_tuple(p.x(), p.y(), p.z());
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    int i = static_cast<int>(mesh->vertices.size());
    mesh->vertices.push_back(p);
    index.emplace(key, i);
    return i;
  }
};

Result<Mesh> ReadStl(const std::string& path, const std::string& bytes) {
  Mesh mesh;
  Welder welder{{}, &mesh};
  // A binary STL may also start with "solid": trust the size formula first.
  if (bytes.size() >= 84) {
    uint32_t count;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (84 + 50ull * count == bytes.size()) {
      for (uint32_t i = 0; i < count; ++i) {
        const char* rec = bytes.data() + 84 + 50ull * i;
        int idx[3];
        for (int k = 0; k < 3; ++k) {
          float f[3];
          std::memcpy(f, rec + 12 + 12 * k, 12);
          Eigen::Vector3d p(f[0], f[1], f[2]);
          if (!AllFinite(p))
            return MakeError(path + ": triangle " + std::to_string(i) + " has a non-finite coordinate");
          idx[k] = welder.Add(p);
        }
        mesh.triangles.push_back({idx[0], idx[1], idx[2]});
      }
      return mesh;
    }
  }
  if (bytes.compare(0, 5, "solid") != 0) {
    if (bytes.size() >= 84) {
      uint32_t count;
      std::memcpy(&count, bytes.data() + 80, 4);
      return MakeError(path + ": binary STL announces " + std::to_string(count) + " triangles (" +
                       std::to_string(84 + 50ull * count) + " bytes) but the file has " +
                       std::to_string(bytes.size()) + " bytes: it is cut short or corrupt");
    }
    return MakeError(path + ": too short for a binary STL (" + std::to_string(bytes.size()) +
                     " bytes, the header alone is 84)");
  }
  std::istringstream in(bytes);
  std::string text;
  int line = 0, corner = 0, idx[3];
  bool ended = false;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream ls(text);
    std::string tag;
    ls >> tag;
    if (tag == "vertex") {
      Eigen::Vector3d p;
      if (!(ls >> p.x() >> p.y() >> p.z())) return At(path, line, "vertex needs 3 numbers");
      if (!AllFinite(p)) return At(path, line, "vertex coordinate is not finite");
      if (corner >= 3) return At(path, line, "facet with more than 3 vertices");
      idx[corner++] = welder.Add(p);
    } else if (tag == "endfacet") {
      if (corner != 3) return At(path, line, "facet with " + std::to_string(corner) + " vertices");
      mesh.triangles.push_back({idx[0], idx[1], idx[2]});
      corner = 0;
    } else if (tag == "endsolid") {
      ended = true;
      break;
    }
  }
  if (!ended) return At(path, line, "ASCII STL ends without 'endsolid': the file is cut short");
  return mesh;
}

// PLY: vertex (x, y, z first three properties read by name) and face (vertex_indices list).
Result<Mesh> ReadPly(const std::string& path, const std::string& bytes) {
  std::istringstream in(bytes);
  std::string text;
  int line = 0;
  std::getline(in, text);
  ++line;
  if (text.rfind("ply", 0) != 0) return At(path, 1, "expected 'ply' header");
  enum Format { kAscii, kLittle, kBig } format = kAscii;
  struct Property {
    std::string name, type, count_type;  // count_type set for lists
  };
  struct Element {
    std::string name;
    long count = 0;
    std::vector<Property> props;
  };
  std::vector<Element> elements;
  bool header_done = false;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream ls(text);
    std::string tag;
    ls >> tag;
    if (tag == "format") {
      std::string f;
      ls >> f;
      if (f == "ascii") format = kAscii;
      else if (f == "binary_little_endian") format = kLittle;
      else if (f == "binary_big_endian") format = kBig;
      else return At(path, line, "unknown PLY format '" + f + "'");
    } else if (tag == "element") {
      Element e;
      ls >> e.name >> e.count;
      elements.push_back(e);
    } else if (tag == "property") {
      if (elements.empty()) return At(path, line, "property before any element");
      Property p;
      ls >> p.type;
      if (p.type == "list") ls >> p.count_type >> p.type;
      ls >> p.name;
      elements.back().props.push_back(p);
    } else if (tag == "end_header") {
      header_done = true;
      break;
    }
  }
  if (!header_done) return At(path, line, "PLY header has no 'end_header'");
  // An 'end_header' on the last line, with no newline after it, leaves the stream at its end.
  std::streamoff at = in.tellg();
  size_t offset = at < 0 ? bytes.size() : std::min(static_cast<size_t>(at), bytes.size());
  auto type_size = [](const std::string& t) -> int {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
  };
  auto read_binary = [&](const std::string& t, double* out) -> bool {
    int n = type_size(t);
    if (n == 0 || offset + n > bytes.size()) return false;
    unsigned char b[8];
    std::memcpy(b, bytes.data() + offset, n);
    offset += n;
    if (format == kBig) std::reverse(b, b + n);
    if (t == "char" || t == "int8") *out = static_cast<int8_t>(b[0]);
    else if (t == "uchar" || t == "uint8") *out = b[0];
    else if (t == "short" || t == "int16") { int16_t v; std::memcpy(&v, b, 2); *out = v; }
    else if (t == "ushort" || t == "uint16") { uint16_t v; std::memcpy(&v, b, 2); *out = v; }
    else if (t == "int" || t == "int32") { int32_t v; std::memcpy(&v, b, 4); *out = v; }
    else if (t == "uint" || t == "uint32") { uint32_t v; std::memcpy(&v, b, 4); *out = v; }
    else if (t == "float" || t == "float32") { float v; std::memcpy(&v, b, 4); *out = v; }
    else { double v; std::memcpy(&v, b, 8); *out = v; }
    return true;
  };
  // Every count is bounded by what the rest of the file can hold before anything is read: each
  // item takes at least a byte per property (a digit in ASCII, the type's size in binary), and an
  // element without properties would loop over its count reading nothing (a fuzzed header asked
  // for 999999999995 of them).
  const double remaining = static_cast<double>(bytes.size() - offset);
  for (const auto& e : elements) {
    if (e.count < 0) return MakeError(path + ": PLY element '" + e.name + "' has a negative count");
    if (e.count == 0) continue;
    if (e.props.empty())
      return MakeError(path + ": PLY element '" + e.name + "' announces " + std::to_string(e.count) +
                       " items but has no properties");
    double least = 0;
    for (const auto& p : e.props)
      least += format == kAscii ? 1 : std::max(1, type_size(p.count_type.empty() ? p.type : p.count_type));
    if (static_cast<double>(e.count) * least > remaining)
      return MakeError(path + ": PLY element '" + e.name + "' announces " + std::to_string(e.count) + " items, more than the " +
                       std::to_string(static_cast<long long>(remaining)) +
                       " bytes after the header can hold (the file is cut short, or the count is wrong)");
  }
  Mesh mesh;
  std::istringstream body(format == kAscii ? bytes.substr(offset) : std::string());
  auto read_ascii = [&](double* out) -> bool { return static_cast<bool>(body >> *out); };
  for (const auto& e : elements) {
    for (long i = 0; i < e.count; ++i) {
      Eigen::Vector3d p(0, 0, 0);
      std::vector<int> poly;
      for (const auto& prop : e.props) {
        double v = 0;
        auto read = [&](const std::string& t, double* o) {
          return format == kAscii ? read_ascii(o) : read_binary(t, o);
        };
        if (!prop.count_type.empty()) {
          double n;
          if (!read(prop.count_type, &n)) return MakeError(path + ": PLY data ends inside element '" + e.name + "' " + std::to_string(i) + ": the file is cut short");
          // A float count or index (a fuzzed "list float int") may be NaN or past int: converting
          // that is undefined, so it is an error first.
          if (!std::isfinite(n) || n < 0 || n > remaining || n != std::floor(n))
            return MakeError(path + ": PLY element '" + e.name + "' " + std::to_string(i) + ": a list length of " +
                             std::to_string(n) + " is not a count the file can hold");
          for (int k = 0; k < static_cast<int>(n); ++k) {
            if (!read(prop.type, &v)) return MakeError(path + ": PLY data ends inside element '" + e.name + "' " + std::to_string(i) + ": the file is cut short");
            if (e.name != "face") continue;
            if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 2e9)
              return MakeError(path + ": PLY face " + std::to_string(i) + ": the index " + std::to_string(v) + " is not a whole number");
            poly.push_back(static_cast<int>(v));
          }
          continue;
        }
        if (!read(prop.type, &v)) return MakeError(path + ": PLY data ends inside element '" + e.name + "' " + std::to_string(i) + ": the file is cut short");
        if (e.name == "vertex") {
          if (prop.name == "x") p.x() = v;
          if (prop.name == "y") p.y() = v;
          if (prop.name == "z") p.z() = v;
        }
      }
      if (e.name == "vertex") {
        if (!AllFinite(p)) return MakeError(path + ": PLY vertex " + std::to_string(i) + " is not finite");
        mesh.vertices.push_back(p);
      } else if (e.name == "face") {
        auto s = AddPolygon(poly, static_cast<int>(mesh.vertices.size()), path, 0, &mesh);
        if (!s) return MakeError(path + ": PLY face " + std::to_string(i) + ": " + s.error().message.substr(s.error().message.find(": ", path.size()) + 2));
      }
    }
  }
  return mesh;
}

}  // namespace

Result<Mesh> ReadMesh(const std::string& path) {
  auto read = ReadTextFile(path);
  if (!read) return read.error();
  const std::string& bytes = *read;
  std::string ext = Extension(path);
  Result<Mesh> mesh = MakeError(path + ": unknown mesh format '." + ext + "' (use .obj, .stl, .ply or .off)");
  if (ext == "obj") {
    std::istringstream in(bytes);
    mesh = ReadObj(path, in);
  } else if (ext == "off" || ext == "coff") {
    std::istringstream in(bytes);
    mesh = ReadOff(path, in);
  } else if (ext == "stl") {
    mesh = ReadStl(path, bytes);
  } else if (ext == "ply") {
    mesh = ReadPly(path, bytes);
  }
  if (mesh && mesh->triangles.empty())
    return MakeError(path + ": the mesh has no triangles");
  return mesh;
}

Status WriteObj(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path);
  if (!out) return MakeError(path + ": cannot write the file");
  out.precision(9);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  if (!out) return MakeError(path + ": write failed");
  return Ok{};
}

Status WriteBinaryStl(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return MakeError(path + ": cannot write the file");
  char header[80] = "cogform binary STL";
  out.write(header, 80);
  uint32_t n = static_cast<uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    const auto& b = mesh.vertices[t[1]];
    const auto& c = mesh.vertices[t[2]];
    Eigen::Vector3d nrm = (b - a).cross(c - a);
    nrm = nrm.norm() > 0 ? Eigen::Vector3d(nrm.normalized()) : Eigen::Vector3d::Zero();
    float f[12] = {float(nrm.x()), float(nrm.y()), float(nrm.z()), float(a.x()), float(a.y()), float(a.z()),
                   float(b.x()), float(b.y()), float(b.z()), float(c.x()), float(c.y()), float(c.z())};
    out.write(reinterpret_cast<const char*>(f), 48);
    uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!out) return MakeError(path + ": write failed");
  return Ok{};
}

}  // namespace cogform
