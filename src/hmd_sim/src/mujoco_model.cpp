#include "hmd_sim/mujoco_model.h"

#include <cstring>
#include <mutex>
#include <vector>

namespace hmd_sim {
namespace {

void throwMujocoError(const char* message) { throw MujocoError(std::string("MuJoCo: ") + message); }

}  // namespace

void installMujocoErrorHandlers() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_error = throwMujocoError; });
}

MjModelPtr loadModelFromXml(const std::string& xml) {
  installMujocoErrorHandlers();
  static constexpr const char* kName = "model.xml";
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: keep it off the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(xml.size())) != 0) {
    throw MujocoError("MuJoCo: could not allocate the virtual model file");
  }
  const int index = mj_findFileVFS(vfs.get(), kName);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::vector<char> error(1024, '\0');
  mjModel* model = mj_loadXML(kName, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw MujocoError(std::string("MuJoCo: model rejected: ") + error.data());
  return MjModelPtr(model);
}

MjModelPtr loadModelFromFile(const std::string& path) {
  installMujocoErrorHandlers();
  std::vector<char> error(1024, '\0');
  mjModel* model;
  try {
    model = mj_loadXML(path.c_str(), nullptr, error.data(), static_cast<int>(error.size()));
  } catch (const MujocoError& e) {
    throw MujocoError(path + ": " + e.what());
  }
  if (model == nullptr) throw MujocoError(path + ": MuJoCo rejected the model: " + error.data());
  return MjModelPtr(model);
}

void throwOnStepWarnings(const mjData* data) {
  for (int kind : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_BADCTRL}) {
    if (data->warning[kind].number > 0) {
      throw MujocoError("MuJoCo: numerical instability (warning " + std::to_string(kind) +
                        ", value index " + std::to_string(data->warning[kind].lastinfo) + ")");
    }
  }
}

}  // namespace hmd_sim
