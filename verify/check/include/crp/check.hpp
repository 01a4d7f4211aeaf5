// The plan checker behind `crp check`. It replays a crp-plan against a
// crp-abstract instance from the file semantics alone and shares no code with
// the solvers or their reader (its own JSON reading, its own travel closure).
#pragma once

#include <string>

namespace crp::check {

struct Verdict {
  bool readable = true;   // false: the instance or plan could not be read (exit 3)
  bool valid = false;     // replay succeeded and the plan's claims hold
  double cost = 0.0;      // replayed cost
  std::string message;    // why invalid / unreadable
  std::string status;     // the plan's status when it was read ("optimal", ..., "unknown")
};

// Both arguments are file contents (JSON text).
Verdict check_plan_text(const std::string& instance_json, const std::string& plan_json);
Verdict check_plan_files(const std::string& instance_path, const std::string& plan_path);

}  // namespace crp::check
