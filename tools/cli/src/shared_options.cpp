#include "obscal/cli/shared_options.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "obscal/core/errors.h"

namespace obscal::cli {
namespace {

const CLI::Validator& kPositiveFinite = positiveNumber();

// A positive number in the option's unit, stored in the engine's unit: `target` = value * `to_engine`
// (/ `divisor`), showing the default back in the option's unit.
CLI::Option* addScaledOption(CLI::App& app, const std::string& name, double& target, double to_engine, double divisor,
                             const std::string& description, const std::string& group) {
  return app
      .add_option_function<double>(
          name, [&target, to_engine, divisor](double value) { target = value * to_engine / divisor; }, description)
      ->check(kPositiveFinite)
      ->default_str(formatNumber(target * divisor / to_engine))
      ->group(group);
}

// A noise level: with an estimated_note, no default is shown (the note says what happens) and
// `given` records that the user chose one.
CLI::Option* addNoiseOption(CLI::App& app, const std::string& name, double& target, const std::string& description,
                            const std::string& group, const std::string& estimated_note, bool* given) {
  if (estimated_note.empty()) return addScaledOption(app, name, target, 1.0, 1.0, description, group);
  return app
      .add_option_function<double>(
          name,
          [&target, given](double value) {
            target = value;
            if (given != nullptr) *given = true;
          },
          description + "; default: " + estimated_note + " (" + formatNumber(target) +
              " when another noise level is given)")
      ->check(kPositiveFinite)
      ->group(group);
}

}  // namespace

std::string formatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.12g", value);
  return text;
}

void addToleranceOptions(CLI::App& app, ParameterTolerances& t, const std::string& group) {
  const std::string note = "; a standard deviation above it is weakly observable, not trusted";
  // deg * pi / 180, the engine's own expression of its default (parameters.h).
  addScaledOption(app, "--rotation-tolerance-deg", t.rotation_rad, kPi, 180.0,
                  "trust tolerance of the extrinsic rotation, deg" + note, group);
  addScaledOption(app, "--translation-tolerance-m", t.translation_m, 1.0, 1.0,
                  "trust tolerance of the extrinsic translation, m" + note, group);
  addScaledOption(app, "--time-offset-tolerance-s", t.time_s, 1.0, 1.0, "trust tolerance of the time offset, s" + note,
                  group);
}

void addGlobalNoiseOptions(CLI::App& app, double& rotation_rad, double& translation_m, const std::string& group,
                           const std::string& estimated_note, bool* given) {
  addNoiseOption(app, "--global-rotation-noise", rotation_rad,
                 "global sensor rotation noise per measurement, rad (when a message has no usable covariance)", group,
                 estimated_note, given);
  addNoiseOption(app, "--global-translation-noise", translation_m,
                 "global sensor position noise per measurement, m (when a message has no usable covariance)", group,
                 estimated_note, given);
}

void addLocalNoiseOptions(CLI::App& app, double& rotation_rad_per_sqrt_s, double& translation_m_per_sqrt_s,
                          const std::string& group, const std::string& estimated_note, bool* given) {
  addNoiseOption(app, "--local-rotation-noise", rotation_rad_per_sqrt_s,
                 "odometry rotation noise as a random walk (also the slow drift between the streams), rad/sqrt(s)",
                 group, estimated_note, given);
  addNoiseOption(app, "--local-translation-noise", translation_m_per_sqrt_s,
                 "odometry translation noise as a random walk, m/sqrt(s)", group, estimated_note, given);
}

void addTimeOffsetSearchOptions(CLI::App& app, std::vector<double>& range, bool& wide, const std::string& group) {
  app.add_option("--time-offset-search", range, "time-offset search range 'min max', s")
      ->expected(2)
      ->capture_default_str()
      ->group(group);
  const std::string half = formatNumber(kWideTimeOffsetSearchS);
  app.add_flag("--wide-time-offset-search", wide,
               "search time offsets in [-" + half + ", " + half + "] s (clocks minutes apart)")
      ->group(group);
}

void addPriorOptions(CLI::App& app, std::vector<double>& initial_extrinsic, std::optional<double>& initial_time_offset_s,
                     const std::string& group, const std::string& time_offset_default) {
  // One quoted word 'x y z qx qy qz qw' is split at the spaces, so both spellings give 7 numbers.
  app.add_option("--initial-extrinsic", initial_extrinsic,
                 "prior T_body_sensor 'x y z qx qy qz qw' (body <- sensor; default identity); the directions the "
                 "motion cannot determine stay here")
      ->expected(1, 7)
      ->delimiter(' ')
      ->type_name("FLOAT x 7")
      ->group(group);
  app.add_option("--initial-time-offset", initial_time_offset_s,
                 "prior time offset, s (t_body = t_sensor + offset); default " + time_offset_default)
      ->group(group);
}

SE3 extrinsicFromNumbers(const std::vector<double>& e) {
  if (e.size() != 7) throw InvalidArgument("--initial-extrinsic needs 7 numbers: x y z qx qy qz qw");
  for (const double v : e) {
    if (!(std::abs(v) <= 1e6)) throw InvalidArgument("--initial-extrinsic: every number must be finite and within +-1e6");
  }
  const Eigen::Quaterniond q(e[6], e[3], e[4], e[5]);
  try {
    return SE3(SO3::fromQuaternion(q, 1e-3), Eigen::Vector3d(e[0], e[1], e[2]));
  } catch (const InvalidArgument& error) {
    throw InvalidArgument(std::string("--initial-extrinsic: ") + error.what());
  }
}

const CLI::Validator& positiveNumber() {
  // CLI11's PositiveNumber prints the whole double range in its message; this one says what is wanted.
  static const CLI::Validator validator(
      [](std::string& text) {
        double value = 0.0;
        return CLI::detail::lexical_cast(text, value) && value > 0.0 && std::isfinite(value)
                   ? std::string()
                   : "must be a number > 0, got '" + text + "'";
      },
      "POSITIVE");
  return validator;
}

}  // namespace obscal::cli
