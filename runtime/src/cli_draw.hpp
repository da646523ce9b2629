// hybridyn draw: a 3D line drawing of any model at a pose (gnuplot splot).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hybridyn/model.hpp"

namespace hybridyn::cli {

struct DrawRequest {
  Eigen::VectorXd q;           // an assembled pose
  double azimuth = 30, elevation = 25;  // deg
  bool labels = false;         // the named points' names
  std::string title;
  std::string out = "robot.png";
  bool quiet = false;          // no "wrote ..." line
  bool keep_script = false;    // leave the gnuplot script beside the PNG (OUT.gp)
  // A segment between two named points (indices) drawn thick in red with this title: the link a singularity names.
  int highlight_from = -1, highlight_to = -1;
  std::string highlight_title;
};

void draw(const Model& m, const DrawRequest& r);

// An animated GIF of the poses (one frame each, delay_cs hundredths of a
// second apart), axes fixed over the motion, each frame with its title.
void animate(const Model& m, const std::vector<Eigen::VectorXd>& poses, const std::vector<std::string>& titles,
             const std::string& gif, double azimuth = 30, double elevation = 25, int delay_cs = 10);

}  // namespace hybridyn::cli
