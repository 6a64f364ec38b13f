// Output of `mannequin torques` (docs/contact.md): the generalised forces of the clothing on
// every DOF per frame, power and work, per-joint totals and per-group wrenches, as JSON and as
// a Markdown report (`render --torques`, io/render/torques_chart.h, reads the JSON).
//
// {"units": {"revolute": "N m", "prismatic": "N", "power": "W", "work": "J",
//            "force": "N", "moment": "N m"},
//  "fps": 100, "frame_count": N, "source": "dh" | "mocap",
//  "dofs": [{"name", "type": "revolute"|"prismatic"}],          (dh only)
//  "frames": [{"frame": k, "tau": {"<dof>": v}, "power": {"<dof>": W}, "total_power": W,
//              "groups": {"<group>": {"force": [..], "moment": [..]}}}],
//  "work": {"<dof>": J}, "joints": [{"name", "dofs": [..], "work", "peak_power"}],
//  "groups": {"pivot": "...", "axes": "group frame (e1, e2, e3)"}}
// A mocap report has no tau/power/work/joints/dofs, only the groups per frame.
#pragma once

#include <string>
#include <vector>

#include "retarget/contact_loads.h"

namespace mannequin {

std::string TorquesJson(const ContactTorques& torques);
std::string GroupWrenchesJson(const GroupWrenchSeries& groups, double fps);
std::string TorquesMarkdown(const ContactTorques& torques, const std::string& title);
std::string GroupWrenchesMarkdown(const GroupWrenchSeries& groups, double fps,
                                  const std::string& title);

}  // namespace mannequin
