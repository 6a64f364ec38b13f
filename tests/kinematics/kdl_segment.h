// The KDL peer of one DH DOF, shared by the tests that check our kinematics against KDL.
#pragma once

#include <kdl/frames.hpp>
#include <kdl/segment.hpp>

#include "kinematics/dh_model.h"

namespace mannequin {

// A KDL segment whose pose is our T_i exactly: KDL::Frame::DH for the standard convention,
// DH_Craig1989 with the joint axis turned by alpha for the modified one.
inline KDL::Segment KdlSegment(DhConvention convention, const DhDof& dof) {
  const bool revolute = dof.type == DofType::kRevolute;
  if (convention == DhConvention::kStandard) {
    return KDL::Segment(dof.name, KDL::Joint(revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ),
                        KDL::Frame::DH(dof.a, dof.alpha, dof.d, dof.theta));
  }
  const KDL::Vector axis = KDL::Rotation::RotX(dof.alpha) * KDL::Vector(0, 0, 1);
  const KDL::Joint joint(dof.name, KDL::Vector(dof.a, 0, 0), axis,
                         revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
  return KDL::Segment(dof.name, joint,
                      KDL::Frame::DH_Craig1989(dof.a, dof.alpha, dof.d, dof.theta));
}

}  // namespace mannequin
