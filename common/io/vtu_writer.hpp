// VTK XML UnstructuredGrid (.vtu) output of a ParticleStore, for ParaView.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "common/particle_store.hpp"

namespace mpsfsi {

struct VtuOptions {
  // Compress the appended binary data (zlib). Off by default: particle data
  // compresses little and compression costs most of the write time.
  bool compress = false;
  // If finite, written as field data "TimeValue" (ParaView shows it).
  double time = std::numeric_limits<double>::quiet_NaN();
};

// Writes `store` to `file` (atomically, see atomic_file.hpp) as a VTK XML
// UnstructuredGrid in appended raw binary (no ASCII, no base64): one point and
// one VTK_VERTEX cell per particle, points = "position" with z = 0, and one
// point-data array per field:
//   f64  -> Float64, 1 component        vec2 -> Float64, 3 components (z = 0, so glyphs work)
//   i32  -> Int32,   1 component        u8   -> UInt8,   1 component
// `fields` selects the fields by name, in the store's registration order;
// empty = every registered field ("position", "kind", "id" included). A name
// the store does not have is skipped (the scene validated the names; a field
// of a physics module that is not in this run is simply absent).
// Throws IoError if the file cannot be written.
void write_vtu(const std::filesystem::path& file, const ParticleStore& store,
               const std::vector<std::string>& fields = {}, const VtuOptions& options = {});

// VTK prints its own errors to stderr (a block with colour codes and its source lines, e.g.
// "vtkExecutive.cxx:752 ERR| ... REQUEST_DATA") before write_vtu's IoError says the same
// in one line with the fix. The CLI turns them off once at start (VTK's global switch).
void silence_vtk_messages();

}  // namespace mpsfsi
