#include "common/io/pvd_series.hpp"

#include <charconv>
#include <cmath>

#include "common/io/atomic_file.hpp"
#include "common/io/xml_escape.hpp"

namespace mpsfsi {

namespace {

std::string format_time(double t) {
  if (!std::isfinite(t)) return "0";  // ParaView cannot read nan/inf; add() rejects them anyway
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, t);
  return std::string(buf, r.ptr);
}

}  // namespace

PvdSeries::PvdSeries(std::filesystem::path pvd_file) : file_(std::move(pvd_file)) {}

void PvdSeries::add(double time, const std::string& relative_vtu_path) {
  if (!std::isfinite(time))
    throw IoError(file_, "add a frame to", 0, "the frame time is not finite");
  frames_.emplace_back(time, relative_vtu_path);
  try {
    write_file_atomic(file_, text());
  } catch (...) {
    frames_.pop_back();  // the file on disk still lists the frames before this one
    throw;
  }
}

std::string PvdSeries::text() const {
  std::string s;
  s += "<?xml version=\"1.0\"?>\n";
  s += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  s += "  <Collection>\n";
  for (const auto& [t, path] : frames_) {
    s += "    <DataSet timestep=\"" + format_time(t) + "\" group=\"\" part=\"0\" file=\"" +
         xml_escape(path) + "\"/>\n";
  }
  s += "  </Collection>\n";
  s += "</VTKFile>\n";
  return s;
}

}  // namespace mpsfsi
