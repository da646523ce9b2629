// hybridyn workspace: maps over two coordinates of a model (grid_continuation.hpp),
// written as CSV and gnuplot figures; for the 3PRS-RRP over the platform
// orientations (alpha, beta) with its singular loci and the case studies marked.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "hybridyn/model.hpp"

namespace hybridyn::cli {

struct WorkspaceRequest {
  std::string out_dir = "out";
  std::vector<std::string> axes;        // two coordinate names; empty: 3PRS alpha,beta
  std::vector<std::string> fixed;       // name=value
  double qz = 0.5256;                   // 3PRS: the platform height
  bool qz_given = false;
  double range_deg = 70, step_deg = 0.5;  // angle axes (deg)
  double range = NAN, step = NAN;         // length axes, in the coordinate's unit (m)
  int threads = 0;
  bool progress = false;                // a progress bar on standard error
  bool figures = true;
  bool tool_position_only = false;      // the output's test on the tool frame's origin alone
};

void workspace(const Model& m, bool prs3, const WorkspaceRequest& r);

}  // namespace hybridyn::cli
