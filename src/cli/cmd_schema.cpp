// traj schema: the JSON Schema of a scenario (io::scenario_json_schema, from
// the table of keys), for editors and validators.
#include <memory>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/io/scenario_keys.hpp"

namespace traj::cli {

Action setup_schema(Command& app) {
  auto* sub = app.add_subcommand(
      "schema", "Print the JSON Schema (draft 2020-12) of a scenario: point an editor or a validator at it");
  auto output = std::make_shared<std::string>();
  add_output_option(*sub, *output, "Write the schema");
  add_pretty_option(*sub);
  return [sub, output]() {
    if (!sub->parsed()) return -1;
    write_output(*output, io::scenario_json_schema());
    return static_cast<int>(kOk);
  };
}

}  // namespace traj::cli
