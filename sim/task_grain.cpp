#include "sim/task_grain.hpp"

namespace fracture::sim {

TaskGrain& taskGrain() {
  static TaskGrain grain;
  return grain;
}

}  // namespace fracture::sim
