#include <strata/robot/robot.hpp>

namespace strata::robot {

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::reached:
      return "reached";
    case StopReason::fall:
      return "fall";
    case StopReason::collision:
      return "collision";
    case StopReason::too_steep:
      return "too_steep";
  }
  return "unknown";
}

}  // namespace strata::robot
