// The project's one rigid transform (and, for placements that scale, its affine sibling),
// templated on the scalar so that Ceres autodiff differentiates through it (T = double or
// ceres::Jet). Named target_from_source by their users: world_from_segment, model_from_dof.
// Eigen only, so every floor (body, kinematics and up) may use it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mannequin {

// target_from_source: p_in_target = rotation * p_in_source + translation. As the frame of a
// body (model_from_dof), the columns of `rotation` are its axes in target coordinates and
// `translation` is its origin.
template <typename T>
struct RigidTransform {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  Matrix3 rotation = Matrix3::Identity();
  Vector3 translation = Vector3::Zero();

  static RigidTransform Identity() { return {}; }
  static RigidTransform FromIsometry(const Eigen::Transform<T, 3, Eigen::Isometry>& isometry) {
    return {isometry.linear(), isometry.translation()};
  }

  // p_in_target from p_in_source.
  Vector3 operator*(const Vector3& p) const { return rotation * p + translation; }
  // Composition: (a_from_b * b_from_c) = a_from_c.
  RigidTransform operator*(const RigidTransform& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  // source_from_target: [R^T, -R^T t].
  RigidTransform Inverse() const {
    return {rotation.transpose(), -(rotation.transpose() * translation)};
  }
  // The homogeneous 4x4 matrix [R t; 0 1].
  Eigen::Matrix<T, 4, 4> Matrix() const {
    Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
    m.template topLeftCorner<3, 3>() = rotation;
    m.template topRightCorner<3, 1>() = translation;
    return m;
  }
  Eigen::Transform<T, 3, Eigen::Isometry> ToIsometry() const {
    Eigen::Transform<T, 3, Eigen::Isometry> out =
        Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
    out.linear() = rotation;
    out.translation() = translation;
    return out;
  }
  template <typename U>
  RigidTransform<U> cast() const {
    return {rotation.template cast<U>(), translation.template cast<U>()};
  }
};

// target_from_source that may scale: p_in_target = linear * p_in_source + translation, where
// `linear` is a rotation times scale matrices (an aligned group or segment file scaled per
// axis, SPEC 6.5), so it is not rigid: no cheap inverse, directions change length. A rigid
// transform is one with linear = rotation.
template <typename T>
struct ScaledTransform {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;

  Matrix3 linear = Matrix3::Identity();
  Vector3 translation = Vector3::Zero();

  static ScaledTransform Identity() { return {}; }
  static ScaledTransform FromRigid(const RigidTransform<T>& rigid) {
    return {rigid.rotation, rigid.translation};
  }

  Vector3 operator*(const Vector3& p) const { return linear * p + translation; }
  // Composition: (a_from_b * b_from_c) = a_from_c.
  ScaledTransform operator*(const ScaledTransform& other) const {
    return {linear * other.linear, linear * other.translation + translation};
  }
  ScaledTransform operator*(const RigidTransform<T>& other) const {
    return {linear * other.rotation, linear * other.translation + translation};
  }
  Eigen::Matrix<T, 4, 4> Matrix() const {
    Eigen::Matrix<T, 4, 4> m = Eigen::Matrix<T, 4, 4>::Identity();
    m.template topLeftCorner<3, 3>() = linear;
    m.template topRightCorner<3, 1>() = translation;
    return m;
  }
};

}  // namespace mannequin
