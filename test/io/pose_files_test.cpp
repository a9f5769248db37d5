// File readers on real data recorded by others (../shared/data) and on small files written here.
#include "obscal/io/pose_files.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "shared_data.h"
#include "unique_temp_path.h"

#include "obscal/io/imu_files.h"

namespace obscal::io {
namespace {

const std::string kData = test::sharedDataDir();

// A file in the test's temporary directory, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& content) : path_(test::uniqueTempPath("io_" + std::to_string(counter_++))) {
    std::ofstream(path_) << content;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::string path_;
};

TEST(PoseFilesTest, ReadsTumWithExactENotationStamps) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/evo/V102.txt");
  // The VIO output repeats 4 stamps with poses a few mm apart: conflicting duplicates, refused
  // naming both lines, and skipped (keeping the first) with skip_invalid_lines.
  try {
    readPoseFile(kData + "/evo/V102.txt");
    FAIL() << "conflicting duplicates accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("V102.txt:433: stamp 1403715572.212143183 s is also on line 432"),
              std::string::npos) << e.what();
  }
  ReadOptions skip;
  skip.skip_invalid_lines = true;
  ReadReport report;
  const auto poses = readPoseFile(kData + "/evo/V102.txt", PoseFileFormat::kAuto, skip, &report);
  EXPECT_EQ(report.invalid_lines, 4u);
  EXPECT_EQ(report.format, "tum");
  EXPECT_EQ(poses.front().t_ns, 1403715529112143517);
  EXPECT_NEAR(poses.front().T_ab.translation().x(), -6.151e-02, 1e-15);
  // TUM stores x y z w: q = (w 2.779e-2, x 0.81321, y -0.0273, z 0.58066).
  const Eigen::Quaterniond q = poses.front().T_ab.rotation().quaternion();
  EXPECT_NEAR(std::abs(q.w()), 2.779e-02, 1e-5);
  EXPECT_NEAR(std::abs(q.x()), 8.1321e-01, 1e-5);
  EXPECT_GT(poses.size(), 700u);
  EXPECT_EQ(report.accepted, poses.size());
}

TEST(PoseFilesTest, ReadsEurocGroundTruthWithWxyzQuaternions) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/evo/V102_groundtruth.csv");
  ReadReport report;
  const auto poses = readPoseFile(kData + "/evo/V102_groundtruth.csv", PoseFileFormat::kAuto, {}, &report);
  EXPECT_EQ(report.format, "euroc");
  EXPECT_EQ(poses.front().t_ns, 1403715524907143168);
  const Eigen::Quaterniond q = poses.front().T_ab.rotation().quaternion();
  EXPECT_NEAR(q.w(), 0.161996, 1e-5);
  EXPECT_NEAR(q.x(), 0.789985, 1e-5);
  EXPECT_NEAR(q.z(), 0.554528, 1e-5);
  EXPECT_NEAR((poses.back().t_ns - poses.front().t_ns) * 1e-9, 83.5, 0.5);
}

TEST(PoseFilesTest, ReadsTumRgbdFilesWithFourDigitQuaternions) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/evo/freiburg1_xyz-groundtruth.txt");
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/evo/freiburg1_xyz-rgbdslam.txt");
  const auto gt = readPoseFile(kData + "/evo/freiburg1_xyz-groundtruth.txt");
  const auto est = readPoseFile(kData + "/evo/freiburg1_xyz-rgbdslam.txt");
  EXPECT_EQ(gt.front().t_ns, 1305031098665900000);
  EXPECT_GT(gt.size(), 2000u);
  EXPECT_GT(est.size(), 700u);
}

TEST(PoseFilesTest, ReadsHandEyeCsv) {
  const TempFile file("0.5,1,2,3,0,0,0.7071067811865476,0.7071067811865476\n1.0,1,2,4,0,0,0,1\n");
  ReadReport report;
  const auto poses = readPoseFile(file.path(), PoseFileFormat::kAuto, {}, &report);
  EXPECT_EQ(report.format, "hand-eye");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].t_ns, 500000000);
  EXPECT_NEAR(poses[0].T_ab.rotation().Log().z(), M_PI / 2, 1e-12);
}

TEST(PoseFilesTest, NamesTheLineOfANonUnitQuaternionOrNaN) {
  const TempFile bad_q("# t x y z qx qy qz qw\n1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 2\n");
  try {
    readPoseFile(bad_q.path());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3u);
    EXPECT_NE(std::string(e.what()).find("not unit"), std::string::npos) << e.what();
  }
  const TempFile nan_line("1 0 0 0 0 0 0 1\n2 nan 0 0 0 0 0 1\n");
  try {
    readPoseFile(nan_line.path());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find("(x)"), std::string::npos) << e.what();
  }
}

TEST(PoseFilesTest, SortsAndDeduplicatesWithCounts) {
  std::string content;
  for (int k = 0; k < 100; ++k) content += std::to_string(k) + " 0 0 0 0 0 0 1\n";
  content += "50.5 0 0 0 0 0 0 1\n7 0 0 0 0 0 0 1\n";  // one late sample, one repeated line
  const TempFile file(content);
  ReadReport report;
  const auto poses = readPoseFile(file.path(), PoseFileFormat::kTum, {}, &report);
  EXPECT_EQ(report.out_of_order, 2u);
  EXPECT_EQ(report.duplicate_stamps, 1u);
  ASSERT_EQ(poses.size(), 101u);
  for (std::size_t k = 1; k < poses.size(); ++k) EXPECT_LT(poses[k - 1].t_ns, poses[k].t_ns);
}

