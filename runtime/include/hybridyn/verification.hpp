// Verification of a model's compiled code: every generated quantity against a
// computation of it made another way (finite differences of the generated
// energies and constraints, the Euler-Lagrange equations by differences,
// algebraic identities), at random states near the reference pose. What a
// user runs after regenerating (hybridyn verify, hybridyn_add_verification_test)
// and what the project's own tests run on the shipped models.
//
// Scale: the coordinates are compared in normalized units, an angle in rad and
// a length divided by the model's length scale L (the largest distance of a
// point or frame origin from the world origin at the reference pose, at least
// 1e-9 m), so that a robot of millimetres and grams is judged as one of metres
// and kilograms. A check's error is the largest difference over its samples
// divided by the largest magnitude of the quantity it checks over the same
// samples (plus, for a quantity that can vanish, the size of the terms it is
// made of), and it passes when that relative error is at most its tolerance.
// The tolerances sit well above the differences' truncation and rounding
// errors and far below any real mistake (a wrong coefficient, a flipped sign).
#pragma once

#include <string>
#include <vector>

#include "hybridyn/model.hpp"

namespace hybridyn {

struct VerificationOptions {
  int samples = 4;          // random states (>= 1)
  unsigned seed = 1;        // of the states
};

struct VerificationCheck {
  std::string name;         // e.g. "constraint_jacobian"
  std::string against;      // what it is compared with
  int samples = 0;          // states it was evaluated at
  double max_error = 0;     // relative, see above
  double tolerance = 0;
  bool passed = false;
};

struct VerificationReport {
  std::string model;
  std::vector<VerificationCheck> checks;
  int mobility = 0;         // nq - rank J at the samples (the same at all of them, or the check fails)
  int motors = 0;           // nu
  double length_scale = 1;  // L (m)
  double seconds = 0;       // wall time of verify()
  bool passed() const;
  std::vector<std::string> failed() const;
};

// Runs every check. Throws std::invalid_argument for samples < 1 and
// std::runtime_error when no assembled state near the reference pose is found.
VerificationReport verify(const Model& m, const VerificationOptions& options = {});

// One line per check (name, samples, largest error, tolerance, pass/fail) and a summary.
std::string format_report(const VerificationReport& r);
// {"model", "checks": [{"name", "against", "samples", "max_error", "tolerance", "passed"}], "mobility", "passed"}.
std::string format_report_json(const VerificationReport& r);

// The program behind hybridyn_add_verification_test: argv may hold
// --samples N, --seed S, --json. Prints the report; returns 0 when every check
// passed, 1 when one failed, 2 for bad arguments.
int verification_main(const GeneratedModel& generated, int argc, char** argv);

}  // namespace hybridyn
