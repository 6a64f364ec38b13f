#include "io/report/torques_report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace mannequin {
namespace {

using Json = nlohmann::ordered_json;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

constexpr const char* kPivot =
    "proximal joint (first control point: pelvis_torso, shoulder, elbow, hip, knee); the "
    "pelvis about its frame origin between the hips";

Json Units() {
  return Json{{"revolute", "N m"}, {"prismatic", "N"}, {"power", "W"},
              {"work", "J"},       {"force", "N"},     {"moment", "N m"}};
}

Json GroupsOfFrame(const GroupWrenchSeries& groups, int k) {
  Json out = Json::object();
  for (std::size_t g = 0; g < groups.group_names.size(); ++g) {
    const Wrench& w = groups.At(k, static_cast<int>(g));
    out[groups.group_names[g]] = Json{{"force", Vec(w.force)}, {"moment", Vec(w.moment)}};
  }
  return out;
}

std::string Fixed(double v, int decimals = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string GroupTable(const GroupWrenchSeries& groups) {
  std::string out =
      "| group | peak force (N) | peak moment (N m) | frame of peak moment |\n|---|---|---|---|\n";
  for (std::size_t g = 0; g < groups.group_names.size(); ++g) {
    double force = 0, moment = 0;
    int at = 0;
    for (int k = 0; k < groups.frame_count; ++k) {
      const Wrench& w = groups.At(k, static_cast<int>(g));
      force = std::max(force, w.force.norm());
      if (w.moment.norm() > moment) {
        moment = w.moment.norm();
        at = k;
      }
    }
    out += "| " + groups.group_names[g] + " | " + Fixed(force) + " | " + Fixed(moment) + " | " +
           std::to_string(at) + " |\n";
  }
  return out;
}

}  // namespace

std::string TorquesJson(const ContactTorques& t) {
  Json dofs = Json::array();
  for (std::size_t i = 0; i < t.dof_names.size(); ++i)
    dofs.push_back({{"name", t.dof_names[i]},
                    {"type", t.dof_types[i] == DofType::kRevolute ? "revolute" : "prismatic"}});
  Json frames = Json::array();
  for (int k = 0; k < t.frame_count; ++k) {
    Json tau = Json::object(), power = Json::object();
    for (std::size_t i = 0; i < t.dof_names.size(); ++i) {
      tau[t.dof_names[i]] = t.tau(i, k);
      power[t.dof_names[i]] = t.power(i, k);
    }
    frames.push_back({{"frame", k},
                      {"tau", std::move(tau)},
                      {"power", std::move(power)},
                      {"total_power", t.total_power[k]},
                      {"groups", GroupsOfFrame(t.groups, k)}});
  }
  Json work = Json::object();
  for (std::size_t i = 0; i < t.dof_names.size(); ++i) work[t.dof_names[i]] = t.work[i];
  Json joints = Json::array();
  for (const JointWork& j : t.joints) {
    Json names = Json::array();
    for (int i : j.dofs) names.push_back(t.dof_names[i]);
    joints.push_back(
        {{"name", j.name}, {"dofs", names}, {"work", j.work}, {"peak_power", j.peak_power}});
  }
  const Json out{{"units", Units()},
                 {"fps", t.fps},
                 {"frame_count", t.frame_count},
                 {"source", "dh"},
                 {"dofs", dofs},
                 {"frames", frames},
                 {"work", work},
                 {"total_work", t.work.sum()},
                 {"joints", joints},
                 {"groups", {{"pivot", kPivot}, {"axes", "group frame (e1, e2, e3)"}}}};
  return out.dump(1) + "\n";
}

std::string GroupWrenchesJson(const GroupWrenchSeries& groups, double fps) {
  Json frames = Json::array();
  for (int k = 0; k < groups.frame_count; ++k)
    frames.push_back({{"frame", k}, {"groups", GroupsOfFrame(groups, k)}});
  const Json out{{"units", Units()},
                 {"fps", fps},
                 {"frame_count", groups.frame_count},
                 {"source", "mocap"},
                 {"frames", frames},
                 {"groups", {{"pivot", kPivot}, {"axes", "group frame (e1, e2, e3)"}}}};
  return out.dump(1) + "\n";
}

std::string TorquesMarkdown(const ContactTorques& t, const std::string& title) {
  std::string out = "# Clothing loads: " + title + "\n\n";
  out += std::to_string(t.frame_count) + " frames at " + Fixed(t.fps, 1) + " Hz (" +
         Fixed(t.frame_count > 0 ? (t.frame_count - 1) / t.fps : 0.0, 2) +
         " s). Generalised forces tau = sum_n J_n(q)^T f_n of the clothing's nodal forces on "
         "every DOF (N m revolute, N prismatic); power tau dq/dt (W); work = trapezoidal "
         "integral of the power (J). Positive work: the clothing drives the motion; negative: "
         "it resists it.\n\n";
  out += "Total work of the clothing on the body: " + Fixed(t.work.sum(), 4) + " J.\n\n";
  out += "## Joints\n\n| joint | DOFs | work (J) | peak power (W) |\n|---|---|---|---|\n";
  for (const JointWork& j : t.joints)
    out += "| " + j.name + " | " + std::to_string(j.dofs.size()) + " | " + Fixed(j.work, 4) +
           " | " + Fixed(j.peak_power, 4) + " |\n";
  out +=
      "\n## DOFs\n\n| DOF | unit | peak abs tau | mean tau | work (J) |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < t.dof_names.size(); ++i) {
    const auto row = t.tau.row(i);
    out += "| " + t.dof_names[i] + " | " + (t.dof_types[i] == DofType::kRevolute ? "N m" : "N") +
           " | " + Fixed(row.cwiseAbs().maxCoeff()) + " | " + Fixed(row.mean()) + " | " +
           Fixed(t.work[i], 4) + " |\n";
  }
  out += "\n## Groups (about the proximal joint, group axes)\n\n" + GroupTable(t.groups);
  return out;
}

std::string GroupWrenchesMarkdown(const GroupWrenchSeries& groups, double fps,
                                  const std::string& title) {
  std::string out = "# Clothing loads: " + title + "\n\n";
  out += std::to_string(groups.frame_count) + " frames at " + Fixed(fps, 1) +
         " Hz. A mocap-driven motion has no DOFs: net force (N) and moment (N m) of the "
         "clothing on each group about its proximal joint, in the group's frame.\n\n";
  out += GroupTable(groups);
  return out;
}

}  // namespace mannequin
