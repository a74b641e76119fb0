// Small inline scenes for the renderer tests: a floor, a chaotic double pendulum of capsules, a
// falling box and an "arm" whose forearm body the close-up camera follows.
#pragma once

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace rad::render::testing {

inline constexpr const char* kTestScene = R"(
<mujoco model="render_test">
  <option timestep="0.002"/>
  <visual><headlight ambient="0.3 0.3 0.3"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.15 0.2"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="4 4" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" castshadow="true"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="grid"/>
    <body name="link1" pos="0 0 1.2">
      <joint name="j1" type="hinge" axis="0 1 0" damping="0.01"/>
      <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" rgba="0.9 0.6 0.2 1"/>
      <body name="link2" pos="0.4 0 0">
        <joint name="j2" type="hinge" axis="0 1 0" damping="0.01"/>
        <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.035" rgba="0.2 0.6 0.9 1"/>
      </body>
    </body>
    <body name="box" pos="0.6 0.5 0.8">
      <freejoint/>
      <geom type="box" size="0.08 0.08 0.08" rgba="0.8 0.8 0.8 1"/>
    </body>
    <body name="person_upper_arm" pos="-0.5 -0.4 0.9">
      <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.05" rgba="0.85 0.7 0.6 1"/>
      <body name="person_forearm" pos="0 0 -0.3">
        <joint name="elbow" type="hinge" axis="1 0 0" limited="true" range="-2 0" damping="0.5"/>
        <geom type="capsule" fromto="0 0 0 0.28 0 0" size="0.04" rgba="0.85 0.7 0.6 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text through MuJoCo's virtual file system.
inline ModelPtr LoadModel(const char* xml = kTestScene) {
  auto vfs = std::make_unique<mjVFS>();  // megabytes of name tables: keep it off the stack
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(std::strlen(xml)));
  const int file = mj_findFileVFS(vfs.get(), "scene.xml");
  std::memcpy(vfs->filedata[file], xml, std::strlen(xml));
  char error[1000] = "";
  mjModel* m = mj_loadXML("scene.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw std::runtime_error(std::string("test scene: ") + error);
  return ModelPtr(m);
}

// Starts the pendulum off vertical so that any perturbation would grow quickly.
inline DataPtr MakeData(const mjModel& m) {
  DataPtr d(mj_makeData(&m));
  d->qpos[m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, "j1")]] = 0.7;
  d->qpos[m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, "j2")]] = -0.4;
  mj_forward(&m, d.get());
  return d;
}

inline void ExpectNoWarnings(const mjData& d) {
  for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d.warning[i].number, 0) << "MuJoCo warning " << i;
}

// A fresh scratch folder for this test's files.
inline std::string ScratchDir(const std::string& name) {
  std::string dir = std::string(RAD_BINARY_DIR) + "/test_scratch/render/" + name;
  std::string command = "rm -rf '" + dir + "' && mkdir -p '" + dir + "'";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("cannot make " + dir);
  return dir;
}

// Standard output of a shell command, or throws when it fails.
inline std::string RunCommand(const std::string& command) {
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error("command failed: " + command);
  return out;
}

// Entries in a folder (a writer must leave no temporary file behind).
inline size_t FilesIn(const std::string& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace rad::render::testing
