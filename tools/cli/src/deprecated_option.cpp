#include "obscal/cli/deprecated_option.h"

#include <cstdio>

namespace obscal::cli {

void addDeprecatedOption(CLI::App& app, const std::string& tool, const std::string& old_name,
                         const std::string& new_name, const std::string& hint, ValueConversion convert,
                         std::ostream& note) {
  CLI::Option* target = app.get_option(new_name);
  app.add_option_function<std::string>(
         old_name,
         [=, &note](const std::string& value) {
           note << tool << ": note: " << old_name << " is deprecated; use " << new_name << (hint.empty() ? "" : " ")
                << hint << "\n";
           target->add_result(convert ? convert(value) : value);
           target->run_callback();
         },
         "deprecated spelling of " + new_name)
      ->group("");
}

ValueConversion scaleBy(double factor) {
  return [factor](const std::string& text) {
    double value = 0.0;
    if (!CLI::detail::lexical_cast(text, value)) return text;
    char scaled[32];  // 17 digits: the converted value reaches the new option exactly
    std::snprintf(scaled, sizeof(scaled), "%.17g", value * factor);
    return std::string(scaled);
  };
}

bool isDeprecated(const CLI::Option& option) { return option.get_group().empty(); }

}  // namespace obscal::cli
