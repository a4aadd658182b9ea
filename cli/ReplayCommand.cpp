// `cavern replay`: placeholder until foundation part 2 lands (reports that it is not available).
#include "Commands.h"
#include "cavern/base/Error.h"

namespace cavern::cli {
int replayCommand(const std::vector<std::string>&) { throw Error("cavern replay: not available in this build yet"); }
int renderCommand(const std::vector<std::string>&) { throw Error("cavern render: not available in this build yet"); }
}  // namespace cavern::cli
