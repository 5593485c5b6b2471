#pragma once
/// \file
/// The bundled MuJoCo robots the model tests load, and a temporary file for a test's own MJCF.

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "robosmc/model/mujoco_model.hpp"

namespace robosmc::test {

inline const std::string kRobots = std::string(ROBOSMC_SOURCE_DIR) + "/robots/";

inline std::unique_ptr<MujocoModel> panda() {
  return MujocoModel::load(kRobots + "panda_arm_torque.xml");
}
inline std::unique_ptr<MujocoModel> planar2() {
  return MujocoModel::load(kRobots + "planar2.xml");
}

/// A file in the temporary directory, removed at the end of the test.
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / name) {
    std::ofstream(path) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

}  // namespace robosmc::test
