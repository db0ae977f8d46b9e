#include "io/vtu_writer.hpp"

#include "io/atomic_file.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace io {
namespace {

struct Array { std::string name, type; int components; std::vector<unsigned char> bytes; };

template <class T>
void put(std::vector<unsigned char>& b, T v) {
  const auto* p = reinterpret_cast<const unsigned char*>(&v);
  b.insert(b.end(), p, p + sizeof(T));
}

}  // namespace

void write_vtu(const std::string& path, const sph::FluidParticles& f, const sph::WallParticles& w,
               const sph::TaitEOS& eos) {
  const std::size_t nf = f.size(), nw = w.size(), n = nf + nw;
  // Fluid in id order, so frames compare across runs whatever the cell ordering.
  std::vector<std::size_t> by_id(nf);
  for (std::size_t i = 0; i < nf; ++i) by_id[f.id[i]] = i;
  std::vector<Array> point_data(4), cells(3);
  Array points{"Points", "Float64", 3, {}};
  point_data[0] = {"velocity", "Float64", 3, {}};
  point_data[1] = {"pressure", "Float64", 1, {}};
  point_data[2] = {"density", "Float64", 1, {}};
  point_data[3] = {"kind", "UInt8", 1, {}};
  for (std::size_t k : by_id) {
    put(points.bytes, f.x[k]); put(points.bytes, f.y[k]); put(points.bytes, 0.0);
    put(point_data[0].bytes, f.vx[k]); put(point_data[0].bytes, f.vy[k]); put(point_data[0].bytes, 0.0);
    put(point_data[1].bytes, eos.pressure(f.rho[k]));
    put(point_data[2].bytes, f.rho[k]);
    put(point_data[3].bytes, std::uint8_t{0});
  }
  for (std::size_t k = 0; k < nw; ++k) {
    put(points.bytes, w.x[k]); put(points.bytes, w.y[k]); put(points.bytes, 0.0);
    put(point_data[0].bytes, w.vx[k]); put(point_data[0].bytes, w.vy[k]); put(point_data[0].bytes, 0.0);
    put(point_data[1].bytes, 0.0);
    put(point_data[2].bytes, eos.rho0);
    put(point_data[3].bytes, std::uint8_t{1});
  }
  cells[0] = {"connectivity", "Int64", 1, {}};
  cells[1] = {"offsets", "Int64", 1, {}};
  cells[2] = {"types", "UInt8", 1, {}};
  for (std::size_t k = 0; k < n; ++k) {
    put(cells[0].bytes, static_cast<std::int64_t>(k));
    put(cells[1].bytes, static_cast<std::int64_t>(k + 1));
    put(cells[2].bytes, std::uint8_t{1});  // VTK_VERTEX
  }
  {
    AtomicFile file(path, true);
    std::ofstream& out = file.out();
    std::uint64_t offset = 0;
    auto header = [&](const Array& a) {
      out << "        <DataArray type=\"" << a.type << "\" Name=\"" << a.name
          << "\" NumberOfComponents=\"" << a.components << "\" format=\"appended\" offset=\""
          << offset << "\"/>\n";
      offset += sizeof(std::uint64_t) + a.bytes.size();
    };
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
        << "      <PointData Scalars=\"pressure\" Vectors=\"velocity\">\n";
    for (const auto& a : point_data) header(a);
    out << "      </PointData>\n      <Points>\n";
    header(points);
    out << "      </Points>\n      <Cells>\n";
    for (const auto& a : cells) header(a);
    out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
    auto body = [&](const Array& a) {
      const std::uint64_t len = a.bytes.size();
      out.write(reinterpret_cast<const char*>(&len), sizeof len);
      out.write(reinterpret_cast<const char*>(a.bytes.data()), static_cast<std::streamsize>(len));
    };
    for (const auto& a : point_data) body(a);
    body(points);
    for (const auto& a : cells) body(a);
    out << "\n  </AppendedData>\n</VTKFile>\n";
    file.commit();
  }
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
  {
    AtomicFile file(path);
    std::ofstream& out = file.out();
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    out.precision(10);
    for (const auto& [t, f] : frames)
      out << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << f << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    file.commit();
  }
}

}  // namespace io
