// Where the rad program finds its data (models, robot settings, plot scripts, the paper's trial
// sets and published figures): for an installed program (cmake --install, then moved anywhere)
// PREFIX/share/rad beside its PREFIX/bin/; for one in a build tree, the source tree.
#pragma once

#include <string>

namespace rad::app {

struct DataPaths {
  std::string models;     // panda.urdf, scene/, dialogue/, verification/, ...
  std::string hw_config;  // franka.yaml, seated_pose.yaml
  std::string scripts;    // plot_trial.py, plot_study.py
  std::string paper;      // the four trial sets of the paper
  std::string emergent;   // the same four protocols with no injected hazards
  std::string reference;  // the paper's published figures (paper.yaml)
};

// Resolved once, at the first call.
const DataPaths& Data();

}  // namespace rad::app
