// The project's version string, from CMake's project() call.
#include "model/version.h"

namespace crush {

const char *version() { return CRUSH_VERSION; }

}  // namespace crush
