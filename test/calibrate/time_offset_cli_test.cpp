// obscal_calibrate on two simulated phone odometry streams (issue 10 item 5): about 33 Hz with
// irregular spacing, gaps and 13 % duplicated stamps, clocks 107.74 s apart, 66 s shared, written
// as TUM files (test/initialization/phone_streams.h). The user saw 78.8 s with
// --wide-time-offset-search and 75.8 s with --time-offset-search 100 115; the time offset must be
// found within 5 ms and never leave the range given.
//
// These runs depend on the calibrator as much as on the initialisation: the initialisation alone
// finds 107.7401 s on these files (test/initialization/time_offset_robustness_test.cpp), but a
// calibrator that initialises from the first seconds of the replay, before any shift in the range
// overlaps the streams, falls back to its prior and ends outside the range.
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../initialization/phone_streams.h"
#include "process_directory.h"
#include "result_file.h"
#include "tool_run.h"

namespace obscal::test {
namespace {

// TUM lines `t x y z qx qy qz qw`, the stamp printed from the integer nanoseconds (no rounding
// through a double), duplicates kept as the phone wrote them.
std::string writeTum(const std::string& name, const std::vector<StampedPose>& poses) {
  const std::string path = processDirectory() + name;
  FILE* out = std::fopen(path.c_str(), "w");
  for (const StampedPose& p : poses) {
    const Eigen::Quaterniond q = p.T_ab.rotation().quaternion();
    const Eigen::Vector3d r = p.T_ab.translation();
    std::fprintf(out, "%lld.%09lld %.9f %.9f %.9f %.12f %.12f %.12f %.12f\n",
                 static_cast<long long>(p.t_ns / kNanosecondsPerSecond),
                 static_cast<long long>(p.t_ns % kNanosecondsPerSecond), r.x(), r.y(), r.z(), q.x(), q.y(), q.z(),
                 q.w());
  }
  std::fclose(out);
  return path;
}

struct PhoneFiles {
  std::string local, global;
};

const PhoneFiles& phoneFiles() {
  static const PhoneFiles files = [] {
    const PhoneStreams streams = makePhoneStreams(PhoneCase{}, 1);
    return PhoneFiles{writeTum("phone_local.tum", streams.local), writeTum("phone_global.tum", streams.global)};
  }();
  return files;
}

struct SearchCase {
  const char* name;
  const char* arguments;
  double min_s, max_s;
};

void PrintTo(const SearchCase& c, std::ostream* os) { *os << c.arguments; }

class TimeOffsetCliTest : public ::testing::TestWithParam<SearchCase> {};

TEST_P(TimeOffsetCliTest, PhoneStreamsOffsetWithinFiveMilliseconds) {
  const PhoneCase phone;
  const std::string output = processDirectory() + GetParam().name + ".json";
  // Phone logs repeat stamps with different poses: --skip-invalid keeps the first of each.
  const ToolRun run = runCalibrate("--skip-invalid --local " + phoneFiles().local + " --global " + phoneFiles().global + " " +
                                   GetParam().arguments + " --json -q -o " + output);
  // 0 (trusted) or 3 (some parameter untrusted) both finish with a result; the time offset is
  // what this test is about.
  ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 3) << run.out;
  const nlohmann::json result = readJson(output);
  const double tau = result.at("timeshift_sensor_body").get<double>();
  EXPECT_GE(tau, GetParam().min_s) << "left the search range; status: " << result.at("status");
  EXPECT_LE(tau, GetParam().max_s) << "left the search range; status: " << result.at("status");
  EXPECT_NEAR(tau, phone.tau_bc_s, 5e-3) << "status: " << result.at("status");
}

INSTANTIATE_TEST_SUITE_P(Searches, TimeOffsetCliTest,
                         ::testing::Values(SearchCase{"range", "--time-offset-search 100 115", 100.0, 115.0},
                                           SearchCase{"wide", "--wide-time-offset-search", -600.0, 600.0}),
                         [](const ::testing::TestParamInfo<SearchCase>& param) { return std::string(param.param.name); });

}  // namespace
}  // namespace obscal::test
