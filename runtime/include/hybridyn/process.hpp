// Running another program (the C++ compiler, hybridyn-gen, gnuplot) without a
// shell: the arguments are passed as they are, so a file or folder name is
// never parsed as a command.
#pragma once

#include <string>
#include <vector>

namespace hybridyn {

struct ProcessResult {
  int spawn_error = 0;  // errno of a failed start (0: it started)
  int exit_status = -1; // its exit status when it exited normally, otherwise -1 (killed by a signal)
  bool succeeded() const { return spawn_error == 0 && exit_status == 0; }
};

// Runs argv[0] with the arguments argv (argv[0] searched on PATH when it has
// no '/'), in the folder `directory` (empty: the current one), its standard
// output and error into the file `log` (appended to, or truncated first; a
// relative path is the caller's, not `directory`'s), and waits for it.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& log,
                          const std::string& directory = "", bool append_to_log = true);

}  // namespace hybridyn
