// hybridyn draw: a 3D line drawing of any model at a pose (gnuplot splot).
#pragma once

#include <Eigen/Core>
#include <string>

#include "hybridyn/model.hpp"

namespace hybridyn::cli {

struct DrawRequest {
  Eigen::VectorXd q;           // an assembled pose
  double azimuth = 30, elevation = 25;  // deg
  bool labels = false;         // the named points' names
  std::string title;
  std::string out = "robot.png";
};

void draw(const Model& m, const DrawRequest& r);

}  // namespace hybridyn::cli
