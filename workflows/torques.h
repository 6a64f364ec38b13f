// `mannequin torques`: the nodal forces of a contact model (docs/contact.md) resolved through
// the kinematics. With a DH model and its joint-angle history: the generalised force on every
// DOF per frame (tau = sum J^T f), its power and work over the motion; with animation data
// alone (mocap): the net force and moment on each group about its proximal joint. The
// mannequin is the one aligned to the motion's first frame, as `animate` takes it.
#pragma once

#include <string>
#include <vector>

#include "retarget/contact_loads.h"
#include "workflows/workflow.h"

namespace mannequin {

struct TorquesRequest {
  std::string mannequin;  // folder of the 15 <segment>.seg files, aligned to the first frame
  std::string forces;     // nodal forces file (text or binary, docs/contact.md 3.1)
  std::string model;      // DH model YAML, with `angles` ("" : `data`)
  std::string angles;     // joint-angle history of the model
  std::string data;       // animation data file of a mocap-driven motion ("" : the model's)
  std::string out;        // torques JSON
  std::string report;     // Markdown report ("" : `out` with the extension .md)
  ContactTorqueOptions torques;
};

struct TorquesResult {
  bool per_dof = true;  // DOF torques (a model), else group wrenches (data)
  int dof_count = 0;    // the model's DOFs
  int force_count = 0;  // nodal forces read
  int frame_count = 0;  // frames of the motion
  double work_j = 0.0;  // total work of the forces over the motion, J (per_dof)
  std::string report;   // the Markdown report written
};

TorquesResult RunTorques(const TorquesRequest& request, const WorkflowLog& log = {});

// The JSON and the Markdown report.
std::vector<WorkflowOutput> TorquesOutputs(const TorquesRequest& request);

}  // namespace mannequin
