// One helper program of the isolated loader: main() hands its arguments and the parser
// of its kinds to loader_main, which does the rest (limits, reply, exit).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dp {

// Parses `file` as `kind` (with the kind's extra arguments) and returns the reply
// payload; throws dp::Error for a file it rejects.
using LoaderRun = std::function<std::string(const std::string &kind, const std::string &file,
                                            const std::vector<std::string> &args)>;

// Never returns normally: ends the process with _exit.
int loader_main(int argc, char **argv, const LoaderRun &run);

}  // namespace dp
