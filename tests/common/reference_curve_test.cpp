// Reference curves (common/reference_curve.hpp): reading a two-column CSV with its
// comments and header, the errors a user's file can cause, interpolation and the RMS
// difference against a computed curve, on cases with known answers.
#include "common/reference_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpsfsi {
namespace {

class ReferenceCurveFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("mpsfsi_curve_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text) {
    const auto p = dir_ / "c.csv";
    std::ofstream(p) << text;
    return p.string();
  }
  // The message of the runtime_error read_curve_csv throws ("" if none).
  std::string error_reading(const std::string& text) {
    const std::string p = write(text);
    try {
      (void)read_curve_csv(p);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).substr(p.size());  // what follows "PATH"
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(ReferenceCurveFile, ReadsRowsAfterCommentsAndTheHeader) {
  const Curve c = read_curve_csv(write("# a comment\n\n  # indented comment\nT,Z\r\n0,1\r\n0.5, 1.25\n2,3\n"));
  ASSERT_EQ(c.x.size(), 3u);
  EXPECT_EQ(c.x[1], 0.5);
  EXPECT_EQ(c.y[1], 1.25);
  EXPECT_EQ(c.y[2], 3.0);
}

TEST_F(ReferenceCurveFile, NamesTheLineAndWhatIsWrong) {
  const std::string two = "expected 2 finite numbers separated by commas";
  EXPECT_EQ(error_reading("T,Z\n0,1\n0.5,abc\n"), ":3: " + two);
  EXPECT_EQ(error_reading("T,Z\n0,1\n0.5\n"), ":3: " + two);
  EXPECT_EQ(error_reading("T,Z\n0,1\n0.5,1,7\n"), ":3: " + two + ", got more");
  EXPECT_EQ(error_reading("T,Z\n0,1\n0.5,nan\n"), ":3: " + two);
  EXPECT_EQ(error_reading("# c\nT,Z\n0,1\n1,2\n\n1,3\n").rfind(":6: x = 1.000000 does not increase", 0), 0u);
  EXPECT_EQ(error_reading("T,Z\n0,1\n"), ": a reference curve needs at least two rows after its header");
  EXPECT_EQ(error_reading("T,Z\n"), ": no rows after the header line; " + two + " per row");
  EXPECT_THROW((void)read_curve_csv((dir_ / "nope.csv").string()), std::runtime_error);
}

TEST_F(ReferenceCurveFile, ATableOfThreeColumnsGivesItsRowsAndTheirLines) {
  std::vector<int> lines;
  const auto rows = read_numeric_csv(write("# FE\ny,ux,uy\n-16,1e-3,2e-5\n# between\n0,1.5e-3,0\n"), 3, &lines);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][1], 1.5e-3);
  EXPECT_EQ(lines, (std::vector<int>{3, 5}));
  const std::string p = write("y,ux,uy\n-16,1e-3\n");
  try {
    (void)read_numeric_csv(p, 3);
    ADD_FAILURE() << "a row of two numbers was read as three";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), p + ":2: expected 3 finite numbers separated by commas");
  }
}

TEST(ReferenceCurve, InterpolatesLinearlyAndClampsAtTheEnds) {
  const Curve c{{0.0, 1.0, 3.0}, {0.0, 2.0, 0.0}};
  EXPECT_DOUBLE_EQ(c.at(0.25), 0.5);
  EXPECT_DOUBLE_EQ(c.at(1.0), 2.0);
  EXPECT_DOUBLE_EQ(c.at(2.5), 0.5);
  EXPECT_DOUBLE_EQ(c.at(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(c.at(9.0), 0.0);
  EXPECT_TRUE(std::isnan(Curve{}.at(0.0)));
}

// y = x sampled at 0, 0.5, 1 against reference points at 0.25 (0.35) and 0.75 (0.65):
// differences -0.1 and +0.1, RMS 0.1; the point at 1.5 is beyond the curve and left out.
TEST(ReferenceCurve, RmsDifferenceOverTheReferencePointsTheCurveCovers) {
  const Curve computed{{0.0, 0.5, 1.0}, {0.0, 0.5, 1.0}};
  const Curve ref{{0.25, 0.75, 1.5}, {0.35, 0.65, 9.0}};
  int points = -1;
  EXPECT_NEAR(rms_difference(computed, ref, points), 0.1, 1e-15);
  EXPECT_EQ(points, 2);
  EXPECT_TRUE(std::isnan(rms_difference(computed, Curve{{2.0, 3.0}, {0.0, 0.0}}, points)));
  EXPECT_EQ(points, 0);
}

}  // namespace
}  // namespace mpsfsi