TEST(PoseFilesTest, ConflictingDuplicateNamesBothLinesAndIsSkippedWithSkipInvalid) {
  std::string content;
  for (int k = 0; k < 100; ++k) content += std::to_string(k) + " 0 0 0 0 0 0 1\n";
  content += "7 1 1 1 0 0 0 1\n";  // line 101: stamp 7 again (line 8), another pose
  const TempFile file(content);
  try {
    readPoseFile(file.path(), PoseFileFormat::kTum);
    FAIL() << "a conflicting duplicate was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":101: stamp 7.000000000 s is also on line 8 with a different value"),
              std::string::npos) << e.what();
  }
  ReadOptions skip;
  skip.skip_invalid_lines = true;
  ReadReport report;
  const auto poses = readPoseFile(file.path(), PoseFileFormat::kTum, skip, &report);
  EXPECT_EQ(poses.size(), 100u);
  EXPECT_EQ(report.invalid_lines, 1u);
  EXPECT_EQ(poses[7].T_ab.translation().x(), 0.0);  // the first of the two is kept
}

// A hand-eye CSV as users have them: a byte-order mark, CR-only line endings, a trailing comma,
// an extra column, and 13 % of the samples out of order: read, sorted, counted, noted.
TEST(PoseFilesTest, AcceptsByteOrderMarkCrLineEndingsTrailingCommaExtraColumnAndLateSamples) {
  std::string content = "\xEF\xBB\xBF";
  std::vector<int> order;
  for (int k = 0; k < 200; ++k) order.push_back(k);
  for (int k = 0; k + 1 < 200; k += 8) std::swap(order[k], order[k + 1]);  // 25 pairs: 12.5 % late
  for (int k : order) content += std::to_string(k) + ".5,0,0," + std::to_string(k) + ",0,0,0,1,extra,\r";
  const TempFile file(content);
  ReadReport report;
  const auto poses = readPoseFile(file.path(), PoseFileFormat::kAuto, {}, &report);
  EXPECT_EQ(report.format, "hand-eye");
  ASSERT_EQ(poses.size(), 200u);
  EXPECT_EQ(report.out_of_order, 25u);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    EXPECT_EQ(poses[k].t_ns, static_cast<Timestamp>(k) * 1'000'000'000 + 500'000'000);
    EXPECT_EQ(poses[k].T_ab.translation().z(), static_cast<double>(k));
  }
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("200 lines have more than 8 columns"), std::string::npos) << report.notes[0];
}

TEST(PoseFilesTest, RefusesAFileMostlyOutOfOrder) {
  const TempFile file("5 0 0 0 0 0 0 1\n4 0 0 0 0 0 0 1\n3 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n");
  EXPECT_THROW(readPoseFile(file.path()), InputError);
}

TEST(PoseFilesTest, ReportsMissingEmptyAndUndetectableFiles) {
  EXPECT_THROW(readPoseFile("/nonexistent/traj.txt"), InputError);
  const TempFile empty("# only a comment\n");
  EXPECT_THROW(readPoseFile(empty.path()), InputError);
  const TempFile odd("1 2 3\n");
  try {
    readPoseFile(odd.path());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("3 whitespace-separated fields"), std::string::npos) << e.what();
  }
}

TEST(PositionFilesTest, ReadsEurocAndWhitespacePositions) {
  const TempFile euroc("#timestamp [ns], x, y, z\n1000000000,1,2,3\n2000000000,4,5,6\n");
  const auto p = readPositionFile(euroc.path());
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[1].t_ns, 2000000000);
  EXPECT_EQ(p[1].r, Eigen::Vector3d(4, 5, 6));
  const TempFile ws("1.5 1 2 3\n");
  EXPECT_EQ(readPositionFile(ws.path()).front().t_ns, 1500000000);
}

TEST(ImuFilesTest, ReadsENotationStampsAndReportsJunkLines) {
  OBSCAL_REQUIRE_SHARED_FILE(kData + "/euroc_mh01/imu0_data.csv");
  const std::string path = kData + "/euroc_mh01/imu0_data.csv";
  try {
    readImuFile(path);
    FAIL() << "the junk lines must not pass silently";
  } catch (const InputError& e) {
    EXPECT_GT(e.line(), 30000u);
  }
  ReadOptions lenient;
  lenient.skip_invalid_lines = true;
  ReadReport report;
  const auto imu = readImuFile(path, lenient, &report);
  EXPECT_EQ(report.invalid_lines, 7u);
  ASSERT_FALSE(report.issues.empty());
  EXPECT_EQ(imu.front().t_ns, 1403636579758560000);
  EXPECT_NEAR(imu.front().accel.x(), 8.1476917083, 1e-12);
  EXPECT_NEAR((imu.back().t_ns - imu.front().t_ns) * 1e-9, 184.0, 1.0);
}

// Found by fuzz_imu: a stamp of 9e18 ns (beyond 4.3e9 s, where stamp differences could overflow)
// was read; it is refused like the pose readers refuse it, naming its line.
TEST(ImuFilesTest, RefusesAnImplausibleStampNamingItsLine) {
  const TempFile far("1000,0,0,0,0,0,9.8\n9000000000000000000,0,0,0,0,0,9.8\n");
  try {
    readImuFile(far.path());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(std::string(e.what()).find("plausible range"), std::string::npos) << e.what();
  }
  ReadOptions lenient;
  lenient.skip_invalid_lines = true;
  lenient.max_invalid_fraction = 0.5;
  const auto imu = readImuFile(far.path(), lenient);
  ASSERT_EQ(imu.size(), 1u);
  EXPECT_EQ(imu.front().t_ns, 1000);
}

}  // namespace
}  // namespace obscal::io
