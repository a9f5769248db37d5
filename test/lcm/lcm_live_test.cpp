// obscal_lcm_live end to end: (a) real LCM over UDP multicast inside a private network namespace
// the test creates (never the host network), (b) LCM's log-file provider, (c) malformed,
// out-of-order, invalid and burst input. Every child runs under timeout(1), so no test can hang.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>

#include "lcm_test_data.h"

namespace obscal::test {
namespace {

using Json = nlohmann::json;

// Truth tolerances: the calibrator's default trust tolerances (0.5 deg, 2 cm, 2 ms).
constexpr double kRotationToleranceRad = 0.5 * M_PI / 180.0;
constexpr double kTranslationToleranceM = 0.02;
constexpr double kTimeToleranceS = 0.002;
constexpr const char* kMulticastUrl = "udpm://239.255.76.67:7667?ttl=0";
// For the paced run that must lose nothing: a 4 MB socket buffer (docs/lcm.md) instead of the
// kernel's default 208 kB, which overflows when the receiving process is starved for about half a
// second (seen at load average 16 on 2 cores: 2991 of 3001 local messages).
constexpr const char* kBufferedMulticastUrl = "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=4194304";

class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/obscal_lcm_test_XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() { if (!std::getenv("OBSCAL_KEEP_TEST_DIR")) std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// Runs a shell script; returns its exit status (or -1 if it did not exit normally).
int runScript(const std::string& path, const std::string& script) {
  std::ofstream(path) << "set -u\n" << script;
  const int status = std::system(("sh '" + path + "'").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string joined(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) out += " '" + a + "'";
  return out;
}

std::string liveCommand(const std::string& url, const std::string& output, const std::string& extra,
                        bool quiet = true) {
  return std::string(OBSCAL_LCM_LIVE_EXE) + " --lcm-url '" + url + "' --json" + (quiet ? " -q" : "") + " -o '" +
         output + "'" + joined(calibrationArguments(LcmCase())) + " " + extra;
}

// A shell loop that waits (up to 10 s) until `condition` holds: a receiver must be subscribed before
// the publisher starts, and a fixed sleep is too short on a loaded machine.
std::string waitUntil(const std::string& condition) {
  return "for i in $(seq 200); do " + condition + " && break; sleep 0.05; done\n";
}

Json readJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Json();
  return Json::parse(in, nullptr, false);
}

std::vector<Json> readJsonLines(const std::string& path) {
  std::vector<Json> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    Json j = Json::parse(line, nullptr, false);
    if (!j.is_discarded()) lines.push_back(j);
  }
  return lines;
}

SE3 poseOf(const Json& translation, const Json& xyzw) {
  const Eigen::Quaterniond q(xyzw[3].get<double>(), xyzw[0].get<double>(), xyzw[1].get<double>(), xyzw[2].get<double>());
  return SE3(SO3::fromQuaternion(q, 1e-6),
             Eigen::Vector3d(translation[0].get<double>(), translation[1].get<double>(), translation[2].get<double>()));
}

void expectNearTruth(const SE3& T_bc, double tau_bc_s, const LcmCase& truth) {
  EXPECT_LT(T_bc.rotation().minus(truth.T_bc.rotation()).norm(), kRotationToleranceRad);
  EXPECT_LT((T_bc.translation() - truth.T_bc.translation()).norm(), kTranslationToleranceM);
  EXPECT_LT(std::abs(tau_bc_s - truth.tau_bc_s), kTimeToleranceS);
}

void expectResultNearTruth(const Json& result, const LcmCase& truth) {
  ASSERT_TRUE(result.is_object()) << "no result file";
  ASSERT_TRUE(result["valid"].get<bool>()) << result["status"];
  EXPECT_TRUE(result["all_trusted"].get<bool>()) << result.dump(1);
  expectNearTruth(poseOf(result["T_body_sensor_translation"], result["T_body_sensor_quaternion_xyzw"]),
                  result["timeshift_sensor_body"].get<double>(), truth);
}

std::size_t countWhere(const std::vector<ReplayEvent>& events, bool global) {
  std::size_t n = 0;
  for (const ReplayEvent& e : events) n += e.global == global ? 1 : 0;
  return n;
}

void writeLog(const std::string& path, const std::vector<ReplayEvent>& events) {
  lcm::LogFile log(path, "w");
  ASSERT_TRUE(log.good());
  int64_t number = 0;
  for (const ReplayEvent& e : events) {
    lcm::LogEvent event;
    event.eventnum = number++;
    event.timestamp = e.t_ns / 1000;  // LCM logs stamp in microseconds
    event.channel = e.channel;
    event.datalen = static_cast<int32_t>(e.data.size());
    event.data = const_cast<std::uint8_t*>(e.data.data());
    ASSERT_EQ(log.writeEvent(&event), 0);
  }
}

// True if this process may create a network namespace (root or user namespaces).
bool canUnshareNetwork() { return std::system("timeout 5 unshare -n true >/dev/null 2>&1") == 0; }

constexpr int kExitNotIsolated = 92;
constexpr int kExitNoMulticast = 90;

// Runs a script inside a fresh network namespace (unshare -n), and only there: the script first
// checks that it sees no interface but a loopback (so it can never configure or send on the host
// network, whatever the caller does), then brings up multicast on that private loopback.
int runInPrivateNetwork(const std::string& path, const std::string& script) {
  const std::string body =
      "[ \"$(ip -o link show | wc -l)\" = 1 ] || exit " + std::to_string(kExitNotIsolated) + "\n" +
      "ip link set lo up && ip link set lo multicast on && ip route add 224.0.0.0/4 dev lo || exit " +
      std::to_string(kExitNoMulticast) + "\n" + script;
  std::ofstream(path + ".inner") << "set -u\n" << body;
  return runScript(path, "timeout -k 5 55 unshare -n sh '" + path + ".inner'\n");
}

// (b) The log provider replays the file as fast as the tool reads it; --idle-timeout ends the run.
TEST(LcmLogReplayTest, RecoversTheTruthFromAnLcmLogFile) {
  TempDir dir;
  const LcmCase truth;
  const std::vector<ReplayEvent> events = buildEvents(truth);
  writeLog(dir / "run.lcmlog", events);
  const int rc = runScript(dir / "run.sh", "timeout -k 2 40 " +
                                               liveCommand("file://" + (dir / "run.lcmlog") + "?speed=0",
                                                           dir / "result.json", "--idle-timeout 1") + "\n");
  EXPECT_EQ(rc, 0);
  const Json result = readJson(dir / "result.json");
  expectResultNearTruth(result, truth);
  ASSERT_TRUE(result.contains("input"));
  EXPECT_EQ(result["input"]["local"]["messages"].get<std::size_t>(), countWhere(events, false));
  EXPECT_EQ(result["input"]["local"]["used"].get<std::size_t>(), countWhere(events, false));
  EXPECT_EQ(result["input"]["global"]["messages"].get<std::size_t>(), countWhere(events, true));
}

// (b) with an IMU as the body: --body-kind imu, the IMU channel and the densities from a Kalibr imu.yaml.
TEST(LcmLogReplayTest, RecoversTheTruthWithAnImuBody) {
  TempDir dir;
  const LcmCase truth;
  const std::vector<ReplayEvent> events = buildImuEvents(truth);
  writeLog(dir / "run.lcmlog", events);
  std::ofstream(dir / "imu.yaml") << imuEventsDensities();
  const std::string command = std::string(OBSCAL_LCM_LIVE_EXE) + " --lcm-url 'file://" + (dir / "run.lcmlog") +
                              "?speed=0' --json -q -o '" + (dir / "result.json") + "' --body-kind imu --imu-config '" +
                              (dir / "imu.yaml") + "' --global-rotation-noise " +
                              std::to_string(truth.global_rotation_sigma_rad) + " --global-translation-noise " +
                              std::to_string(truth.global_position_sigma_m) + " --idle-timeout 1";
  EXPECT_EQ(runScript(dir / "run.sh", "timeout -k 2 60 " + command + "\n"), 0);
  const Json result = readJson(dir / "result.json");
  expectResultNearTruth(result, truth);
  ASSERT_TRUE(result.contains("input"));
  EXPECT_FALSE(result["input"].contains("local"));
  EXPECT_EQ(result["input"]["imu"]["channel"], "OBSCAL_IMU");
  EXPECT_EQ(result["input"]["imu"]["messages"].get<std::size_t>(), countWhere(events, false));
  EXPECT_EQ(result["input"]["imu"]["used"].get<std::size_t>(), countWhere(events, false));
  EXPECT_EQ(result["input"]["global"]["messages"].get<std::size_t>(), countWhere(events, true));
}

// (b) with an IMU against a local odometry (--global-kind odometry, configuration F): only the
// odometry's increments enter, in a world tilted against gravity. Trust is not asserted: on this
// 30 s recording the split-half check finds the configuration's sigmas optimistic (the halves
// disagree by 8 sigma in rotation; docs/calibrator.md, known gap).
TEST(LcmLogReplayTest, RecoversTheExtrinsicOfAnImuAgainstAnOdometry) {
  TempDir dir;
  const LcmCase truth;
  const OdometryDrift drift;
  const std::vector<ReplayEvent> events = buildImuOdometryEvents(truth, drift);
  writeLog(dir / "run.lcmlog", events);
  std::ofstream(dir / "imu.yaml") << imuEventsDensities();
  const std::string command = std::string(OBSCAL_LCM_LIVE_EXE) + " --lcm-url 'file://" + (dir / "run.lcmlog") +
                              "?speed=0' --json -q -o '" + (dir / "result.json") +
                              "' --body-kind imu --global-kind odometry --imu-config '" + (dir / "imu.yaml") +
                              "' --local-rotation-noise " + std::to_string(drift.rotation_rad_per_sqrt_s) +
                              " --local-translation-noise " + std::to_string(drift.position_m_per_sqrt_s) +
                              " --idle-timeout 1";
  runScript(dir / "run.sh", "timeout -k 2 60 " + command + "\n");  // exit 3 when a block is untrusted
  const Json result = readJson(dir / "result.json");
  ASSERT_TRUE(result.is_object()) << "no result file";
  ASSERT_TRUE(result["valid"].get<bool>()) << result["status"];
  expectNearTruth(poseOf(result["T_body_sensor_translation"], result["T_body_sensor_quaternion_xyzw"]),
                  result["timeshift_sensor_body"].get<double>(), truth);
  EXPECT_EQ(result["input"]["global"]["messages"].get<std::size_t>(), countWhere(events, true));
  EXPECT_EQ(result["sensor"], "local_odometry") << "the result file says what the sensor's poses were used as";
  EXPECT_EQ(result["sensor_poses"].get<std::string>().rfind("increments:", 0), 0u);
}

// (c) Faults in a log (deterministic: the log provider never drops) are counted by reason, exactly,
// and the estimate stays at the truth.
TEST(LcmFaultTest, CountsMalformedOutOfOrderAndInvalidMessagesAndSurvives) {
  TempDir dir;
  const LcmCase truth;
  Faults faults;
  faults.garbage_local = 40;
  faults.garbage_global = 10;
  faults.out_of_order_local = 25;
  faults.invalid_rotation_local = 5;
  faults.bad_covariance_global = 3;
  const std::vector<ReplayEvent> events = buildEvents(truth, faults);
  writeLog(dir / "faults.lcmlog", events);
  const int rc = runScript(dir / "run.sh", "timeout -k 2 40 " +
                                               liveCommand("file://" + (dir / "faults.lcmlog") + "?speed=0",
                                                           dir / "result.json", "--idle-timeout 1") + "\n");
  EXPECT_EQ(rc, 0);
  const Json result = readJson(dir / "result.json");
  expectResultNearTruth(result, truth);
  const Json& local = result["input"]["local"];
  const Json& global = result["input"]["global"];
  EXPECT_EQ(local["messages"].get<std::size_t>(), countWhere(events, false));
  EXPECT_EQ(local["rejected"]["undecodable"].get<int>(), faults.garbage_local);
  EXPECT_EQ(local["rejected"]["out_of_order"].get<int>(), faults.out_of_order_local);
  EXPECT_EQ(local["rejected"]["invalid_rotation"].get<int>(), faults.invalid_rotation_local);
  EXPECT_EQ(local["used"].get<std::size_t>(),
            countWhere(events, false) - faults.garbage_local - faults.out_of_order_local - faults.invalid_rotation_local);
  EXPECT_EQ(global["rejected"]["undecodable"].get<int>(), faults.garbage_global);
  EXPECT_EQ(global["rejected"]["bad_covariance"].get<int>(), faults.bad_covariance_global);
  EXPECT_EQ(result["calibrator_counts"]["rejected_out_of_order"].get<int>(), faults.out_of_order_local);
  EXPECT_FALSE(local["first_issues"].empty());
}

// (a) Real multicast, private namespace: the live tool, a status probe and a publisher replaying
// the case at 3x real time. Statuses must converge to the truth with every flag trusted; SIGINT
// then writes the result file.
TEST(LcmMulticastTest, ConvergesLiveOverUdpMulticastInAPrivateNetworkNamespace) {
  if (!canUnshareNetwork()) GTEST_SKIP() << "cannot create a network namespace (unshare -n); multicast is never "
                                            "sent on the host network, so this test is skipped";
  TempDir dir;
  const LcmCase truth;
  std::ostringstream script;
  script << "timeout -k 2 40 " << OBSCAL_LCM_PROBE_EXE << " --lcm-url '" << kMulticastUrl << "' --output '"
         << (dir / "status.jsonl") << "' --max-seconds 35 & PROBE=$!\n"
         << "timeout -k 2 40 " << liveCommand(kBufferedMulticastUrl, dir / "result.json", "--status-rate 4 --estimate-rate 4")
         << " & LIVE=$!\n"
         // The first liveness status reaching the probe: both are subscribed.
         << waitUntil("[ -s '" + (dir / "status.jsonl") + "' ]")
         << "timeout -k 2 30 " << OBSCAL_LCM_PUBLISHER_EXE << " --lcm-url '" << kMulticastUrl << "' --speed 3 >/dev/null"
         << " || echo publisher failed >&2\n"
         << "sleep 1\n"
         << "kill -INT $LIVE; wait $LIVE; RC=$?\n"
         << "sleep 0.5; kill -TERM $PROBE; wait $PROBE\n"
         << "exit $RC\n";
  const int rc = runInPrivateNetwork(dir / "run.sh", script.str());
  ASSERT_NE(rc, kExitNotIsolated) << "the script did not run in a private network namespace";
  ASSERT_NE(rc, kExitNoMulticast) << "could not enable multicast on the namespace's loopback";
  EXPECT_EQ(rc, 0);

  const std::vector<Json> statuses = readJsonLines(dir / "status.jsonl");
  ASSERT_GE(statuses.size(), 5u);
  // Trust is reached during the run (a trust_changed status), and the last status is at the truth.
  bool trust_announced = false;
  for (const Json& s : statuses) trust_announced |= s["trust_changed"].get<bool>() && s["all_trusted"].get<bool>();
  EXPECT_TRUE(trust_announced);
  const Json& last = statuses.back();
  ASSERT_TRUE(last["valid"].get<bool>()) << last["status"];
  EXPECT_TRUE(last["all_trusted"].get<bool>());
  EXPECT_TRUE(last["extrinsic_rotation"]["trusted"].get<bool>());
  EXPECT_TRUE(last["extrinsic_translation"]["trusted"].get<bool>());
  EXPECT_TRUE(last["time_offset"]["trusted"].get<bool>());
  expectNearTruth(poseOf(last["translation"], last["orientation_xyzw"]), last["time_offset_s"].get<double>(), truth);
  // Paced at 3x real time over loopback nothing is lost.
  const std::vector<ReplayEvent> events = buildEvents(truth);
  EXPECT_EQ(last["counts"]["local_received"].get<std::size_t>(), countWhere(events, false));
  EXPECT_EQ(last["counts"]["global_received"].get<std::size_t>(), countWhere(events, true));

  expectResultNearTruth(readJson(dir / "result.json"), truth);
}

// (c) A burst over multicast: the whole case with garbage, unpaced (about 3700 datagrams in a few
// milliseconds). LCM's UDP transport itself loses most of such a burst (a subscriber that only
// counts received 851-923 of 3601 here), and no receiver can count datagrams it never got; so the
// test demands what the tool controls: it keeps running, writes its result on SIGTERM, counts the
// garbage it got as undecodable, and accounts for every message it received by a reason.
TEST(LcmMulticastTest, SurvivesAnUnpacedBurstWithGarbage) {
  if (!canUnshareNetwork()) GTEST_SKIP() << "cannot create a network namespace (unshare -n); skipped";
  TempDir dir;
  const std::string receiver_url = std::string(kMulticastUrl) + "&recv_buf_size=4194304";
  std::ostringstream script;
  const std::string live_log = dir / "live.err";
  script << "timeout -k 2 40 " << liveCommand(receiver_url, dir / "result.json", "", false) << " 2>'" << live_log
         << "' & LIVE=$!\n"
         << waitUntil("grep -q listening '" + live_log + "'")
         << "timeout -k 2 20 " << OBSCAL_LCM_PUBLISHER_EXE << " --lcm-url '" << kMulticastUrl
         << "' --speed 0 --garbage-local 300 --garbage-global 60 >/dev/null || echo publisher failed >&2\n"
         << "sleep 1\n"
         << "kill -0 $LIVE || exit 91\n"  // it must still be running
         << "kill -TERM $LIVE; wait $LIVE; exit $?\n";
  const int rc = runInPrivateNetwork(dir / "run.sh", script.str());
  ASSERT_NE(rc, kExitNotIsolated) << "the script did not run in a private network namespace";
  ASSERT_NE(rc, kExitNoMulticast) << "could not enable multicast on the namespace's loopback";
  ASSERT_NE(rc, 91) << "obscal_lcm_live died during the burst";
  EXPECT_TRUE(rc == 0 || rc == 3) << rc;
  const Json result = readJson(dir / "result.json");
  ASSERT_TRUE(result.is_object());
  for (const char* stream : {"local", "global"}) {
    const Json& s = result["input"][stream];
    const Json& r = s["rejected"];
    const auto received = s["messages"].get<std::size_t>();
    EXPECT_GT(received, 0u) << stream;
    EXPECT_GT(r["undecodable"].get<std::size_t>(), 0u) << stream;
    EXPECT_EQ(received, s["used"].get<std::size_t>() + r["undecodable"].get<std::size_t>() +
                            r["invalid_rotation"].get<std::size_t>() + r["non_finite"].get<std::size_t>() +
                            r["out_of_order"].get<std::size_t>() + r["bad_covariance"].get<std::size_t>())
        << stream;
  }
}

// The HTML report at shutdown: the parameters and the counts the live tool has, and "not available"
// for what it does not keep (docs/report.md).
TEST(LcmLogReplayTest, WritesTheReportAtShutdownWithWhatItHas) {
  TempDir dir;
  const LcmCase truth;
  const std::vector<ReplayEvent> events = buildEvents(truth);
  writeLog(dir / "run.lcmlog", events);
  const int rc = runScript(dir / "run.sh", "timeout -k 2 40 " +
                                               liveCommand("file://" + (dir / "run.lcmlog") + "?speed=0",
                                                           dir / "result.json",
                                                           "--idle-timeout 1 --report '" + (dir / "report.html") + "'") +
                                               "\n");
  EXPECT_EQ(rc, 0);
  std::ifstream in(dir / "report.html");
  std::stringstream html;
  html << in.rdbuf();
  const std::string page = html.str();
  ASSERT_FALSE(page.empty()) << "no report written";
  EXPECT_NE(page.find("<div id=\"verdict\" class=\"verdict ok\"><strong>Every parameter is trusted.</strong>"),
            std::string::npos);
  for (const char* block : {"extrinsic_rotation", "extrinsic_translation", "time_offset"}) {
    EXPECT_NE(page.find(std::string("<tr><td>") + block + "</td>"), std::string::npos) << block;
  }
  for (const char* id : {"trajectories", "residuals", "time-offset", "observability", "consistency"}) {
    EXPECT_NE(page.find(std::string("<section id=\"") + id + "\" class=\"unavailable\">"), std::string::npos) << id;
  }
  EXPECT_EQ(page.find("<svg"), std::string::npos);  // nothing to plot, nothing faked
  EXPECT_NE(page.find("<tr><th>messages</th><td>" + std::to_string(countWhere(events, false)) + "</td></tr>"),
            std::string::npos);
}

TEST(LcmLiveCliTest, ExitCodesForHelpBadUsageAndBadUrl) {
  EXPECT_EQ(std::system((std::string(OBSCAL_LCM_LIVE_EXE) + " --help >/dev/null").c_str()), 0);
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(OBSCAL_LCM_LIVE_EXE) + " --no-such-option 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system(
                (std::string(OBSCAL_LCM_LIVE_EXE) + " --lcm-url 'nosuchprovider://x' -q 2>/dev/null").c_str())),
            2);
  EXPECT_EQ(WEXITSTATUS(std::system(
                (std::string(OBSCAL_LCM_LIVE_EXE) + " --local-channel A --global-channel A -q 2>/dev/null").c_str())),
            2);
  // An odometry against an odometry (the increments mode needs an IMU body).
  EXPECT_EQ(WEXITSTATUS(std::system(
                (std::string(OBSCAL_LCM_LIVE_EXE) + " --global-kind odometry --lcm-url memq:// -q 2>/dev/null").c_str())),
            2);
}

}  // namespace
}  // namespace obscal::test
