#include "hmd_sim/mujoco_env.h"

#include <stdexcept>

namespace hmd_sim {

MujocoEnv::MujocoEnv(MjModelPtr model, int frame_skip)
    : model_(std::move(model)), frame_skip_(frame_skip) {
  if (frame_skip_ < 1) {
    throw std::invalid_argument("frame_skip: expected a positive integer, got " +
                                std::to_string(frame_skip_));
  }
  data_ = MjDataPtr(mj_makeData(model_.get()));
  if (!data_) throw MujocoError("MuJoCo: could not allocate the simulation data");
}

void MujocoEnv::simulate() {
  for (int i = 0; i < frame_skip_; ++i) {
    mj_step(model_.get(), data_.get());
    throwOnStepWarnings(data_.get());
  }
}

void MujocoEnv::simulateCompensatingBias(int dofs) {
  mjModel* model = model_.get();
  mjData* data = data_.get();
  for (int i = 0; i < frame_skip_; ++i) {
    // mj_step1 computes qfrc_bias at the current state; the applied force cancels it before the
    // integration in mj_step2.
    mj_step1(model, data);
    for (int dof = 0; dof < dofs; ++dof) data->qfrc_applied[dof] = data->qfrc_bias[dof];
    mj_step2(model, data);
    throwOnStepWarnings(data);
  }
}

std::vector<std::string> MujocoEnv::jointNames() const {
  std::vector<std::string> names;
  for (int j = 0; j < model_->njnt; ++j) {
    const int type = model_->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
    const char* name = mj_id2name(model_.get(), mjOBJ_JOINT, j);
    names.emplace_back(name != nullptr ? name : "joint_" + std::to_string(j));
  }
  return names;
}

void MujocoEnv::jointStates(std::vector<double>& positions, std::vector<double>& velocities) const {
  positions.clear();
  velocities.clear();
  for (int j = 0; j < model_->njnt; ++j) {
    const int type = model_->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) continue;
    positions.push_back(data_->qpos[model_->jnt_qposadr[j]]);
    velocities.push_back(data_->qvel[model_->jnt_dofadr[j]]);
  }
}

std::string MujocoEnv::bodyName(int body) const {
  const mjModel* model = model_.get();
  const char* name = mj_id2name(model, mjOBJ_BODY, body);
  return name != nullptr && name[0] != '\0' ? name : "body_" + std::to_string(body);
}

std::vector<SceneShape> MujocoEnv::geomShapes(double infinite_plane) const {
  const mjModel* model = model_.get();
  std::vector<SceneShape> shapes;
  for (int g = 0; g < model->ngeom; ++g) {
    SceneShape shape;
    const mjtNum* size = model->geom_size + 3 * static_cast<ptrdiff_t>(g);
    switch (model->geom_type[g]) {
      case mjGEOM_SPHERE:
        shape.kind = SceneShape::Kind::kSphere;
        shape.extents.setConstant(2.0 * size[0]);
        break;
      case mjGEOM_CAPSULE:
        shape.kind = SceneShape::Kind::kCapsule;
        shape.extents = Eigen::Vector3d(2.0 * size[0], 2.0 * size[0], 2.0 * size[1]);
        break;
      case mjGEOM_CYLINDER:
        shape.kind = SceneShape::Kind::kCylinder;
        shape.extents = Eigen::Vector3d(2.0 * size[0], 2.0 * size[0], 2.0 * size[1]);
        break;
      case mjGEOM_BOX:
        shape.kind = SceneShape::Kind::kBox;
        shape.extents = 2.0 * Eigen::Vector3d(size[0], size[1], size[2]);
        break;
      case mjGEOM_ELLIPSOID:
        shape.kind = SceneShape::Kind::kEllipsoid;
        shape.extents = 2.0 * Eigen::Vector3d(size[0], size[1], size[2]);
        break;
      case mjGEOM_PLANE:
        shape.kind = SceneShape::Kind::kPlane;
        shape.extents = Eigen::Vector3d(size[0] > 0 ? 2.0 * size[0] : infinite_plane,
                                        size[1] > 0 ? 2.0 * size[1] : infinite_plane, 0.0);
        break;
      default:
        continue;  // meshes, height fields: no primitive to draw
    }
    const char* name = mj_id2name(model, mjOBJ_GEOM, g);
    shape.name = name != nullptr && name[0] != '\0' ? name : "geom_" + std::to_string(g);
    const int body = model->geom_bodyid[g];
    shape.body = body == 0 ? "" : bodyName(body);
    const mjtNum* pos = model->geom_pos + 3 * static_cast<ptrdiff_t>(g);
    const mjtNum* quat = model->geom_quat + 4 * static_cast<ptrdiff_t>(g);
    shape.position = Eigen::Vector3d(pos[0], pos[1], pos[2]);
    shape.orientation = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]);
    const float* rgba = model->geom_rgba + 4 * static_cast<ptrdiff_t>(g);
    shape.rgba = {rgba[0], rgba[1], rgba[2], rgba[3]};
    shapes.push_back(shape);
  }
  return shapes;
}

}  // namespace hmd_sim
