#include "common/io/vtu_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

#include "common/io/atomic_file.hpp"

namespace {

// True if the file ends with "</VTKFile>" (and optional white space): a VTK
// XML file is complete only then.
bool ends_with_closing_tag(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary | std::ios::ate);
  if (!f) return false;
  const std::streamoff size = f.tellg();
  const std::streamoff n = std::min<std::streamoff>(size, 64);
  std::string tail(static_cast<std::size_t>(n), '\0');
  f.seekg(size - n);
  f.read(tail.data(), n);
  if (!f) return false;
  const auto end = tail.find_last_not_of(" \t\r\n");
  const std::string tag = "</VTKFile>";
  return end != std::string::npos && end + 1 >= tag.size() && tail.compare(end + 1 - tag.size(), tag.size(), tag) == 0;
}

}  // namespace

namespace mpsfsi {

namespace {

bool selected(const std::string& name, const std::vector<std::string>& fields) {
  return fields.empty() || std::find(fields.begin(), fields.end(), name) != fields.end();
}

// One point-data array for a field; the bytes are copied (the store keeps its own).
vtkSmartPointer<vtkDataArray> make_array(const FieldInfo& f, std::size_t n) {
  const auto nt = static_cast<vtkIdType>(n);
  switch (f.type) {
    case FieldType::f64: {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetNumberOfComponents(1);
      a->SetNumberOfTuples(nt);
      if (n > 0) std::memcpy(a->GetPointer(0), f.data, n * sizeof(double));
      return a;
    }
    case FieldType::vec2: {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetNumberOfComponents(3);
      a->SetNumberOfTuples(nt);
      const auto* v = static_cast<const Vec2*>(f.data);
      double* out = n > 0 ? a->GetPointer(0) : nullptr;
      for (std::size_t i = 0; i < n; ++i) {
        out[3 * i] = v[i].x;
        out[3 * i + 1] = v[i].y;
        out[3 * i + 2] = 0.0;
      }
      return a;
    }
    case FieldType::i32: {
      auto a = vtkSmartPointer<vtkIntArray>::New();
      static_assert(sizeof(int) == sizeof(std::int32_t));
      a->SetNumberOfComponents(1);
      a->SetNumberOfTuples(nt);
      if (n > 0) std::memcpy(a->GetPointer(0), f.data, n * sizeof(std::int32_t));
      return a;
    }
    case FieldType::u8: {
      auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
      a->SetNumberOfComponents(1);
      a->SetNumberOfTuples(nt);
      if (n > 0) std::memcpy(a->GetPointer(0), f.data, n);
      return a;
    }
  }
  return nullptr;
}

}  // namespace

void write_vtu(const std::filesystem::path& file, const ParticleStore& store,
               const std::vector<std::string>& fields, const VtuOptions& options) {
  const std::size_t n = store.size();
  const auto nt = static_cast<vtkIdType>(n);

  vtkNew<vtkUnstructuredGrid> grid;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nt);
  {
    auto pos = store.position();
    auto* xyz = static_cast<double*>(points->GetVoidPointer(0));
    for (std::size_t i = 0; i < n; ++i) {
      xyz[3 * i] = pos[i].x;
      xyz[3 * i + 1] = pos[i].y;
      xyz[3 * i + 2] = 0.0;
    }
  }
  grid->SetPoints(points);

  // One VTK_VERTEX per particle: connectivity 0..n-1, offsets 0..n.
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(nt + 1);
  connectivity->SetNumberOfTuples(nt);
  for (vtkIdType i = 0; i < nt; ++i) {
    connectivity->SetValue(i, i);
    offsets->SetValue(i, i);
  }
  offsets->SetValue(nt, nt);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_VERTEX, cells);

  vtkPointData* pd = grid->GetPointData();
  for (const FieldInfo& f : store.fields()) {
    if (!selected(f.name, fields)) continue;
    auto a = make_array(f, n);
    a->SetName(f.name.c_str());
    pd->AddArray(a);
  }

  if (std::isfinite(options.time)) {
    vtkNew<vtkDoubleArray> t;
    t->SetName("TimeValue");
    t->SetNumberOfTuples(1);
    t->SetValue(0, options.time);
    grid->GetFieldData()->AddArray(t);
  }

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw binary, not base64
  writer->SetHeaderTypeToUInt64();  // arrays over 4 GiB stay readable
  if (options.compress)
    writer->SetCompressorTypeToZLib();
  else
    writer->SetCompressorTypeToNone();
  // VTK writes the temporary file itself (no in-memory copy of the frame);
  // write_file_atomic_with fsyncs and renames it, or removes it on failure.
  write_file_atomic_with(file, [&](const std::filesystem::path& tmp) {
    writer->SetFileName(tmp.c_str());
    errno = 0;
    const int ok = writer->Write();
    const unsigned long code = writer->GetErrorCode();
    // VTK can report success for a file it could not finish (seen with a
    // file-size limit, EFBIG): also require no error code and the closing tag.
    if (ok == 1 && code == vtkErrorCode::NoError && ends_with_closing_tag(tmp)) return;
    if (ok == 1 && code == vtkErrorCode::NoError)
      throw IoError(file, "write", errno != 0 ? errno : EIO, "the VTK writer stopped before the end of the file");
    if (code == vtkErrorCode::OutOfDiskSpaceError) throw IoError(file, "write", ENOSPC);
    const char* what = vtkErrorCode::GetStringFromErrorCode(code);
    throw IoError(file, "write", errno != 0 ? errno : EIO,
                  std::string("VTK writer: ") + (what ? what : "unknown error"));
  });
}

void silence_vtk_messages() { vtkObject::GlobalWarningDisplayOff(); }

}  // namespace mpsfsi
