// The human-readable report of obscal_degeneracy: per window and overall, the motion classes, the
// nullity, and per calibration block its verdict, standard deviation (deg, cm, ms), unobservable
// directions (unit vectors, body frame) and the causes with the motion that removes them.
#pragma once

#include <ostream>
#include <string>

#include "obscal/observability/degeneracy_check.h"

namespace obscal::degeneracy {

void printWindow(std::ostream& out, const std::string& title, const WindowReport& report,
                 const DegeneracyOptions& options);

}  // namespace obscal::degeneracy
