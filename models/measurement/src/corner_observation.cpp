#include "obscal/models/corner_observation.h"

#include <set>
#include <sstream>

#include "obscal/core/errors.h"

namespace obscal {

void validateCornerObservations(const std::vector<CornerObservation>& corners, const char* who) {
  std::set<int> seen;
  for (const CornerObservation& c : corners) {
    if (!seen.insert(c.id).second || !c.pixel.allFinite()) {
      std::ostringstream msg;
      msg << who << ": corner " << c.id << (c.pixel.allFinite() ? " is listed twice" : " has a non-finite pixel");
      throw InvalidArgument(msg.str());
    }
  }
}

}  // namespace obscal
