#pragma once
// The host: one controller run with no world, for a robot's own driver (or
// a ROS node) to talk to over a pipe (docs/sdk.md, "The host protocol").
// Each line it reads on its input holds one control step's readings as a
// JSON object, {"readings": {...}}; for each it writes one line,
// {"step": N, "commands": {...}, "status": {...}}: the commands the
// controller issued from those readings. A trace (swarmsim run --trace)
// can be fed to it as it is: its header line is skipped, and so are the
// lines of robots other than --robot.
#include <iosfwd>
#include <string>
#include <vector>

namespace swarmsim::trace {

// `swarmsim host ARGS` (and the swarmsim-host program): parses `args`
// (options after "host"), loads the plugins, runs the controller over
// `in`. Exit status: 0 at the input's end, 1 the controller failed, 2 bad
// input (command line, plugin, a line that is not readings).
int hostMain(const std::vector<std::string>& args, std::istream& in, std::ostream& out,
             std::ostream& err);

extern const char* const kHostUsage;

}  // namespace swarmsim::trace
