#include "baselines/planner_names.h"

namespace htamp::baselines {

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names{"htamp", "ap1", "ap2"};
  return names;
}

}  // namespace htamp::baselines
