#include "common/io/vtu_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/io/atomic_file.hpp"

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mpsfsi_io_vtu_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// 1000 particles with one field of every type; values that are not round in binary.
void fill(ParticleStore& s) {
  auto pos = s.position();
  auto kind = s.kind();
  auto p = s.add_field<double>("pressure");
  auto v = s.add_field<Vec2>("velocity");
  auto r = s.add_field<std::int32_t>("region");
  auto f = s.add_field<std::uint8_t>("flag");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d = static_cast<double>(i);
    pos[i] = {0.1 * d / 3.0, -1.0 / (d + 7.0)};
    kind[i] = static_cast<Kind>(i % 4);
    p[i] = d * 0.5 + 1.0 / 3.0;
    v[i] = {d, -d * 1e-3 + 1e-300};
    r[i] = static_cast<std::int32_t>(i % 7) - 3;
    f[i] = static_cast<std::uint8_t>(i % 256);
  }
}

vtkSmartPointer<vtkUnstructuredGrid> read_back(const fs::path& file) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> g = reader->GetOutput();
  return g;
}

TEST(VtuWriter, RoundTripsEveryFieldExactly) {
  const fs::path d = scratch("roundtrip");
  ParticleStore s(1000);
  fill(s);
  write_vtu(d / "f.vtu", s);
  auto g = read_back(d / "f.vtu");
  ASSERT_EQ(g->GetNumberOfPoints(), 1000);
  ASSERT_EQ(g->GetNumberOfCells(), 1000);
  for (vtkIdType c = 0; c < 1000; c += 137) {
    EXPECT_EQ(g->GetCellType(c), VTK_VERTEX);
    EXPECT_EQ(g->GetCell(c)->GetPointId(0), c);
  }
  auto pos = s.position();
  for (vtkIdType i = 0; i < 1000; ++i) {
    double x[3];
    g->GetPoint(i, x);
    // Binary output: bit-exact doubles, so exact equality is the right test.
    ASSERT_EQ(x[0], pos[i].x);
    ASSERT_EQ(x[1], pos[i].y);
    ASSERT_EQ(x[2], 0.0);
  }
  vtkPointData* pd = g->GetPointData();
  // Every registered field, in registration order.
  const auto fields = s.fields();
  ASSERT_EQ(pd->GetNumberOfArrays(), static_cast<int>(fields.size()));
  for (std::size_t k = 0; k < fields.size(); ++k) EXPECT_EQ(pd->GetArrayName(static_cast<int>(k)), fields[k].name);

  vtkDataArray* p = pd->GetArray("pressure");
  vtkDataArray* v = pd->GetArray("velocity");
  vtkDataArray* r = pd->GetArray("region");
  vtkDataArray* f = pd->GetArray("flag");
  vtkDataArray* kind = pd->GetArray("kind");
  vtkDataArray* id = pd->GetArray("id");
  ASSERT_TRUE(p && v && r && f && kind && id);
  EXPECT_EQ(p->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(v->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(r->GetDataType(), VTK_INT);
  EXPECT_EQ(f->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(kind->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(p->GetNumberOfComponents(), 1);
  EXPECT_EQ(v->GetNumberOfComponents(), 3);  // vec2 with z = 0
  EXPECT_EQ(r->GetNumberOfComponents(), 1);
  EXPECT_EQ(f->GetNumberOfComponents(), 1);
  const auto sp = s.field<double>("pressure");
  const auto sv = s.field<Vec2>("velocity");
  const auto sr = s.field<std::int32_t>("region");
  const auto sf = s.field<std::uint8_t>("flag");
  const auto sk = s.kind();
  const auto sid = s.id();
  for (vtkIdType i = 0; i < 1000; ++i) {
    const auto u = static_cast<std::size_t>(i);
    // Exact: binary doubles and integers convert to double without loss.
    ASSERT_EQ(p->GetComponent(i, 0), sp[u]);
    ASSERT_EQ(v->GetComponent(i, 0), sv[u].x);
    ASSERT_EQ(v->GetComponent(i, 1), sv[u].y);
    ASSERT_EQ(v->GetComponent(i, 2), 0.0);
    ASSERT_EQ(r->GetComponent(i, 0), sr[u]);
    ASSERT_EQ(f->GetComponent(i, 0), sf[u]);
    ASSERT_EQ(kind->GetComponent(i, 0), static_cast<double>(sk[u]));
    ASSERT_EQ(id->GetComponent(i, 0), sid[u]);
  }
  fs::remove_all(d);
}

TEST(VtuWriter, IsAppendedRawBinary) {
  const fs::path d = scratch("binary");
  ParticleStore s(1000);
  fill(s);
  write_vtu(d / "f.vtu", s);
  const std::string text = slurp(d / "f.vtu");
  EXPECT_EQ(text.find("format=\"ascii\""), std::string::npos);
  EXPECT_EQ(text.find("format=\"binary\""), std::string::npos);  // inline base64
  EXPECT_NE(text.find("format=\"appended\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(text.find("type=\"UnstructuredGrid\""), std::string::npos);
  // Raw doubles: at least 8 bytes per particle per f64 component (pressure,
  // 3 velocity, 3 points) are in the file.
  EXPECT_GT(text.size(), 1000u * 8u * 7u);
  fs::remove_all(d);
}

TEST(VtuWriter, WritesOnlySelectedFieldsAndSkipsUnknownNames) {
  const fs::path d = scratch("select");
  ParticleStore s(10);
  fill(s);
  write_vtu(d / "f.vtu", s, {"velocity", "no_such_field", "kind"});
  auto g = read_back(d / "f.vtu");
  vtkPointData* pd = g->GetPointData();
  ASSERT_EQ(pd->GetNumberOfArrays(), 2);
  EXPECT_STREQ(pd->GetArrayName(0), "kind");  // registration order, not request order
  EXPECT_STREQ(pd->GetArrayName(1), "velocity");
  EXPECT_EQ(g->GetNumberOfPoints(), 10);  // points are always written
  fs::remove_all(d);
}

TEST(VtuWriter, WritesTimeValueAndEmptyStores) {
  const fs::path d = scratch("empty");
  ParticleStore s(0);
  VtuOptions o;
  o.time = 0.125;
  write_vtu(d / "e.vtu", s, {}, o);
  auto g = read_back(d / "e.vtu");
  EXPECT_EQ(g->GetNumberOfPoints(), 0);
  vtkDataArray* t = g->GetFieldData()->GetArray("TimeValue");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->GetComponent(0, 0), 0.125);  // exact: binary double
  fs::remove_all(d);
}

TEST(VtuWriter, CompressedOutputReadsBackTheSame) {
  const fs::path d = scratch("zlib");
  ParticleStore s(1000);
  fill(s);
  VtuOptions o;
  o.compress = true;
  write_vtu(d / "z.vtu", s, {}, o);
  EXPECT_NE(slurp(d / "z.vtu").find("vtkZLibDataCompressor"), std::string::npos);
  auto g = read_back(d / "z.vtu");
  ASSERT_EQ(g->GetNumberOfPoints(), 1000);
  vtkDataArray* p = g->GetPointData()->GetArray("pressure");
  ASSERT_NE(p, nullptr);
  const auto sp = s.field<double>("pressure");
  for (vtkIdType i = 0; i < 1000; ++i) ASSERT_EQ(p->GetComponent(i, 0), sp[static_cast<std::size_t>(i)]);  // lossless
  fs::remove_all(d);
}

TEST(VtuWriter, MissingDirectoryThrowsIoError) {
  const fs::path d = scratch("missing");
  ParticleStore s(5);
  EXPECT_THROW(write_vtu(d / "nope" / "f.vtu", s), IoError);
  EXPECT_FALSE(fs::exists(d / "nope"));
  fs::remove_all(d);
}

TEST(VtuWriter, HundredThousandParticlesAreFast) {
  const fs::path d = scratch("fast");
  ParticleStore s(100000);
  fill(s);
  const auto t0 = std::chrono::steady_clock::now();
  write_vtu(d / "big.vtu", s);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Target is well under 0.5 s: measured 0.05-0.09 s per frame (10.7 MB),
  // 0.25 s for a process's first frame on a machine with load 8 on 2 cores.
  // The bound is 4x the target so a loaded CI machine passes, while an ASCII
  // or otherwise pathological writer (seconds) still fails.
  EXPECT_LT(sec, 2.0) << "write_vtu of 1e5 particles took " << sec << " s";
  fs::remove_all(d);
}

}  // namespace
}  // namespace mpsfsi
