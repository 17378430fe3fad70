#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace hmd_sim {

//! A MuJoCo failure (bad model, bad numbers during a step). MuJoCo's own handler would exit().
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MjModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct MjDataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

//! Replaces MuJoCo's print-and-exit error handler by one that throws MujocoError. Idempotent.
void installMujocoErrorHandlers();

//! Compiles an MJCF document held in memory (through MuJoCo's virtual file system).
MjModelPtr loadModelFromXml(const std::string& xml);
//! Compiles an MJCF file; its <include> files and assets resolve relative to its directory.
//! Throws MujocoError naming the file for a missing or rejected model.
MjModelPtr loadModelFromFile(const std::string& path);

//! Throws MujocoError if the last step raised a numerical warning (MuJoCo then silently resets
//! the data, which would otherwise hide a diverged simulation).
void throwOnStepWarnings(const mjData* data);

}  // namespace hmd_sim
