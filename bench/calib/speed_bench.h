// Speed of the calibrator: latency of an update (median, 99th percentile) at window sizes 20, 50,
// 100; throughput for long odometry + global pose streams as a multiple of real time; peak memory;
// and whether the per-update cost stays flat as the data grows.
//
// An "update" is the add* call that turns a global measurement into a keyframe (and, every half
// window, solves the window and marginalises its oldest half). Because a keyframe needs odometry
// past its body time, that call is usually the addLocalPose that brings it; addGlobalPose itself only
// buffers. The call that initialises (and creates every keyframe buffered until then) is reported
// apart. Each add* call and estimate() are timed with std::chrono::steady_clock.
#pragma once

namespace obscal::bench {

void runSpeedBench(double latency_duration_s, double throughput_duration_s);

}  // namespace obscal::bench
