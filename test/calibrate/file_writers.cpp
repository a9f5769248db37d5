#include "file_writers.h"

#include <cinttypes>
#include <cstdio>
#include <fstream>

#include "obscal/core/errors.h"

namespace obscal::test {
namespace {

// Exact seconds from integer nanoseconds, as the readers convert them back without rounding.
std::string seconds(Timestamp t_ns) {
  char text[40];
  std::snprintf(text, sizeof(text), "%" PRId64 ".%09" PRId64, t_ns / kNanosecondsPerSecond, t_ns % kNanosecondsPerSecond);
  return text;
}

std::ofstream openOrThrow(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error("cannot write " + path);
  out.precision(17);
  return out;
}

}  // namespace

void writeEurocCsv(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ofstream out = openOrThrow(path);
  out << "#timestamp [ns], p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z []\n";
  for (const StampedPose& p : poses) {
    const Eigen::Vector3d& r = p.T_ab.translation();
    const Eigen::Quaterniond q = p.T_ab.rotation().quaternion();
    out << p.t_ns << "," << r.x() << "," << r.y() << "," << r.z() << "," << q.w() << "," << q.x() << "," << q.y() << ","
        << q.z() << "\n";
  }
}

void writeHandEyeCsv(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ofstream out = openOrThrow(path);
  for (const StampedPose& p : poses) {
    const Eigen::Vector3d& r = p.T_ab.translation();
    const Eigen::Quaterniond q = p.T_ab.rotation().quaternion();
    out << seconds(p.t_ns) << "," << r.x() << "," << r.y() << "," << r.z() << "," << q.x() << "," << q.y() << ","
        << q.z() << "," << q.w() << "\n";
  }
}

std::vector<StampedPose> asStampedPoses(const std::vector<simulation::GlobalPoseSample>& samples) {
  std::vector<StampedPose> poses;
  poses.reserve(samples.size());
  for (const simulation::GlobalPoseSample& s : samples) poses.push_back({s.t_c_ns, s.T_ac});
  return poses;
}

void writePositionFile(const std::string& path, const std::vector<simulation::GlobalPositionSample>& positions) {
  std::ofstream out = openOrThrow(path);
  for (const simulation::GlobalPositionSample& p : positions) {
    out << seconds(p.t_c_ns) << " " << p.r_ca_a.x() << " " << p.r_ca_a.y() << " " << p.r_ca_a.z() << "\n";
  }
}

}  // namespace obscal::test
