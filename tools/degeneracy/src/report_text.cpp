#include "report_text.h"

#include <cmath>
#include <iomanip>

#include "obscal/output/null_direction_text.h"
#include "obscal/report/display_units.h"

namespace obscal::degeneracy {
namespace {

void printVector(std::ostream& out, const Eigen::VectorXd& v) {
  out << "(";
  // Components that round to zero print as 0.000, not -0.000.
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out << (i ? ", " : "") << std::setprecision(3) << std::fixed << (std::abs(v(i)) < 5e-4 ? 0.0 : v(i));
  }
  out << ")";
}

}  // namespace

void printWindow(std::ostream& out, const std::string& title, const WindowReport& report,
                 const DegeneracyOptions& options) {
  out << "== " << title << ": t = [" << std::fixed << std::setprecision(3) << toSeconds(report.start_ns) << ", "
      << toSeconds(report.end_ns) << "] s, " << report.samples << " poses\n";
  out << "   motion: ";
  for (std::size_t i = 0; i < report.motion.classes.size(); ++i) {
    out << (i ? ", " : "") << motionClassDescription(report.motion.classes[i]);
  }
  out << "\n   nullity " << report.analysis.nullity << " of " << report.analysis.column_scale.size()
      << " parameters (structural level " << std::scientific << std::setprecision(1)
      << report.analysis.structural_level << ")\n";
  for (CalibrationBlock block : allCalibrationBlocks()) {
    const CalibrationBlockReport* b = report.analysis.findBlock(block);
    out << "   " << std::left << std::setw(22) << calibrationBlockName(block) << std::right;
    if (b == nullptr) {
      out << "not applicable to " << sensorConfigurationDescription(options.configuration) << "\n";
      continue;
    }
    out << verdictName(b->verdict) << ", std per axis [" << report::displayUnit(block) << "]:";
    for (Eigen::Index i = 0; i < b->standard_deviation.size(); ++i) {
      const double sd = b->standard_deviation(i);
      if (std::isfinite(sd)) {
        out << " " << std::setprecision(3) << std::fixed << sd * report::displayScale(block);
      } else {
        out << " inf";
      }
    }
    out << "\n";
    for (const Eigen::VectorXd& d : b->unobservable_directions) {
      out << "      unobservable along ";
      printVector(out, d);
      out << (block == CalibrationBlock::kTimeOffset ? "\n" : " (body frame)\n");
    }
    for (const WeakDirection& d : b->weak_directions) {
      out << "      weak along ";
      printVector(out, d.direction);
      out << ": std " << std::setprecision(3) << d.standard_deviation * report::displayScale(block) << " "
          << report::displayUnit(block)
          << " > tolerance " << b->tolerance * report::displayScale(block) << "\n";
    }
    if (b->verdict == Verdict::kObservable) continue;
    for (const NullDirection* d : report.causesOf(block)) {
      out << "      because (" << motionClassDescription(d->cause) << (d->in_nullspace ? "" : ", nearly") << "): "
          << output::nullDirectionMeaning(*d) << "\n         -> " << output::nullDirectionAdvice(*d) << "\n";
    }
  }
  if (report.unexplained_nullity > 0) {
    out << "   " << report.unexplained_nullity << " null direction(s) not explained by the motion classes\n";
  }
}

}  // namespace obscal::degeneracy
