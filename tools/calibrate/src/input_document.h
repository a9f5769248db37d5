// The "input" section of obscal_calibrate's result: per stream what was read, used and rejected.
#pragma once

#include "input_streams.h"
#include "obscal/output/result_document.h"

namespace obscal::tools {

output::Document inputDocument(const LoadedInput& input);

}  // namespace obscal::tools
