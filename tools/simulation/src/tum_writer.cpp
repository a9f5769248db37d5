#include "obscal/simulation/tum_writer.h"

#include <cinttypes>
#include <cstdio>

#include "number_format.h"
#include "obscal/io/atomic_file.h"

namespace obscal {
namespace simulation {
namespace {

// Seconds with exactly 9 decimals from integer nanoseconds (no floating point, so it is exact and
// negative stamps print correctly too).
std::string formatSeconds(Timestamp t_ns) {
  const bool negative = t_ns < 0;
  // Magnitude in unsigned arithmetic: -INT64_MIN overflows a signed integer.
  const std::uint64_t magnitude =
      negative ? static_cast<std::uint64_t>(-(t_ns + 1)) + 1U : static_cast<std::uint64_t>(t_ns);
  const std::uint64_t ns_per_s = static_cast<std::uint64_t>(kNanosecondsPerSecond);
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), "%s%" PRIu64 ".%09" PRIu64, negative ? "-" : "", magnitude / ns_per_s,
                magnitude % ns_per_s);
  return buffer;
}

template <typename Sample, typename Time, typename Pose>
void writeSamples(const std::string& path, const std::vector<Sample>& samples, Time time, Pose pose) {
  std::string text;
  for (const Sample& sample : samples) text += formatTumLine(time(sample), pose(sample)) + "\n";
  io::writeTextFileAtomically(path, text);
}

}  // namespace

std::string formatTumLine(Timestamp t_ns, const SE3& T) {
  const Eigen::Vector3d& r = T.translation();
  const Eigen::Quaterniond q = T.rotation().quaternion();
  std::string line = formatSeconds(t_ns);
  for (const double value : {r.x(), r.y(), r.z(), q.x(), q.y(), q.z(), q.w()}) line += " " + detail::formatDouble(value);
  return line;
}

void writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  writeSamples(
      path, poses, [](const StampedPose& p) { return p.t_ns; }, [](const StampedPose& p) { return p.T_ab; });
}

void writeTum(const std::string& path, const std::vector<GlobalPoseSample>& poses) {
  writeSamples(
      path, poses, [](const GlobalPoseSample& p) { return p.t_c_ns; }, [](const GlobalPoseSample& p) { return p.T_ac; });
}

}  // namespace simulation
}  // namespace obscal
