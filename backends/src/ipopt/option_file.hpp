#pragma once
// Ipopt's option file format (ipopt.opt): `name value` pairs separated by white space, `#` to the
// end of a line a comment, a value in double quotes may hold spaces. Read by stride itself, not
// by Ipopt, so that a file that is not there or holds a bad option is an error naming the file
// and the line (Ipopt skips a missing file and reports a bad option only on its log), and so
// that the command line's options can be applied after the file's.

#include <string>
#include <vector>

#include "stride/backends/solver.hpp"

namespace stride::backends {

struct FileOption {
  std::string name;
  OptionValue value;
  int line = 0;  // 1-based, where the name stands
};

/// The options of `path` in file order. On failure returns false and sets `error` to
/// "<path>:<line>: <why>" (or "<path>: <why>" when it cannot be read).
bool read_ipopt_option_file(const std::string& path, std::vector<FileOption>& options,
                            std::string& error);

}  // namespace stride::backends
