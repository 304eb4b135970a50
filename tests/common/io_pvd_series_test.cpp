#include "common/io/pvd_series.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/io/atomic_file.hpp"

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mpsfsi_io_pvd_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Frame {
  double time;
  std::string file;
};

// Parses the .pvd with VTK's XML parser (so it is well-formed XML) and returns
// the DataSet entries in file order.
std::vector<Frame> parse_pvd(const fs::path& pvd) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.c_str());
  EXPECT_EQ(parser->Parse(), 1) << "not well-formed XML: " << pvd;
  std::vector<Frame> out;
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root) return out;
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  if (!coll) return out;
  for (int i = 0; i < coll->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = coll->GetNestedElement(i);
    EXPECT_STREQ(e->GetName(), "DataSet");
    out.push_back({std::stod(e->GetAttribute("timestep")), e->GetAttribute("file")});
  }
  return out;
}

TEST(PvdSeries, ListsFramesInOrderAfterEveryAdd) {
  const fs::path d = scratch("order");
  PvdSeries pvd(d / "dam.pvd");
  EXPECT_FALSE(fs::exists(d / "dam.pvd"));  // nothing before the first frame
  const double times[3] = {0.0, 0.1, 0.30000000000000004};
  for (int k = 0; k < 3; ++k) {
    pvd.add(times[k], "vtk/dam_00000" + std::to_string(k) + ".vtu");
    // The file on disk is complete after each add: a killed run leaves k+1 frames.
    const auto frames = parse_pvd(d / "dam.pvd");
    ASSERT_EQ(frames.size(), static_cast<std::size_t>(k + 1));
    for (int j = 0; j <= k; ++j) {
      EXPECT_EQ(frames[j].time, times[j]);  // exact: shortest round-trip formatting
      EXPECT_EQ(frames[j].file, "vtk/dam_00000" + std::to_string(j) + ".vtu");
    }
  }
  fs::remove_all(d);
}

TEST(PvdSeries, EscapesFileNames) {
  const fs::path d = scratch("escape");
  PvdSeries pvd(d / "s.pvd");
  pvd.add(1.5, "vtk/a&b\"<c>.vtu");
  const auto frames = parse_pvd(d / "s.pvd");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].file, "vtk/a&b\"<c>.vtu");  // the parser unescapes what we escaped
  fs::remove_all(d);
}

TEST(PvdSeries, FailedAddThrowsIoErrorAndKeepsFrames) {
  const fs::path d = scratch("fail");
  PvdSeries pvd(d / "missing_dir" / "s.pvd");
  EXPECT_THROW(pvd.add(0.0, "vtk/s_0.vtu"), IoError);
  EXPECT_TRUE(pvd.frames().empty());  // not recorded, since not written
  PvdSeries ok(d / "s.pvd");
  EXPECT_THROW(ok.add(std::numeric_limits<double>::quiet_NaN(), "x.vtu"), IoError);
  EXPECT_TRUE(ok.frames().empty());
  fs::remove_all(d);
}

}  // namespace
}  // namespace mpsfsi
