#include "workflows/workflow.h"

#include <algorithm>

namespace mannequin {

std::vector<WorkflowOutput> NonEmptyOutputs(std::vector<WorkflowOutput> outputs) {
  std::erase_if(outputs, [](const WorkflowOutput& o) { return o.path.empty(); });
  return outputs;
}

}  // namespace mannequin
