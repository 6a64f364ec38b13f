#include "workflows/fk.h"

#include <optional>

#include "io/legacy/data_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/progress.h"

namespace mannequin {

FkResult RunFk(const FkRequest& request) {
  DhControlPointOptions fk = request.fk;
  fk.Check();
  const DhModel model = ReadDhModelFile(request.model);
  const JointAngleHistory history = ReadJointAngleHistory(request.angles, model);
  std::optional<ProgressBar> progress;
  fk.progress = [&progress](int done, int total) {
    if (!progress) progress.emplace("fk", total);
    progress->Update(done);
  };
  FkResult result{DhControlPoints(model, history, fk)};
  if (progress) progress->Finish();
  if (!request.out.empty()) WriteDataFile(request.out, result.points.series);
  return result;
}

std::vector<WorkflowOutput> FkOutputs(const FkRequest& request) {
  return NonEmptyOutputs({{"data", request.out}});
}

}  // namespace mannequin
