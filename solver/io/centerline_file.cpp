#include "io/centerline_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "io/mesh_file.h"

namespace braid {

namespace {

constexpr Real kMm = 1e-3;

CenterlinePolyline read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open centerline file");
  CenterlinePolyline c;
  std::string line;
  int lineno = 0, ncol = -1;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (auto& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream ls(line);
    std::vector<double> v;
    std::string tok;
    bool numeric = true;
    while (ls >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end) numeric = false;
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (!numeric) {
      if (header_seen || !c.points.empty())
        throw InputError(path + ": line " + std::to_string(lineno) + ": not a row of numbers");
      header_seen = true;
      continue;
    }
    if (v.size() != 3 && v.size() != 4)
      throw InputError(path + ": line " + std::to_string(lineno) + ": expected 3 (x,y,z) or 4 (x,y,z,r) numbers");
    if (ncol >= 0 && static_cast<int>(v.size()) != ncol)
      throw InputError(path + ": line " + std::to_string(lineno) + ": inconsistent number of columns");
    ncol = static_cast<int>(v.size());
    for (double x : v)
      if (!std::isfinite(x)) throw InputError(path + ": line " + std::to_string(lineno) + ": non-finite value");
    c.points.emplace_back(kMm * v[0], kMm * v[1], kMm * v[2]);
    if (ncol == 4) {
      if (!(v[3] > 0)) throw InputError(path + ": line " + std::to_string(lineno) + ": radius must be > 0");
      c.radii.push_back(kMm * v[3]);
    }
  }
  return c;
}

// Numbers of the first <DataArray ...> inside the first <tag> ... </tag> block whose
// attributes match `name_filter` ("" = any).
bool data_array(const std::string& xml, const std::string& tag, const std::string& name,
                std::vector<double>& out, const std::string& path) {
  const auto t0 = xml.find("<" + tag);
  if (t0 == std::string::npos) return false;
  const auto t1 = xml.find("</" + tag + ">", t0);
  const std::string block = xml.substr(t0, t1 == std::string::npos ? std::string::npos : t1 - t0);
  size_t pos = 0;
  while ((pos = block.find("<DataArray", pos)) != std::string::npos) {
    const auto close = block.find('>', pos);
    const std::string head = block.substr(pos, close - pos);
    const auto end = block.find("</DataArray>", close);
    pos = close;
    if (!name.empty() && head.find("Name=\"" + name + "\"") == std::string::npos) continue;
    if (head.find("format=\"ascii\"") == std::string::npos)
      throw InputError(path + ": only ASCII VTP DataArrays are supported (write with ascii format)");
    std::istringstream s(block.substr(close + 1, end - close - 1));
    double x;
    while (s >> x) out.push_back(x);
    return true;
  }
  return false;
}

CenterlinePolyline read_vtp(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open centerline file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  if (xml.find("PolyData") == std::string::npos) throw InputError(path + ": not a VTK PolyData (.vtp) file");
  std::vector<double> pts, conn, rad;
  if (!data_array(xml, "Points", "", pts, path) || pts.size() % 3)
    throw InputError(path + ": <Points> DataArray missing or not a multiple of 3 values");
  const size_t n = pts.size() / 3;
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  if (data_array(xml, "Lines", "connectivity", conn, path) && !conn.empty()) {
    order.clear();
    for (double v : conn) {
      if (v < 0 || v >= n) throw InputError(path + ": <Lines> connectivity index out of range");
      order.push_back(static_cast<size_t>(v));
    }
  }
  data_array(xml, "PointData", "radius", rad, path);
  if (!rad.empty() && rad.size() != n) throw InputError(path + ": point data 'radius' has the wrong length");
  CenterlinePolyline c;
  for (size_t i : order) {
    c.points.emplace_back(kMm * pts[3 * i], kMm * pts[3 * i + 1], kMm * pts[3 * i + 2]);
    if (!rad.empty()) {
      if (!(rad[i] > 0)) throw InputError(path + ": radius must be > 0");
      c.radii.push_back(kMm * rad[i]);
    }
  }
  return c;
}

}  // namespace

CenterlinePolyline read_centerline(const std::string& path) {
  const std::string ext = mesh_extension(path);
  CenterlinePolyline c;
  if (ext == "csv" || ext == "txt") c = read_csv(path);
  else if (ext == "vtp") c = read_vtp(path);
  else throw InputError(path + ": unsupported centerline format '." + ext + "' (CSV or VTP)");
  if (c.points.size() < 2) throw InputError(path + ": a centerline needs at least 2 points");
  for (size_t i = 1; i < c.points.size(); ++i)
    if (!((c.points[i] - c.points[i - 1]).norm() > 0))
      throw InputError(path + ": centerline points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide");
  return c;
}

void write_centerline(const std::string& path, const CenterlinePolyline& c) {
  const std::string ext = mesh_extension(path);
  std::ofstream out(path);
  if (!out) throw RuntimeError(path + ": cannot create file");
  char buf[160];
  const bool r = !c.radii.empty();
  if (ext == "csv") {
    out << (r ? "x_mm,y_mm,z_mm,radius_mm\n" : "x_mm,y_mm,z_mm\n");
    for (size_t i = 0; i < c.points.size(); ++i) {
      const Vec3 p = c.points[i] / kMm;
      if (r) std::snprintf(buf, sizeof buf, "%.12g,%.12g,%.12g,%.12g\n", p.x(), p.y(), p.z(), c.radii[i] / kMm);
      else std::snprintf(buf, sizeof buf, "%.12g,%.12g,%.12g\n", p.x(), p.y(), p.z());
      out << buf;
    }
  } else if (ext == "vtp") {
    const size_t n = c.points.size();
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData><Piece NumberOfPoints=\"" << n << "\" NumberOfLines=\"1\">\n<Points>\n"
        << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& p0 : c.points) {
      const Vec3 p = p0 / kMm;
      std::snprintf(buf, sizeof buf, "%.12g %.12g %.12g\n", p.x(), p.y(), p.z());
      out << buf;
    }
    out << "</DataArray>\n</Points>\n";
    if (r) {
      out << "<PointData><DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
      for (Real v : c.radii) out << v / kMm << "\n";
      out << "</DataArray></PointData>\n";
    }
    out << "<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (size_t i = 0; i < n; ++i) out << i << (i + 1 < n ? " " : "\n");
    out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" << n
        << "\n</DataArray>\n</Lines>\n</Piece></PolyData>\n</VTKFile>\n";
  } else {
    throw InputError(path + ": can write .csv or .vtp centerlines");
  }
  if (!out) throw RuntimeError(path + ": write failed");
}

}  // namespace braid
